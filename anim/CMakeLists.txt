# fm_anim: the scene loader (YAML -> description structs -> core SceneData).
