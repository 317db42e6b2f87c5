grader_stage(scene
  SOURCES mesh.cpp harness_scene.cpp scenarios.cpp
  DEPS grader_core)
