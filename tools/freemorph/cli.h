#pragma once
// The freemorph command line: what the user asked for, checked in full before anything runs.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/freemorph/device.h"
#include "anim/clip.h"
#include "render_cpu/renderer.h"
#include "tools/io/video_writer.h"

namespace fm::cli {

// The exit status of every outcome; docs/CLI.md and the help text list the same.
enum class Exit : int {
  Ok = 0,
  Internal = 1,
  Usage = 2,
  InvalidScene = 3,
  Io = 4,
  Mismatch = 5,     // check: a frame differs from the reference
  NoDevice = 6,     // --device cuda without a usable CUDA device (or a build without CUDA)
  Cancelled = 130,  // 128 + SIGINT, as a shell reports a process killed by Ctrl-C
};

// A command line that cannot run: unknown command or flag, missing or bad value.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Command { Help, Version, Render, Encode, Check, Sheet, Validate, Info, Tradeoff };

// `--frames A-B[:STEP]` or `--frames N`: A, A + STEP, ... up to B.
struct FrameSpec {
  int first = 0, last = 0, step = 1;

  std::vector<int> Expand() const;
  std::string Text() const;  // as the user would write it
};

struct RenderOptions {
  // Beauty: an image, an image pattern with '#' (one file per frame) or a video (.mp4, .mkv).
  // Empty: none when aovPath or hashPath is given, else <scene stem>.png for one frame and
  // <scene stem>.####.png for several.
  std::string beautyPath;
  std::string aovPath;              // empty: no AOVs; otherwise settings.depth and .normal are on
  std::string hashPath;             // empty: no framemd5
  std::optional<FrameSpec> frames;  // empty: the clip's own range
  RenderSettings settings;
  VideoSettings video;
  bool md5 = false;
  bool quiet = false;
  bool skipExisting = false;
  Device device = Device::Cpu;
  bool labels = false;  // object names drawn on the beauty (tools/freemorph/labels.h)
};

struct EncodeOptions {
  std::string inputPattern;  // frames/frame.####.png
  std::string outputPath;    // .mp4 or .mkv
  FrameRate fps{24, 1};
  std::optional<FrameSpec> frames;  // empty: every frame the pattern finds
  VideoSettings video;
  bool quiet = false;
};

struct CheckOptions {
  std::string againstPath;          // the reference framemd5
  std::string referenceFrames;      // pattern of the reference images; empty: hashes only
  std::string diffPath;             // empty: <against stem>.diff.png beside it
  std::optional<FrameSpec> frames;  // empty: every frame of the reference
  RenderSettings settings;          // width 0: the reference's size
  Device device = Device::Cpu;
  bool quiet = false;
};

struct SheetOptions {
  std::string outputPath;  // empty: <scene stem>.sheet.png
  std::optional<FrameSpec> frames;
  int every = 0;            // 0: so that there are at most kSheetDefaultThumbnails
  int columns = 0;          // 0: min(thumbnails, kSheetDefaultColumns)
  RenderSettings settings;  // width 0: the scene's size, shrunk to kSheetDefaultWidth wide
  Device device = Device::Cpu;
  bool quiet = false;
};

// `tradeoff`: every method and setting timed and compared with a reference render of one frame.
struct TradeoffOptions {
  std::optional<int> frame;  // empty: the clip's first frame
  std::string outDir;        // empty: the current directory
  int repeat = 3;            // timed renders per setting; the median is reported
  RenderSettings settings;   // size, threads and tile only; the sweep sets the rest
  bool quiet = false;
};

inline constexpr int kSheetDefaultThumbnails = 24;
inline constexpr int kSheetDefaultColumns = 6;
inline constexpr int kSheetDefaultWidth = 160;

struct Invocation {
  Command command = Command::Help;
  std::string helpTopic;  // Help: "" for the overview, else a command name
  std::string scenePath;  // the SCENE or CLIP of Render, Check, Sheet, Validate, Info
  RenderOptions render;
  EncodeOptions encode;
  CheckOptions check;
  SheetOptions sheet;
  TradeoffOptions tradeoff;
};

// `args` excludes the program name. Throws UsageError.
Invocation ParseCommandLine(const std::vector<std::string>& args);

// The overview for "", a command's reference for its name. Throws UsageError for another topic.
std::string HelpText(const std::string& topic);

}  // namespace fm::cli
