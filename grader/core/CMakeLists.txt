grader_stage(core
  SOURCES diagnostic.cpp glsl_type.cpp scenario.cpp
  DEPS glm::glm)
