grader_stage(report
  SOURCES text_report.cpp json_report.cpp class_report.cpp
  DEPS grader_pipeline fmt::fmt nlohmann_json::nlohmann_json)
