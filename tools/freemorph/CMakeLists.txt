# freemorph: the command line over fm_io and fm_anim. Everything but main() is fm_cli, so the
# tests can reach the parts that have no command of their own (progress, the contact sheet).
add_library(fm_cli STATIC bitmap_font.cpp check_command.cpp cli.cpp clip_frames.cpp commands.cpp
                          contact_sheet.cpp device.cpp encode_command.cpp labels.cpp progress.cpp quality.cpp
                          render_command.cpp sheet_command.cpp tradeoff.cpp tradeoff_command.cpp
                          tradeoff_plot.cpp)
target_link_libraries(fm_cli PUBLIC fm_io fm_anim fm_render_cuda Threads::Threads)

add_executable(freemorph main.cpp)
target_link_libraries(freemorph PRIVATE fm_cli)
target_compile_definitions(freemorph PRIVATE FM_VERSION="${PROJECT_VERSION}")
