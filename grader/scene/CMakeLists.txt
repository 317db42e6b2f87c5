grader_stage(scene
  SOURCES mesh.cpp harness_scene.cpp scenarios.cpp fragment_samples.cpp
  DEPS grader_core)
