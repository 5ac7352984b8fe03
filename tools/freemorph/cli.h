#pragma once
// The freemorph command line: what the user asked for, checked in full before anything runs.
#include <stdexcept>
#include <string>
#include <vector>

#include "render_cpu/renderer.h"

namespace fm::cli {

// The exit status of every outcome; docs/CLI.md and the help text list the same.
enum class Exit : int {
  Ok = 0,
  Internal = 1,
  Usage = 2,
  InvalidScene = 3,
  Io = 4,
  Cancelled = 130,  // 128 + SIGINT, as a shell reports a process killed by Ctrl-C
};

// A command line that cannot run: unknown command or flag, missing or bad value.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Command { Help, Version, Render, Validate, Info };

struct RenderOptions {
  std::string beautyPath;  // empty: no beauty image (only when aovPath is given)
  std::string aovPath;     // empty: no AOVs; otherwise settings.depth and .normal are on
  RenderSettings settings;
  bool md5 = false;
  bool quiet = false;
};

struct Invocation {
  Command command = Command::Help;
  std::string helpTopic;  // Help: "" for the overview, else a command name
  std::string scenePath;  // Render, Validate, Info
  RenderOptions render;   // Render
};

// `args` excludes the program name. Throws UsageError.
Invocation ParseCommandLine(const std::vector<std::string>& args);

// The overview for "", a command's reference for its name. Throws UsageError for another topic.
std::string HelpText(const std::string& topic);

}  // namespace fm::cli
