# grader: the CLI. No GL and no glslang: those live in grader-worker.
add_executable(grader main.cpp common.cpp progress.cpp check_command.cpp grade_command.cpp merge_command.cpp
  explain_command.cpp rubric_command.cpp)
target_link_libraries(grader PRIVATE grader_batch grader_report grader_pipeline CLI11::CLI11 fmt::fmt)
grader_default_options(grader)
# The pictures' module the grader loads when it writes report.html (grader/report/image_codec.h).
add_dependencies(grader grader_image)

# grader-worker: the lean worker (glslang + OSMesa, no OpenImageIO).
add_executable(grader-worker worker_main.cpp)
target_link_libraries(grader-worker PRIVATE grader_worker_job)
grader_default_options(grader-worker)
