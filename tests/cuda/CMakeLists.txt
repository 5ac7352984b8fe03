# The launch plan runs on the host in every build; the renderer's own tests need the CUDA backend.
fm_add_test(launch_plan_test SOURCES launch_plan_test.cpp LIBS fm_render_cuda fm_render_cpu fm_anim)
if(FM_HAVE_CUDA)
  fm_add_test(cuda_renderer_test SOURCES cuda_renderer_test.cpp
              LIBS fm_render_cuda fm_render_cpu fm_anim)
endif()
