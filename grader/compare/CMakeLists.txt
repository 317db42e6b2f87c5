grader_stage(compare
  SOURCES compare.cpp
  DEPS grader_core)
