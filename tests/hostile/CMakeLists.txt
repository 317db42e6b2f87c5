# The hostile-input corpus: every case through the real CLI, one ctest test per case.
# The corpus (corpus.h) is shared with bench/hostile_bench.
add_library(hostile_corpus STATIC corpus.cpp)
target_include_directories(hostile_corpus PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(hostile_corpus PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
grader_default_options(hostile_corpus)

# Its hang guards (above the grader's own wall-clock guard for each case's budget, three times longer in
# sanitizer builds) can pass ctest's default 300 s; the grader's own guards end every case before.
grader_test(hostile_test
  SOURCES hostile_test.cpp
  DEPS hostile_corpus grader_sandbox nlohmann_json::nlohmann_json
  TIMEOUT 3000)
target_compile_definitions(hostile_test PRIVATE GRADER_EXE="$<TARGET_FILE:grader>")
target_include_directories(hostile_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(hostile_test grader grader-worker)
