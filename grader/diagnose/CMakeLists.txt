grader_embed_files(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/catalogue_file.cpp
  HEADER grader/diagnose/catalogue_file.h
  FUNCTION grader::diagnose::embeddedCatalogue
  FILES catalogue=${CMAKE_CURRENT_SOURCE_DIR}/catalogue.toml generated=${CMAKE_CURRENT_SOURCE_DIR}/generated.toml)

grader_stage(diagnose
  SOURCES fault_matching.cpp constant_material.cpp catalogue.cpp source_pointers.cpp metamorphic.cpp terms.cpp localise.cpp ${CMAKE_CURRENT_BINARY_DIR}/catalogue_file.cpp
  DEPS grader_core grader_model grader_compare grader_bind grader_scene tomlplusplus::tomlplusplus fmt::fmt)
