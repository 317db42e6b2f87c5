# The fragment path's run stage: the student's vertex + fragment pair drawn so that the GL interpolates the
# varyings at the sample scene's points. Runs in the worker.
grader_stage(raster
  SOURCES atlas_run.cpp pixel_pictures.cpp
  DEPS grader_core grader_glsl grader_gl grader_bind grader_run grader_scene fmt::fmt)
