grader_stage(score
  SOURCES score.cpp power.cpp
  DEPS grader_core grader_compare grader_diagnose grader_rubric grader_scene)
