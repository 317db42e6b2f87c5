grader_test(core_test SOURCES diagnostic_test.cpp DEPS grader_core)
