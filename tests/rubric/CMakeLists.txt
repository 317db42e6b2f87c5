grader_test(rubric_test SOURCES rubric_test.cpp DEPS grader_rubric)
