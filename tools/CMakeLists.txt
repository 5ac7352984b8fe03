# fm_io (tools/io) and the freemorph command (tools/freemorph).
add_subdirectory(io)
add_subdirectory(freemorph)
