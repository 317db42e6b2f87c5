grader_stage(pipeline
  SOURCES grade_submission.cpp grade_program.cpp pictures.cpp shared_jobs.cpp
  DEPS grader_core grader_locate grader_sandbox grader_model grader_compare grader_diagnose grader_score grader_scene grader_rubric
       grader_program_compile grader_program_run grader_program_judge grader_intake fmt::fmt)
