# The binding stress set (README.md): the set's labels proven against the CPU reference with each shader driven
# as its own program would drive it (oracle_test). It carries the ctest label "stress".
add_library(stress_set STATIC stress_set.cpp)
target_include_directories(stress_set PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(stress_set PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
grader_default_options(stress_set)

# grader_test() with a label: the same executable set-up and environment, and LABELS stress on every test. Each
# property value is a single word here: gtest_discover_tests pairs PROPERTIES as name/value words, so a list
# value ("A=1;B=2") would keep its first element only and shift every property after it.
function(stress_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE stress_set ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  grader_default_options(${name})
  gtest_discover_tests(${name}
    PROPERTIES ENVIRONMENT MESA_SHADER_CACHE_DISABLE=true ENVIRONMENT_MODIFICATION LP_NUM_THREADS=set:0 LABELS stress
    DISCOVERY_TIMEOUT 60)
endfunction()

stress_test(oracle_test SOURCES oracle_test.cpp DEPS grader_gl grader_model grader_compare grader_rubric grader_scene)
