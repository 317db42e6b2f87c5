include(GoogleTest)

# grader_test(NAME SOURCES... DEPS ...): one GoogleTest executable, its tests registered with ctest.
# Tests read data from the source tree through GRADER_SOURCE_DIR; nothing is copied into build/.
# grader_test(NAME SOURCES... DEPS... [TIMEOUT seconds]): TIMEOUT replaces ctest's default per-test limit
# (the presets' 300 s) for tests whose own hang guards are longer.
# LABELS: ctest labels of its tests (ctest -L / -LE).
function(grader_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  grader_default_options(${name})
  # One variable only: gtest_discover_tests splits a list value ("A=1;B=2") into separate arguments, which shifts
  # every property after it (TIMEOUT, LABELS) out of place, so that ctest drops them. (LP_NUM_THREADS=0, once
  # listed here too, never reached a test for that reason.)
  set(properties ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  if(ARG_TIMEOUT)
    list(APPEND properties TIMEOUT ${ARG_TIMEOUT})
  endif()
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name} PROPERTIES ${properties} DISCOVERY_TIMEOUT 60)
endfunction()

# Unit tests, one folder per stage (mirroring grader/), then end-to-end tests.
foreach(stage core moodle scene model rubric intake locate glsl bind gl run raster compare probe diagnose score sandbox report batch hostile e2e binding-stress error-model program)
  add_subdirectory(${stage})
endforeach()
# The sanitizer build leaves out what its test preset (asan) never runs: the binding stress set (label stress),
# the Qt program tests (program) and fault injection (fault-injection) run in the dev build only (README.md);
# each folder says so where it declares them (8 % of the sanitizer build's compile time).
add_subdirectory(fuzz)
add_subdirectory(bundle)
add_subdirectory(slurm)
