grader_test(probe_test
  SOURCES probe_test.cpp
  DEPS grader_probe grader_rubric)
