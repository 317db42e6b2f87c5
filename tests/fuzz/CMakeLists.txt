# Fuzz targets (README.md). Each <name>_fuzzer.cpp defines LLVMFuzzerTestOneInput.
#   always:          <name>_replay (the target + replay_main.cpp, any compiler) and the ctest test
#                    fuzz_replay_<name>, which replays corpus/<name> and regressions/<name>;
#   GRADER_FUZZ=ON:  <name>_fuzzer, the libFuzzer executable (clang; scripts/fuzz.sh runs them).
if(GRADER_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GRADER_FUZZ needs clang (libFuzzer); use the fuzz preset: cmake --preset fuzz")
endif()

# FuzzedDataProvider.h is a header of clang's; GCC builds of the replays take a copy of an installed clang's
# (copied alone: clang's include folder also holds its own stddef.h and the like, which GCC must not see).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(GLOB _grader_fdp_headers /usr/lib/llvm-*/lib/clang/*/include/fuzzer/FuzzedDataProvider.h)
  list(SORT _grader_fdp_headers COMPARE NATURAL ORDER DESCENDING)
  if(_grader_fdp_headers)
    list(GET _grader_fdp_headers 0 _grader_fdp_header)
    set(GRADER_FUZZED_DATA_PROVIDER_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/provider)
    configure_file(${_grader_fdp_header} ${GRADER_FUZZED_DATA_PROVIDER_INCLUDE}/fuzzer/FuzzedDataProvider.h COPYONLY)
  endif()
endif()

# grader_fuzz_target(NAME DEPS libs... [PROVIDER]): PROVIDER for targets that use FuzzedDataProvider.
function(grader_fuzz_target name)
  cmake_parse_arguments(ARG "PROVIDER" "" "DEPS" ${ARGN})
  if(ARG_PROVIDER AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND NOT GRADER_FUZZED_DATA_PROVIDER_INCLUDE)
    message(STATUS "fuzz: no fuzzer/FuzzedDataProvider.h (install clang): ${name}_replay is not built")
    return()
  endif()
  add_executable(${name}_replay replay_main.cpp ${name}_fuzzer.cpp)
  target_link_libraries(${name}_replay PRIVATE ${ARG_DEPS})
  if(ARG_PROVIDER AND GRADER_FUZZED_DATA_PROVIDER_INCLUDE)
    target_include_directories(${name}_replay SYSTEM PRIVATE ${GRADER_FUZZED_DATA_PROVIDER_INCLUDE})
  endif()
  grader_default_options(${name}_replay)
  add_test(NAME fuzz_replay_${name}
           COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true" TIMEOUT 300
                                                      LABELS fuzz)
  if(GRADER_FUZZ)
    add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
    target_link_libraries(${name}_fuzzer PRIVATE ${ARG_DEPS})
    grader_default_options(${name}_fuzzer)
    target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  endif()
endfunction()

grader_fuzz_target(rubric DEPS grader_rubric grader_scene)
grader_fuzz_target(info_log DEPS grader_glsl)
grader_fuzz_target(binding PROVIDER DEPS grader_bind grader_rubric)
grader_fuzz_target(locate DEPS grader_locate)
grader_fuzz_target(archive DEPS grader_intake)

# Writes the generated seeds (archives, binding inputs) into corpus/; run by hand, not built by default:
#   cmake --build <dir> --target fuzz_make_seeds && <dir>/tests/fuzz/fuzz_make_seeds tests/fuzz/corpus
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR GRADER_FUZZED_DATA_PROVIDER_INCLUDE)
  add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL make_seeds.cpp ${PROJECT_SOURCE_DIR}/tests/intake/archive_builder.cpp)
  target_link_libraries(fuzz_make_seeds PRIVATE grader_intake grader_rubric LibArchive::LibArchive)
  if(GRADER_FUZZED_DATA_PROVIDER_INCLUDE)
    target_include_directories(fuzz_make_seeds SYSTEM PRIVATE ${GRADER_FUZZED_DATA_PROVIDER_INCLUDE})
  endif()
  grader_default_options(fuzz_make_seeds)
endif()
