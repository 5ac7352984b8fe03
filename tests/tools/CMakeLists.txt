fm_add_test(atomic_file_test SOURCES atomic_file_test.cpp LIBS fm_io)
fm_add_test(image_writer_test SOURCES image_writer_test.cpp LIBS fm_io OpenImageIO::OpenImageIO)
fm_add_test(frame_hash_test SOURCES frame_hash_test.cpp LIBS fm_io)

# Runs the built command on scenes written to a temporary directory.
fm_add_test(cli_test SOURCES cli_test.cpp LIBS fm_io OpenImageIO::OpenImageIO)
target_compile_definitions(cli_test PRIVATE FM_FREEMORPH_EXE="$<TARGET_FILE:freemorph>")
add_dependencies(cli_test freemorph)
