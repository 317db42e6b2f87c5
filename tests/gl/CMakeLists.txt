grader_test(gl_test SOURCES osmesa_backend_test.cpp DEPS grader_gl)
