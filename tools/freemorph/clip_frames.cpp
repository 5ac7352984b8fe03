#include "tools/freemorph/clip_frames.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "anim/texturing.h"
#include "core/error.h"

namespace fm::cli {

Clip LoadClip(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec) throw IoError(path, ec.message());
  if (std::filesystem::is_directory(status)) throw IoError(path, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, std::strerror(errno));
  return LoadClipFile(path);
}

std::vector<int> SelectFrames(const Clip& clip, const std::optional<FrameSpec>& spec,
                              const std::string& clipPath) {
  const FrameRange range = clip.Frames();
  if (!spec) {
    std::vector<int> frames;
    for (int f = range.first; f <= range.last; ++f) frames.push_back(f);
    return frames;
  }
  if (spec->first < range.first || spec->last > range.last)
    throw UsageError("--frames " + spec->Text() + ": " + clipPath + " has frames " +
                     std::to_string(range.first) + "-" + std::to_string(range.last) +
                     (range.first == 0 && range.last == 0
                          ? " (a scene without a timeline is the single frame 0)"
                          : ""));
  return spec->Expand();
}

void RenderSize(const Clip& clip, const RenderSettings& settings, int& width, int& height) {
  width = settings.width > 0 ? settings.width : clip.Scene().image.width;
  height = settings.height > 0 ? settings.height : clip.Scene().image.height;
}

std::function<FrameBuffers(int, const std::atomic<bool>&)> FrameRenderer(
    const Clip& clip, const std::vector<int>& frames, const RenderSettings& settings,
    Device device) {
  auto textures = std::make_shared<ClipTextures>(clip, settings.threads);
  auto source = std::make_shared<FrameSource>(
      device, settings, int(frames.size()), [&clip, &frames, textures](int index) {
        return TexturedSceneAt(clip, *textures, frames[std::size_t(index)]);
      });
  return [source](int index, const std::atomic<bool>& stop) {
    RenderControl control;
    control.cancel = &stop;
    return source->Render(index, control).buffers;
  };
}

}  // namespace fm::cli
