add_library(fm_render_cpu STATIC frame.cpp renderer.cpp texture_pass.cpp)
target_link_libraries(fm_render_cpu PUBLIC fm_core Threads::Threads)
fm_image_source(fm_render_cpu texture_image)
