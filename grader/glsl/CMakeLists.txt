grader_stage(glsl
  SOURCES source.cpp info_log.cpp explain.cpp validate.cpp ast_interface.cpp ast_facts.cpp declaration_lines.cpp fast_gl.cpp
  DEPS grader_core glslang::glslang glslang::glslang-default-resource-limits)

# libglslang is built without RTTI. Files that use its AST classes must be too: otherwise
# -fsanitize=undefined (its vptr check) needs type_info for glslang's classes, which the library lacks.
set_source_files_properties(validate.cpp ast_interface.cpp ast_facts.cpp fast_gl.cpp PROPERTIES COMPILE_OPTIONS -fno-rtti)
