# fm_render_cuda always exists, so that a caller links one API: with the CUDA backend it launches
# core's kernels, without it every render answers NoDevice (no_device.cpp). The launch plan
# (launch_plan.cpp) is host code in both, so that its tests run without CUDA.
if(FM_HAVE_CUDA)
  find_package(CUDAToolkit REQUIRED)
  # One translation unit holds every kernel for float and double: nvcc is slow, so keep it one.
  add_library(fm_render_cuda STATIC cuda_renderer.cu launch_plan.cpp)
  target_link_libraries(fm_render_cuda PUBLIC fm_core fm_render_cpu PRIVATE CUDA::cudart_static)
  # The reference configuration for bit parity with the host: no fused multiply-add on the device,
  # no contraction in the host pass, no fast maths anywhere.
  target_compile_options(fm_render_cuda PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -diag-suppress=20012 -fmad=false
      -Xcompiler=-ffp-contract=off>)
  set_target_properties(fm_render_cuda PROPERTIES CUDA_STANDARD 20 CUDA_STANDARD_REQUIRED ON)
else()
  add_library(fm_render_cuda STATIC no_device.cpp launch_plan.cpp)
  target_link_libraries(fm_render_cuda PUBLIC fm_core fm_render_cpu)
endif()
