#include "tools/freemorph/cli.h"

#include <charconv>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "anim/scene_desc.h"
#include "core/error.h"
#include "tools/io/image_writer.h"

namespace fm::cli {
namespace {

const char kExitStatus[] =
    "exit status:\n"
    "  0    success\n"
    "  1    internal error\n"
    "  2    usage error: unknown command or flag, missing or bad value\n"
    "  3    invalid scene: every problem is printed to stderr as file:line:col: key: message\n"
    "  4    I/O error: a file could not be read or written\n"
    "  130  cancelled by Ctrl-C (SIGINT); nothing is written\n";

std::string OverviewHelp() {
  return std::string(
             "freemorph: renders free forms, implicit surfaces built from quadrics.\n"
             "\n"
             "usage:\n"
             "  freemorph render SCENE [options]   render SCENE to an image\n"
             "  freemorph validate SCENE           check SCENE and report every problem\n"
             "  freemorph info SCENE               describe the objects, image and camera\n"
             "  freemorph help [COMMAND]           this text, or the reference of COMMAND\n"
             "  freemorph --version                versions of freemorph and its libraries\n"
             "\n") +
         kExitStatus;
}

std::string RenderHelp() {
  const RenderSettings defaults;
  return std::string(
             "usage: freemorph render SCENE [options]\n"
             "\n"
             "Renders SCENE. Without -o and --aov, writes <scene stem>.png in the current\n"
             "directory. Prints \"wrote PATH\" for each file written. Files appear whole or\n"
             "not at all: each is written beside its target under a temporary name and renamed\n"
             "into place only after every requested file was written. Missing parent\n"
             "directories are created.\n"
             "\n"
             "options:\n"
             "  -o, --output PATH   beauty image by extension: .png (8-bit sRGB), .exr (linear\n"
             "                      float RGBA), .tif or .jpg (8-bit sRGB)\n"
             "      --aov PATH      AOV image, .exr: float R, G, B, A, Z (ray distance, inf where\n"
             "                      nothing was hit), N.X, N.Y, N.Z (world normal)\n"
             "      --method M      exact (root isolation, the default) or march\n"
             "      --steps N       march: samples per ray, at least 1 (default ") +
         std::to_string(defaults.trace.march.steps) +
         ")\n"
         "      --bisections K  march: bisections of the first sign change, at least 0\n"
         "                      (default " +
         std::to_string(defaults.trace.march.bisections) +
         ")\n"
         "      --precision P   double (the default) or float\n"
         "      --threads N     worker threads, 0 for one per hardware thread (default " +
         std::to_string(defaults.threads) +
         ")\n"
         "      --tile N        tile side in pixels, at least 1 (default " +
         std::to_string(defaults.tileSize) +
         ")\n"
         "      --size WxH      image size instead of the scene's: sides 1 to " +
         std::to_string(kMaxImageSide) + ",\n                      " +
         std::to_string(kMaxImagePixels) +
         " pixels at most\n"
         "      --md5           print \"md5 HEX\": the MD5 of the 8-bit sRGB RGB frame, rows top\n"
         "                      to bottom\n"
         "  -q, --quiet         print no \"wrote\" lines and no progress\n"
         "  -h, --help          this text\n"
         "\n" +
         kExitStatus;
}

std::string ValidateHelp() {
  return std::string(
             "usage: freemorph validate SCENE\n"
             "\n"
             "Loads and builds SCENE without rendering it. Prints \"SCENE: ok\", or every problem\n"
             "found, one per line on stderr as file:line:col: key: message, and exits with 3.\n"
             "\n") +
         kExitStatus;
}

std::string InfoHelp() {
  return std::string(
             "usage: freemorph info SCENE\n"
             "\n"
             "Describes SCENE: image size, camera, and for each object its name, degree, number\n"
             "of perturbations and of coefficients (10 per quadric, so 10 x (1 + perturbations))\n"
             "and world bounds; then the size of the description, as the scene file and as\n"
             "coefficients stored as doubles.\n"
             "\n") +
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

bool HasExrExtension(const std::string& path) {
  try {
    return BeautyFormatFor(path) == ImageFormat::Exr;
  } catch (const ValueError&) {
    return false;
  }
}

// Whether the command's help was asked for anywhere before "--".
bool WantsHelp(const std::vector<std::string>& args, std::size_t first) {
  for (std::size_t i = first; i < args.size() && args[i] != "--"; ++i)
    if (args[i] == "-h" || args[i] == "--help") return true;
  return false;
}

void ParseRender(ArgReader& reader, Invocation& inv) {
  RenderOptions& opt = inv.render;
  RenderSettings& s = opt.settings;
  std::set<std::string> seen;
  while (!reader.Done()) {
    const std::optional<std::string> next = reader.Next();
    if (!next) continue;
    const std::string& token = *next;
    if (!reader.IsFlag()) {
      if (!inv.scenePath.empty())
        throw UsageError("render: unexpected argument '" + token + "' (one SCENE only)");
      inv.scenePath = token;
      continue;
    }
    const std::string flag = token == "-o" ? "--output" : token == "-q" ? "--quiet" : token;
    if (!seen.insert(flag).second) throw UsageError(flag + " given more than once");
    if (flag == "--output") {
      opt.beautyPath = reader.Value(token);
      try {
        BeautyFormatFor(opt.beautyPath);
      } catch (const ValueError& e) {
        throw UsageError(std::string("--output: ") + e.what());
      }
    } else if (flag == "--aov") {
      opt.aovPath = reader.Value(flag);
      if (!HasExrExtension(opt.aovPath))
        throw UsageError("--aov: " + opt.aovPath + ": AOVs are written as EXR, use .exr");
    } else if (flag == "--method") {
      const std::string v = reader.Value(flag);
      if (v == "exact")
        s.trace.method = Method::Exact;
      else if (v == "march")
        s.trace.method = Method::March;
      else
        throw UsageError("--method: '" + v + "' is not exact or march");
    } else if (flag == "--steps") {
      s.trace.march.steps = ParseInt(flag, reader.Value(flag), 1, std::numeric_limits<int>::max());
    } else if (flag == "--bisections") {
      s.trace.march.bisections =
          ParseInt(flag, reader.Value(flag), 0, std::numeric_limits<int>::max());
    } else if (flag == "--precision") {
      const std::string v = reader.Value(flag);
      if (v == "double")
        s.precision = Precision::Double;
      else if (v == "float")
        s.precision = Precision::Float;
      else
        throw UsageError("--precision: '" + v + "' is not float or double");
    } else if (flag == "--threads") {
      s.threads = ParseInt(flag, reader.Value(flag), 0, 4096);
    } else if (flag == "--tile") {
      s.tileSize = ParseInt(flag, reader.Value(flag), 1, kMaxImageSide);
    } else if (flag == "--size") {
      ParseSize(reader.Value(flag), s.width, s.height);
    } else if (flag == "--md5") {
      reader.NoValue(flag);
      opt.md5 = true;
    } else if (flag == "--quiet") {
      reader.NoValue(flag);
      opt.quiet = true;
    } else {
      throw UsageError("render: unknown option '" + token + "'");
    }
  }
  if (inv.scenePath.empty()) throw UsageError("render: missing SCENE");
  if (opt.beautyPath.empty() && opt.aovPath.empty())
    opt.beautyPath = std::filesystem::path(inv.scenePath).stem().string() + ".png";
  if (!opt.beautyPath.empty() && !opt.aovPath.empty() &&
      std::filesystem::path(opt.beautyPath).lexically_normal() ==
          std::filesystem::path(opt.aovPath).lexically_normal())
    throw UsageError("--output and --aov name the same file");
  s.depth = s.normal = !opt.aovPath.empty();
}

void ParseSceneOnly(ArgReader& reader, Invocation& inv, const std::string& command) {
  while (!reader.Done()) {
    const std::optional<std::string> next = reader.Next();
    if (!next) continue;
    const std::string& token = *next;
    if (reader.IsFlag()) throw UsageError(command + ": unknown option '" + token + "'");
    if (!inv.scenePath.empty())
      throw UsageError(command + ": unexpected argument '" + token + "' (one SCENE only)");
    inv.scenePath = token;
  }
  if (inv.scenePath.empty()) throw UsageError(command + ": missing SCENE");
}

const std::set<std::string_view> kCommands = {"render", "validate", "info"};

}  // namespace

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
  } else {
    inv.command = first == "validate" ? Command::Validate : Command::Info;
    ParseSceneOnly(reader, inv, first);
  }
  return inv;
}

std::string HelpText(const std::string& topic) {
  if (topic.empty() || topic == "help") return OverviewHelp();
  if (topic == "render") return RenderHelp();
  if (topic == "validate") return ValidateHelp();
  if (topic == "info") return InfoHelp();
  throw UsageError("help: unknown command '" + topic + "'");
}

}  // namespace fm::cli
