# fm_io: OpenImageIO and libav* behind small classes; its headers name neither library.

add_library(fm_io STATIC atomic_file.cpp frame_hash.cpp frame_pattern.cpp framemd5.cpp
                         image_reader.cpp image_writer.cpp library_versions.cpp video_writer.cpp)
# Uses anim/frame_rate.h, a header of plain structs, and no other part of anim.
target_link_libraries(fm_io PUBLIC fm_render_cpu
                            PRIVATE OpenImageIO::OpenImageIO PkgConfig::LIBAV)
