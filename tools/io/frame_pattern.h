#pragma once
// Frame sequences named by a pattern: in "out/frame.####.png" every run of '#' stands for the
// frame number, zero-padded to the run's length ("out/frame.0012.png" for frame 12). A number
// with more digits than the run is written whole; a negative one keeps its sign ("-012").
#include <string>
#include <vector>

namespace fm {

// Whether `path` has at least one '#'.
bool IsFramePattern(const std::string& path);

// `pattern` with every run of '#' replaced by `frame`; a path without '#' is returned unchanged.
std::string FramePath(const std::string& pattern, int frame);

// The frames whose files exist in the pattern's folder, ascending: the names FramePath gives
// exactly. Throws ValueError when a '#' is in the folder part of the pattern, IoError when the
// folder cannot be listed (a missing folder has no frames).
std::vector<int> ExistingFrames(const std::string& pattern);

}  // namespace fm
