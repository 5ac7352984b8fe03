#include "tools/io/framemd5.h"

#include <cerrno>
#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <sstream>

#include "core/error.h"

namespace fm {
namespace {

// The time base 1/rate in lowest terms, as "num/den".
std::string TimeBase(FrameRate rate) {
  const std::int64_t g = std::gcd(rate.num, rate.den);
  return std::to_string(rate.den / g) + "/" + std::to_string(rate.num / g);
}

std::string Trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool ParseInt64(const std::string& text, std::int64_t& value) {
  const std::string t = Trim(text);
  const char* end = t.data() + t.size();
  const auto [ptr, ec] = std::from_chars(t.data(), end, value);
  return !t.empty() && ec == std::errc() && ptr == end;
}

bool IsMd5(const std::string& s) {
  if (s.size() != 32) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

}  // namespace

std::string FrameMd5Header(FrameRate rate, int width, int height) {
  if (rate.num <= 0 || rate.den <= 0)
    throw ValueError("frame rate " + std::to_string(rate.num) + "/" + std::to_string(rate.den) +
                     " is not positive");
  if (width < 1 || height < 1)
    throw ValueError("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                     " has no pixels");
  std::string h;
  h += "#format: frame checksums\n";
  h += "#version: 2\n";
  h += "#hash: MD5\n";
  h += "#tb 0: " + TimeBase(rate) + "\n";
  h += "#media_type 0: video\n";
  h += "#codec_id 0: rawvideo\n";
  h += "#dimensions 0: " + std::to_string(width) + "x" + std::to_string(height) + "\n";
  h += "#sar 0: 1/1\n";
  h += "#stream#, dts,        pts, duration,     size, hash\n";
  return h;
}

std::string FrameMd5Line(const FrameMd5Entry& e) {
  // FFmpeg's hashenc.c: "%d, %10" PRId64 ", %10" PRId64 ", %8" PRId64 ", %8d, " then the hash.
  char buf[128];
  std::snprintf(buf, sizeof buf, "0, %10" PRId64 ", %10" PRId64 ", %8" PRId64 ", %8" PRId64 ", ",
                e.pts, e.pts, e.duration, e.size);
  return std::string(buf) + e.md5 + "\n";
}

FrameMd5Writer::FrameMd5Writer(const std::filesystem::path& path, FrameRate rate, int width,
                               int height)
    : file_(path), frameSize_(std::int64_t(width) * height * 3) {
  const std::string header = FrameMd5Header(rate, width, height);
  out_.open(file_.TempPath(), std::ios::binary | std::ios::trunc);
  if (!out_) throw IoError(file_.Target().string(), std::strerror(errno));
  Put(header);
}

void FrameMd5Writer::Put(const std::string& text) {
  out_ << text;
  if (!out_)
    throw IoError(file_.Target().string(), std::string("write failed: ") + std::strerror(errno));
}

void FrameMd5Writer::Add(int frame, const std::string& md5) {
  FrameMd5Entry e;
  e.pts = frame;
  e.size = frameSize_;
  e.md5 = md5;
  Put(FrameMd5Line(e));
}

void FrameMd5Writer::Commit() {
  out_.flush();
  if (!out_)
    throw IoError(file_.Target().string(), std::string("write failed: ") + std::strerror(errno));
  out_.close();
  if (!out_)
    throw IoError(file_.Target().string(), std::string("close failed: ") + std::strerror(errno));
  file_.Commit();
}

FrameMd5File ReadFrameMd5(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, std::strerror(errno));
  FrameMd5File file;
  bool sawFormat = false, sawColumns = false, sawTimeBase = false, sawSize = false;
  std::string line;
  int lineNumber = 0;
  auto fail = [&](const std::string& message) -> void {
    throw IoError(path, "line " + std::to_string(lineNumber) + ": " + message);
  };
  while (std::getline(in, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (Trim(line).empty()) continue;
    if (line[0] == '#') {
      const std::size_t colon = line.find(':');
      const std::string key =
          line.substr(1, colon == std::string::npos ? std::string::npos : colon - 1);
      const std::string value = colon == std::string::npos ? "" : Trim(line.substr(colon + 1));
      if (key == "format") {
        if (value != "frame checksums") fail("not a framemd5 file (format '" + value + "')");
        sawFormat = true;
      } else if (key == "hash") {
        if (value != "MD5") fail("hash '" + value + "' is not MD5");
      } else if (key.rfind("tb ", 0) == 0 || key.rfind("dimensions ", 0) == 0 ||
                 key.rfind("media_type ", 0) == 0) {
        if (Trim(key.substr(key.find(' '))) != "0") fail("only stream 0 is supported");
        if (key.rfind("media_type", 0) == 0 && value != "video") fail("stream 0 is not video");
        if (key.rfind("tb", 0) == 0) {
          const std::size_t slash = value.find('/');
          std::int64_t num = 0, den = 0;
          if (slash == std::string::npos || !ParseInt64(value.substr(0, slash), num) ||
              !ParseInt64(value.substr(slash + 1), den) || num <= 0 || den <= 0)
            fail("bad time base '" + value + "'");
          file.rate = FrameRate{den, num};
          sawTimeBase = true;
        }
        if (key.rfind("dimensions", 0) == 0) {
          const std::size_t x = value.find('x');
          std::int64_t w = 0, h = 0;
          if (x == std::string::npos || !ParseInt64(value.substr(0, x), w) ||
              !ParseInt64(value.substr(x + 1), h) || w < 1 || h < 1 || w > 1 << 20 || h > 1 << 20)
            fail("bad dimensions '" + value + "'");
          file.width = int(w);
          file.height = int(h);
          sawSize = true;
        }
      } else if (key.rfind("stream#", 0) == 0) {
        sawColumns = true;
      }
      continue;  // #version, #software, #codec_id, #sar, #extradata: nothing to check
    }
    if (!sawFormat || !sawColumns) fail("frame line before the framemd5 header");
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, ',');) fields.push_back(Trim(field));
    if (fields.size() < 6) fail("expected 'stream, dts, pts, duration, size, hash'");
    std::int64_t stream = 0, dts = 0;
    FrameMd5Entry e;
    if (!ParseInt64(fields[0], stream) || stream != 0) fail("only stream 0 is supported");
    if (!ParseInt64(fields[1], dts) || !ParseInt64(fields[2], e.pts) ||
        !ParseInt64(fields[3], e.duration) || !ParseInt64(fields[4], e.size))
      fail("bad number");
    if (!IsMd5(fields[5])) fail("'" + fields[5] + "' is not an MD5 hash");
    e.md5 = fields[5];
    file.frames.push_back(std::move(e));
  }
  if (in.bad()) throw IoError(path, std::strerror(errno));
  if (!sawFormat) throw IoError(path, "not a framemd5 file (no '#format: frame checksums')");
  if (!sawTimeBase || !sawSize) throw IoError(path, "no '#tb 0' or '#dimensions 0' line");
  return file;
}

}  // namespace fm
