# grader_moodle: Moodle's grading worksheet: its strings per language (one table, with their sources), CSV as
# Moodle writes and reads it, reading a downloaded worksheet and filling its grade and feedback cells.
# Depends on core only; the report stage writes the gradebook with it.
grader_stage(moodle
  SOURCES moodle_strings.cpp csv.cpp worksheet.cpp
  DEPS grader_core fmt::fmt)
