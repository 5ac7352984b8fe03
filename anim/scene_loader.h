#pragma once
// The scene file reader (docs/SCENE_FORMAT.md). Everything it returns has been validated, so
// BuildScene on it cannot fail.
#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/scene_desc.h"
#include "anim/timeline.h"

namespace fm {

// A scene file read whole: the scene as written and its timeline (docs/CLIP_FORMAT.md).
struct ClipDesc {
  SceneDesc scene;
  bool hasTimeline = false;  // false: rate and frames keep their defaults and there are no tracks
  FrameRate rate;
  FrameRange frames;
  std::vector<Track> tracks;  // prepared, in file order
};

// Throws ConfigError with every problem of the scene and of its timeline, like LoadSceneFile.
ClipDesc LoadClipDescFile(const std::string& path);
ClipDesc LoadClipDescText(const std::string& text, const std::string& fileNameForMessages);

// The scene part of a file. A file with a timeline is read as well, and its timeline checked: the
// scene returned is the one the file writes, before any track is applied.
// Throws ConfigError carrying every problem found, in file order; a file that cannot be read
// gives a single diagnostic (line 0) with the system's reason.
SceneDesc LoadSceneFile(const std::string& path);

// As LoadSceneFile, for text already in memory; `fileNameForMessages` names it in diagnostics.
SceneDesc LoadSceneText(const std::string& text, const std::string& fileNameForMessages);

}  // namespace fm
