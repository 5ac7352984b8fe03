# fm_anim: the scene loader (YAML -> description structs -> core SceneData).
add_library(fm_anim STATIC scene_build.cpp scene_loader.cpp)
target_link_libraries(fm_anim PUBLIC fm_core PRIVATE yaml-cpp)
