grader_test(model_test SOURCES lighting_model_test.cpp DEPS grader_model)
