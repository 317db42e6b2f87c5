grader_stage(pipeline
  SOURCES grade_submission.cpp
  DEPS grader_core grader_locate grader_sandbox grader_model grader_compare grader_diagnose grader_score grader_scene grader_rubric)
