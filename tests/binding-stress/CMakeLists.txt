# The binding stress set (README.md): every shader through the real CLI (stress_test, one ctest test per shader),
# and the set's labels proven against the CPU reference with each shader driven as its own program would drive
# it (oracle_test). Both carry the ctest label "stress": `ctest --preset dev -L stress`.
# Not in the sanitizer build (tests/CMakeLists.txt): the asan test preset does not run the label.
if(GRADER_SANITIZE)
  return()
endif()
add_library(stress_set STATIC stress_set.cpp)
target_include_directories(stress_set PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(stress_set PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
grader_default_options(stress_set)

# grader_test() with a label: the same executable set-up and environment, and LABELS stress. Each property value
# is a single word here: gtest_discover_tests pairs PROPERTIES as name/value words, so a list value ("A=1;B=2")
# would keep its first element only and shift every property after it.
# WHOLE: one ctest test runs the whole executable (its gtest output still names every failing shader) instead
# of one process per gtest test, for a suite whose tests share one costly set-up.
function(stress_test name)
  cmake_parse_arguments(ARG "WHOLE" "TIMEOUT" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE stress_set ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  grader_default_options(${name})
  if(ARG_WHOLE)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;LP_NUM_THREADS=0" LABELS stress TIMEOUT ${ARG_TIMEOUT})
  else()
    gtest_discover_tests(${name}
      PROPERTIES ENVIRONMENT MESA_SHADER_CACHE_DISABLE=true ENVIRONMENT_MODIFICATION LP_NUM_THREADS=set:0 LABELS stress
      DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

stress_test(stress_test SOURCES stress_test.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(stress_test PRIVATE GRADER_EXE="$<TARGET_FILE:grader>")
add_dependencies(stress_test grader grader-worker)

# One GL context for all 131 shaders: about a minute on the 2-core build machine under load (0.4 s a shader); its
# timeout is a hang guard far above that, sanitizer builds included.
stress_test(oracle_test WHOLE TIMEOUT 1200
  SOURCES oracle_test.cpp DEPS grader_gl grader_model grader_compare grader_rubric grader_scene)

# The fast GL settings against Mesa's defaults over every shader of the project (glsl/fast_gl.h): a few minutes.
stress_test(fast_gl_test WHOLE TIMEOUT 1800
  SOURCES fast_gl_test.cpp DEPS grader_pipeline grader_report grader_glsl)
target_compile_definitions(fast_gl_test PRIVATE GRADER_WORKER_EXE="$<TARGET_FILE:grader-worker>")
add_dependencies(fast_gl_test grader-worker)
