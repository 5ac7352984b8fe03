#include "tools/io/frame_pattern.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <system_error>

#include "core/error.h"

namespace fm {
namespace {

// As printf's "%0*d": the sign, then the digits zero-padded so that both fill `width`.
std::string Padded(int frame, std::size_t width) {
  const long long value = frame;
  const std::string digits = std::to_string(value < 0 ? -value : value);
  const std::size_t used = digits.size() + (value < 0 ? 1 : 0);
  std::string out = value < 0 ? "-" : "";
  if (used < width) out.append(width - used, '0');
  return out + digits;
}

// The frame number `name` stands for under `pattern`, if FramePath would give exactly `name`.
std::optional<int> MatchFrame(const std::string& pattern, const std::string& name) {
  // The first run's digits decide the number; FramePath then confirms the whole name.
  const std::size_t run = pattern.find('#');
  if (run == std::string::npos || name.compare(0, run, pattern, 0, run) != 0) return std::nullopt;
  std::size_t end = run;
  if (end < name.size() && name[end] == '-') ++end;
  const std::size_t digitsBegin = end;
  while (end < name.size() && end - digitsBegin < 10 && name[end] >= '0' && name[end] <= '9') ++end;
  if (end == digitsBegin) return std::nullopt;
  long long value = std::stoll(name.substr(run, end - run));
  if (value < -2147483647LL || value > 2147483647LL) return std::nullopt;
  const int frame = int(value);
  if (FramePath(pattern, frame) != name) return std::nullopt;
  return frame;
}

}  // namespace

bool IsFramePattern(const std::string& path) { return path.find('#') != std::string::npos; }

std::string FramePath(const std::string& pattern, int frame) {
  std::string out;
  for (std::size_t i = 0; i < pattern.size();) {
    if (pattern[i] != '#') {
      out += pattern[i++];
      continue;
    }
    std::size_t j = i;
    while (j < pattern.size() && pattern[j] == '#') ++j;
    out += Padded(frame, j - i);
    i = j;
  }
  return out;
}

std::vector<int> ExistingFrames(const std::string& pattern) {
  const std::filesystem::path path(pattern);
  const std::string folderPart = path.parent_path().string();
  if (IsFramePattern(folderPart))
    throw ValueError(pattern + ": '#' in a folder name; give the frames explicitly");
  const std::string namePattern = path.filename().string();
  const std::filesystem::path folder = folderPart.empty() ? "." : path.parent_path();
  std::vector<int> frames;
  std::error_code ec;
  if (!std::filesystem::exists(folder, ec)) return frames;
  std::filesystem::directory_iterator it(folder, ec);
  if (ec) throw IoError(folder.string(), "cannot list: " + ec.message());
  for (const std::filesystem::directory_entry& entry : it) {
    if (!entry.is_regular_file(ec)) continue;
    if (const std::optional<int> frame = MatchFrame(namePattern, entry.path().filename().string()))
      frames.push_back(*frame);
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

}  // namespace fm
