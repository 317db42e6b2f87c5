# The program path. Unit tests (no Qt, no sandbox): the rubric's [program] section, the project stage (whose
# main() runs, the build tree), the build log parser, the observation reader and the judge on made-up
# observations. Then, labelled "program" (they build and run Qt
# programs in the sandbox, about 30 s a sample): the sandbox test and the golden tests over
# tests/program/students/ through the real CLI. `ctest -L program` runs those alone, `-LE program` the rest.
grader_test(program_unit_test SOURCES program_unit_test.cpp
  DEPS grader_program_judge grader_program_build grader_rubric)
grader_test(program_project_test SOURCES project_test.cpp DEPS grader_program_project grader_program_build)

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
