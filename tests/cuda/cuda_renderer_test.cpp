// The CUDA renderer against the CPU renderer, and its answer when no device is present. Every
// test that needs a device skips with a message without one; the no-device test runs only then.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "../render/render_test_util.h"
#include "core/error.h"
#include "render_cpu/renderer.h"
#include "render_cuda/cuda_renderer.h"

namespace fm {
namespace {

#define FM_REQUIRE_DEVICE()                                                               \
  if (!CudaAvailable())                                                                   \
  GTEST_SKIP() << CudaDeviceDescription() << "; the CUDA renderer is not checked here"

TEST(CudaRenderer, NoDeviceIsReportedAsNoDevice) {
  if (CudaAvailable()) GTEST_SKIP() << "a CUDA device is present: " << CudaDeviceDescription();
  const std::string description = CudaDeviceDescription();
  EXPECT_EQ(0u, description.rfind("no CUDA device: ", 0)) << description;
  const SceneData scene = test::LoadClip("clips/three_objects.yaml");
  RenderSettings s;
  try {
    RenderFrameCuda(scene, s);
    FAIL() << "RenderFrameCuda rendered without a device";
  } catch (const NoDevice& e) {
    EXPECT_EQ(description, e.what());
  }
  EXPECT_THROW(CudaSequence{s}, NoDevice);
}

TEST(CudaRenderer, BadSettingsAreValueErrors) {
  RenderSettings s;
  s.trace.march.steps = 0;
  // Settings are checked before the device, so this holds with and without one.
  EXPECT_THROW(CudaSequence{s}, ValueError);
}

// Tolerances, relative to the depth and absolute on each normal component and texture
// coordinate: the device's arithmetic is IEEE (no FMA, correctly rounded division and square
// root) but its libm (pow, exp, log) is not glibc's, so blends that call it may round
// differently. The texture pass runs on the host for both, from the depth and normal each
// backend gave, so its coordinates differ only as much as those move the hit point (a few
// times the depth's difference on the example clips' textures).
struct Tolerance {
  double depth, normal, uv;
};

Tolerance ToleranceOf(Precision p) {
  return p == Precision::Float ? Tolerance{1e-4, 1e-3, 1e-3} : Tolerance{1e-9, 1e-7, 1e-6};
}

// Of a textured frame's hit pixels, at most this share may have texture coordinates beyond
// Tolerance::uv: where the two hit points lie on either side of a tear or chart boundary of the
// sample mesh, the coordinates jump.
constexpr double kUvJumpShare = 1e-3;

// The period u wraps with on a textured object: its charts' largest, 0 when none wraps.
double UPeriodOf(const SceneData& scene, int object) {
  double period = 0.0;
  for (const TexturedObject& t : scene.textured)
    if (t.object == object)
      for (double p : t.mesh.uPeriods) period = std::max(period, p);
  return period;
}

// |a − b| for u, across the seam where it wraps.
double UDistance(double a, double b, double period) {
  const double d = std::fabs(a - b);
  return period > 0.0 ? std::min(d, std::fabs(period - d)) : d;
}

TEST(CudaRenderer, EveryClipMatchesTheCpu) {
  FM_REQUIRE_DEVICE();
  int frames = 0, identicalBeauty = 0, identicalAll = 0;
  for (const test::ClipFrame& cf : test::ClipSampleFrames()) {
    const bool textured = !cf.scene.textured.empty();
    for (Method method : test::kMethods) {
      for (Precision precision : test::kPrecisions) {
        // Partial cells and subcells at the right and bottom edges.
        const RenderSettings s = test::EveryBufferAt(method, precision, 97, 61);
        RenderStats cpuStats, gpuStats;
        RenderControl cpuControl, gpuControl;
        cpuControl.stats = &cpuStats;
        gpuControl.stats = &gpuStats;
        const FrameBuffers cpu = RenderFrame(cf.scene, s, cpuControl);
        const FrameBuffers gpu = RenderFrameCuda(cf.scene, s, gpuControl);
        const std::string what = test::ConfigName(cf, method, precision);
        ASSERT_EQ(cpu.rgba.size(), gpu.rgba.size()) << what;
        ASSERT_EQ(cpu.depth.size(), gpu.depth.size()) << what;
        ASSERT_EQ(cpu.normal.size(), gpu.normal.size()) << what;
        ASSERT_EQ(cpu.object.size(), gpu.object.size()) << what;
        ASSERT_EQ(cpu.uv.size(), gpu.uv.size()) << what;
        if (textured) {
          ASSERT_EQ(gpu.rgba.size() / 4, gpu.object.size()) << what;
        }
        // The same pruning decisions: the same perturbations kept per subcell.
        EXPECT_DOUBLE_EQ(cpuStats.activePerturbationsPerPixel,
                         gpuStats.activePerturbationsPerPixel)
            << what;
        const Tolerance tol = ToleranceOf(precision);
        int hitsDiffer = 0, hits = 0, uvJumps = 0;
        for (std::size_t p = 0; p < cpu.depth.size(); ++p) {
          const float dc = cpu.depth[p], dg = gpu.depth[p];
          if (std::isinf(dc) != std::isinf(dg)) {
            ++hitsDiffer;
            continue;
          }
          if (textured) {  // the same object, or none, wherever both hit or both miss
            EXPECT_EQ(cpu.object[p], gpu.object[p]) << what << " pixel " << p;
            if (std::isinf(dc)) {
              EXPECT_EQ(-1, gpu.object[p]) << what << " pixel " << p;
            }
          }
          if (std::isinf(dc)) continue;
          ++hits;
          EXPECT_NEAR(dc, dg, tol.depth * std::fabs(dc)) << what << " pixel " << p;
          for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(cpu.normal[p * 3 + c], gpu.normal[p * 3 + c], tol.normal)
                << what << " pixel " << p << " normal " << c;
          if (textured && cpu.object[p] == gpu.object[p]) {
            const double period = UPeriodOf(cf.scene, cpu.object[p]);
            const double du = UDistance(cpu.uv[p * 2], gpu.uv[p * 2], period);
            const double dv = std::fabs(double(cpu.uv[p * 2 + 1]) - double(gpu.uv[p * 2 + 1]));
            uvJumps += du > tol.uv || dv > tol.uv;
          }
        }
        EXPECT_EQ(0, hitsDiffer) << what << ": pixels hit on one backend only";
        EXPECT_LE(uvJumps, int(kUvJumpShare * hits))
            << what << ": texture coordinates beyond " << tol.uv << " at " << uvJumps << " of "
            << hits << " hit pixels";
        if (uvJumps > 0) std::cout << "[ uv jumps ] " << what << ": " << uvJumps << "\n";
        ++frames;
        const bool beauty = test::SameBits(cpu.rgba, gpu.rgba);
        identicalBeauty += beauty;
        identicalAll += beauty && test::SameBits(cpu.depth, gpu.depth) &&
                        test::SameBits(cpu.normal, gpu.normal) && test::SameBits(cpu.uv, gpu.uv) &&
                        cpu.object == gpu.object;
        if (!beauty) std::cout << "[ beauty differs ] " << what << "\n";
      }
    }
  }
  std::cout << "[ parity ] " << CudaDeviceDescription() << ": " << identicalBeauty << " of "
            << frames << " frames with bit-identical beauty, " << identicalAll
            << " with every AOV bit-identical (texture coordinates and object ids included)\n";
  RecordProperty("identical_beauty", identicalBeauty);
  RecordProperty("frames", frames);
}

TEST(CudaRenderer, PruningChangesNoBitsOnTheDevice) {
  FM_REQUIRE_DEVICE();
  for (const char* clip : {"clips/ellipsoid_8_perturbations.yaml", "clips/three_objects.yaml"}) {
    const SceneData scene = test::LoadClip(clip);
    for (Method method : {Method::Exact, Method::March}) {
      for (Precision precision : {Precision::Double, Precision::Float}) {
        RenderSettings s;
        s.trace.method = method;
        s.precision = precision;
        s.width = 160;
        s.height = 90;
        s.depth = s.normal = true;
        const FrameBuffers pruned = RenderFrameCuda(scene, s);
        s.prune = false;
        const FrameBuffers whole = RenderFrameCuda(scene, s);
        EXPECT_TRUE(test::SameBits(pruned.rgba, whole.rgba))
            << clip << " " << test::MethodName(method);
        EXPECT_TRUE(test::SameBits(pruned.depth, whole.depth))
            << clip << " " << test::MethodName(method);
        EXPECT_TRUE(test::SameBits(pruned.normal, whole.normal))
            << clip << " " << test::MethodName(method);
      }
    }
  }
}

TEST(CudaRenderer, SequenceGivesTheFramesOfSingleRendersInOrder) {
  FM_REQUIRE_DEVICE();
  const Clip clip = LoadClipFile("clips/ellipsoid_8_perturbations.yaml");
  const FrameRange range = clip.Frames();
  RenderSettings s;
  s.width = 128;
  s.height = 72;
  s.depth = true;
  CudaSequence sequence(s);
  EXPECT_THROW(sequence.Wait(), ValueError);
  const int n = std::min(4, range.Count());
  sequence.Submit(clip.SceneAt(range.first));
  for (int f = 0; f < n; ++f) {
    if (f + 1 < n) {
      sequence.Submit(clip.SceneAt(range.first + f + 1));
      EXPECT_THROW(sequence.Submit(clip.SceneAt(range.first)), ValueError);  // two in flight
    }
    const FrameBuffers got = sequence.Wait();
    const FrameBuffers want = RenderFrameCuda(clip.SceneAt(range.first + f), s);
    EXPECT_TRUE(test::SameBits(got.rgba, want.rgba)) << "frame " << f;
    EXPECT_TRUE(test::SameBits(got.depth, want.depth)) << "frame " << f;
  }
  EXPECT_EQ(0, sequence.Pending());
}

// The texture pass needs depth, normal and object ids: they come back from the device whatever
// was asked for, and only those asked for stay, as on the CPU. The clip's textures are checkers,
// so that a build without image I/O (the GPU check's bundle) runs this too.
TEST(CudaRenderer, TexturedFramesKeepOnlyTheBuffersAskedFor) {
  FM_REQUIRE_DEVICE();
  const SceneData scene = test::LoadClip("clips/stick_vs_elastic.yaml");
  ASSERT_FALSE(scene.textured.empty());
  RenderSettings s;
  s.width = 80;
  s.height = 45;
  const FrameBuffers plain = RenderFrameCuda(scene, s);
  s.depth = s.normal = s.object = s.uv = true;
  const FrameBuffers full = RenderFrameCuda(scene, s);
  const std::size_t pixels = std::size_t(s.width) * std::size_t(s.height);
  EXPECT_TRUE(plain.depth.empty());
  EXPECT_TRUE(plain.normal.empty());
  EXPECT_TRUE(plain.object.empty());
  EXPECT_TRUE(plain.uv.empty());
  EXPECT_EQ(pixels, full.depth.size());
  EXPECT_EQ(pixels * 3, full.normal.size());
  EXPECT_EQ(pixels, full.object.size());
  EXPECT_EQ(pixels * 2, full.uv.size());
  EXPECT_TRUE(test::SameBits(plain.rgba, full.rgba));
  // Some pixels are textured: their coordinates are not all 0.
  EXPECT_TRUE(std::any_of(full.uv.begin(), full.uv.end(), [](float x) { return x != 0.0f; }));
}

// A sequence of textured frames (checkers, as above): each comes out of Wait textured, as a single
// render gives it.
TEST(CudaRenderer, SequenceTexturesEachFrameAsASingleRender) {
  FM_REQUIRE_DEVICE();
  const Clip clip = LoadClipFile("clips/stick_vs_elastic.yaml");
  ClipTextures textures(clip);
  const FrameRange range = clip.Frames();
  const int n = std::min(3, range.Count());
  std::vector<SceneData> scenes;
  for (int f = 0; f < n; ++f) scenes.push_back(TexturedSceneAt(clip, textures, range.first + f));
  RenderSettings s;
  s.width = 80;
  s.height = 45;
  s.object = s.uv = true;
  CudaSequence sequence(s);
  sequence.Submit(scenes[0]);
  for (int f = 0; f < n; ++f) {
    if (f + 1 < n) sequence.Submit(scenes[std::size_t(f + 1)]);
    const FrameBuffers got = sequence.Wait();
    const FrameBuffers want = RenderFrameCuda(scenes[std::size_t(f)], s);
    EXPECT_TRUE(test::SameBits(got.rgba, want.rgba)) << "frame " << f;
    EXPECT_TRUE(test::SameBits(got.uv, want.uv)) << "frame " << f;
    EXPECT_EQ(got.object, want.object) << "frame " << f;
    EXPECT_TRUE(got.depth.empty()) << "frame " << f;
  }
}

}  // namespace
}  // namespace fm
