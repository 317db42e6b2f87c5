# grader_sandbox: the parent's side (protocol, worker processes). No GL, no glslang.
grader_stage(sandbox
  SOURCES protocol.cpp worker_process.cpp
  DEPS grader_core grader_bind grader_rubric nlohmann_json::nlohmann_json)

# grader_worker_job: the worker's side. Linked only into grader-worker.
grader_stage(worker_job
  SOURCES worker_job.cpp
  DEPS grader_sandbox grader_glsl grader_gl grader_run grader_raster grader_probe grader_scene)
