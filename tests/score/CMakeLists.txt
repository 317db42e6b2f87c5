grader_test(score_test SOURCES score_test.cpp DEPS grader_score)
