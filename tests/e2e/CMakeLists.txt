# End-to-end tests run the real executables: they must be built first.
grader_test(e2e_test SOURCES golden_test.cpp bad_input_test.cpp rubric_check_test.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(e2e_test PRIVATE GRADER_EXE="$<TARGET_FILE:grader>")
add_dependencies(e2e_test grader grader-worker)
