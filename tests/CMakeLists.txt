include(GoogleTest)

# grader_test(NAME SOURCES... DEPS ...): one GoogleTest executable, its tests registered with ctest.
# Tests read data from the source tree through GRADER_SOURCE_DIR; nothing is copied into build/.
# grader_test(NAME SOURCES... DEPS... [TIMEOUT seconds]): TIMEOUT replaces ctest's default per-test limit
# (the presets' 300 s) for tests whose own hang guards are longer.
function(grader_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  grader_default_options(${name})
  set(properties ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;LP_NUM_THREADS=0")
  if(ARG_TIMEOUT)
    list(APPEND properties TIMEOUT ${ARG_TIMEOUT})
  endif()
  gtest_discover_tests(${name} PROPERTIES ${properties} DISCOVERY_TIMEOUT 60)
endfunction()

# Unit tests, one folder per stage (mirroring grader/), then end-to-end tests.
foreach(stage core scene model rubric intake locate glsl bind gl run compare diagnose score sandbox report batch hostile e2e program)
  add_subdirectory(${stage})
endforeach()
add_subdirectory(fuzz)
