#pragma once
// A clip: a scene plus a timeline of keyframed tracks (docs/CLIP_FORMAT.md). Evaluating the clip
// at a frame applies every track to the scene description and builds the result.
#include <string>
#include <vector>

#include "anim/frame_rate.h"
#include "anim/scene_desc.h"
#include "core/scene.h"

namespace fm {

struct Track;     // defined in anim/timeline.h
struct ClipDesc;  // defined in anim/scene_loader.h

class Clip {
 public:
  Clip();
  ~Clip();
  Clip(Clip&&) noexcept;
  Clip& operator=(Clip&&) noexcept;

  // The scene as the file writes it, before any track is applied.
  const SceneDesc& Scene() const { return scene_; }
  FrameRate Rate() const { return rate_; }
  FrameRange Frames() const { return frames_; }
  bool Animated() const { return !tracks_.empty(); }
  // The tracks, in file order (anim/timeline.h).
  const std::vector<Track>& Tracks() const { return tracks_; }

  // The scene description at `frame` (fractional frames allowed): every track evaluated there and
  // applied. At a key's frame each animated value is exactly the key's value.
  SceneDesc DescriptionAt(double frame) const;
  // DescriptionAt(frame), built. Throws ValueError naming the frame when the scene there cannot be
  // built (an animated value driven out of its domain between or beyond the keys, such as a
  // radius through 0: docs/CLIP_FORMAT.md, "Values between keys").
  SceneData SceneAt(double frame) const;

 private:
  explicit Clip(ClipDesc&& desc);
  friend Clip LoadClipText(const std::string& text, const std::string& fileNameForMessages);
  friend Clip LoadClipFile(const std::string& path);
  SceneDesc scene_;
  FrameRate rate_;
  FrameRange frames_;
  std::vector<Track> tracks_;
};

// Loads a clip file: a scene file (docs/SCENE_FORMAT.md) with an optional `timeline`. A scene
// without one is a clip of the single frame 0 at 24 fps. Throws ConfigError with every problem.
Clip LoadClipFile(const std::string& path);
Clip LoadClipText(const std::string& text, const std::string& fileNameForMessages);

}  // namespace fm
