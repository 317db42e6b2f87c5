# The program path (DESIGN.md): the student's Qt program built and run in a sandbox, its GL calls observed,
# the lab's C++ tasks judged. One library per stage: project -> compile (qmake + make) -> run -> observe -> judge, over jail
# (the bubblewrap sandbox). harness/ holds what goes into the student's program: the harness (a source built
# into the grader as text and compiled into the student's program beside their own sources) and the GL spy (a
# preloaded shared object, gl_spy.so beside the grader).

grader_stage(program_jail SOURCES jail/jail.cpp DEPS grader_core)

grader_embed_files(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/harness_files.cpp
  HEADER grader/program/project/harness_source.h
  FUNCTION grader::program::harnessFiles
  FILES grader_harness.cpp=${CMAKE_CURRENT_SOURCE_DIR}/harness/harness.cpp)
grader_stage(program_project SOURCES project/project.cpp ${CMAKE_CURRENT_BINARY_DIR}/harness_files.cpp DEPS grader_core)
grader_stage(program_compile SOURCES compile/build.cpp DEPS grader_program_jail grader_program_project)
grader_stage(program_run SOURCES run/run.cpp DEPS grader_program_jail grader_program_project)
grader_stage(program_observe SOURCES observe/observation.cpp DEPS grader_core nlohmann_json::nlohmann_json)
grader_stage(program_judge SOURCES judge/judge.cpp DEPS grader_program_observe grader_rubric grader_score glm::glm)

# The GL spy is loaded into the student's (uninstrumented) Qt program: never built with the sanitizers.
add_library(gl_spy MODULE harness/gl_spy.cpp)
set_target_properties(gl_spy PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/grader/app)
target_compile_options(gl_spy PRIVATE -Wall -Wextra -O2 $<$<BOOL:${GRADER_WARNINGS_AS_ERRORS}>:-Werror>)
target_link_libraries(gl_spy PRIVATE ${CMAKE_DL_LIBS})
