#pragma once
// Progress of a frame sequence on stderr: a bar redrawn in place on a terminal, one plain line
// per frame otherwise (a log file, CI), nothing with --quiet.
#include <chrono>
#include <ostream>
#include <string>

namespace fm::cli {

enum class ProgressStyle { None, Bar, Lines };

// "[#########---------------] frame 12/240  4.10 frames/s  ETA 0:56"
std::string ProgressBarText(int done, int total, double seconds);
// "frame 12/240 (#111)  4.10 frames/s  ETA 0:56": `frame` is the number of the frame just done.
std::string ProgressLineText(int done, int total, int frame, double seconds);
// "0:56", "12:05", "1:02:03"; "?" for a negative or unmeasurable time.
std::string FormatDuration(double seconds);

class FrameProgress {
 public:
  FrameProgress(std::ostream& err, ProgressStyle style, int total);
  // Erases the bar however the run ends.
  ~FrameProgress();
  FrameProgress(const FrameProgress&) = delete;
  FrameProgress& operator=(const FrameProgress&) = delete;

  // One more frame finished; `frame` is its number in the clip. Call from one thread at a time.
  void Done(int frame);

 private:
  std::ostream& err_;
  ProgressStyle style_;
  int total_;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace fm::cli
