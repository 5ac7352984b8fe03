#pragma once
// Video files through libavcodec and libavformat (docs/VIDEO.md): H.264 (libx264) in MP4 for
// watching, FFV1 in Matroska for a lossless archive. Frames go in as 8-bit sRGB RGB; the file is
// written beside its target under a temporary name and renamed onto it by Finish(), so a failed
// or abandoned encode leaves no partial video and never touches an existing file.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "anim/frame_rate.h"
#include "render_cpu/frame.h"
#include "tools/io/rgb8_image.h"

namespace fm {

enum class VideoCodec {
  H264,  // libx264, yuv420p limited range, BT.709 matrix; sides padded to even numbers
  Ffv1   // FFV1, bgr0: lossless RGB at any size
};

struct VideoSettings {
  std::optional<VideoCodec> codec;  // empty: by the extension (DefaultVideoCodec)
  int crf = 18;                     // H.264 only: 0 (lossless) to 51; lower is better
  std::string preset = "medium";    // H.264 only: one of kX264Presets
};

// libx264's presets, fastest first.
inline constexpr const char* kX264Presets[] = {"ultrafast", "superfast", "veryfast", "faster",
                                               "fast",      "medium",    "slow",     "slower",
                                               "veryslow",  "placebo"};

// Whether the extension (any case) names a video container: .mp4 or .mkv.
bool IsVideoPath(const std::string& path);

// H.264 for .mp4, FFV1 for .mkv. Throws ValueError for any other extension.
VideoCodec DefaultVideoCodec(const std::string& path);

// Throws ValueError unless `settings` can write `path`: a known container, a codec it can hold
// (MP4 holds H.264 only, Matroska both), CRF in 0..51 and a known preset.
void CheckVideoSettings(const std::string& path, const VideoSettings& settings);

// "H.264" or "FFV1".
std::string VideoCodecName(VideoCodec codec);

class VideoWriter {
 public:
  // Claims the temporary file, opens the encoder and writes the container header. The time base
  // is 1/rate (in lowest terms) and frame n has pts n. Throws ValueError for settings that
  // CheckVideoSettings refuses, a size below 1x1 or a rate that is not positive, IoError naming
  // `path` with libav's message for everything else.
  VideoWriter(const std::filesystem::path& path, int width, int height, FrameRate rate,
              const VideoSettings& settings = {});
  // Without Finish(), removes the temporary file: no video appears.
  ~VideoWriter();
  VideoWriter(VideoWriter&&) noexcept;
  VideoWriter& operator=(VideoWriter&&) noexcept;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Encodes the next frame: width * height RGB triples, rows top to bottom. Throws ValueError
  // for a frame of another size, IoError when encoding or writing fails.
  void Write(const Rgb8Image& frame);
  // ToSrgb8(frame): the bytes a PNG of the frame holds.
  void Write(const FrameBuffers& frame);

  // Flushes the encoder, writes the trailer, closes the file and renames it onto the target.
  // Throws IoError (then nothing appears), ValueError when no frame was written.
  void Finish();

  VideoCodec Codec() const;
  // The size stored in the file: for H.264 each odd side is one larger, the extra column or row
  // repeating the last one.
  int CodedWidth() const;
  int CodedHeight() const;
  std::int64_t FramesWritten() const;
  const std::filesystem::path& Target() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fm
