// Advected textures as a rendered frame sees them: after a 4× stretch every textured pixel still
// finds an intact triangle of the sample mesh (no holes), by nearest triangle and by its ray, and
// where two blobs have merged each
// pixel's coordinates are those its own chart alone gives (no smear across charts).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "anim/clip.h"
#include "anim/texturing.h"
#include "core/camera.h"
#include "core/texture_lookup.h"
#include "render_cpu/renderer.h"

namespace fm {
namespace {

struct Hit {
  Vec3<double> p, n;
  int i, j;  // the pixel
};

// The surface points and normals of the frame's pixels on object 0.
std::vector<Hit> HitsOfObject0(const SceneData& scene, const FrameBuffers& f) {
  std::vector<Hit> hits;
  for (int j = 0; j < f.height; ++j) {
    for (int i = 0; i < f.width; ++i) {
      const std::size_t idx = std::size_t(j) * std::size_t(f.width) + std::size_t(i);
      if (f.object[idx] != 0) continue;
      const Ray<double> ray = CameraRay(scene.camera, i, j);
      const float* n = &f.normal[idx * 3];
      hits.push_back({ray.origin + double(f.depth[idx]) * ray.direction,
                      glm::normalize(Vec3<double>(n[0], n[1], n[2])), i, j});
    }
  }
  return hits;
}

SceneData SceneAtLastFrame(const std::string& yaml, std::size_t& seeded) {
  const Clip clip = LoadClipText(yaml, "clip.yaml");
  ClipTextures textures(clip, 2);
  seeded = textures.Samples(0).positions.size();
  RenderSettings sizing;
  return SizedScene(TexturedSceneAt(clip, textures, clip.Frames().last), sizing);
}

TEST(AdvectedTexture, AFourfoldStretchLeavesNoHoles) {
  std::size_t seeded = 0;
  const SceneData scene = SceneAtLastFrame(R"(format: 1
image: {width: 192, height: 80}
camera: {position: [0, 0, 7], fov_y: 30}
objects:
  - freeform: {base: {shape: ellipsoid, radii: [0.5, 0.5, 0.5]}}
    texture: {chart: spherical, axis: [0, 1, 0], spacing: 0.06}
timeline:
  frames: [0, 12]
  tracks:
    - target: objects[0].freeform.base.radii
      interpolation: linear
      keys: [{frame: 0, value: [0.5, 0.5, 0.5]}, {frame: 12, value: [2, 0.5, 0.5]}]
)",
                                           seeded);
  RenderSettings s;
  s.depth = s.normal = s.object = true;
  const FrameBuffers f = RenderFrame(scene, s);
  const TextureMesh& mesh = scene.textured[0].mesh;
  // The stretch split samples (seeding's marching tetrahedra are denser than the split length,
  // so far fewer than the area's 2.9×).
  EXPECT_GT(mesh.positions.size(), seeded + seeded / 5);
  UvLookup lookup(mesh);
  const std::vector<Hit> hits = HitsOfObject0(scene, f);
  ASSERT_GT(hits.size(), 1200u);
  int holes = 0;
  for (const Hit& h : hits)
    if (lookup.At(h.p, h.n).source != UvSource::Triangle) ++holes;
  EXPECT_EQ(holes, 0) << "of " << hits.size() << " textured pixels";
  // And the pixel lookup the texture pass asks first places every pixel on a triangle.
  UvLookup pixels;
  pixels.BuildForPixels(mesh, scene.camera, 0, 0, f.width, f.height);
  int unplaced = 0;
  for (const Hit& h : hits) {
    UvHit hit;
    if (!pixels.AtPixel(h.i, h.j, h.p, h.n, hit) || hit.source != UvSource::Triangle) ++unplaced;
  }
  EXPECT_EQ(unplaced, 0) << "of " << hits.size() << " textured pixels";
}

// The samples of one chart of `mesh`, with the triangles among them.
TextureMesh OnlyChart(const TextureMesh& mesh, int chart) {
  TextureMesh out;
  out.uPeriods = mesh.uPeriods;
  out.spacing = mesh.spacing;
  std::vector<int> index(mesh.positions.size(), -1);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (mesh.charts[v] != chart) continue;
    index[v] = int(out.positions.size());
    out.positions.push_back(mesh.positions[v]);
    out.uvs.push_back(mesh.uvs[v]);
    out.charts.push_back(chart);
  }
  for (const std::array<int, 3>& t : mesh.triangles)
    if (index[std::size_t(t[0])] >= 0)
      out.triangles.push_back(
          {index[std::size_t(t[0])], index[std::size_t(t[1])], index[std::size_t(t[2])]});
  return out;
}

TEST(AdvectedTexture, MergedBlobsNeverMixTheirCharts) {
  // Two blobs on a base negative everywhere, seeded apart (two pieces, two charts each centred on
  // its own blob), then moved into one another.
  std::size_t seeded = 0;
  const SceneData scene = SceneAtLastFrame(R"(format: 1
image: {width: 160, height: 96}
camera: {position: [0, 0, 5], fov_y: 30}
objects:
  - freeform:
      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, -0.2]
      perturbations:
        - {name: a, shape: sphere, center: [-0.7, 0, 0], radius: 0.5, factor: 10}
        - {name: b, shape: sphere, center: [0.7, 0, 0], radius: 0.5, factor: 10}
    texture: {chart: spherical, spacing: 0.05}
timeline:
  frames: [0, 10]
  tracks:
    - target: objects[0].freeform.perturbations.a.center
      keys: [{frame: 0, value: [-0.7, 0, 0]}, {frame: 10, value: [-0.3, 0, 0]}]
    - target: objects[0].freeform.perturbations.b.center
      keys: [{frame: 0, value: [0.7, 0, 0]}, {frame: 10, value: [0.3, 0, 0]}]
)",
                                           seeded);
  const TextureMesh& mesh = scene.textured[0].mesh;
  ASSERT_EQ(mesh.uPeriods.size(), 2u);
  RenderSettings s;
  s.depth = s.normal = s.object = true;
  const FrameBuffers f = RenderFrame(scene, s);
  const UvLookup all(mesh);
  const TextureMesh chart0 = OnlyChart(mesh, 0), chart1 = OnlyChart(mesh, 1);
  const UvLookup only0(chart0), only1(chart1);
  // Whatever chart answers a pixel, the whole mesh gives exactly what that chart's samples alone
  // give: nothing of the other chart entered the answer.
  std::set<int> charts;
  int checked = 0;
  for (const Hit& h : HitsOfObject0(scene, f)) {
    const UvHit hit = all.At(h.p, h.n);
    ASSERT_TRUE(hit.found);
    ASSERT_TRUE(hit.chart == 0 || hit.chart == 1);
    charts.insert(hit.chart);
    const UvHit alone = (hit.chart == 0 ? only0 : only1).At(h.p, h.n);
    EXPECT_EQ(alone.uv, hit.uv) << "at " << h.p.x << ", " << h.p.y << ", " << h.p.z;
    ++checked;
  }
  EXPECT_EQ(charts.size(), 2u);
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace fm
