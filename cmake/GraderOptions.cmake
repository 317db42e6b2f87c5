# Compile options shared by every target of the project.
function(grader_default_options target)
  # -Wno-restrict: GCC 12 reports false -Wrestrict positives inside std::string's operator+ at -O2/-O3
  # (GCC bug 105329).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion -Wno-restrict)
  if(GRADER_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(GRADER_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# A library of one pipeline stage: grader_stage(NAME SOURCES... DEPS ...).
function(grader_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(grader_${name} STATIC ${ARG_SOURCES})
  target_include_directories(grader_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(grader_${name} PUBLIC ${ARG_DEPS})
  grader_default_options(grader_${name})
endfunction()
