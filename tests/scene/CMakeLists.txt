grader_test(scene_test SOURCES scene_test.cpp DEPS grader_scene)
