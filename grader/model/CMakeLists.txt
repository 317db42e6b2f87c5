grader_stage(model
  SOURCES faults.cpp lighting_model.cpp
  DEPS grader_core grader_scene)
