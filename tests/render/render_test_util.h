#pragma once
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "anim/scene_build.h"
#include "anim/scene_loader.h"

namespace fm::test {

inline std::vector<std::string> ClipFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator("clips"))
    if (entry.path().extension() == ".yaml") files.push_back("clips/" + entry.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

inline SceneData LoadClip(const std::string& path) { return BuildScene(LoadSceneFile(path)); }

}  // namespace fm::test
