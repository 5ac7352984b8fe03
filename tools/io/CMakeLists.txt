# fm_io: OpenImageIO and libav* behind small classes; its headers name neither library.

add_library(fm_io STATIC atomic_file.cpp frame_hash.cpp image_writer.cpp library_versions.cpp)
target_link_libraries(fm_io PUBLIC fm_render_cpu PRIVATE OpenImageIO::OpenImageIO PkgConfig::LIBAV)
