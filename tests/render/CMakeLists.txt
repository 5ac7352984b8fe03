fm_add_test(renderer_test SOURCES renderer_test.cpp LIBS fm_anim fm_render_cpu)
fm_add_test(determinism_test SOURCES determinism_test.cpp LIBS fm_anim fm_render_cpu)
fm_add_test(clips_test SOURCES clips_test.cpp LIBS fm_anim fm_render_cpu fm_io)
fm_add_test(march_accuracy_test SOURCES march_accuracy_test.cpp LIBS fm_anim fm_render_cpu)
