# grader_report: every output writer (text, JSON, class outputs, JUnit, GitHub, Gradescope, HTML with pictures).
# Pictures are drawn here from per-vertex outputs, and compared and encoded as PNG by OpenImageIO in
# grader_image.so, a module loaded only when a picture is written (image_codec.h): the grader does not link it.
grader_stage(report
  SOURCES text_report.cpp json_report.cpp class_report.cpp student_paths.cpp
          feedback_text.cpp junit_report.cpp github_report.cpp gradescope_report.cpp
          pictures.cpp image_codec.cpp html_report.cpp
  DEPS grader_pipeline grader_moodle fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# grader_image.so, beside the grader (find_package(OpenImageIO CONFIG) breaks on Debian 12: pkg-config it is).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO)
add_library(grader_image MODULE image/oiio_module.cpp)
set_target_properties(grader_image PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                              LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/grader/app)
target_include_directories(grader_image PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(grader_image PRIVATE PkgConfig::OIIO)
grader_default_options(grader_image)
