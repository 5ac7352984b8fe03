# fm_anim: scenes and clips (YAML -> description structs -> core SceneData), timelines and morphs.
add_library(fm_anim STATIC
  advection.cpp
  blend_table.cpp
  clip.cpp
  curve.cpp
  freeform_state.cpp
  interpolation.cpp
  rotation.cpp
  scene_build.cpp
  scene_loader.cpp
  shape_table.cpp
  suggest.cpp
  target.cpp
  texturing.cpp
  timeline.cpp)
target_link_libraries(fm_anim PUBLIC fm_core PRIVATE yaml-cpp)
fm_image_source(fm_anim image_probe)
