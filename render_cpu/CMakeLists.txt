add_library(fm_render_cpu STATIC frame.cpp renderer.cpp texture_pass.cpp)
target_link_libraries(fm_render_cpu PUBLIC fm_core Threads::Threads)
# Image textures are read through OpenImageIO in texture_image.cpp alone.
if(FM_ENABLE_IO)
  target_sources(fm_render_cpu PRIVATE texture_image.cpp)
  target_link_libraries(fm_render_cpu PRIVATE OpenImageIO::OpenImageIO)
else()
  target_sources(fm_render_cpu PRIVATE texture_image_none.cpp)
endif()
