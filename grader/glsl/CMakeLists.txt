grader_stage(glsl
  SOURCES source.cpp info_log.cpp explain.cpp validate.cpp
  DEPS grader_core glslang::glslang glslang::glslang-default-resource-limits)
