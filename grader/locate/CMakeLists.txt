grader_stage(locate
  SOURCES locate.cpp
  DEPS grader_core)
