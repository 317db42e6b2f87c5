# The error model's set (README.md): shaders with mistakes outside the hand-written catalogue, each through the
# real CLI, its diagnosis and line pointer asserted from expected.tsv.
grader_test(error_model_test SOURCES error_model_test.cpp DEPS nlohmann_json::nlohmann_json)
target_include_directories(error_model_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(error_model_test PRIVATE GRADER_EXE="$<TARGET_FILE:grader>")
add_dependencies(error_model_test grader grader-worker)
