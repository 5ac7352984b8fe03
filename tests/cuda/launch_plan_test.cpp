// The CUDA launcher's plan (render_cuda/launch_plan.h) carried out on the host, as
// cuda_renderer.cu carries it out on a device: the scene is staged with its pointers aimed at a
// separate buffer standing for device memory, copied there, and the stage and the flat scene are
// then destroyed; every thread of the three launches runs in turn over that copy, and the image
// buffer is collected. The host runs the same code as RenderFrame, so the frames must be its own
// bit for bit: what this checks is the plan (rebased pointers, the cells' and subcells' arenas,
// which pixel each thread renders), which otherwise only a GPU would show wrong.
#include "render_cuda/launch_plan.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../render/render_test_util.h"
#include "render_cpu/renderer.h"

namespace fm {
namespace {

// Bytes with the alignment device allocations have, filled with a pattern no pixel writes: a
// float of 3.4e38, an int of 0x7f7f7f7f.
class Memory {
 public:
  explicit Memory(std::size_t bytes)
      : words_((bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t)), bytes_(bytes) {
    Poison();
  }
  char* Data() { return reinterpret_cast<char*>(words_.data()); }
  const char* Data() const { return reinterpret_cast<const char*>(words_.data()); }
  std::size_t Bytes() const { return bytes_; }
  void Poison() { std::memset(words_.data(), 0x7f, words_.size() * sizeof(std::max_align_t)); }

  // Whether [p, p + count) lies inside.
  template <class U>
  bool Holds(const U* p, int count) const {
    const auto* begin = reinterpret_cast<const char*>(p);
    return count == 0 ||
           (begin >= Data() && begin + sizeof(U) * std::size_t(count) <= Data() + bytes_);
  }

 private:
  std::vector<std::max_align_t> words_;
  std::size_t bytes_;
};

// Every pointer the kernels follow from `in` leads into `device`.
template <class T>
void ExpectAllInside(const PruneInput<T>& in, int materialCount, const Memory& device,
                     const std::string& what) {
  const SceneView<T>& v = in.scene;
  int perturbations = 0;
  auto freeForm = [&](const FreeFormView<T>& ff, const char* kind, int k) {
    EXPECT_TRUE(device.Holds(ff.perturbations, ff.perturbationCount)) << what << " " << kind << k;
    if (ff.perturbationCount) {
      EXPECT_EQ(perturbations, ff.perturbations - in.perturbations) << what << " " << kind << k;
    }
    perturbations += ff.perturbationCount;
  };
  EXPECT_TRUE(device.Holds(v.objects, v.objectCount)) << what;
  EXPECT_TRUE(device.Holds(v.morphs, v.morphCount)) << what;
  EXPECT_TRUE(device.Holds(v.trees, v.treeCount)) << what;
  EXPECT_TRUE(device.Holds(v.materials, materialCount)) << what;
  EXPECT_TRUE(device.Holds(v.lights, v.lightCount)) << what;
  for (int k = 0; k < v.objectCount; ++k) freeForm(v.objects[k], "object ", k);
  for (int k = 0; k < v.morphCount; ++k) {
    freeForm(v.morphs[k].from, "morph from ", k);
    freeForm(v.morphs[k].to, "morph to ", k);
  }
  int leaves = 0;
  for (int k = 0; k < v.treeCount; ++k) {
    const TreeView<T>& t = v.trees[k];
    EXPECT_TRUE(device.Holds(t.nodes, t.nodeCount)) << what << " tree " << k;
    EXPECT_TRUE(device.Holds(t.leaves, t.leafCount)) << what << " tree " << k;
    for (int i = 0; i < t.leafCount; ++i) {
      freeForm(t.leaves[i], "tree leaf ", leaves + i);
      const Box<T>* support = in.leafSupports[leaves + i];
      if (t.leaves[i].perturbationCount) {
        EXPECT_EQ(SupportsOf(in, t.leaves[i]), support) << what << " tree leaf " << leaves + i;
      } else {
        EXPECT_EQ(nullptr, support) << what << " tree leaf " << leaves + i;
      }
    }
    leaves += t.leafCount;
  }
  EXPECT_TRUE(device.Holds(in.perturbations, perturbations)) << what;
  EXPECT_TRUE(device.Holds(in.supports, perturbations)) << what;
  EXPECT_TRUE(device.Holds(in.leafSupports, leaves)) << what;
}

// The scene staged as Submit stages it, with its pointers aimed at `device`, and copied there.
// The stage is poisoned before it is freed, so that a pointer left aimed at it reads garbage.
template <class T>
PruneInput<T> Upload(const FlatScene<T>& flat, int materialCount, std::optional<Memory>& device) {
  const SceneUpload<T> upload(flat, materialCount);
  Memory stage(upload.Bytes());
  device.emplace(upload.Bytes());
  const PruneInput<T> in = upload.Stage(stage.Data(), device->Data());
  std::memcpy(device->Data(), stage.Data(), upload.Bytes());
  stage.Poison();
  return in;
}

// A frame as the device would render it, every launch's threads run one after another.
template <class T>
FrameBuffers RenderAsTheDevice(const SceneData& sceneIn, const RenderSettings& settings,
                               RenderStats& stats, const std::string& what) {
  const SceneData scene = SizedScene(sceneIn, settings);
  auto flat = std::make_unique<FlatScene<T>>(scene);
  const FramePlan plan(scene, settings, flat->PerturbationCount());
  const CellCapacity capacity = CapacityOf(flat->View());
  Memory image(plan.imageBytes);

  std::optional<Memory> sceneMemory;
  const PruneInput<T> in = Upload(*flat, int(scene.materials.size()), sceneMemory);
  flat.reset();  // nothing the kernels read may lie in the flat scene either
  ExpectAllInside(in, int(scene.materials.size()), *sceneMemory, what);

  const SceneView<T>* subViews = nullptr;
  std::optional<Memory> cellMemory;
  if (plan.prune) {
    const CellPlan<T> cells(capacity, plan.Cells());
    cellMemory.emplace(cells.Bytes());
    const CellArena<T> arena =
        cells.Carve(cellMemory->Data(), plan.Kept(image.Data()), plan.cellsX);
    constexpr int threads = 64;  // as the launcher's blocks: the last one runs past the end
    const int cellBlocks = (plan.Cells() + threads - 1) / threads;
    for (int c = 0; c < cellBlocks * threads; ++c) PruneCellThread(in, arena, c);
    const int subs = plan.Cells() * kSubcellsPerCell;
    for (int s = 0; s < (subs + threads - 1) / threads * threads; ++s)
      SelectSubcellThread(in, arena, s);
    subViews = arena.subViews;
  }
  const DeviceImage out = plan.Image(image.Data());
  for (int by = 0; by < plan.BlocksY(); ++by)
    for (int bx = 0; bx < plan.BlocksX(); ++bx)
      for (int ty = 0; ty < kSubcellSize; ++ty)
        for (int tx = 0; tx < kSubcellSize; ++tx)
          PixelThread(in.scene, subViews, plan.cellsX, settings.trace, out, bx * kSubcellSize + tx,
                      by * kSubcellSize + ty);
  // The copy back: only the spans the plan names reach the host's buffer, as on the device.
  Memory host(plan.imageBytes);
  for (const FramePlan::Span& span : plan.ComingBack())
    std::memcpy(host.Data() + span.at, image.Data() + span.at, span.bytes);
  return CollectFrame(plan, host.Data(), scene, settings, &stats);
}

void ExpectSameFrame(const FrameBuffers& want, const FrameBuffers& got, const std::string& what) {
  EXPECT_EQ(want.width, got.width) << what;
  EXPECT_EQ(want.height, got.height) << what;
  EXPECT_TRUE(test::SameBits(want.rgba, got.rgba)) << what << ": rgba";
  EXPECT_TRUE(test::SameBits(want.depth, got.depth)) << what << ": depth";
  EXPECT_TRUE(test::SameBits(want.normal, got.normal)) << what << ": normal";
  EXPECT_TRUE(test::SameBits(want.uv, got.uv)) << what << ": uv";
  EXPECT_EQ(want.object, got.object) << what << ": object ids";
}

FrameBuffers RenderAsTheDevice(const SceneData& scene, const RenderSettings& settings,
                               RenderStats& stats, const std::string& what) {
  return settings.precision == Precision::Float
             ? RenderAsTheDevice<float>(scene, settings, stats, what)
             : RenderAsTheDevice<double>(scene, settings, stats, what);
}

// Every example clip at its sampled frames, every method and precision, at a size whose cells
// and subcells are partial at the right and bottom edges.
TEST(LaunchPlan, EveryClipRendersAsRenderFrame) {
  int frames = 0;
  for (const test::ClipFrame& cf : test::ClipSampleFrames()) {
    for (Method method : test::kMethods) {
      for (Precision precision : test::kPrecisions) {
        const RenderSettings s = test::EveryBufferAt(method, precision, 97, 61);
        const std::string what = test::ConfigName(cf, method, precision);
        RenderStats cpuStats, planStats;
        RenderControl control;
        control.stats = &cpuStats;
        const FrameBuffers cpu = RenderFrame(cf.scene, s, control);
        const FrameBuffers plan = RenderAsTheDevice(cf.scene, s, planStats, what);
        ExpectSameFrame(cpu, plan, what);
        EXPECT_EQ(cpuStats.perturbationsPerPixel, planStats.perturbationsPerPixel) << what;
        EXPECT_EQ(cpuStats.activePerturbationsPerPixel, planStats.activePerturbationsPerPixel)
            << what;
        ++frames;
      }
    }
  }
  EXPECT_GT(frames, 100);
}

// Without pruning every thread renders the whole scene; with only some buffers asked for, only
// those come back; sizes of one pixel and of whole cells and subcells.
TEST(LaunchPlan, SettingsAndSizesRenderAsRenderFrame) {
  for (const char* clip : {"clips/ellipsoid_32_perturbations.yaml", "clips/molecule.yaml",
                           "clips/stick_vs_elastic.yaml"}) {
    const SceneData scene = test::LoadClip(clip);
    struct Case {
      int width, height;
      bool prune, depth, normal, object, uv;
    };
    for (const Case& c :
         {Case{1, 1, true, true, true, true, true}, Case{64, 32, true, false, false, false, false},
          Case{40, 24, false, true, false, false, false},
          Case{33, 9, true, false, true, true, false},
          Case{72, 40, false, false, false, false, true}}) {
      RenderSettings s;
      s.width = c.width;
      s.height = c.height;
      s.prune = c.prune;
      s.depth = c.depth;
      s.normal = c.normal;
      s.object = c.object;
      s.uv = c.uv;
      const std::string what = std::string(clip) + " " + std::to_string(c.width) + "x" +
                               std::to_string(c.height) + (c.prune ? "" : " unpruned");
      RenderStats cpuStats, planStats;
      RenderControl control;
      control.stats = &cpuStats;
      const FrameBuffers cpu = RenderFrame(scene, s, control);
      const FrameBuffers plan = RenderAsTheDevice(scene, s, planStats, what);
      ExpectSameFrame(cpu, plan, what);
      EXPECT_EQ(cpu.depth.empty(), !c.depth) << what;
      EXPECT_EQ(cpuStats.activePerturbationsPerPixel, planStats.activePerturbationsPerPixel)
          << what;
    }
  }
}

// The image buffer: the arrays asked for, each aligned, none overlapping, in the plan's bytes,
// and what comes back exactly those arrays.
TEST(LaunchPlan, ImageArraysDoNotOverlap) {
  SceneData scene = test::LoadClip("clips/three_objects.yaml");
  RenderSettings s;
  s.width = 97;
  s.height = 61;
  s.depth = s.normal = s.object = true;
  const SceneData sized = SizedScene(scene, s);
  const FramePlan plan(sized, s, 0);
  EXPECT_EQ(4, plan.cellsX);
  EXPECT_EQ(2, plan.cellsY);
  EXPECT_EQ(16, plan.BlocksX());
  EXPECT_EQ(8, plan.BlocksY());
  const std::size_t pixels = 97 * 61;
  struct Array {
    std::size_t at, bytes;
  };
  const Array arrays[] = {{plan.rgbaAt, pixels * 16},
                          {plan.depthAt, pixels * 4},
                          {plan.normalAt, pixels * 12},
                          {plan.objectAt, pixels * 4},
                          {plan.keptAt, std::size_t(plan.Cells()) * kSubcellsPerCell * 4}};
  for (std::size_t a = 0; a < std::size(arrays); ++a) {
    EXPECT_EQ(0u, arrays[a].at % 16) << "array " << a;
    EXPECT_LE(arrays[a].at + arrays[a].bytes, plan.imageBytes) << "array " << a;
    for (std::size_t b = a + 1; b < std::size(arrays); ++b)
      EXPECT_LE(arrays[a].at + arrays[a].bytes, arrays[b].at) << "arrays " << a << ", " << b;
  }
  const std::vector<FramePlan::Span> back = plan.ComingBack();
  ASSERT_EQ(std::size(arrays), back.size());
  for (std::size_t a = 0; a < back.size(); ++a) {
    EXPECT_EQ(arrays[a].at, back[a].at) << "array " << a;
    EXPECT_EQ(arrays[a].bytes, back[a].bytes) << "array " << a;
  }
  // Nothing asked for beside the beauty: the other arrays take no bytes, and without pruning no
  // subcell's count is written or comes back.
  const FramePlan bare(sized, RenderSettings{}, 0);
  EXPECT_FALSE(bare.depth || bare.normal || bare.object);
  EXPECT_EQ(bare.depthAt, bare.normalAt);
  EXPECT_EQ(bare.normalAt, bare.objectAt);
  EXPECT_EQ(nullptr, bare.Image(nullptr).depth);
  RenderSettings unpruned;
  unpruned.prune = false;
  const std::vector<FramePlan::Span> beauty = FramePlan(sized, unpruned, 0).ComingBack();
  ASSERT_EQ(1u, beauty.size());
  EXPECT_EQ(pixels * 16, beauty[0].bytes);
}

}  // namespace
}  // namespace fm
