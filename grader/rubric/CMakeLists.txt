# The rubrics in rubrics/ listed here are built into the binary; the first is the default.
set(builtin_rubrics lab-3.1-phong lab-3.1-lambert)
set(GRADER_EMBEDDED_RUBRICS "")
foreach(id IN LISTS builtin_rubrics)
  set(file ${PROJECT_SOURCE_DIR}/rubrics/${id}.toml)
  file(READ ${file} content)
  string(APPEND GRADER_EMBEDDED_RUBRICS "    {\"${id}\", R\"grader_rubric(${content})grader_rubric\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
configure_file(builtin_rubrics.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_rubrics.cpp @ONLY)

grader_stage(rubric
  SOURCES rubric.cpp load.cpp ${CMAKE_CURRENT_BINARY_DIR}/builtin_rubrics.cpp
  DEPS grader_core grader_model tomlplusplus::tomlplusplus)
