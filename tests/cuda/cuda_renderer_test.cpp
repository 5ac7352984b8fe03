// The CUDA renderer against the CPU renderer, and its answer when no device is present. Every
// test that needs a device skips with a message without one; the no-device test runs only then.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>

#include "../render/render_test_util.h"
#include "core/error.h"
#include "render_cpu/renderer.h"
#include "render_cuda/cuda_renderer.h"

namespace fm {
namespace {

#define FM_REQUIRE_DEVICE()                                                               \
  if (!CudaAvailable())                                                                   \
  GTEST_SKIP() << CudaDeviceDescription() << "; the CUDA renderer is not checked here"

const char* MethodName(Method m) {
  return m == Method::Exact ? "exact" : m == Method::March ? "march" : "interval";
}

bool SameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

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

// Tolerances, relative to the depth and absolute on each normal component: the device's
// arithmetic is IEEE (no FMA, correctly rounded division and square root) but its libm (pow,
// exp, log) is not glibc's, so blends that call it may round differently.
struct Tolerance {
  double depth, normal;
};

Tolerance ToleranceOf(Precision p) {
  return p == Precision::Float ? Tolerance{1e-4, 1e-3} : Tolerance{1e-9, 1e-7};
}

TEST(CudaRenderer, EveryClipMatchesTheCpu) {
  FM_REQUIRE_DEVICE();
  int frames = 0, identicalBeauty = 0, identicalAll = 0;
  for (const test::ClipFrame& cf : test::ClipSampleFrames()) {
    if (!cf.scene.textured.empty()) continue;  // the texture pass runs on the CPU only
    for (Method method : {Method::Exact, Method::March, Method::Interval}) {
      for (Precision precision : {Precision::Double, Precision::Float}) {
        RenderSettings s;
        s.trace.method = method;
        s.precision = precision;
        s.width = 97;  // partial cells and subcells at the right and bottom edges
        s.height = 61;
        s.depth = s.normal = true;
        RenderStats cpuStats, gpuStats;
        RenderControl cpuControl, gpuControl;
        cpuControl.stats = &cpuStats;
        gpuControl.stats = &gpuStats;
        const FrameBuffers cpu = RenderFrame(cf.scene, s, cpuControl);
        const FrameBuffers gpu = RenderFrameCuda(cf.scene, s, gpuControl);
        const std::string what = cf.Name() + " " + MethodName(method) +
                                 (precision == Precision::Float ? " float" : " double");
        ASSERT_EQ(cpu.rgba.size(), gpu.rgba.size()) << what;
        ASSERT_EQ(cpu.depth.size(), gpu.depth.size()) << what;
        ASSERT_EQ(cpu.normal.size(), gpu.normal.size()) << what;
        // The same pruning decisions: the same perturbations kept per subcell.
        EXPECT_DOUBLE_EQ(cpuStats.activePerturbationsPerPixel,
                         gpuStats.activePerturbationsPerPixel)
            << what;
        const Tolerance tol = ToleranceOf(precision);
        int hitsDiffer = 0;
        for (std::size_t p = 0; p < cpu.depth.size(); ++p) {
          const float dc = cpu.depth[p], dg = gpu.depth[p];
          if (std::isinf(dc) != std::isinf(dg)) {
            ++hitsDiffer;
            continue;
          }
          if (std::isinf(dc)) continue;
          EXPECT_NEAR(dc, dg, tol.depth * std::fabs(dc)) << what << " pixel " << p;
          for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(cpu.normal[p * 3 + c], gpu.normal[p * 3 + c], tol.normal)
                << what << " pixel " << p << " normal " << c;
        }
        EXPECT_EQ(0, hitsDiffer) << what << ": pixels hit on one backend only";
        ++frames;
        const bool beauty = SameBits(cpu.rgba, gpu.rgba);
        identicalBeauty += beauty;
        identicalAll += beauty && SameBits(cpu.depth, gpu.depth) &&
                        SameBits(cpu.normal, gpu.normal);
        if (!beauty) std::cout << "[ beauty differs ] " << what << "\n";
      }
    }
  }
  std::cout << "[ parity ] " << CudaDeviceDescription() << ": " << identicalBeauty << " of "
            << frames << " frames with bit-identical beauty, " << identicalAll
            << " with every AOV bit-identical\n";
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
        EXPECT_TRUE(SameBits(pruned.rgba, whole.rgba)) << clip << " " << MethodName(method);
        EXPECT_TRUE(SameBits(pruned.depth, whole.depth)) << clip << " " << MethodName(method);
        EXPECT_TRUE(SameBits(pruned.normal, whole.normal)) << clip << " " << MethodName(method);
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
    EXPECT_TRUE(SameBits(got.rgba, want.rgba)) << "frame " << f;
    EXPECT_TRUE(SameBits(got.depth, want.depth)) << "frame " << f;
  }
  EXPECT_EQ(0, sequence.Pending());
}

}  // namespace
}  // namespace fm
