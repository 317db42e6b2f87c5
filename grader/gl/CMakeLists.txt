# The only target that links OSMesa. Never link libGL / OpenGL::GL beside it (PLATFORM-NOTES.md).
grader_stage(gl
  SOURCES osmesa_backend.cpp
  DEPS grader_core PkgConfig::OSMESA glm::glm)
target_compile_definitions(grader_gl PRIVATE GL_GLEXT_PROTOTYPES)
