# End-to-end tests run the real executables: they must be built first.
grader_test(e2e_test
  SOURCES golden_test.cpp bad_input_test.cpp rubric_check_test.cpp batch_test.cpp formats_test.cpp gradescope_test.cpp
          outside_faults_test.cpp fragment_path_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/intake/archive_builder.cpp
  DEPS nlohmann_json::nlohmann_json grader_intake)
target_compile_definitions(e2e_test PRIVATE GRADER_EXE="$<TARGET_FILE:grader>")
target_include_directories(e2e_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(e2e_test grader grader-worker)

# Faults struck at random moments of a class run, then resumed (issue 13). Root only (it mounts a tmpfs, and runs
# the grader as nobody): label fault-injection, about 2 minutes on the 2-core build machine.
# Not in the sanitizer build (tests/CMakeLists.txt): the asan test preset does not run the label.
if(NOT GRADER_SANITIZE)
  grader_test(fault_injection_test SOURCES fault_injection_test.cpp ${PROJECT_SOURCE_DIR}/tests/intake/archive_builder.cpp
    DEPS grader_intake TIMEOUT 1800 LABELS fault-injection)
  target_compile_definitions(fault_injection_test PRIVATE GRADER_EXE="$<TARGET_FILE:grader>")
  target_include_directories(fault_injection_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(fault_injection_test grader grader-worker)
endif()

# The HTML reports in a real headless browser (Debian's chromium, installed by scripts/install-deps.sh).
grader_test(browser_test SOURCES browser_test.cpp ${PROJECT_SOURCE_DIR}/tests/intake/archive_builder.cpp
  DEPS grader_intake PkgConfig::OIIO)
target_compile_definitions(browser_test PRIVATE GRADER_EXE="$<TARGET_FILE:grader>")
target_include_directories(browser_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(browser_test grader grader-worker)
