# freemorph: the command line over fm_io and fm_anim.
add_executable(freemorph main.cpp cli.cpp commands.cpp)
target_link_libraries(freemorph PRIVATE fm_io fm_anim)
target_compile_definitions(freemorph PRIVATE FM_VERSION="${PROJECT_VERSION}")
