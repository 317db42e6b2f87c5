grader_test(batch_test SOURCES protocol_test.cpp worker_process_test.cpp DEPS grader_batch grader_scene)
