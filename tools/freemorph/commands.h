#pragma once
// The work behind each subcommand. Errors leave as the library's typed exceptions; main maps them
// to exit codes.
#include <atomic>
#include <ostream>
#include <string>

#include "tools/freemorph/cli.h"
#include "tools/freemorph/progress.h"

namespace fm::cli {

// How the commands report while they run: where progress goes, how, and the flag Ctrl-C sets.
struct RunContext {
  const std::atomic<bool>& cancel;
  bool stderrIsTerminal = false;
  std::ostream& out;
  std::ostream& err;

  // Bar on a terminal, lines otherwise, none when `quiet`.
  ProgressStyle Progress(bool quiet) const {
    return quiet              ? ProgressStyle::None
           : stderrIsTerminal ? ProgressStyle::Bar
                              : ProgressStyle::Lines;
  }
};

// Loads, renders and writes; prints "wrote PATH" lines and md5 lines to `out`, progress to
// `err`. Throws Cancelled once `cancel` is set: the frame in hand is not committed.
void RunRender(const std::string& clipPath, const RenderOptions& options, const RunContext& run);

// Reads the frames and writes the video; prints "wrote PATH".
void RunEncode(const EncodeOptions& options, const RunContext& run);

// Exit::Ok when every frame matches the reference, Exit::Mismatch otherwise.
Exit RunCheck(const std::string& clipPath, const CheckOptions& options, const RunContext& run);

void RunSheet(const std::string& clipPath, const SheetOptions& options, const RunContext& run);

// Writes tradeoff.csv, tradeoff.md and tradeoff.png into options.outDir; prints one progress
// line per setting to `err`, then "wrote PATH" for each file.
void RunTradeoff(const std::string& scenePath, const TradeoffOptions& options,
                 const RunContext& run);

// Prints "CLIP: ok"; throws ConfigError with every problem otherwise.
void RunValidate(const std::string& clipPath, std::ostream& out);

void RunInfo(const std::string& clipPath, std::ostream& out);

}  // namespace fm::cli
