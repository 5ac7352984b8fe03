fm_add_test(atomic_file_test SOURCES atomic_file_test.cpp LIBS fm_io)
fm_add_test(image_writer_test SOURCES image_writer_test.cpp LIBS fm_io OpenImageIO::OpenImageIO)
fm_add_test(image_reader_test SOURCES image_reader_test.cpp LIBS fm_io OpenImageIO::OpenImageIO)
fm_add_test(frame_hash_test SOURCES frame_hash_test.cpp LIBS fm_io)
fm_add_test(frame_pattern_test SOURCES frame_pattern_test.cpp LIBS fm_io)
fm_add_test(framemd5_test SOURCES framemd5_test.cpp LIBS fm_io)
# Reads the videos back through libavformat and libavcodec.
fm_add_test(video_writer_test SOURCES video_writer_test.cpp LIBS fm_io PkgConfig::LIBAV)
fm_add_test(cli_parts_test SOURCES cli_parts_test.cpp LIBS fm_cli)
fm_add_test(frame_source_test SOURCES frame_source_test.cpp LIBS fm_cli)

# Run the built command on scenes written to a temporary directory.
foreach(name cli_test cli_sequence_test)
  fm_add_test(${name} SOURCES ${name}.cpp LIBS fm_io OpenImageIO::OpenImageIO PkgConfig::LIBAV)
  target_compile_definitions(${name} PRIVATE FM_FREEMORPH_EXE="$<TARGET_FILE:freemorph>")
  add_dependencies(${name} freemorph)
endforeach()

fm_add_test(cli_device_test SOURCES cli_device_test.cpp LIBS fm_render_cuda)
target_compile_definitions(cli_device_test PRIVATE FM_FREEMORPH_EXE="$<TARGET_FILE:freemorph>")
add_dependencies(cli_device_test freemorph)

fm_add_test(golden_framemd5_test SOURCES golden_framemd5_test.cpp)
target_compile_definitions(golden_framemd5_test PRIVATE FM_FREEMORPH_EXE="$<TARGET_FILE:freemorph>")
add_dependencies(golden_framemd5_test freemorph)

# freemorph tradeoff's metrics, front, tables and plot; the --quality and --tolerance parsing.
fm_add_test(tradeoff_test SOURCES tradeoff_test.cpp LIBS fm_cli)
fm_add_test(quality_test SOURCES quality_test.cpp LIBS fm_cli)
fm_add_test(cli_tradeoff_test SOURCES cli_tradeoff_test.cpp LIBS fm_cli OpenImageIO::OpenImageIO)
target_compile_definitions(cli_tradeoff_test PRIVATE FM_FREEMORPH_EXE="$<TARGET_FILE:freemorph>")
add_dependencies(cli_tradeoff_test freemorph)
fm_add_test(labels_test SOURCES labels_test.cpp LIBS fm_cli)

fm_add_test(cli_texture_test SOURCES cli_texture_test.cpp
            LIBS fm_io fm_render_cuda OpenImageIO::OpenImageIO)
target_compile_definitions(cli_texture_test PRIVATE FM_FREEMORPH_EXE="$<TARGET_FILE:freemorph>")
add_dependencies(cli_texture_test freemorph)
