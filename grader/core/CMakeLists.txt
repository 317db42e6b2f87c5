grader_stage(core
  SOURCES diagnostic.cpp file_name.cpp glsl_type.cpp outside_fault.cpp process_memory.cpp scenario.cpp utf8.cpp varying_meaning.cpp version.cpp
  DEPS glm::glm)
target_compile_definitions(grader_core PRIVATE GRADER_VERSION="${PROJECT_VERSION}")
