// freemorph render: frames of a clip to images, image sequences, a video and a framemd5.
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "anim/texturing.h"
#include "core/error.h"
#include "tools/freemorph/clip_frames.h"
#include "tools/freemorph/commands.h"
#include "tools/freemorph/frame_pipeline.h"
#include "tools/freemorph/labels.h"
#include "tools/io/atomic_file.h"
#include "tools/io/frame_hash.h"
#include "tools/io/frame_pattern.h"
#include "tools/io/framemd5.h"
#include "tools/io/image_reader.h"
#include "tools/io/image_writer.h"
#include "tools/io/video_writer.h"

namespace fm::cli {
namespace {

// "tiles DONE/TOTAL" redrawn in place on a terminal while a single frame renders, erased however
// the render ends.
class TileProgress {
 public:
  explicit TileProgress(std::ostream& err) : err_(err) {}
  ~TileProgress() { err_ << "\r\x1b[2K" << std::flush; }
  TileProgress(const TileProgress&) = delete;
  TileProgress& operator=(const TileProgress&) = delete;

  void Show(int tilesDone, int tiles) {
    err_ << "\rtiles " << tilesDone << "/" << tiles << std::flush;
  }

 private:
  std::ostream& err_;
};

// What happens to one frame, decided before it renders. The files to write are claimed then,
// so an unwritable folder fails before the first render, not after it.
struct FramePlan {
  int frame = 0;
  std::optional<AtomicFile> beauty, aov;  // to write
  std::vector<std::string> kept;          // --skip-existing: files already complete
  bool render = false;
  bool rehash = false;  // hash the kept beauty file instead of rendering
};

struct FrameItem {
  FramePlan plan;
  std::optional<FrameBuffers> buffers;  // when plan.render
};

bool IsRegularFile(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

// PNG and TIFF frames hold exactly the 8-bit bytes that are hashed; EXR and JPEG do not.
bool HoldsHashedBytes(const std::string& path) {
  const ImageFormat format = BeautyFormatFor(path);
  return format == ImageFormat::Png || format == ImageFormat::Tiff;
}

// Temporary files that a killed run left beside any of `targets`.
void RemoveStaleTempFiles(const std::vector<std::string>& targets) {
  std::map<std::filesystem::path, std::set<std::string>> byFolder;
  for (const std::string& t : targets) {
    const std::filesystem::path p(t);
    byFolder[p.parent_path()].insert(p.filename().string());
  }
  for (const auto& [folder, names] : byFolder)
    fm::RemoveStaleTempFiles(folder, [&](const std::string& n) { return names.contains(n); });
}

}  // namespace

void RunRender(const std::string& clipPath, const RenderOptions& options, const RunContext& run) {
  const Clip clip = LoadClip(clipPath);
  const std::vector<int> frames = SelectFrames(clip, options.frames, clipPath);
  const int count = int(frames.size());

  std::string beauty = options.beautyPath;
  const std::string& aov = options.aovPath;
  const std::string& hashPath = options.hashPath;
  if (beauty.empty() && aov.empty() && hashPath.empty())
    beauty = std::filesystem::path(clipPath).stem().string() + (count == 1 ? ".png" : ".####.png");
  const bool video = IsVideoPath(beauty);
  const std::string images = video ? "" : beauty;  // the beauty image or pattern, if any
  if (count > 1) {
    for (const auto& [flag, path] : {std::pair{"--output", images}, std::pair{"--aov", aov}})
      if (!path.empty() && !IsFramePattern(path))
        throw UsageError(std::string(flag) + " " + path + " names one file for " +
                         std::to_string(count) +
                         " frames: put a run of '#' where the frame number goes "
                         "(frame.####.png), or choose one frame with --frames N");
  }
  int width = 0, height = 0;
  RenderSize(clip, options.settings, width, height);
  const bool wantHash = !hashPath.empty() || options.md5;
  const bool skip = options.skipExisting;

  std::vector<std::string> targets;
  for (int f : frames) {
    if (!images.empty()) targets.push_back(FramePath(images, f));
    if (!aov.empty()) targets.push_back(FramePath(aov, f));
  }
  if (video) targets.push_back(beauty);
  if (!hashPath.empty()) targets.push_back(hashPath);
  RemoveStaleTempFiles(targets);

  std::optional<VideoWriter> videoWriter;
  bool videoKept = false;
  if (video) {
    if (skip && IsRegularFile(beauty)) {
      videoKept = true;
    } else {
      // A step of S shows every S-th frame: the same motion at 1/S the frame rate.
      const std::int64_t step = options.frames ? options.frames->step : 1;
      const FrameRate rate = clip.Rate();
      videoWriter.emplace(beauty, width, height, FrameRate{rate.num, rate.den * step},
                          options.video);
    }
  }
  std::optional<FrameMd5Writer> hash;
  if (!hashPath.empty()) hash.emplace(hashPath, clip.Rate(), width, height);

  auto plan = [&](int frame) {
    FramePlan p;
    p.frame = frame;
    const std::string b = images.empty() ? "" : FramePath(images, frame);
    const std::string a = aov.empty() ? "" : FramePath(aov, frame);
    const bool bKept = !b.empty() && skip && IsRegularFile(b);
    const bool aKept = !a.empty() && skip && IsRegularFile(a);
    if (!b.empty() && !bKept) p.beauty.emplace(b);
    if (!a.empty() && !aKept) p.aov.emplace(a);
    if (bKept) p.kept.push_back(b);
    if (aKept) p.kept.push_back(a);
    p.render = p.beauty || p.aov || videoWriter;
    if (!p.render && wantHash) {
      p.rehash = bKept && HoldsHashedBytes(b);
      p.render = !p.rehash;
    }
    return p;
  };

  // A frame's plan is made when first needed: at its turn, or before when the device looks
  // ahead for the next frame to queue. Either way it is made once, on the rendering thread.
  std::vector<std::optional<FramePlan>> plans(frames.size());
  auto planAt = [&](int index) -> FramePlan& {
    std::optional<FramePlan>& p = plans[std::size_t(index)];
    if (!p) p = plan(frames[std::size_t(index)]);
    return *p;
  };

  std::optional<TileProgress> tiles;
  std::optional<FrameProgress> progress;
  if (count == 1) {
    if (!options.quiet && run.stderrIsTerminal) tiles.emplace(run.err);
  } else {
    progress.emplace(run.err, run.Progress(options.quiet), count);
  }

  // Textured objects carry samples from the clip's first frame; frames render in order, so
  // the advection steps forward once per frame whatever frames were chosen.
  ClipTextures textures(clip, options.settings.threads);
  FrameSource source(
      options.device, options.settings, count,
      [&](int index) { return TexturedSceneAt(clip, textures, frames[std::size_t(index)]); },
      [&](int index) { return planAt(index).render; });
  const std::function<FrameItem(int, const std::atomic<bool>&)> produce =
      [&](int index, const std::atomic<bool>& stop) {
        FrameItem item;
        item.plan = std::move(planAt(index));
        if (item.plan.render) {
          RenderControl control;
          control.cancel = &stop;
          if (tiles) control.progress = [&](int done, int all) { tiles->Show(done, all); };
          RenderedFrame frame = source.Render(index, control);
          if (options.labels) DrawObjectLabels(frame.scene, frame.buffers);
          item.buffers = std::move(frame.buffers);
        }
        return item;
      };

  const std::function<void(int, FrameItem&)> consume = [&](int, FrameItem& item) {
    FramePlan& p = item.plan;
    std::string md5;
    if (item.buffers) {
      const FrameBuffers& frame = *item.buffers;
      if (p.beauty) WriteBeautyImage(*p.beauty, frame);
      if (p.aov) WriteAovExr(*p.aov, frame);
      if (videoWriter || wantHash) {
        Rgb8Image rgb;
        rgb.width = frame.width;
        rgb.height = frame.height;
        rgb.rgb = ToSrgb8(frame);
        if (videoWriter) videoWriter->Write(rgb);
        if (wantHash) md5 = Md5Hex(rgb.rgb.data(), rgb.rgb.size());
      }
    } else if (p.rehash) {
      const std::string kept = FramePath(images, p.frame);
      const Rgb8Image rgb = ReadRgb8Image(kept);
      if (rgb.width != width || rgb.height != height)
        throw IoError(kept, "is " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height) +
                                " but the frames render at " + std::to_string(width) + "x" +
                                std::to_string(height) +
                                "; remove it, or render without --skip-existing");
      md5 = Md5Hex(rgb.rgb.data(), rgb.rgb.size());
    }
    if (run.cancel.load()) throw Cancelled();
    tiles.reset();  // before the "wrote" lines: a terminal shows both streams on one screen
    for (std::optional<AtomicFile>* file : {&p.beauty, &p.aov}) {
      if (!*file) continue;
      (*file)->Commit();
      if (!options.quiet) run.out << "wrote " << (*file)->Target().string() << "\n";
    }
    if (!options.quiet)
      for (const std::string& k : p.kept) run.out << "kept " << k << "\n";
    if (hash) hash->Add(p.frame, md5);
    if (options.md5) run.out << "md5 " << md5 << "\n";
    run.out << std::flush;
    if (progress) progress->Done(p.frame);
  };

  RunPipeline<FrameItem>(count, run.cancel, produce, consume);
  progress.reset();

  if (videoWriter) {
    videoWriter->Finish();
    if (!options.quiet) run.out << "wrote " << beauty << "\n";
  } else if (videoKept && !options.quiet) {
    run.out << "kept " << beauty << "\n";
  }
  if (hash) {
    hash->Commit();
    if (!options.quiet) run.out << "wrote " << hashPath << "\n";
  }
  run.out << std::flush;
}

}  // namespace fm::cli
