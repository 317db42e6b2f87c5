grader_test(report_test SOURCES class_report_test.cpp DEPS grader_report)
