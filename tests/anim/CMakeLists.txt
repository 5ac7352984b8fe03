fm_add_test(scene_loader_test SOURCES scene_loader_test.cpp LIBS fm_anim)
fm_add_test(scene_build_test SOURCES scene_build_test.cpp LIBS fm_anim)
