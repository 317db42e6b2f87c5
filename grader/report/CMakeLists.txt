# grader_report: every output writer (text, JSON, class outputs, JUnit, GitHub, Gradescope, HTML with pictures).
# Pictures are drawn here from per-vertex outputs, and written and compared with OpenImageIO
# (find_package(OpenImageIO CONFIG) breaks on Debian 12: pkg-config it is).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO)
grader_stage(report
  SOURCES text_report.cpp json_report.cpp class_report.cpp student_paths.cpp
          feedback_text.cpp junit_report.cpp github_report.cpp gradescope_report.cpp
          pictures.cpp html_report.cpp
  DEPS grader_pipeline grader_moodle fmt::fmt nlohmann_json::nlohmann_json PkgConfig::OIIO)
