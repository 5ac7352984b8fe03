#pragma once
// The scene file reader (docs/SCENE_FORMAT.md). Everything it returns has been validated, so
// BuildScene on it cannot fail.
#include <string>

#include "anim/scene_desc.h"

namespace fm {

// Throws ConfigError carrying every problem found, in file order; a file that cannot be read
// gives a single diagnostic (line 0) with the system's reason.
SceneDesc LoadSceneFile(const std::string& path);

// As LoadSceneFile, for text already in memory; `fileNameForMessages` names it in diagnostics.
SceneDesc LoadSceneText(const std::string& text, const std::string& fileNameForMessages);

}  // namespace fm
