add_library(fm_core STATIC affine.cpp blend.cpp bounds.cpp error.cpp polygonize.cpp shapes.cpp
  mip_texture.cpp texture.cpp texture_lookup.cpp tree_bounds.cpp)
target_include_directories(fm_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fm_core PUBLIC glm::glm)
