// freemorph sheet: a contact sheet of labelled thumbnails of a clip.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "tools/freemorph/clip_frames.h"
#include "tools/freemorph/commands.h"
#include "tools/freemorph/contact_sheet.h"
#include "tools/freemorph/frame_pipeline.h"
#include "tools/io/atomic_file.h"
#include "tools/io/image_writer.h"

namespace fm::cli {

void RunSheet(const std::string& clipPath, const SheetOptions& options, const RunContext& run) {
  const Clip clip = LoadClip(clipPath);
  const std::vector<int> all = SelectFrames(clip, options.frames, clipPath);
  const int every =
      options.every > 0
          ? options.every
          : std::max(1, int((all.size() + kSheetDefaultThumbnails - 1) / kSheetDefaultThumbnails));
  std::vector<int> frames;
  for (std::size_t i = 0; i < all.size(); i += std::size_t(every)) frames.push_back(all[i]);

  RenderSettings settings = options.settings;
  if (settings.width == 0) {
    RenderSize(clip, settings, settings.width, settings.height);
    if (settings.width > kSheetDefaultWidth) {
      settings.height = std::max(
          1, int(std::lround(double(settings.height) * kSheetDefaultWidth / settings.width)));
      settings.width = kSheetDefaultWidth;
    }
  }
  const int columns = options.columns > 0 ? options.columns : kSheetDefaultColumns;
  const SheetLayout layout =
      LayoutSheet(int(frames.size()), columns, settings.width, settings.height);
  const std::string output = options.outputPath.empty()
                                 ? std::filesystem::path(clipPath).stem().string() + ".sheet.png"
                                 : options.outputPath;
  AtomicFile file(output);  // claimed now: an unwritable folder fails before the renders

  Rgb8Image sheet = BlankSheet(layout);
  std::optional<FrameProgress> progress;
  progress.emplace(run.err, run.Progress(options.quiet), int(frames.size()));
  const std::function<FrameBuffers(int, const std::atomic<bool>&)> render =
      FrameRenderer(clip, frames, settings, options.device);
  const std::function<void(int, FrameBuffers&)> place = [&](int index, FrameBuffers& frame) {
    Rgb8Image thumb(frame.width, frame.height);
    thumb.rgb = ToSrgb8(frame);
    PlaceThumbnail(sheet, layout, index, thumb, frames[std::size_t(index)]);
    progress->Done(frames[std::size_t(index)]);
  };
  RunPipeline<FrameBuffers>(int(frames.size()), run.cancel, render, place);
  progress.reset();
  WriteRgb8Image(file, sheet);
  file.Commit();
  if (!options.quiet) run.out << "wrote " << output << "\n" << std::flush;
}

}  // namespace fm::cli
