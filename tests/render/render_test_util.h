#pragma once
// The example clips as the render tests see them: every file in clips/, each at a few frames.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/texturing.h"
#include "core/error.h"
#include "render_cpu/renderer.h"

namespace fm::test {

inline std::vector<std::string> ClipFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator("clips"))
    if (entry.path().extension() == ".yaml")
      files.push_back("clips/" + entry.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

// A clip's first frame (a static scene's only frame), textures included.
inline SceneData LoadClip(const std::string& path) {
  const Clip clip = LoadClipFile(path);
  ClipTextures textures(clip);
  return TexturedSceneAt(clip, textures, clip.Frames().first);
}

struct ClipFrame {
  std::string clip;
  int frame;
  SceneData scene;

  std::string Name() const { return clip + " frame " + std::to_string(frame); }
};

// The clip at `path`. A build that reads no images (FM_ENABLE_IO=OFF) leaves out, saying so, a
// clip refused for its image texture (the refusal names FM_ENABLE_IO=OFF,
// anim/image_probe_none.cpp); in every other case a clip that does not load is an error.
inline std::optional<Clip> LoadClipThisBuildReads(const std::string& path) {
  try {
    return LoadClipFile(path);
  } catch (const ConfigError& e) {
    if (BuildReadsImages() || std::string(e.what()).find("FM_ENABLE_IO=OFF") == std::string::npos)
      throw;
    std::cout << "[ left out ] " << path << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

// Each clip at its first frame and, when animated, at a middle and its last frame, textures
// advected from the first frame.
inline std::vector<ClipFrame> ClipSampleFrames() {
  std::vector<ClipFrame> frames;
  for (const std::string& path : ClipFiles()) {
    const std::optional<Clip> loaded = LoadClipThisBuildReads(path);
    if (!loaded) continue;
    const Clip& clip = *loaded;
    const FrameRange range = clip.Frames();
    std::vector<int> picks = {range.first};
    if (clip.Animated()) {
      picks.push_back(range.first + range.Count() / 2);
      picks.push_back(range.last);
    }
    picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
    ClipTextures textures(clip);
    for (int f : picks) frames.push_back({path, f, TexturedSceneAt(clip, textures, f)});
  }
  return frames;
}

inline constexpr Method kMethods[] = {Method::Exact, Method::March, Method::Interval};
inline constexpr Precision kPrecisions[] = {Precision::Double, Precision::Float};

// A width × height frame in `method` and `precision` with every buffer (depth, normal, object
// ids, texture coordinates); the rest as the defaults.
inline RenderSettings EveryBufferAt(Method method, Precision precision, int width, int height) {
  RenderSettings s;
  s.trace.method = method;
  s.precision = precision;
  s.width = width;
  s.height = height;
  s.depth = s.normal = s.object = s.uv = true;
  return s;
}

inline const char* MethodName(Method m) {
  return m == Method::Exact ? "exact" : m == Method::March ? "march" : "interval";
}

// "clips/x.yaml frame 3 exact float": what a failure message names.
inline std::string ConfigName(const ClipFrame& cf, Method m, Precision p) {
  return cf.Name() + " " + MethodName(m) + (p == Precision::Float ? " float" : " double");
}

inline bool SameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace fm::test
