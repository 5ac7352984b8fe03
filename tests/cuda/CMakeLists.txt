if(TARGET fm_render_cuda)
  fm_add_test(cuda_smoke_test SOURCES cuda_smoke_test.cpp LIBS fm_render_cuda fm_render_cpu fm_anim)
endif()
