#include "tools/io/video_writer.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstring>
#include <mutex>
#include <utility>
#include <vector>

#include "core/error.h"
#include "tools/io/atomic_file.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/mathematics.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace fm {
namespace {

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return char(std::tolower(ch)); });
  return ext;
}

// libavformat's muxer for the container the extension names.
const char* MuxerName(const std::string& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".mp4") return "mp4";
  if (ext == ".mkv") return "matroska";
  throw ValueError(path + ": unknown video extension (use .mp4 or .mkv)");
}

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// libav prints its own chatter (x264's statistics, muxer notes) to stderr at the INFO level;
// keep only its errors there. The level is libav's one global; set it once.
void QuietLibav() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_level(AV_LOG_ERROR); });
}

}  // namespace

bool IsVideoPath(const std::string& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".mp4" || ext == ".mkv";
}

VideoCodec DefaultVideoCodec(const std::string& path) {
  MuxerName(path);
  return LowerExtension(path) == ".mp4" ? VideoCodec::H264 : VideoCodec::Ffv1;
}

std::string VideoCodecName(VideoCodec codec) {
  return codec == VideoCodec::H264 ? "H.264" : "FFV1";
}

void CheckVideoSettings(const std::string& path, const VideoSettings& settings) {
  const VideoCodec codec = settings.codec.value_or(DefaultVideoCodec(path));
  if (codec == VideoCodec::Ffv1 && LowerExtension(path) == ".mp4")
    throw ValueError(path + ": MP4 cannot hold FFV1; use .mkv");
  if (settings.crf < 0 || settings.crf > 51)
    throw ValueError("CRF " + std::to_string(settings.crf) + " is not in 0..51");
  if (std::find_if(std::begin(kX264Presets), std::end(kX264Presets),
                   [&](const char* p) { return settings.preset == p; }) == std::end(kX264Presets))
    throw ValueError("unknown x264 preset '" + settings.preset +
                     "' (ultrafast, superfast, veryfast, faster, fast, medium, slow, slower, "
                     "veryslow, placebo)");
}

struct VideoWriter::Impl {
  // Destroyed last: the libav objects below close the temporary file before it is removed.
  AtomicFile file;
  VideoCodec codec = VideoCodec::H264;
  int width = 0, height = 0;
  int codedWidth = 0, codedHeight = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  AVFrame* picture = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::vector<std::uint8_t> padded;  // H.264 with an odd side: the frame with its edge repeated
  std::int64_t frames = 0;
  bool finished = false;

  explicit Impl(const std::filesystem::path& path) : file(path) {}

  ~Impl() {
    sws_freeContext(sws);
    av_frame_free(&picture);
    av_packet_free(&packet);
    avcodec_free_context(&encoder);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  [[noreturn]] void Fail(const std::string& what, int code) const {
    throw IoError(file.Target().string(), what + ": " + AvError(code));
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw IoError(file.Target().string(), what);
  }

  void Open(FrameRate rate, const VideoSettings& settings);
  void Encode(const AVFrame* frame);  // nullptr drains the encoder
  void Convert(const std::uint8_t* rgb);
};

void VideoWriter::Impl::Open(FrameRate rate, const VideoSettings& settings) {
  const std::string target = file.Target().string();
  const bool h264 = codec == VideoCodec::H264;

  int ret =
      avformat_alloc_output_context2(&format, nullptr, MuxerName(target), file.TempPath().c_str());
  if (ret < 0 || !format) Fail("cannot create the container", ret);
  // No library versions, dates or random UIDs in the file: the same frames give the same bytes.
  format->flags |= AVFMT_FLAG_BITEXACT;

  const AVCodec* avcodec =
      h264 ? avcodec_find_encoder_by_name("libx264") : avcodec_find_encoder(AV_CODEC_ID_FFV1);
  if (!avcodec) Fail(h264 ? "this libavcodec has no libx264 encoder" : "no FFV1 encoder");
  if (avformat_query_codec(format->oformat, avcodec->id, FF_COMPLIANCE_NORMAL) != 1)
    throw ValueError(target + ": the container cannot hold " + VideoCodecName(codec));

  stream = avformat_new_stream(format, nullptr);
  encoder = avcodec_alloc_context3(avcodec);
  packet = av_packet_alloc();
  picture = av_frame_alloc();
  if (!stream || !encoder || !packet || !picture) Fail("out of memory", AVERROR(ENOMEM));

  AVRational timeBase{};
  if (!av_reduce(&timeBase.num, &timeBase.den, rate.den, rate.num, INT_MAX))
    throw ValueError("frame rate " + std::to_string(rate.num) + "/" + std::to_string(rate.den) +
                     " cannot be stored exactly");
  encoder->codec_type = AVMEDIA_TYPE_VIDEO;
  encoder->width = codedWidth;
  encoder->height = codedHeight;
  encoder->time_base = timeBase;
  encoder->framerate = AVRational{timeBase.den, timeBase.num};
  encoder->sample_aspect_ratio = AVRational{1, 1};
  encoder->flags |= AV_CODEC_FLAG_BITEXACT;
  if (format->oformat->flags & AVFMT_GLOBALHEADER) encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  encoder->color_primaries = AVCOL_PRI_BT709;
  if (h264) {
    encoder->pix_fmt = AV_PIX_FMT_YUV420P;
    encoder->color_trc = AVCOL_TRC_BT709;
    encoder->colorspace = AVCOL_SPC_BT709;
    encoder->color_range = AVCOL_RANGE_MPEG;
    ret = av_opt_set(encoder->priv_data, "preset", settings.preset.c_str(), 0);
    if (ret < 0) Fail("libx264 preset '" + settings.preset + "'", ret);
    ret = av_opt_set_double(encoder->priv_data, "crf", settings.crf, 0);
    if (ret < 0) Fail("libx264 crf", ret);
  } else {
    // RGB as it is: no matrix, full range, the sRGB curve the values were encoded with.
    encoder->pix_fmt = AV_PIX_FMT_BGR0;
    encoder->color_trc = AVCOL_TRC_IEC61966_2_1;
    encoder->colorspace = AVCOL_SPC_RGB;
    encoder->color_range = AVCOL_RANGE_JPEG;
  }
  ret = avcodec_open2(encoder, avcodec, nullptr);
  if (ret < 0) Fail("cannot open the " + VideoCodecName(codec) + " encoder", ret);

  ret = avcodec_parameters_from_context(stream->codecpar, encoder);
  if (ret < 0) Fail("cannot describe the stream", ret);
  stream->time_base = encoder->time_base;  // a hint: the muxer may choose a finer one
  stream->avg_frame_rate = encoder->framerate;
  stream->r_frame_rate = encoder->framerate;
  stream->sample_aspect_ratio = encoder->sample_aspect_ratio;

  ret = avio_open(&format->pb, file.TempPath().c_str(), AVIO_FLAG_WRITE);
  if (ret < 0) Fail("cannot open " + file.TempPath().string(), ret);
  AVDictionary* options = nullptr;
  // The index first, so a player can start before the whole file arrived; colour tags in `colr`.
  if (std::strcmp(format->oformat->name, "mp4") == 0)
    av_dict_set(&options, "movflags", "+faststart+write_colr", 0);
  ret = avformat_write_header(format, &options);
  av_dict_free(&options);
  if (ret < 0) Fail("cannot write the container header", ret);

  picture->format = encoder->pix_fmt;
  picture->width = codedWidth;
  picture->height = codedHeight;
  picture->color_primaries = encoder->color_primaries;
  picture->color_trc = encoder->color_trc;
  picture->colorspace = encoder->colorspace;
  picture->color_range = encoder->color_range;
  picture->sample_aspect_ratio = encoder->sample_aspect_ratio;
  ret = av_frame_get_buffer(picture, 0);
  if (ret < 0) Fail("cannot allocate a frame", ret);

  if (h264) {
    // Same size, format change only. BITEXACT and ACCURATE_RND: the same bytes on every CPU.
    sws = sws_getContext(codedWidth, codedHeight, AV_PIX_FMT_RGB24, codedWidth, codedHeight,
                         AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr,
                         nullptr, nullptr);
    if (!sws) Fail("cannot convert RGB to yuv420p");
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    // Source full-range RGB, destination BT.709 limited range (16..235 luma, 16..240 chroma).
    if (sws_setColorspaceDetails(sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16) < 0)
      Fail("cannot set the BT.709 conversion");
    if (codedWidth != width || codedHeight != height)
      padded.resize(std::size_t(codedWidth) * std::size_t(codedHeight) * 3);
  }
}

void VideoWriter::Impl::Convert(const std::uint8_t* rgb) {
  const int ret = av_frame_make_writable(picture);
  if (ret < 0) Fail("cannot reuse the frame", ret);
  if (codec == VideoCodec::Ffv1) {
    for (int y = 0; y < height; ++y) {
      const std::uint8_t* src = rgb + std::size_t(y) * std::size_t(width) * 3;
      std::uint8_t* dst = picture->data[0] + std::size_t(y) * std::size_t(picture->linesize[0]);
      for (int x = 0; x < width; ++x, src += 3, dst += 4) {
        dst[0] = src[2];  // bgr0: B, G, R, then an unused byte
        dst[1] = src[1];
        dst[2] = src[0];
        dst[3] = 0;
      }
    }
    return;
  }
  const std::uint8_t* source = rgb;
  if (!padded.empty()) {
    // yuv420p halves chroma both ways, so the sides must be even: repeat the last column and
    // row, which keeps the edge pixels' chroma their own.
    const std::size_t srcRow = std::size_t(width) * 3, dstRow = std::size_t(codedWidth) * 3;
    for (int y = 0; y < codedHeight; ++y) {
      const std::uint8_t* src = rgb + std::size_t(std::min(y, height - 1)) * srcRow;
      std::uint8_t* dst = padded.data() + std::size_t(y) * dstRow;
      std::memcpy(dst, src, srcRow);
      if (codedWidth > width) std::memcpy(dst + srcRow, src + srcRow - 3, 3);
    }
    source = padded.data();
  }
  const std::uint8_t* planes[1] = {source};
  const int strides[1] = {codedWidth * 3};
  sws_scale(sws, planes, strides, 0, codedHeight, picture->data, picture->linesize);
}

void VideoWriter::Impl::Encode(const AVFrame* frame) {
  int ret = avcodec_send_frame(encoder, frame);
  if (ret < 0) Fail("cannot encode frame " + std::to_string(frames), ret);
  for (;;) {
    ret = avcodec_receive_packet(encoder, packet);
    if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
    if (ret < 0) Fail("cannot encode frame " + std::to_string(frames), ret);
    if (packet->duration == 0) packet->duration = 1;  // one frame, in the encoder's time base
    packet->stream_index = stream->index;
    av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
    ret = av_interleaved_write_frame(format, packet);  // takes the packet's data, resets it
    if (ret < 0) Fail("cannot write", ret);
    if (format->pb->error < 0) Fail("cannot write", format->pb->error);
  }
}

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height, FrameRate rate,
                         const VideoSettings& settings) {
  const std::string target = path.string();
  CheckVideoSettings(target, settings);
  if (width < 1 || height < 1)
    throw ValueError(target + ": video size " + std::to_string(width) + "x" +
                     std::to_string(height) + " has no pixels");
  if (rate.num <= 0 || rate.den <= 0)
    throw ValueError(target + ": frame rate " + std::to_string(rate.num) + "/" +
                     std::to_string(rate.den) + " is not positive");
  QuietLibav();
  impl_ = std::make_unique<Impl>(path);
  impl_->codec = settings.codec.value_or(DefaultVideoCodec(target));
  impl_->width = width;
  impl_->height = height;
  const bool h264 = impl_->codec == VideoCodec::H264;
  impl_->codedWidth = h264 ? width + (width & 1) : width;
  impl_->codedHeight = h264 ? height + (height & 1) : height;
  impl_->Open(rate, settings);
}

VideoWriter::~VideoWriter() = default;
VideoWriter::VideoWriter(VideoWriter&&) noexcept = default;
VideoWriter& VideoWriter::operator=(VideoWriter&&) noexcept = default;

void VideoWriter::Write(const Rgb8Image& frame) {
  Impl& m = *impl_;
  if (m.finished) throw ValueError(m.file.Target().string() + ": written after Finish()");
  if (frame.width != m.width || frame.height != m.height ||
      frame.rgb.size() != std::size_t(m.width) * std::size_t(m.height) * 3)
    throw ValueError(m.file.Target().string() + ": frame of " + std::to_string(frame.width) + "x" +
                     std::to_string(frame.height) + " for a video of " + std::to_string(m.width) +
                     "x" + std::to_string(m.height));
  m.Convert(frame.rgb.data());
  m.picture->pts = m.frames;
  m.Encode(m.picture);
  ++m.frames;
}

void VideoWriter::Write(const FrameBuffers& frame) {
  Rgb8Image image;
  image.width = frame.width;
  image.height = frame.height;
  image.rgb = ToSrgb8(frame);
  Write(image);
}

void VideoWriter::Finish() {
  Impl& m = *impl_;
  if (m.finished) throw ValueError(m.file.Target().string() + ": finished twice");
  if (m.frames == 0) throw ValueError(m.file.Target().string() + ": a video needs a frame");
  m.Encode(nullptr);
  int ret = av_write_trailer(m.format);
  if (ret < 0) m.Fail("cannot finish the container", ret);
  if (m.format->pb->error < 0) m.Fail("cannot write", m.format->pb->error);
  ret = avio_closep(&m.format->pb);
  if (ret < 0) m.Fail("cannot close", ret);
  m.file.Commit();
  m.finished = true;
}

VideoCodec VideoWriter::Codec() const { return impl_->codec; }
int VideoWriter::CodedWidth() const { return impl_->codedWidth; }
int VideoWriter::CodedHeight() const { return impl_->codedHeight; }
std::int64_t VideoWriter::FramesWritten() const { return impl_->frames; }
const std::filesystem::path& VideoWriter::Target() const { return impl_->file.Target(); }

}  // namespace fm
