# grader_batch: a whole class. Intake's submissions go to N worker processes; each finished one is journaled;
# the class outputs (gradebook, results, manifest) and `merge` of shards. After report: it writes reports.
grader_stage(batch
  SOURCES output_folder.cpp journal.cpp shard.cpp class_grading.cpp class_outputs.cpp merge.cpp
  DEPS grader_intake grader_pipeline grader_report fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
