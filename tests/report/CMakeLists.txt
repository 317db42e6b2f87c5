grader_test(report_test SOURCES class_report_test.cpp html_report_test.cpp pictures_test.cpp
  DEPS grader_report grader_worker_job)

# The tool formats (JUnit, GitHub, Gradescope): no GL needed.
grader_test(report_formats_test SOURCES formats_test.cpp DEPS grader_report)
