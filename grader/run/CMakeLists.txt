grader_stage(run
  SOURCES harness_run.cpp
  DEPS grader_core grader_glsl grader_gl grader_bind grader_scene)
