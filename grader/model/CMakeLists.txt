grader_stage(model
  SOURCES lighting_model.cpp
  DEPS grader_core grader_scene)
