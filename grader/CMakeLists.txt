# One library per pipeline stage (DESIGN.md). Each depends only on core and on stages before it:
# core -> scene -> model -> rubric -> intake -> locate -> glsl -> bind -> gl -> run -> raster -> compare -> probe -> diagnose
#      -> score
#      -> program (the program path: jail, project, compile, run, observe, judge)
#      -> sandbox (worker protocol, worker processes) -> pipeline (one submission) -> report -> batch (a class) -> app
# moodle (Moodle's grading worksheet) depends on core only; report and batch use it.
add_subdirectory(core)
add_subdirectory(moodle)
add_subdirectory(scene)
add_subdirectory(model)
add_subdirectory(rubric)
add_subdirectory(intake)
add_subdirectory(locate)
add_subdirectory(glsl)
add_subdirectory(bind)
add_subdirectory(gl)
add_subdirectory(run)
add_subdirectory(raster)
add_subdirectory(compare)
add_subdirectory(probe)
add_subdirectory(diagnose)
add_subdirectory(score)
add_subdirectory(program)
add_subdirectory(sandbox)
add_subdirectory(pipeline)
add_subdirectory(report)
add_subdirectory(batch)
add_subdirectory(app)
