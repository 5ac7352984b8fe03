#pragma once
// Reads a video back through libavformat and libavcodec for the tests: what the container says,
// and every frame decoded, in presentation order.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

namespace fm::test {

struct DecodedFrame {
  std::int64_t pts = 0;               // in the stream's time base
  std::vector<std::uint8_t> rgb;      // bgr0 streams: R, G, B per pixel
  std::vector<std::uint8_t> y, u, v;  // yuv420p streams: the planes without padding
};

struct VideoReadBack {
  bool opened = false;
  std::string container;  // the demuxer's name list, e.g. "mov,mp4,m4a,3gp,3g2,mj2"
  std::string codec;      // "h264", "ffv1"
  std::string pixelFormat;
  int width = 0, height = 0;
  AVColorPrimaries primaries = AVCOL_PRI_UNSPECIFIED;
  AVColorTransferCharacteristic transfer = AVCOL_TRC_UNSPECIFIED;
  AVColorSpace matrix = AVCOL_SPC_UNSPECIFIED;
  AVColorRange range = AVCOL_RANGE_UNSPECIFIED;
  AVRational timeBase{0, 1};
  AVRational frameRate{0, 1};                    // avg_frame_rate
  std::int64_t streamDuration = AV_NOPTS_VALUE;  // in timeBase
  std::int64_t formatDurationUs = AV_NOPTS_VALUE;
  std::int64_t packets = 0;
  std::vector<DecodedFrame> frames;
};

inline void KeepFrame(const AVFrame* f, VideoReadBack& r) {
  DecodedFrame d;
  d.pts = f->best_effort_timestamp;
  if (f->format == AV_PIX_FMT_BGR0) {
    for (int y = 0; y < f->height; ++y) {
      const std::uint8_t* row = f->data[0] + std::size_t(y) * f->linesize[0];
      for (int x = 0; x < f->width; ++x) {
        d.rgb.push_back(row[4 * x + 2]);
        d.rgb.push_back(row[4 * x + 1]);
        d.rgb.push_back(row[4 * x + 0]);
      }
    }
  } else if (f->format == AV_PIX_FMT_YUV420P) {
    const auto plane = [&](int p, int w, int h, std::vector<std::uint8_t>& out) {
      for (int y = 0; y < h; ++y)
        out.insert(out.end(), f->data[p] + std::size_t(y) * f->linesize[p],
                   f->data[p] + std::size_t(y) * f->linesize[p] + w);
    };
    plane(0, f->width, f->height, d.y);
    plane(1, (f->width + 1) / 2, (f->height + 1) / 2, d.u);
    plane(2, (f->width + 1) / 2, (f->height + 1) / 2, d.v);
  }
  r.frames.push_back(std::move(d));
}

inline VideoReadBack ReadVideo(const std::filesystem::path& path) {
  VideoReadBack r;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) {
    ADD_FAILURE() << "cannot open " << path;
    return r;
  }
  EXPECT_GE(avformat_find_stream_info(format, nullptr), 0);
  EXPECT_EQ(format->nb_streams, 1u);
  const AVStream* st = format->streams[0];
  const AVCodecParameters* par = st->codecpar;
  r.opened = true;
  r.container = format->iformat->name;
  r.codec = avcodec_get_name(par->codec_id);
  const char* pixName = av_get_pix_fmt_name(AVPixelFormat(par->format));
  r.pixelFormat = pixName ? pixName : "";
  r.width = par->width;
  r.height = par->height;
  r.primaries = par->color_primaries;
  r.transfer = par->color_trc;
  r.matrix = par->color_space;
  r.range = par->color_range;
  r.timeBase = st->time_base;
  r.frameRate = st->avg_frame_rate;
  r.streamDuration = st->duration;
  r.formatDurationUs = format->duration;

  const AVCodec* decoder = avcodec_find_decoder(par->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(ctx, par);
  ctx->pkt_timebase = st->time_base;
  EXPECT_GE(avcodec_open2(ctx, decoder, nullptr), 0);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  const auto drain = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      KeepFrame(frame, r);
      av_frame_unref(frame);
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    ++r.packets;
    EXPECT_GE(avcodec_send_packet(ctx, packet), 0);
    av_packet_unref(packet);
    drain();
  }
  avcodec_send_packet(ctx, nullptr);
  drain();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&ctx);
  avformat_close_input(&format);
  return r;
}

}  // namespace fm::test
