# fm_io: OpenImageIO and libav* behind small classes; its headers name neither library.

add_library(fm_io STATIC atomic_file.cpp frame_hash.cpp frame_pattern.cpp framemd5.cpp
                         image_reader.cpp image_writer.cpp library_versions.cpp video_writer.cpp)
# fm_anim for FrameRate only (anim/clip.h).
target_link_libraries(fm_io PUBLIC fm_render_cpu fm_anim
                            PRIVATE OpenImageIO::OpenImageIO PkgConfig::LIBAV)
