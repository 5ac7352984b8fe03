#include "render_cuda/launch_plan.h"

#include <vector>

#include "render_cpu/texture_pass.h"

namespace fm {

FramePlan::FramePlan(const SceneData& scene, const RenderSettings& settings,
                     std::size_t perturbationCount)
    : width(scene.width),
      height(scene.height),
      cellsX((scene.width + kCellSize - 1) / kCellSize),
      cellsY((scene.height + kCellSize - 1) / kCellSize),
      prune(settings.prune),
      textured(!scene.textured.empty()),
      depth(settings.depth || textured),
      normal(settings.normal || textured),
      object(settings.object || textured),
      perturbations(double(perturbationCount)) {
  const std::size_t pixels = Pixels();
  Layout image;
  rgbaAt = image.Add<float>(pixels * 4);
  depthAt = image.Add<float>(depth ? pixels : 0);
  normalAt = image.Add<float>(normal ? pixels * 3 : 0);
  objectAt = image.Add<int>(object ? pixels : 0);
  keptAt = image.Add<int>(std::size_t(Cells()) * kSubcellsPerCell);
  imageBytes = image.Size();
}

DeviceImage FramePlan::Image(char* base) const {
  return {At<float>(base, rgbaAt),
          depth ? At<float>(base, depthAt) : nullptr,
          normal ? At<float>(base, normalAt) : nullptr,
          object ? At<int>(base, objectAt) : nullptr,
          width,
          height};
}

std::vector<FramePlan::Span> FramePlan::ComingBack() const {
  const std::size_t pixels = Pixels();
  std::vector<Span> spans;
  auto add = [&](bool wanted, std::size_t at, std::size_t bytes) {
    if (wanted && bytes > 0) spans.push_back({at, bytes});
  };
  add(true, rgbaAt, pixels * 4 * sizeof(float));
  add(depth, depthAt, pixels * sizeof(float));
  add(normal, normalAt, pixels * 3 * sizeof(float));
  add(object, objectAt, pixels * sizeof(int));
  add(prune, keptAt, std::size_t(Cells()) * kSubcellsPerCell * sizeof(int));
  return spans;
}

namespace {

// Perturbations per pixel the pruned subcells kept, averaged over the image: Σ kept × pixels of
// each subcell, as the CPU renderer sums it over its tiles.
double ActivePerturbationsPerPixel(const FramePlan& plan, const int* kept) {
  double sum = 0;
  for (int c = 0; c < plan.Cells(); ++c) {
    const PixelRect cell = CellRect(c % plan.cellsX, c / plan.cellsX, plan.width, plan.height);
    for (int s = 0; s < kSubcellsPerCell; ++s) {
      const PixelRect sub = SubcellRect(cell, s);
      if (sub.x0 >= sub.x1 || sub.y0 >= sub.y1) continue;
      sum += double(kept[c * kSubcellsPerCell + s]) * double(sub.x1 - sub.x0) *
             double(sub.y1 - sub.y0);
    }
  }
  return sum / double(plan.Pixels());
}

}  // namespace

FrameBuffers CollectFrame(const FramePlan& plan, const char* image, const SceneData& scene,
                          const RenderSettings& settings, RenderStats* stats) {
  FrameBuffers frame;
  frame.width = plan.width;
  frame.height = plan.height;
  const std::size_t pixels = plan.Pixels();
  auto take = [&]<class U>(std::vector<U>& to, std::size_t at, std::size_t count) {
    const U* from = reinterpret_cast<const U*>(image + at);
    to.assign(from, from + count);
  };
  take(frame.rgba, plan.rgbaAt, pixels * 4);
  if (plan.depth) take(frame.depth, plan.depthAt, pixels);
  if (plan.normal) take(frame.normal, plan.normalAt, pixels * 3);
  if (plan.object) take(frame.object, plan.objectAt, pixels);
  if (stats) {
    stats->perturbationsPerPixel = plan.perturbations;
    stats->activePerturbationsPerPixel =
        !plan.prune || pixels == 0
            ? plan.perturbations
            : ActivePerturbationsPerPixel(plan, reinterpret_cast<const int*>(image + plan.keptAt));
  }
  // A textured frame gets the CPU renderer's texture pass here, on the host; then only the
  // buffers asked for stay.
  if (plan.textured) {
    ApplyTextures(scene, frame, settings.threads, settings.uv);
    if (!settings.depth) frame.depth = {};
    if (!settings.normal) frame.normal = {};
    if (!settings.object) frame.object = {};
  }
  return frame;
}

}  // namespace fm
