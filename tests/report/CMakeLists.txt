grader_test(report_test SOURCES class_report_test.cpp html_report_test.cpp pictures_test.cpp
  DEPS grader_report grader_worker_job)
target_compile_definitions(report_test PRIVATE GRADER_IMAGE_MODULE_PATH="$<TARGET_FILE:grader_image>")
add_dependencies(report_test grader_image)

# The tool formats (JUnit, GitHub, Gradescope): no GL needed.
grader_test(report_formats_test SOURCES formats_test.cpp DEPS grader_report)
