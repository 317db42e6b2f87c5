# Benchmarks: ratios measured in one run, medians. Run: build/default/bench/grading_bench [repetitions]
add_executable(grading_bench grading_bench.cpp)
target_link_libraries(grading_bench PRIVATE grader_worker_job grader_pipeline)
target_compile_definitions(grading_bench PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 GRADER_EXE="$<TARGET_FILE:grader>"
                                                 GRADER_WORKER_EXE="$<TARGET_FILE:grader-worker>")
add_dependencies(grading_bench grader grader-worker)
grader_default_options(grading_bench)

# The default scenarios' power over the fault catalogue (singles and pairs). Run: build/default/bench/fault_power
add_executable(fault_power fault_power.cpp)
target_link_libraries(fault_power PRIVATE grader_score)
grader_default_options(fault_power)

# A whole class through `grader grade` against the summed GL floor of its shaders.
# Run: build/default/bench/class_bench [students] [repetitions] [workers] [share of copies]
add_executable(class_bench class_bench.cpp)
target_link_libraries(class_bench PRIVATE grader_worker_job nlohmann_json::nlohmann_json)
target_compile_definitions(class_bench PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRADER_EXE="$<TARGET_FILE:grader>")
add_dependencies(class_bench grader grader-worker)
grader_default_options(class_bench)

# A class at scale (500 and 5,000 students by default): throughput, peak memory, journal and output size.
# Run: build/default/bench/scale_bench [workers] [size ...]
add_executable(scale_bench scale_bench.cpp)
target_include_directories(scale_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(scale_bench PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(scale_bench PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRADER_EXE="$<TARGET_FILE:grader>")
add_dependencies(scale_bench grader grader-worker)
grader_default_options(scale_bench)

# The hostile-input corpus (tests/hostile/corpus.h), each case's time as medians.
# Run: build/default/bench/hostile_bench [repetitions] [case ...]
add_executable(hostile_bench hostile_bench.cpp ${PROJECT_SOURCE_DIR}/tests/hostile/corpus.cpp)
target_include_directories(hostile_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hostile_bench PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(hostile_bench PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRADER_EXE="$<TARGET_FILE:grader>")
add_dependencies(hostile_bench grader grader-worker)
grader_default_options(hostile_bench)

# The program path (build + run + observe per student) and its share of a class run.
# Run: build/default/bench/program_bench [class copies] [repetitions] [workers]
add_executable(program_bench program_bench.cpp)
target_link_libraries(program_bench PRIVATE grader_program_compile grader_program_run grader_program_judge grader_rubric)
target_compile_definitions(program_bench PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRADER_EXE="$<TARGET_FILE:grader>"
                                                 GRADER_GL_SPY_PATH="$<TARGET_FILE:gl_spy>")
add_dependencies(program_bench grader grader-worker gl_spy)
grader_default_options(program_bench)

# The fragment path: one vertex + fragment pair against its GL floor, and a class's throughput on 2 workers.
# Run: build/default/bench/fragment_bench [repetitions]
add_executable(fragment_bench fragment_bench.cpp)
target_link_libraries(fragment_bench PRIVATE grader_worker_job grader_pipeline)
target_compile_definitions(fragment_bench PRIVATE GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  GRADER_EXE="$<TARGET_FILE:grader>"
                                                  GRADER_WORKER_EXE="$<TARGET_FILE:grader-worker>")
add_dependencies(fragment_bench grader grader-worker)
grader_default_options(fragment_bench)
