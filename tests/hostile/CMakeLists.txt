# The hostile-input corpus: every case through the real CLI, one ctest test per case.
grader_test(hostile_test
  SOURCES hostile_test.cpp
  DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(hostile_test PRIVATE GRADER_EXE="$<TARGET_FILE:grader>")
target_include_directories(hostile_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(hostile_test grader grader-worker)
