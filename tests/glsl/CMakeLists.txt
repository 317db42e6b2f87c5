grader_test(glsl_test SOURCES source_test.cpp info_log_test.cpp explain_test.cpp declaration_lines_test.cpp validate_test.cpp DEPS grader_glsl)
