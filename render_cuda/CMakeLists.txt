find_package(CUDAToolkit REQUIRED)
add_library(fm_render_cuda STATIC smoke.cu)
target_link_libraries(fm_render_cuda PUBLIC fm_core PRIVATE CUDA::cudart)
target_compile_options(fm_render_cuda PRIVATE
  $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -diag-suppress=20012 -fmad=false>)
set_target_properties(fm_render_cuda PROPERTIES CUDA_STANDARD 20 CUDA_STANDARD_REQUIRED ON)
