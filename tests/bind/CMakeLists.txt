grader_test(bind_test SOURCES binding_test.cpp DEPS grader_bind)
