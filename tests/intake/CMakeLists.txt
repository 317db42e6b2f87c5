grader_test(intake_test
  SOURCES archive_builder.cpp archive_test.cpp intake_test.cpp moodle_name_test.cpp submission_hash_test.cpp
  DEPS grader_intake LibArchive::LibArchive)
