# The portable bundle (scripts/make-bundle.sh), packed from this build and run in an empty chroot holding only
# it, /proc, /dev and the submissions. Label "bundle": packing ~520 MB of libraries takes minutes
# (`ctest -L bundle` runs it alone, `ctest -LE bundle` leaves it out). Not in the sanitizer and fuzz builds:
# a bundle carries release executables (packing instrumented ones is no use anyone has), and the dev build's
# run of the test covers the packing and the chroot run.
if(NOT GRADER_SANITIZE AND NOT GRADER_FUZZ)
  add_test(NAME bundle.RunsInAnEmptyRoot
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bundle_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(bundle.RunsInAnEmptyRoot PROPERTIES LABELS bundle TIMEOUT 1800
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endif()
