grader_test(core_test SOURCES diagnostic_test.cpp file_name_test.cpp DEPS grader_core)
