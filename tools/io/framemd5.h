#pragma once
// FFmpeg's framemd5 text format (format version 2), for one stream of raw RGB24 frames: the lines
// `ffmpeg -i frame.%04d.png -pix_fmt rgb24 -flags +bitexact -f framemd5 -` writes, so a
// fingerprint can be made and checked with standard tools. An example, for 24 fps:
//
//   #format: frame checksums
//   #version: 2
//   #hash: MD5
//   #tb 0: 1/24
//   #media_type 0: video
//   #codec_id 0: rawvideo
//   #dimensions 0: 32x24
//   #sar 0: 1/1
//   #stream#, dts,        pts, duration,     size, hash
//   0,          0,          0,        1,     2304, 0a58968422a74ec810e8a48979b33e1a
//
// The time base is one frame (the frame rate inverted, in lowest terms), pts and dts are the
// frame number and the duration is 1.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "anim/frame_rate.h"
#include "tools/io/atomic_file.h"

namespace fm {

struct FrameMd5Entry {
  std::int64_t pts = 0;  // the frame number; dts is the same
  std::int64_t duration = 1;
  std::int64_t size = 0;  // bytes of the RGB24 frame: width * height * 3
  std::string md5;        // 32 lowercase hexadecimal digits
};

// What a framemd5 file says about its stream. `rate` is the inverse of its time base.
struct FrameMd5File {
  FrameRate rate;
  int width = 0, height = 0;
  std::vector<FrameMd5Entry> frames;  // in file order
};

// The header, every line ending in '\n'. Throws ValueError for a rate or size that is not
// positive.
std::string FrameMd5Header(FrameRate rate, int width, int height);

// One frame's line, ending in '\n': the fields right-aligned in FFmpeg's widths.
std::string FrameMd5Line(const FrameMd5Entry& entry);

// Writes a framemd5 file frame by frame into a temporary file beside `path`; the file appears
// at `path` only on Commit. Every failure throws IoError naming `path`.
class FrameMd5Writer {
 public:
  FrameMd5Writer(const std::filesystem::path& path, FrameRate rate, int width, int height);

  // The line of frame `frame` whose RGB24 bytes hash to `md5`.
  void Add(int frame, const std::string& md5);
  void Commit();

  const std::filesystem::path& Target() const { return file_.Target(); }

 private:
  void Put(const std::string& text);

  AtomicFile file_;
  std::ofstream out_;
  std::int64_t frameSize_;
};

// Parses a framemd5 file of one video stream with MD5 hashes (a `#software` line and other
// comment lines are allowed). Throws IoError naming `path`, with the line number, when it cannot
// be read or is not such a file.
FrameMd5File ReadFrameMd5(const std::string& path);

}  // namespace fm
