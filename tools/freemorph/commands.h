#pragma once
// The work behind each subcommand. Errors leave as the library's typed exceptions; main maps them
// to exit codes.
#include <atomic>
#include <ostream>
#include <string>

#include "tools/freemorph/cli.h"

namespace fm::cli {

// Loads, renders and writes; prints "wrote PATH" lines and the md5 line to `out`, progress to
// `err` when `progressToErr`. Throws Cancelled once `cancel` is set, before any file is committed.
void RunRender(const std::string& scenePath, const RenderOptions& options,
               const std::atomic<bool>& cancel, bool progressToErr, std::ostream& out,
               std::ostream& err);

// Prints "SCENE: ok"; throws ConfigError with every problem otherwise.
void RunValidate(const std::string& scenePath, std::ostream& out);

void RunInfo(const std::string& scenePath, std::ostream& out);

}  // namespace fm::cli
