grader_stage(score
  SOURCES score.cpp
  DEPS grader_core grader_compare grader_rubric grader_scene)
