# The program path. Unit tests (no Qt, no sandbox): the rubric's [program] section, the project stage (whose
# main() runs, the build tree), the build log parser, the observation reader and the judge on made-up
# observations. Then, labelled "program" (they build and run Qt programs in the sandbox, 30 s to a minute a
# sample): the sandbox test, the golden tests over tests/program/students/ through the real CLI and the class
# test (program_batch_test). `ctest -L program` runs those alone, `-LE program` the rest; the asan test
# preset leaves them out.
grader_test(program_unit_test SOURCES program_unit_test.cpp
  DEPS grader_program_judge grader_program_compile grader_rubric)
grader_test(program_project_test SOURCES project_test.cpp DEPS grader_program_project grader_program_compile)

# The labelled tests are not in the sanitizer build (tests/CMakeLists.txt): the asan test preset does not run them.
if(GRADER_SANITIZE)
  return()
endif()

function(grader_program_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  grader_default_options(${name})
  gtest_discover_tests(${name}
    PROPERTIES LABELS program TIMEOUT 600 ENVIRONMENT MESA_SHADER_CACHE_DISABLE=true
    DISCOVERY_TIMEOUT 60)
endfunction()

grader_program_test(program_sandbox_test SOURCES sandbox_test.cpp DEPS grader_program_jail)

grader_program_test(program_golden_test SOURCES golden_test.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(program_golden_test PRIVATE GRADER_EXE="$<TARGET_FILE:grader>")
add_dependencies(program_golden_test grader grader-worker gl_spy)

# One ctest entry for the whole executable: its tests share one graded class (SetUpTestSuite), which a
# ctest process per test would grade again for each.
add_executable(program_batch_test batch_test.cpp ${PROJECT_SOURCE_DIR}/tests/intake/archive_builder.cpp)
target_link_libraries(program_batch_test PRIVATE grader_pipeline grader_rubric grader_intake nlohmann_json::nlohmann_json
                                                 PkgConfig::OIIO GTest::gmock GTest::gtest_main)
target_compile_definitions(program_batch_test PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRADER_EXE="$<TARGET_FILE:grader>"
                                                      GRADER_GL_SPY_PATH="$<TARGET_FILE:gl_spy>")
target_include_directories(program_batch_test PRIVATE ${PROJECT_SOURCE_DIR})
grader_default_options(program_batch_test)
add_dependencies(program_batch_test grader grader-worker gl_spy)
add_test(NAME program_batch_test COMMAND program_batch_test)
set_tests_properties(program_batch_test PROPERTIES LABELS program TIMEOUT 1800 ENVIRONMENT MESA_SHADER_CACHE_DISABLE=true)
