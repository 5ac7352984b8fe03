# fm_io (tools/io) and the freemorph command (tools/freemorph).
