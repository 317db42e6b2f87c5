grader_test(locate_test SOURCES locate_test.cpp DEPS grader_locate)
