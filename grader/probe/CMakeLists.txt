# The probe stage: settles by experiment what the names leave open in a binding. Runs in the worker.
grader_stage(probe
  SOURCES probe.cpp
  DEPS grader_core grader_bind grader_run grader_raster grader_model grader_compare grader_scene)
