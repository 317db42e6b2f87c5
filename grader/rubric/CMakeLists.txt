# The rubrics in rubrics/ listed here are built into the binary; the first is the default.
grader_embed_files(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_rubrics.cpp
  HEADER grader/rubric/builtin.h
  FUNCTION grader::rubric::embeddedRubrics
  FILES lab-3.1-phong=${PROJECT_SOURCE_DIR}/rubrics/lab-3.1-phong.toml
        lab-3.1-lambert=${PROJECT_SOURCE_DIR}/rubrics/lab-3.1-lambert.toml)

grader_stage(rubric
  SOURCES rubric.cpp load.cpp formula.cpp program_section.cpp ${CMAKE_CURRENT_BINARY_DIR}/builtin_rubrics.cpp
  DEPS grader_core grader_model grader_scene tomlplusplus::tomlplusplus)
