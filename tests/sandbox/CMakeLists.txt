grader_test(sandbox_test SOURCES protocol_test.cpp worker_process_test.cpp persistent_worker_test.cpp
  DEPS grader_sandbox grader_scene grader_rubric)
target_compile_definitions(sandbox_test PRIVATE GRADER_WORKER_EXE="$<TARGET_FILE:grader-worker>")
add_dependencies(sandbox_test grader-worker)
