if(FM_HAVE_CUDA)
  fm_add_test(cuda_renderer_test SOURCES cuda_renderer_test.cpp
              LIBS fm_render_cuda fm_render_cpu fm_anim)
endif()
