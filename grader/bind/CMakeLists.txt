grader_stage(bind
  SOURCES binding.cpp
  DEPS grader_core grader_rubric)
