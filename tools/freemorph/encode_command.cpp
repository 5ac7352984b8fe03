// freemorph encode: existing frames into a video.
#include <filesystem>

#include "core/error.h"
#include "tools/freemorph/commands.h"
#include "tools/freemorph/frame_pipeline.h"
#include "tools/io/atomic_file.h"
#include "tools/io/frame_pattern.h"
#include "tools/io/image_reader.h"
#include "tools/io/video_writer.h"

namespace fm::cli {

void RunEncode(const EncodeOptions& options, const RunContext& run) {
  const std::string& pattern = options.inputPattern;
  std::vector<int> frames;
  if (options.frames) {
    frames = options.frames->Expand();
  } else {
    frames = ExistingFrames(pattern);
    if (frames.empty()) throw IoError(pattern, "no file matches the pattern");
    for (std::size_t i = 1; i < frames.size(); ++i)
      if (frames[i] != frames[i - 1] + 1)
        throw IoError(FramePath(pattern, frames[i - 1] + 1),
                      "missing: the frames found run from " + std::to_string(frames.front()) +
                          " to " + std::to_string(frames.back()) +
                          " with a gap (choose a run with --frames)");
  }
  // Every input is there before the video is begun, so a missing frame costs nothing.
  for (int f : frames) {
    const std::string path = FramePath(pattern, f);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw IoError(path, "no such file");
  }
  const std::filesystem::path target(options.outputPath);
  RemoveStaleTempFiles(target.parent_path(),
                       [&](const std::string& name) { return name == target.filename().string(); });

  Rgb8Image first = ReadRgb8Image(FramePath(pattern, frames.front()));
  const int width = first.width, height = first.height;
  VideoWriter video(options.outputPath, width, height, options.fps, options.video);
  std::optional<FrameProgress> progress;
  progress.emplace(run.err, run.Progress(options.quiet), int(frames.size()));

  const std::function<Rgb8Image(int, const std::atomic<bool>&)> read =
      [&](int index, const std::atomic<bool>&) {
        if (index == 0) return std::move(first);
        return ReadRgb8Image(FramePath(pattern, frames[std::size_t(index)]));
      };
  const std::function<void(int, Rgb8Image&)> encode = [&](int index, Rgb8Image& image) {
    const int frame = frames[std::size_t(index)];
    if (image.width != width || image.height != height)
      throw IoError(FramePath(pattern, frame),
                    "is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                        " but the first frame is " + std::to_string(width) + "x" +
                        std::to_string(height));
    video.Write(image);
    progress->Done(frame);
  };
  RunPipeline<Rgb8Image>(int(frames.size()), run.cancel, read, encode);
  progress.reset();
  video.Finish();
  if (!options.quiet) run.out << "wrote " << options.outputPath << "\n" << std::flush;
}

}  // namespace fm::cli
