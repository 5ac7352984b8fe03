// The command's parts without a command of their own: progress text, the bitmap font, the
// contact sheet layout, the queue and pipeline between rendering and writing.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/error.h"
#include "tools/freemorph/bitmap_font.h"
#include "tools/freemorph/bounded_queue.h"
#include "tools/freemorph/contact_sheet.h"
#include "tools/freemorph/frame_pipeline.h"
#include "tools/freemorph/progress.h"

namespace fm::cli {
namespace {

TEST(Progress, BarAndLineText) {
  EXPECT_EQ(ProgressBarText(12, 240, 3.0),
            "[#-----------------------] frame 12/240  4.00 frames/s  ETA 0:57");
  EXPECT_EQ(ProgressBarText(240, 240, 60.0),
            "[########################] frame 240/240  4.00 frames/s  ETA 0:00");
  EXPECT_EQ(ProgressBarText(0, 10, 0.0),
            "[------------------------] frame 0/10  -- frames/s  ETA ?");
  EXPECT_EQ(ProgressLineText(12, 240, 111, 3.0), "frame 12/240 (#111)  4.00 frames/s  ETA 0:57");
}

TEST(Progress, Durations) {
  EXPECT_EQ(FormatDuration(0.4), "0:00");
  EXPECT_EQ(FormatDuration(56.6), "0:57");
  EXPECT_EQ(FormatDuration(725), "12:05");
  EXPECT_EQ(FormatDuration(3723), "1:02:03");
  EXPECT_EQ(FormatDuration(-1), "?");
}

TEST(Progress, LinesWhenNotATerminalNothingWhenQuiet) {
  std::ostringstream lines, none;
  {
    FrameProgress p(lines, ProgressStyle::Lines, 2);
    p.Done(10);
    p.Done(11);
    FrameProgress q(none, ProgressStyle::None, 2);
    q.Done(10);
  }
  EXPECT_EQ(lines.str().rfind("frame 1/2 (#10)  ", 0), 0u) << lines.str();
  EXPECT_NE(lines.str().find("\nframe 2/2 (#11)  "), std::string::npos) << lines.str();
  EXPECT_EQ(none.str(), "");
  std::ostringstream bar;
  { FrameProgress p(bar, ProgressStyle::Bar, 1); }
  EXPECT_EQ(bar.str().substr(bar.str().size() - 5), "\r\x1b[2K");  // erased at the end
}

TEST(BitmapFont, GlyphsAndWidths) {
  // "1": the stem in the middle column, a base three wide.
  for (int row = 0; row < 6; ++row) EXPECT_TRUE(GlyphRow('1', row) & 0b00100) << row;
  EXPECT_EQ(GlyphRow('1', 6), 0b01110);
  EXPECT_EQ(GlyphRow('-', 3), 0b11111);
  EXPECT_EQ(GlyphRow('x', 3), 0);  // not in the font: blank
  EXPECT_EQ(TextWidth("", 1), 0);
  EXPECT_EQ(TextWidth("7", 1), 5);
  EXPECT_EQ(TextWidth("239", 2), (3 * 6 - 1) * 2);
}

TEST(BitmapFont, DrawsScaledPixelsAndClips) {
  Rgb8Image image(12, 16);
  DrawText(image, 1, 1, "1", 2, {255, 0, 0});
  // Glyph column 2 is the stem: pixels x = 1 + 2*2 .. +1, rows 1 .. 1 + 2*7 - 1.
  EXPECT_EQ(image.Pixel(5, 1)[0], 255);
  EXPECT_EQ(image.Pixel(6, 14)[0], 255);
  EXPECT_EQ(image.Pixel(5, 1)[1], 0);
  EXPECT_EQ(image.Pixel(1, 1)[0], 0);          // column 0 of row 0 is blank
  DrawText(image, 9, 10, "88", 3, {1, 1, 1});  // mostly outside: must not write past the edges
  EXPECT_EQ(image.rgb.size(), 12u * 16u * 3u);
}

TEST(ContactSheet, LayoutSizes) {
  const SheetLayout l = LayoutSheet(7, 3, 32, 24);
  EXPECT_EQ(l.columns, 3);
  EXPECT_EQ(l.rows, 3);
  EXPECT_EQ(l.labelScale, 1);
  EXPECT_EQ(l.labelHeight, 9);
  EXPECT_EQ(l.Width(), 3 * 32 + 4 * kSheetGap);
  EXPECT_EQ(l.Height(), 3 * (24 + 9) + 4 * kSheetGap);
  const SheetLayout few = LayoutSheet(2, 6, 240, 135);
  EXPECT_EQ(few.columns, 2);
  EXPECT_EQ(few.rows, 1);
  EXPECT_EQ(few.labelScale, 2);
  EXPECT_EQ(few.labelHeight, 18);
  EXPECT_THROW(LayoutSheet(0, 3, 32, 24), ValueError);
}

TEST(ContactSheet, PlacesThumbnailAndLabel) {
  const SheetLayout l = LayoutSheet(2, 2, 8, 6);
  Rgb8Image sheet = BlankSheet(l);
  Rgb8Image thumb(8, 6);
  for (std::uint8_t& b : thumb.rgb) b = 200;
  PlaceThumbnail(sheet, l, 1, thumb, 1);
  const int left = kSheetGap + 8 + kSheetGap, top = kSheetGap;
  EXPECT_EQ(sheet.Pixel(left, top)[0], 200);
  EXPECT_EQ(sheet.Pixel(left + 7, top + 5)[2], 200);
  EXPECT_EQ(sheet.Pixel(left - 1, top)[0], kSheetBackground[0]);
  EXPECT_EQ(sheet.Pixel(kSheetGap, top)[0], kSheetBackground[0]);  // cell 0 still empty
  // "1" drawn at (left + 1, top + 6 + 1): its stem is glyph column 2.
  EXPECT_EQ(sheet.Pixel(left + 1 + 2, top + 6 + 1)[0], kSheetLabel[0]);
  EXPECT_EQ(sheet.Pixel(left + 1, top + 6 + 1)[0], kSheetBackground[0]);
  EXPECT_THROW(PlaceThumbnail(sheet, l, 0, Rgb8Image(4, 4), 0), ValueError);
}

TEST(BoundedQueue, KeepsOrderAndBlocksWhenFull) {
  BoundedQueue<int> q(2);
  EXPECT_TRUE(q.Push(1));
  EXPECT_TRUE(q.Push(2));
  std::atomic<bool> pushed{false};
  std::thread t([&] {
    q.Push(3);  // waits for room
    pushed = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(pushed.load());
  int v = 0;
  EXPECT_EQ(q.Pop(v, std::chrono::milliseconds(100)), BoundedQueue<int>::PopResult::Item);
  EXPECT_EQ(v, 1);
  t.join();
  EXPECT_TRUE(pushed.load());
  q.Close();
  EXPECT_FALSE(q.Push(4));
  EXPECT_EQ(q.Pop(v, std::chrono::milliseconds(100)), BoundedQueue<int>::PopResult::Item);
  EXPECT_EQ(v, 2);
  EXPECT_EQ(q.Pop(v, std::chrono::milliseconds(100)), BoundedQueue<int>::PopResult::Item);
  EXPECT_EQ(v, 3);
  EXPECT_EQ(q.Pop(v, std::chrono::milliseconds(100)), BoundedQueue<int>::PopResult::Done);
  BoundedQueue<int> empty(1);
  EXPECT_EQ(empty.Pop(v, std::chrono::milliseconds(10)), BoundedQueue<int>::PopResult::Timeout);
}

TEST(RunPipeline, ConsumesEveryItemInOrderOnAnotherThread) {
  std::atomic<bool> cancel{false};
  std::vector<int> seen;
  const std::thread::id caller = std::this_thread::get_id();
  std::thread::id writer;
  RunPipeline<int>(
      20, cancel, [](int i, const std::atomic<bool>&) { return i * i; },
      [&](int i, int& v) {
        writer = std::this_thread::get_id();
        EXPECT_EQ(v, i * i);
        seen.push_back(i);
      });
  ASSERT_EQ(seen.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(seen[std::size_t(i)], i);
  EXPECT_NE(writer, caller);
}

// Rendering and writing overlap: while the writer handles frame i, the next frame is being made.
TEST(RunPipeline, ProducerAndConsumerOverlap) {
  std::atomic<bool> cancel{false};
  std::atomic<int> producing{-1};
  std::atomic<int> overlaps{0};
  RunPipeline<int>(
      6, cancel,
      [&](int i, const std::atomic<bool>&) {
        producing = i;
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        producing = -1;
        return i;
      },
      [&](int i, int&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(15));
        if (producing.load() == i + 1) ++overlaps;  // the next frame is in the making
      });
  EXPECT_GE(overlaps.load(), 2);
}

// A write that fails stops the render in progress through its cancel flag: the pipeline does
// not wait out the 5 s that frame 1 would take.
TEST(RunPipeline, WriterErrorStopsTheProducerAndIsRethrown) {
  std::atomic<bool> cancel{false};
  std::atomic<int> produced{0};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(RunPipeline<int>(
                   100, cancel,
                   [&](int i, const std::atomic<bool>& stop) {
                     ++produced;
                     for (int ms = 0; i > 0 && ms < 5000; ++ms) {
                       if (stop.load()) throw Cancelled();  // as RenderFrame does
                       std::this_thread::sleep_for(std::chrono::milliseconds(1));
                     }
                     return i;
                   },
                   [&](int, int&) {
                     std::this_thread::sleep_for(std::chrono::milliseconds(20));
                     throw IoError("out.png", "No space left on device");
                   }),
               IoError);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.5);
  EXPECT_LE(produced.load(), 2);
}

TEST(RunPipeline, ProducerErrorIsRethrown) {
  std::atomic<bool> cancel{false};
  int consumed = 0;
  EXPECT_THROW(RunPipeline<int>(
                   10, cancel,
                   [](int i, const std::atomic<bool>&) {
                     if (i == 3) throw ValueError("bad frame");
                     return i;
                   },
                   [&](int, int&) { ++consumed; }),
               ValueError);
  EXPECT_LE(consumed, 3);
}

TEST(RunPipeline, CancelStopsBothSides) {
  std::atomic<bool> cancel{false};
  int consumed = 0;
  EXPECT_THROW(RunPipeline<int>(
                   1000, cancel,
                   [&](int i, const std::atomic<bool>& stop) {
                     if (i == 5) cancel = true;  // as Ctrl-C would, from elsewhere
                     std::this_thread::sleep_for(std::chrono::milliseconds(2));
                     (void)stop;
                     return i;
                   },
                   [&](int, int&) { ++consumed; }),
               Cancelled);
  EXPECT_LT(consumed, 20);
}

}  // namespace
}  // namespace fm::cli
