# The Moodle worksheet stage, and the model of Moodle's importer (importer_model.*) the end-to-end test runs the
# real gradebook through.
grader_test(moodle_test SOURCES moodle_test.cpp importer_model.cpp DEPS grader_moodle)
target_include_directories(moodle_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# A real `grader grade` of a Moodle class, its gradebook uploaded to the model in en, ca and es.
grader_test(moodle_import_test SOURCES importer_test.cpp importer_model.cpp
                                       ${PROJECT_SOURCE_DIR}/tests/intake/archive_builder.cpp
  DEPS grader_moodle grader_intake nlohmann_json::nlohmann_json)
target_include_directories(moodle_import_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_definitions(moodle_import_test PRIVATE GRADER_EXE="$<TARGET_FILE:grader>")
add_dependencies(moodle_import_test grader grader-worker)
