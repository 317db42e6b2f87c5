# One library per pipeline stage (DESIGN.md). Each depends only on core and on stages before it.
add_subdirectory(core)
add_subdirectory(glsl)
add_subdirectory(gl)
