#pragma once
// What the rendering commands share: loading a clip, choosing its frames, the render size.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tools/freemorph/device.h"
#include "anim/clip.h"
#include "render_cpu/renderer.h"
#include "tools/freemorph/cli.h"

namespace fm::cli {

// LoadClipFile, with an unreadable file reported as an IoError (exit 4) rather than as a scene
// problem.
Clip LoadClip(const std::string& path);

// The frames `spec` names, or the clip's whole range. Throws UsageError for a frame outside the
// clip's range.
std::vector<int> SelectFrames(const Clip& clip, const std::optional<FrameSpec>& spec,
                              const std::string& clipPath);

// The size frames render at: --size, else the scene's image size.
void RenderSize(const Clip& clip, const RenderSettings& settings, int& width, int& height);

// Renders frames[index] of the clip, stopping when `stop` is set: the producer of the frame
// pipeline for commands that render every frame of a list, asked for in order (a FrameSource;
// on CUDA the next frame renders while the caller uses this one).
std::function<FrameBuffers(int, const std::atomic<bool>&)> FrameRenderer(
    const Clip& clip, const std::vector<int>& frames, const RenderSettings& settings,
    Device device = Device::Cpu);

}  // namespace fm::cli
