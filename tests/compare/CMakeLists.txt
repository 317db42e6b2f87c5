grader_test(compare_test SOURCES compare_test.cpp DEPS grader_compare)
