// freemorph check: re-render a clip and compare every frame with a framemd5 reference.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

#include "core/error.h"
#include "tools/freemorph/clip_frames.h"
#include "tools/freemorph/commands.h"
#include "tools/freemorph/frame_pipeline.h"
#include "tools/io/frame_hash.h"
#include "tools/io/frame_pattern.h"
#include "tools/io/framemd5.h"
#include "tools/io/image_reader.h"
#include "tools/io/image_writer.h"

namespace fm::cli {
namespace {

struct PixelStats {
  int maxAbsDifference = 0;  // of 255, over every channel of every pixel
  double psnr = 0.0;         // dB over all channels; +inf for equal images
};

PixelStats Compare(const Rgb8Image& a, const Rgb8Image& b) {
  PixelStats s;
  double squares = 0.0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    const int d = std::abs(int(a.rgb[i]) - int(b.rgb[i]));
    s.maxAbsDifference = std::max(s.maxAbsDifference, d);
    squares += double(d) * d;
  }
  const double mse = squares / double(a.rgb.size());
  s.psnr = mse == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
  return s;
}

// |a - b| per channel, scaled so that the largest difference is 255: a change of one level
// still shows.
Rgb8Image Difference(const Rgb8Image& a, const Rgb8Image& b, int maxAbsDifference) {
  Rgb8Image d(a.width, a.height);
  const int scale = std::max(1, maxAbsDifference);
  for (std::size_t i = 0; i < a.rgb.size(); ++i)
    d.rgb[i] = std::uint8_t(std::abs(int(a.rgb[i]) - int(b.rgb[i])) * 255 / scale);
  return d;
}

std::string Decibels(double psnr) {
  if (std::isinf(psnr)) return "inf dB";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f dB", psnr);
  return buf;
}

std::string DefaultDiffPath(const std::string& against) {
  const std::filesystem::path p(against);
  return (p.parent_path() / (p.stem().string() + ".diff.png")).string();
}

}  // namespace

Exit RunCheck(const std::string& clipPath, const CheckOptions& options, const RunContext& run) {
  const FrameMd5File reference = ReadFrameMd5(options.againstPath);
  const Clip clip = LoadClip(clipPath);

  std::map<std::int64_t, std::string> expected;  // pts -> md5; the first line of a pts counts
  for (const FrameMd5Entry& e : reference.frames) expected.emplace(e.pts, e.md5);
  std::vector<int> frames;
  if (options.frames) {
    frames = SelectFrames(clip, options.frames, clipPath);
    for (int f : frames)
      if (!expected.contains(f))
        throw UsageError("--frames " + options.frames->Text() + ": frame " + std::to_string(f) +
                         " is not in " + options.againstPath);
  } else {
    if (reference.frames.empty()) throw IoError(options.againstPath, "lists no frames to check");
    FrameSpec all{clip.Frames().first, clip.Frames().last, 1};
    for (const auto& [pts, md5] : expected) {
      if (pts < all.first || pts > all.last)
        throw UsageError(options.againstPath + " lists frame " + std::to_string(pts) + " but " +
                         clipPath + " has frames " + all.Text());
      frames.push_back(int(pts));
    }
  }

  RenderSettings settings = options.settings;
  if (settings.width == 0) {
    settings.width = reference.width;
    settings.height = reference.height;
  }
  if (settings.width != reference.width || settings.height != reference.height) {
    run.out << "check: frames render at " << settings.width << "x" << settings.height << " but "
            << options.againstPath << " holds " << reference.width << "x" << reference.height
            << " frames: every frame differs\n"
            << std::flush;
    return Exit::Mismatch;
  }
  const std::string diffPath =
      options.diffPath.empty() ? DefaultDiffPath(options.againstPath) : options.diffPath;

  std::vector<int> differing;
  std::optional<FrameProgress> progress;
  progress.emplace(run.err, run.Progress(options.quiet), int(frames.size()));
  const std::function<FrameBuffers(int, const std::atomic<bool>&)> render =
      FrameRenderer(clip, frames, settings, options.device);
  const std::function<void(int, FrameBuffers&)> compare = [&](int index, FrameBuffers& frame) {
    const int number = frames[std::size_t(index)];
    Rgb8Image rendered(frame.width, frame.height);
    rendered.rgb = ToSrgb8(frame);
    const std::string md5 = Md5Hex(rendered.rgb.data(), rendered.rgb.size());
    const std::string& want = expected.at(number);
    if (md5 != want) {
      differing.push_back(number);
      run.out << "frame " << number << " differs: md5 " << md5 << ", reference " << want << "\n";
      if (!options.referenceFrames.empty()) {
        const std::string refPath = FramePath(options.referenceFrames, number);
        const Rgb8Image ref = ReadRgb8Image(refPath);
        if (ref.width != rendered.width || ref.height != rendered.height)
          throw IoError(refPath, "is " + std::to_string(ref.width) + "x" +
                                     std::to_string(ref.height) + ", the frames " +
                                     std::to_string(rendered.width) + "x" +
                                     std::to_string(rendered.height));
        if (Md5Hex(ref.rgb.data(), ref.rgb.size()) != want)
          run.out << "  note: " << refPath << " does not hash to its line in "
                  << options.againstPath << "\n";
        const PixelStats stats = Compare(rendered, ref);
        run.out << "  max abs difference " << stats.maxAbsDifference << " of 255, PSNR "
                << Decibels(stats.psnr) << " against " << refPath << "\n";
        if (differing.size() == 1) {
          WriteRgb8Image(diffPath, Difference(rendered, ref, stats.maxAbsDifference));
          run.out << "  wrote " << diffPath << " (|render - reference|, scaled so "
                  << stats.maxAbsDifference << " shows as 255)\n";
        }
      }
      run.out << std::flush;
    }
    progress->Done(number);
  };
  RunPipeline<FrameBuffers>(int(frames.size()), run.cancel, render, compare);
  progress.reset();

  if (differing.empty()) {
    run.out << "check: " << frames.size()
            << (frames.size() == 1 ? " frame matches " : " frames match ") << options.againstPath
            << "\n"
            << std::flush;
    return Exit::Ok;
  }
  run.out << "check: " << differing.size() << " of " << frames.size() << " frames differ from "
          << options.againstPath << "; the first is frame " << differing.front() << "\n";
  if (options.referenceFrames.empty())
    run.out << "(give --reference-frames for the pixel differences and a difference image)\n";
  run.out << std::flush;
  return Exit::Mismatch;
}

}  // namespace fm::cli
