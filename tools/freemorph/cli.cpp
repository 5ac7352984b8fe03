#include "tools/freemorph/cli.h"

#include <charconv>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "anim/scene_desc.h"
#include "core/error.h"
#include "tools/freemorph/quality.h"
#include "tools/freemorph/setting_names.h"
#include "tools/io/frame_pattern.h"
#include "tools/io/image_writer.h"

namespace fm::cli {
namespace {

const char kExitStatus[] =
    "exit status:\n"
    "  0    success (check: every frame matches)\n"
    "  1    internal error\n"
    "  2    usage error: unknown command or flag, missing or bad value, frames outside the\n"
    "       clip\n"
    "  3    invalid scene or clip: every problem is printed to stderr as\n"
    "       file:line:col: key: message\n"
    "  4    I/O error: a file could not be read or written (the message names it and gives\n"
    "       the system's or library's reason); files completed before stay\n"
    "  5    check: a frame differs from the reference\n"
    "  6    --device cuda without a usable CUDA device, or in a build without CUDA\n"
    "  130  cancelled by Ctrl-C (SIGINT); frames completed before stay, nothing else is\n"
    "       written\n";

std::string OverviewHelp() {
  return std::string(
             "freemorph: renders free forms, implicit surfaces built from quadrics.\n"
             "\n"
             "usage:\n"
             "  freemorph render CLIP [options]        render CLIP to images, a video or hashes\n"
             "  freemorph encode PATTERN -o VIDEO      assemble existing frames into a video\n"
             "  freemorph check CLIP --against REF     re-render and compare with a framemd5\n"
             "  freemorph sheet CLIP [-o SHEET]        a contact sheet of labelled thumbnails\n"
             "  freemorph validate CLIP                check CLIP and report every problem\n"
             "  freemorph info CLIP                    describe the objects, image and camera\n"
             "  freemorph tradeoff SCENE               time and measure every method's accuracy\n"
             "  freemorph help [COMMAND]               this text, or the reference of COMMAND\n"
             "  freemorph --version                    versions of freemorph and its libraries\n"
             "\n"
             "A CLIP is a scene file, with or without a timeline; a scene without one is the\n"
             "single frame 0. (The first form, freemorph render SCENE, still renders one image.)\n"
             "\n") +
         kExitStatus;
}

// The shortest text that reads back as `x`: 1e-05, 0.001.
std::string Shortest(double x) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, result.ptr);
}

// --method, --steps, --bisections, --tolerance, --precision and --quality.
std::string TraceSettingsHelp() {
  const RenderSettings defaults;
  std::string presets;
  for (const QualityPreset& p : kQualityPresets) {
    presets += presets.empty() ? "" : ", ";
    presets += p.name;
  }
  return "      --method M      exact (root isolation, the default), march or interval\n"
         "      --steps N       march: samples per ray, at least 1 (default " +
         std::to_string(defaults.trace.march.steps) +
         ")\n"
         "      --bisections K  march: bisections of the first sign change, at least 0\n"
         "                      (default " +
         std::to_string(defaults.trace.march.bisections) +
         ")\n"
         "      --tolerance X   interval: stop bisecting at segments X times the ray's span,\n"
         "                      0 < X < 1 (default " +
         Shortest(defaults.trace.interval.tolerance) +
         ")\n"
         "      --precision P   double (the default) or float\n"
         "      --quality Q     " +
         presets +
         ": a preset of method, precision and their\n"
         "                      settings; the flags above, given anywhere, override its fields\n";
}

// --threads and --tile.
std::string ParallelSettingsHelp() {
  const RenderSettings defaults;
  return "      --threads N     worker threads, 0 for one per hardware thread (default " +
         std::to_string(defaults.threads) +
         ")\n"
         "      --tile N        tile side in pixels, at least 1 (default " +
         std::to_string(defaults.tileSize) + ")\n";
}

std::string RenderSettingsHelp() {
  return TraceSettingsHelp() + ParallelSettingsHelp() +
         "      --device D      cpu or cuda (default cpu); cuda without a usable device, or in\n"
         "                      a build without CUDA, exits with status 6\n";
}

std::string SizeHelp(const std::string& what) {
  return "      --size WxH      " + what + ": sides 1 to " + std::to_string(kMaxImageSide) +
         ",\n                      " + std::to_string(kMaxImagePixels) + " pixels at most\n";
}

const char kFramesHelp[] =
    "      --frames A-B[:S]  frames A, A+S, ... up to B (or one frame: --frames N); they\n"
    "                      must lie in the clip's range (default: the whole range)\n";

std::string VideoHelp() {
  const VideoSettings defaults;
  return "      --codec C       h264 or ffv1 instead of the extension's (.mp4: h264, .mkv:\n"
         "                      ffv1; MP4 cannot hold FFV1)\n"
         "      --crf N         H.264 quality, 0 (lossless) to 51, lower is better (default " +
         std::to_string(defaults.crf) +
         ")\n"
         "      --preset NAME   x264 speed: ultrafast ... medium ... veryslow, placebo\n"
         "                      (default " +
         defaults.preset + ")\n";
}

std::string RenderHelp() {
  return std::string(
             "usage: freemorph render CLIP [options]\n"
             "\n"
             "Renders the frames of CLIP. One frame and a plain output name give one image, as\n"
             "`freemorph render scene.yaml -o image.png`; several frames need a name with a run\n"
             "of '#', which each frame fills with its number, zero-padded to the run's length\n"
             "(out/frame.####.png: out/frame.0012.png), or a video name. Without -o, --aov and\n"
             "--hash, writes <stem>.png (one frame) or <stem>.####.png in the current directory.\n"
             "Prints \"wrote PATH\" for each file written. Each file is written beside its\n"
             "target under a temporary name and renamed into place when complete, so it\n"
             "appears whole or not at all; a video appears only once every frame is in it.\n"
             "Missing parent directories are created.\n"
             "\n"
             "options:\n"
             "  -o, --output PATH   beauty by extension: .png (8-bit sRGB), .exr (linear float\n"
             "                      RGBA), .tif or .jpg (8-bit sRGB); .mp4 (H.264) or .mkv\n"
             "                      (FFV1, lossless) for a video at the clip's frame rate\n"
             "                      (divided by the --frames step)\n"
             "      --aov PATH      AOV image, .exr: float R, G, B, A, Z (ray distance, inf where\n"
             "                      nothing was hit), N.X, N.Y, N.Z (world normal)\n") +
         kFramesHelp +
         "      --hash PATH     write the frames' fingerprint in FFmpeg's framemd5 format: the\n"
         "                      MD5 of each 8-bit sRGB RGB24 frame, pts = frame number\n" +
         VideoHelp() +
         "      --skip-existing keep the frames whose files exist (they only ever appear\n"
         "                      whole) and render only the others; --hash reads kept\n"
         "                      .png/.tif frames back to hash them; an existing video is kept\n" +
         RenderSettingsHelp() + SizeHelp("image size instead of the scene's") +
         "      --md5           print \"md5 HEX\" for each frame: the MD5 of the 8-bit sRGB RGB\n"
         "                      frame, rows top to bottom\n"
         "      --labels        draw each object's name under it, in capitals (the beauty only;\n"
         "                      hashes and videos see the labelled frame)\n"
         "  -q, --quiet         print no \"wrote\" lines and no progress\n"
         "  -h, --help          this text\n"
         "\n"
         "Progress goes to stderr: for several frames a bar (frame, frames/s, ETA) on a\n"
         "terminal, else one line per frame; for one frame a tile count on a terminal.\n"
         "\n" +
         kExitStatus;
}

std::string EncodeHelp() {
  return std::string(
             "usage: freemorph encode PATTERN -o VIDEO [options]\n"
             "\n"
             "Assembles existing 8-bit frames (PNG, TIFF, JPEG; all of one size) named by\n"
             "PATTERN, such as 'frames/frame.####.png', into VIDEO. Without --frames, takes\n"
             "every frame the pattern finds, which must be consecutive. The video's first\n"
             "frame is the first one given, at pts 0.\n"
             "\n"
             "options:\n"
             "  -o, --output PATH   .mp4 (H.264) or .mkv (FFV1, lossless); required\n"
             "      --fps R         frame rate: 24, 30000/1001 or 29.97 (default 24)\n") +
         kFramesHelp + VideoHelp() +
         "  -q, --quiet         print no \"wrote\" line and no progress\n"
         "  -h, --help          this text\n"
         "\n" +
         kExitStatus;
}

std::string CheckHelp() {
  return std::string(
             "usage: freemorph check CLIP --against REF.framemd5 [options]\n"
             "\n"
             "Renders the frames REF lists (or --frames, each of which REF must list) at REF's\n"
             "size and compares each frame's MD5 with REF's. Prints \"check: N frames match\n"
             "REF\" and exits 0, or names each differing frame and then the first of them, and\n"
             "exits 5. With --reference-frames, also prints each differing frame's largest\n"
             "difference (of 255) and PSNR, and writes the first one's difference image.\n"
             "\n"
             "options:\n"
             "      --against PATH  the reference framemd5 (freemorph render --hash); required\n") +
         kFramesHelp +
         "      --reference-frames PATTERN\n"
         "                      the reference's frames as images ('ref/frame.####.png')\n"
         "      --diff PATH     where the difference image goes (default: <REF stem>.diff.png\n"
         "                      beside REF): |render - reference| per channel, scaled so the\n"
         "                      largest difference is 255\n" +
         RenderSettingsHelp() + SizeHelp("render size (default: the size REF gives)") +
         "  -q, --quiet         no progress\n"
         "  -h, --help          this text\n"
         "\n" +
         kExitStatus;
}

std::string SheetHelp() {
  return std::string(
             "usage: freemorph sheet CLIP [options]\n"
             "\n"
             "Renders every N-th frame of CLIP as a thumbnail and lays them out left to right,\n"
             "top to bottom, each labelled with its frame number, in one 8-bit image.\n"
             "\n"
             "options:\n"
             "  -o, --output PATH   .png, .tif or .jpg (default: <stem>.sheet.png)\n") +
         kFramesHelp +
         "      --every N       every N-th of those frames, starting with the first (default:\n"
         "                      the smallest N giving at most " +
         std::to_string(kSheetDefaultThumbnails) +
         " thumbnails)\n"
         "      --cols C        thumbnails per row (default: " +
         std::to_string(kSheetDefaultColumns) + ", or fewer thumbnails)\n" +
         SizeHelp("thumbnail size (default: the scene's, shrunk to " +
                  std::to_string(kSheetDefaultWidth) + " wide)") +
         RenderSettingsHelp() +
         "  -q, --quiet         print no \"wrote\" line and no progress\n"
         "  -h, --help          this text\n"
         "\n" +
         kExitStatus;
}

std::string ValidateHelp() {
  return std::string(
             "usage: freemorph validate CLIP\n"
             "\n"
             "Loads and builds CLIP without rendering it. Prints \"CLIP: ok\", or every problem\n"
             "found, one per line on stderr as file:line:col: key: message, and exits with 3.\n"
             "\n") +
         kExitStatus;
}

std::string InfoHelp() {
  return std::string(
             "usage: freemorph info CLIP\n"
             "\n"
             "Describes CLIP at its first frame: frames and frame rate, image size, camera, and\n"
             "for each object its name, degree, number of perturbations and of coefficients\n"
             "(10 per quadric, so 10 x (1 + perturbations)) and world bounds; then the size of\n"
             "the description, as the scene file and as coefficients stored as doubles.\n"
             "\n") +
         kExitStatus;
}

std::string TradeoffHelp() {
  return std::string(
             "usage: freemorph tradeoff SCENE [options]\n"
             "\n"
             "Renders one frame of SCENE (a scene or clip) with every method and setting:\n"
             "march at several step and bisection counts, interval at several tolerances,\n"
             "exact, each in float and double. Times each (ms per frame, the median of\n"
             "--repeat renders after an untimed one) and compares its depth and normals with a\n"
             "reference: double exact, or double interval at tolerance 1e-8 for a scene with\n"
             "trees. Writes tradeoff.csv, tradeoff.md (a table, the Pareto front marked) and\n"
             "tradeoff.png (error against time) into --out.\n"
             "\n"
             "options:\n"
             "      --frame N       the clip frame to render (default: the first)\n"
             "      --out DIR       the folder for the three files (default: the current one)\n"
             "      --repeat N      timed renders per setting, 1 to 1000 (default 3)\n") +
         SizeHelp("image size instead of the scene's") + ParallelSettingsHelp() +
         "  -q, --quiet         print no progress and no \"wrote\" lines\n"
         "  -h, --help          this text\n"
         "\n" +
         kExitStatus;
}

// Flags of one command, in the order given, with their values.
class ArgReader {
 public:
  explicit ArgReader(const std::vector<std::string>& args, std::size_t first)
      : args_(args), next_(first) {}

  bool Done() const { return next_ >= args_.size(); }

  // The next token; for "--flag=value" the flag, with the value kept for Value(). Nothing for
  // the "--" that ends the flags.
  std::optional<std::string> Next() {
    std::string token = args_[next_++];
    inlineValue_.reset();
    if (!flagsEnded_ && token == "--") {
      flagsEnded_ = true;
      return std::nullopt;
    }
    if (!flagsEnded_ && token.starts_with("--")) {
      const std::size_t eq = token.find('=');
      if (eq != std::string::npos) {
        inlineValue_ = token.substr(eq + 1);
        token.resize(eq);
      }
    }
    lastWasFlag_ = !flagsEnded_ && token.size() > 1 && token[0] == '-';
    return token;
  }

  bool IsFlag() const { return lastWasFlag_; }

  std::string Value(const std::string& flag) {
    if (inlineValue_) return *std::exchange(inlineValue_, std::nullopt);
    if (Done()) throw UsageError(flag + " needs a value");
    return args_[next_++];
  }

  // A flag that takes no value must not be given one.
  void NoValue(const std::string& flag) {
    if (inlineValue_) throw UsageError(flag + " takes no value");
  }

 private:
  const std::vector<std::string>& args_;
  std::size_t next_;
  std::optional<std::string> inlineValue_;
  bool flagsEnded_ = false;
  bool lastWasFlag_ = false;
};

int ParseInt(const std::string& flag, const std::string& text, int lo, int hi) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value < lo || value > hi) {
    std::string range = "an integer from " + std::to_string(lo);
    range += hi == std::numeric_limits<int>::max() ? " up" : " to " + std::to_string(hi);
    throw UsageError(flag + ": '" + text + "' is not " + range);
  }
  return value;
}

void ParseSize(const std::string& text, int& width, int& height) {
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string::npos) throw UsageError("--size: '" + text + "' is not WxH");
  width = ParseInt("--size width", text.substr(0, x), 1, kMaxImageSide);
  height = ParseInt("--size height", text.substr(x + 1), 1, kMaxImageSide);
  if ((long long)width * height > kMaxImagePixels)
    throw UsageError("--size: " + text + " is more than " + std::to_string(kMaxImagePixels) +
                     " pixels");
}

// "A-B", "A-B:S" or "N"; A and B may be negative ("-5--1").
FrameSpec ParseFrames(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return UsageError("--frames: '" + text + "' " + why);
  };
  std::string range = text;
  FrameSpec spec;
  const std::size_t colon = text.find(':');
  if (colon != std::string::npos) {
    range = text.substr(0, colon);
    spec.step =
        ParseInt("--frames step", text.substr(colon + 1), 1, std::numeric_limits<int>::max());
  }
  // The '-' between A and B is the first one after A's digits.
  const std::size_t dash = range.find('-', range.starts_with("-") ? 1 : 0);
  const int lo = std::numeric_limits<int>::min() + 1, hi = std::numeric_limits<int>::max() - 1;
  try {
    if (dash == std::string::npos) {
      spec.first = spec.last = ParseInt("--frames", range, lo, hi);
    } else {
      spec.first = ParseInt("--frames", range.substr(0, dash), lo, hi);
      spec.last = ParseInt("--frames", range.substr(dash + 1), lo, hi);
    }
  } catch (const UsageError&) {
    throw bad("is not A-B, A-B:STEP or N");
  }
  if (spec.last < spec.first) throw bad("is reversed: the last frame comes before the first");
  return spec;
}

// "24", "30000/1001" or a decimal such as "29.97" (exactly 2997/100).
FrameRate ParseRate(const std::string& flag, const std::string& text) {
  const auto bad = [&] {
    return UsageError(flag + ": '" + text +
                      "' is not a positive frame rate (24, 30000/1001 or 29.97)");
  };
  std::int64_t num = 0, den = 1;
  auto parse = [&](const std::string& s, std::int64_t& v) {
    const char* end = s.data() + s.size();
    const auto [ptr, ec] = std::from_chars(s.data(), end, v);
    return !s.empty() && ec == std::errc() && ptr == end && v >= 0;
  };
  const std::size_t slash = text.find('/'), dot = text.find('.');
  if (slash != std::string::npos) {
    if (!parse(text.substr(0, slash), num) || !parse(text.substr(slash + 1), den)) throw bad();
  } else if (dot != std::string::npos) {
    const std::string whole = text.substr(0, dot), fraction = text.substr(dot + 1);
    std::int64_t w = 0, f = 0;
    if (fraction.empty() || fraction.size() > 6 || !parse(whole.empty() ? "0" : whole, w) ||
        !parse(fraction, f) || w > 1000000)
      throw bad();
    den = 1;
    for (std::size_t i = 0; i < fraction.size(); ++i) den *= 10;
    num = w * den + f;
  } else if (!parse(text, num)) {
    throw bad();
  }
  if (num <= 0 || den <= 0 || num > std::numeric_limits<int>::max() ||
      den > std::numeric_limits<int>::max())
    throw bad();
  const std::int64_t g = std::gcd(num, den);
  return FrameRate{num / g, den / g};
}

bool HasExrExtension(const std::string& path) {
  try {
    return BeautyFormatFor(path) == ImageFormat::Exr;
  } catch (const ValueError&) {
    return false;
  }
}

bool IsImagePath(const std::string& path) {
  try {
    BeautyFormatFor(path);
    return true;
  } catch (const ValueError&) {
    return false;
  }
}

bool SamePath(const std::string& a, const std::string& b) {
  return !a.empty() && !b.empty() &&
         std::filesystem::path(a).lexically_normal() == std::filesystem::path(b).lexically_normal();
}

// Whether the command's help was asked for anywhere before "--".
bool WantsHelp(const std::vector<std::string>& args, std::size_t first) {
  for (std::size_t i = first; i < args.size() && args[i] != "--"; ++i)
    if (args[i] == "-h" || args[i] == "--help") return true;
  return false;
}

// The entry of `choices` (a range of items with a `name`) whose name is the value of `flag`.
template <class Choices>
const auto& ParseChoice(const std::string& flag, ArgReader& reader, const Choices& choices) {
  const std::string v = reader.Value(flag);
  for (const auto& c : choices)
    if (v == c.name) return c;
  std::string names;
  const std::size_t count = std::size(choices);
  for (std::size_t i = 0; i < count; ++i) {
    names += i == 0 ? "" : i + 1 == count ? " or " : ", ";
    names += std::data(choices)[i].name;
  }
  throw UsageError(flag + ": '" + v + "' is not " + names);
}

// A number strictly between 0 and 1, as --tolerance takes.
double ParseFraction(const std::string& flag, const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !(value > 0.0 && value < 1.0))
    throw UsageError(flag + ": '" + text + "' is not a number greater than 0 and less than 1");
  return value;
}

// The flags every rendering command shares, as they come; then Finish() lets --quality fill in
// what no other flag set, wherever it stood on the line.
class RenderFlags {
 public:
  // `device`: where --device goes; null for a command that renders on the CPU only.
  explicit RenderFlags(RenderSettings& settings, Device* device = nullptr)
      : s_(settings), device_(device) {}

  // False for a flag that is not one of them.
  bool Parse(const std::string& flag, ArgReader& reader) {
    if (flag == "--method") {
      s_.trace.method = ParseChoice(flag, reader, kMethodNames).value;
      given_.method = true;
    } else if (flag == "--steps") {
      s_.trace.march.steps = ParseInt(flag, reader.Value(flag), 1, std::numeric_limits<int>::max());
      given_.steps = true;
    } else if (flag == "--bisections") {
      s_.trace.march.bisections =
          ParseInt(flag, reader.Value(flag), 0, std::numeric_limits<int>::max());
      given_.bisections = true;
    } else if (flag == "--tolerance") {
      s_.trace.interval.tolerance = ParseFraction(flag, reader.Value(flag));
      given_.tolerance = true;
    } else if (flag == "--precision") {
      s_.precision = ParseChoice(flag, reader, kPrecisionNames).value;
      given_.precision = true;
    } else if (flag == "--quality") {
      quality_ = &ParseChoice(flag, reader, kQualityPresets);
    } else if (flag == "--threads") {
      s_.threads = ParseInt(flag, reader.Value(flag), 0, 4096);
    } else if (flag == "--tile") {
      s_.tileSize = ParseInt(flag, reader.Value(flag), 1, kMaxImageSide);
    } else if (flag == "--size") {
      ParseSize(reader.Value(flag), s_.width, s_.height);
    } else if (flag == "--device" && device_) {
      *device_ = ParseChoice(flag, reader, kDeviceNames).value;
    } else {
      return false;
    }
    return true;
  }

  void Finish() {
    if (quality_) ApplyQualityPreset(*quality_, given_, s_);
  }

 private:
  RenderSettings& s_;
  Device* device_;
  ExplicitSettings given_;
  const QualityPreset* quality_ = nullptr;
};

constexpr std::array<Named<VideoCodec>, 2> kCodecNames = {
    {{"h264", VideoCodec::H264}, {"ffv1", VideoCodec::Ffv1}}};

// --codec, --crf, --preset. False for another flag.
bool ParseVideoSetting(const std::string& flag, ArgReader& reader, VideoSettings& v) {
  if (flag == "--codec") {
    v.codec = ParseChoice(flag, reader, kCodecNames).value;
  } else if (flag == "--crf") {
    v.crf = ParseInt(flag, reader.Value(flag), 0, 51);
  } else if (flag == "--preset") {
    v.preset = reader.Value(flag);
    VideoSettings probe;
    probe.preset = v.preset;
    try {
      CheckVideoSettings("probe.mp4", probe);
    } catch (const ValueError& e) {
      throw UsageError(std::string("--preset: ") + e.what());
    }
  } else {
    return false;
  }
  return true;
}

const std::set<std::string> kVideoFlags = {"--codec", "--crf", "--preset"};

// Reads the flags of one command: `onFlag(flag)` handles a (normalised) flag or returns false;
// the first positional argument goes to `positional`.
template <class OnFlag>
void ReadFlags(ArgReader& reader, const std::string& command, std::string& positional,
               const std::string& positionalName, std::set<std::string>& seen, OnFlag onFlag) {
  while (!reader.Done()) {
    const std::optional<std::string> next = reader.Next();
    if (!next) continue;
    const std::string& token = *next;
    if (!reader.IsFlag()) {
      if (!positional.empty())
        throw UsageError(command + ": unexpected argument '" + token + "' (one " + positionalName +
                         " only)");
      positional = token;
      continue;
    }
    const std::string flag = token == "-o" ? "--output" : token == "-q" ? "--quiet" : token;
    if (!seen.insert(flag).second) throw UsageError(flag + " given more than once");
    if (!onFlag(flag, token)) throw UsageError(command + ": unknown option '" + token + "'");
  }
  if (positional.empty()) throw UsageError(command + ": missing " + positionalName);
}

void ParseRender(ArgReader& reader, Invocation& inv) {
  RenderOptions& opt = inv.render;
  std::set<std::string> seen;
  RenderFlags renderFlags(opt.settings, &opt.device);
  ReadFlags(reader, "render", inv.scenePath, "CLIP", seen,
            [&](const std::string& flag, const std::string& token) {
              if (flag == "--output") {
                opt.beautyPath = reader.Value(token);
                if (!IsVideoPath(opt.beautyPath) && !IsImagePath(opt.beautyPath))
                  throw UsageError("--output: " + opt.beautyPath +
                                   ": unknown extension (use .png, .exr, .tif, .jpg for images, "
                                   ".mp4 or .mkv for a video)");
              } else if (flag == "--aov") {
                opt.aovPath = reader.Value(flag);
                if (!HasExrExtension(opt.aovPath))
                  throw UsageError("--aov: " + opt.aovPath + ": AOVs are written as EXR, use .exr");
              } else if (flag == "--hash") {
                opt.hashPath = reader.Value(flag);
              } else if (flag == "--frames") {
                opt.frames = ParseFrames(reader.Value(flag));
              } else if (flag == "--md5") {
                reader.NoValue(flag);
                opt.md5 = true;
              } else if (flag == "--quiet") {
                reader.NoValue(flag);
                opt.quiet = true;
              } else if (flag == "--skip-existing") {
                reader.NoValue(flag);
                opt.skipExisting = true;
              } else if (flag == "--labels") {
                reader.NoValue(flag);
                opt.labels = true;
              } else if (!renderFlags.Parse(flag, reader) &&
                         !ParseVideoSetting(flag, reader, opt.video)) {
                return false;
              }
              return true;
            });
  renderFlags.Finish();
  const bool video = IsVideoPath(opt.beautyPath);
  for (const std::string& f : kVideoFlags)
    if (seen.contains(f) && !video) throw UsageError(f + " needs a video output (-o out.mp4)");
  if (video) {
    try {
      CheckVideoSettings(opt.beautyPath, opt.video);
    } catch (const ValueError& e) {
      throw UsageError(std::string("--output: ") + e.what());
    }
    if (IsFramePattern(opt.beautyPath))
      throw UsageError("--output: " + opt.beautyPath + ": a video is one file; drop the '#'");
  }
  if (SamePath(opt.beautyPath, opt.aovPath))
    throw UsageError("--output and --aov name the same file");
  if (SamePath(opt.hashPath, opt.beautyPath) || SamePath(opt.hashPath, opt.aovPath))
    throw UsageError("--hash names the same file as --output or --aov");
  opt.settings.depth = opt.settings.normal = opt.settings.uv = !opt.aovPath.empty();
}

void ParseEncode(ArgReader& reader, Invocation& inv) {
  EncodeOptions& opt = inv.encode;
  std::set<std::string> seen;
  ReadFlags(reader, "encode", opt.inputPattern, "PATTERN", seen,
            [&](const std::string& flag, const std::string& token) {
              if (flag == "--output") {
                opt.outputPath = reader.Value(token);
              } else if (flag == "--fps") {
                opt.fps = ParseRate(flag, reader.Value(flag));
              } else if (flag == "--frames") {
                opt.frames = ParseFrames(reader.Value(flag));
              } else if (flag == "--quiet") {
                reader.NoValue(flag);
                opt.quiet = true;
              } else if (!ParseVideoSetting(flag, reader, opt.video)) {
                return false;
              }
              return true;
            });
  if (!IsFramePattern(opt.inputPattern))
    throw UsageError("encode: '" + opt.inputPattern +
                     "' is not a pattern: put a run of '#' where the frame number goes "
                     "('frames/frame.####.png')");
  if (opt.outputPath.empty()) throw UsageError("encode: missing -o VIDEO (.mp4 or .mkv)");
  if (!IsVideoPath(opt.outputPath))
    throw UsageError("--output: " + opt.outputPath + ": a video is .mp4 or .mkv");
  try {
    CheckVideoSettings(opt.outputPath, opt.video);
  } catch (const ValueError& e) {
    throw UsageError(std::string("--output: ") + e.what());
  }
}

void ParseCheck(ArgReader& reader, Invocation& inv) {
  CheckOptions& opt = inv.check;
  std::set<std::string> seen;
  RenderFlags renderFlags(opt.settings, &opt.device);
  ReadFlags(reader, "check", inv.scenePath, "CLIP", seen,
            [&](const std::string& flag, const std::string&) {
              if (flag == "--against") {
                opt.againstPath = reader.Value(flag);
              } else if (flag == "--reference-frames") {
                opt.referenceFrames = reader.Value(flag);
              } else if (flag == "--diff") {
                opt.diffPath = reader.Value(flag);
              } else if (flag == "--frames") {
                opt.frames = ParseFrames(reader.Value(flag));
              } else if (flag == "--quiet") {
                reader.NoValue(flag);
                opt.quiet = true;
              } else if (!renderFlags.Parse(flag, reader)) {
                return false;
              }
              return true;
            });
  renderFlags.Finish();
  if (opt.againstPath.empty()) throw UsageError("check: missing --against REF.framemd5");
  if (!opt.referenceFrames.empty() && !IsFramePattern(opt.referenceFrames))
    throw UsageError("--reference-frames: '" + opt.referenceFrames +
                     "' is not a pattern: put a run of '#' where the frame number goes");
  if (!opt.diffPath.empty() && (!IsImagePath(opt.diffPath) || HasExrExtension(opt.diffPath)))
    throw UsageError("--diff: " + opt.diffPath + ": use .png, .tif or .jpg");
}

void ParseSheet(ArgReader& reader, Invocation& inv) {
  SheetOptions& opt = inv.sheet;
  std::set<std::string> seen;
  RenderFlags renderFlags(opt.settings, &opt.device);
  ReadFlags(reader, "sheet", inv.scenePath, "CLIP", seen,
            [&](const std::string& flag, const std::string& token) {
              if (flag == "--output") {
                opt.outputPath = reader.Value(token);
                if (!IsImagePath(opt.outputPath) || HasExrExtension(opt.outputPath))
                  throw UsageError("--output: " + opt.outputPath + ": use .png, .tif or .jpg");
              } else if (flag == "--frames") {
                opt.frames = ParseFrames(reader.Value(flag));
              } else if (flag == "--every") {
                opt.every = ParseInt(flag, reader.Value(flag), 1, std::numeric_limits<int>::max());
              } else if (flag == "--cols") {
                opt.columns = ParseInt(flag, reader.Value(flag), 1, 1024);
              } else if (flag == "--quiet") {
                reader.NoValue(flag);
                opt.quiet = true;
              } else if (!renderFlags.Parse(flag, reader)) {
                return false;
              }
              return true;
            });
  renderFlags.Finish();
}

// The options that shape the frame but not how it is traced: the sweep sets those.
const std::set<std::string> kTradeoffRenderFlags = {"--size", "--threads", "--tile"};

void ParseTradeoff(ArgReader& reader, Invocation& inv) {
  TradeoffOptions& opt = inv.tradeoff;
  std::set<std::string> seen;
  RenderFlags renderFlags(opt.settings);
  ReadFlags(reader, "tradeoff", inv.scenePath, "SCENE", seen,
            [&](const std::string& flag, const std::string&) {
              if (flag == "--frame") {
                opt.frame = ParseInt(flag, reader.Value(flag), std::numeric_limits<int>::min(),
                                     std::numeric_limits<int>::max());
              } else if (flag == "--out") {
                opt.outDir = reader.Value(flag);
                if (opt.outDir.empty()) throw UsageError("--out: the folder name is empty");
              } else if (flag == "--repeat") {
                opt.repeat = ParseInt(flag, reader.Value(flag), 1, 1000);
              } else if (flag == "--quiet") {
                reader.NoValue(flag);
                opt.quiet = true;
              } else if (!kTradeoffRenderFlags.contains(flag) || !renderFlags.Parse(flag, reader)) {
                return false;
              }
              return true;
            });
}

void ParseSceneOnly(ArgReader& reader, Invocation& inv, const std::string& command) {
  std::set<std::string> seen;
  ReadFlags(reader, command, inv.scenePath, "CLIP", seen,
            [](const std::string&, const std::string&) { return false; });
}

const std::set<std::string_view> kCommands = {"render",   "encode", "check",   "sheet",
                                              "validate", "info",   "tradeoff"};

}  // namespace

std::vector<int> FrameSpec::Expand() const {
  std::vector<int> frames;
  for (long long f = first; f <= last; f += step) frames.push_back(int(f));
  return frames;
}

std::string FrameSpec::Text() const {
  std::string text = std::to_string(first);  // appended piecewise: GCC 12's -Wrestrict
  if (last != first) {
    text += '-';
    text += std::to_string(last);
  }
  if (step != 1) {
    text += ':';
    text += std::to_string(step);
  }
  return text;
}

Invocation ParseCommandLine(const std::vector<std::string>& args) {
  Invocation inv;
  if (args.empty()) throw UsageError("missing command");
  const std::string& first = args[0];
  if (first == "-h" || first == "--help") return inv;
  if (first == "--version") {
    if (args.size() > 1) throw UsageError("--version takes no arguments");
    inv.command = Command::Version;
    return inv;
  }
  if (first == "help") {
    if (args.size() > 2) throw UsageError("help: one COMMAND at most");
    if (args.size() == 2) {
      if (!kCommands.contains(args[1]) && args[1] != "help")
        throw UsageError("help: unknown command '" + args[1] + "'");
      inv.helpTopic = args[1];
    }
    return inv;
  }
  if (!kCommands.contains(first)) {
    if (first.starts_with("-")) throw UsageError("unknown option '" + first + "'");
    throw UsageError("unknown command '" + first + "'");
  }
  if (WantsHelp(args, 1)) {
    inv.helpTopic = first;
    return inv;
  }
  ArgReader reader(args, 1);
  if (first == "render") {
    inv.command = Command::Render;
    ParseRender(reader, inv);
  } else if (first == "encode") {
    inv.command = Command::Encode;
    ParseEncode(reader, inv);
  } else if (first == "check") {
    inv.command = Command::Check;
    ParseCheck(reader, inv);
  } else if (first == "sheet") {
    inv.command = Command::Sheet;
    ParseSheet(reader, inv);
  } else if (first == "tradeoff") {
    inv.command = Command::Tradeoff;
    ParseTradeoff(reader, inv);
  } else {
    inv.command = first == "validate" ? Command::Validate : Command::Info;
    ParseSceneOnly(reader, inv, first);
  }
  return inv;
}

std::string HelpText(const std::string& topic) {
  if (topic.empty() || topic == "help") return OverviewHelp();
  if (topic == "render") return RenderHelp();
  if (topic == "encode") return EncodeHelp();
  if (topic == "check") return CheckHelp();
  if (topic == "sheet") return SheetHelp();
  if (topic == "validate") return ValidateHelp();
  if (topic == "info") return InfoHelp();
  if (topic == "tradeoff") return TradeoffHelp();
  throw UsageError("help: unknown command '" + topic + "'");
}

}  // namespace fm::cli
