cmake_minimum_required(VERSION 3.25)
project(shader_grader VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GRADER_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(GRADER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRADER_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; instruments every grader target)" OFF)
option(GRADER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRADER_BUILD_BENCH "Build the benchmarks under bench/" ON)

include(cmake/GraderOptions.cmake)

# Threads must be found before glslang (its config references Threads::Threads).
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)

add_subdirectory(grader)

if(GRADER_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
if(GRADER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
