include(GoogleTest)

# grader_test(NAME SOURCES... DEPS ...): one GoogleTest executable, its tests registered with ctest.
# Tests read data from the source tree through GRADER_SOURCE_DIR; nothing is copied into build/.
function(grader_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  grader_default_options(${name})
  gtest_discover_tests(${name}
    PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;LP_NUM_THREADS=0"
    DISCOVERY_TIMEOUT 60)
endfunction()

# Unit tests, one folder per stage (mirroring grader/), then end-to-end tests.
foreach(stage core moodle scene model rubric intake locate glsl bind gl run compare diagnose score sandbox report batch hostile e2e)
  add_subdirectory(${stage})
endforeach()
add_subdirectory(fuzz)
add_subdirectory(bundle)
