#include "anim/clip.h"

#include <cstdio>

#include "anim/scene_build.h"
#include "anim/scene_loader.h"
#include "anim/timeline.h"

namespace fm {
namespace {

std::string FrameText(double frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", frame);
  return buf;
}

}  // namespace

Clip::Clip() = default;
Clip::~Clip() = default;
Clip::Clip(Clip&&) noexcept = default;
Clip::Clip(ClipDesc&& d) : scene_(std::move(d.scene)) {
  if (!d.hasTimeline) return;
  rate_ = d.rate;
  frames_ = d.frames;
  tracks_ = std::move(d.tracks);
}
Clip& Clip::operator=(Clip&&) noexcept = default;

SceneDesc Clip::DescriptionAt(double frame) const {
  SceneDesc desc = scene_;
  for (const Track& track : tracks_) track.ApplyTo(desc, frame);
  return desc;
}

SceneData Clip::SceneAt(double frame) const {
  const SceneDesc desc = DescriptionAt(frame);
  try {
    return BuildScene(desc);
  } catch (const ValueError& e) {
    // Keys are checked when the clip is read; values between and beyond them are not.
    throw ValueError(scene_.file + ": frame " + FrameText(frame) + ": " + e.what());
  }
}

Clip LoadClipText(const std::string& text, const std::string& fileNameForMessages) {
  return Clip(LoadClipDescText(text, fileNameForMessages));
}

Clip LoadClipFile(const std::string& path) { return Clip(LoadClipDescFile(path)); }

}  // namespace fm
