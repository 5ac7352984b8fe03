#include "render_cpu/texture_pass.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/polygonize.h"
#include "core/shapes.h"
#include "core/texture_lookup.h"
#include "render_cpu/renderer.h"
#include "tests/tools/temp_dir.h"

namespace fm {
namespace {

const Vec3<double> kBallCentre(0.0), kSideCentre(1.3, 1.1, 0.3);

// A unit sphere textured through the spherical chart about the origin (u = longitude about z,
// v = polar angle from +z), a small untextured sphere beside it, one light, seen from above the
// equator so that the north pole and both halves in u show.
SceneData BallScene(int width, int height, const TextureSource& source, double spacing = 0.1) {
  SceneData scene;
  scene.width = width;
  scene.height = height;
  scene.background = {0.2, 0.3, 0.4};
  scene.backgroundAlpha = 0.0;
  scene.camera = MakeCamera({3.4, 0.0, 0.7}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, false, 40.0, 0.0,
                            width, height);
  scene.lights = {{LightKind::Directional, {-1.0, -0.5, -1.0}, {1.0, 0.95, 0.9}},
                  {LightKind::Point, {2.0, 2.0, 3.0}, {4.0, 4.0, 4.0}}};
  scene.materials = {{{0.5, 0.5, 0.5}, 0.1, 0.8, 0.4, 30.0},
                     {{0.2, 0.7, 0.2}, 0.1, 0.8, 0.2, 10.0}};
  FreeFormData ball;
  ball.name = "ball";
  ball.base = SphereQuadric(kBallCentre, 1.0);
  ball.bounds = {Vec3<double>(-1.0), Vec3<double>(1.0)};
  ball.material = 0;
  FreeFormData side;
  side.name = "side";
  side.base = SphereQuadric(kSideCentre, 0.3);
  side.bounds = {kSideCentre - Vec3<double>(0.3), kSideCentre + Vec3<double>(0.3)};
  side.material = 1;
  scene.objects = {ball, side};

  TexturedObject t;
  t.object = 0;
  t.source = source;
  const Chart chart;
  const TriangleMesh mesh = Polygonize([&](Vec3<double> p) { return ball.base.Value(p); },
                                       {Vec3<double>(-1.2), Vec3<double>(1.2)}, spacing);
  for (const Vec3<double>& v : mesh.vertices) {
    const Vec3<double> p = glm::normalize(v);
    t.mesh.positions.push_back(p);
    t.mesh.uvs.push_back(ChartUv(chart, p));
    t.mesh.charts.push_back(0);
  }
  t.mesh.triangles = mesh.triangles;
  t.mesh.uPeriods = {chart.UPeriod()};
  t.mesh.spacing = spacing;
  scene.textured = {t};
  return scene;
}

// The geometry of the scene with depth, normal and object ids, as the texture pass finds it.
FrameBuffers Geometry(const SceneData& scene) {
  SceneData plain = scene;
  plain.textured.clear();
  RenderSettings settings;
  settings.depth = settings.normal = settings.object = true;
  settings.threads = 2;
  return RenderFrame(plain, settings);
}

struct Pixel {
  std::size_t idx;
  Vec3<double> p, n, toEye;
  double sinTheta;
  Vec2<double> uv;  // ChartUv at p
};

// Every pixel of the ball, with what the test needs to predict it.
std::vector<Pixel> BallPixels(const SceneData& scene, const FrameBuffers& frame) {
  std::vector<Pixel> out;
  for (int j = 0; j < frame.height; ++j)
    for (int i = 0; i < frame.width; ++i) {
      const std::size_t idx = std::size_t(j) * frame.width + i;
      if (frame.object[idx] != 0) continue;
      const Ray<double> ray = CameraRay(scene.camera, i, j);
      Pixel px;
      px.idx = idx;
      px.p = ray.origin + double(frame.depth[idx]) * ray.direction;
      px.n = glm::normalize(Vec3<double>(frame.normal[idx * 3], frame.normal[idx * 3 + 1],
                                         frame.normal[idx * 3 + 2]));
      px.toEye = -ray.direction;
      px.sinTheta = std::hypot(px.p.x, px.p.y) / glm::length(px.p);
      px.uv = ChartUv(Chart{}, px.p);
      out.push_back(px);
    }
  return out;
}

Vec3<double> Shaded(const SceneData& scene, const Pixel& px, Vec3<double> color) {
  MaterialView<double> m = scene.materials[0];
  m.color = color;
  return ShadeBlinnPhong(m, scene.lights.data(), int(scene.lights.size()), px.p, px.n, px.toEye);
}

bool SameColor(const float* rgba, Vec3<double> c) {
  return rgba[0] == float(c.x) && rgba[1] == float(c.y) && rgba[2] == float(c.z) && rgba[3] == 1.0f;
}

TextureSource Checker() {
  TextureSource s;
  s.kind = TextureSource::Kind::Checker;
  s.checks = 4.0;
  s.colorA = {0.9, 0.6, 0.1};
  s.colorB = {0.1, 0.2, 0.8};
  return s;
}

TEST(TexturePass, CheckerPixelsAreShadedCheckerColours) {
  const SceneData scene = BallScene(64, 48, Checker());
  const FrameBuffers geometry = Geometry(scene);
  FrameBuffers frame = geometry;
  ApplyTextures(scene, frame, 2);
  ASSERT_EQ(frame.uv.size(), 2u * 64 * 48);

  const TextureSource& s = scene.textured[0].source;
  int a = 0, b = 0;
  for (const Pixel& px : BallPixels(scene, frame)) {
    const float* rgba = &frame.rgba[px.idx * 4];
    const bool isA = SameColor(rgba, Shaded(scene, px, s.colorA));
    const bool isB = SameColor(rgba, Shaded(scene, px, s.colorB));
    ASSERT_TRUE(isA || isB) << "pixel " << px.idx;
    a += isA;
    b += isB;
    if (px.sinTheta < 0.3) continue;  // u is singular at the pole
    // At the grazing rim the mesh, inscribed in the sphere, is missed by the pixel's ray, and the
    // coordinates come from the triangles about the pixel that face the camera (a pixel there
    // is half a spacing wide): not checked against the chart.
    if (glm::dot(px.n, px.toEye) < 0.1) continue;
    // The uv written matches the chart at the hit point: within a tenth of the mesh spacing on
    // the sphere (linear interpolation over triangles of side 0.1).
    const Vec2<double> uv(frame.uv[px.idx * 2], frame.uv[px.idx * 2 + 1]);
    EXPECT_NEAR((Unwrap(uv.x, px.uv.x, 1.0) - px.uv.x) * kTwoPi * px.sinTheta, 0.0, 1e-2);
    EXPECT_NEAR((uv.y - px.uv.y) * 0.5 * kTwoPi, 0.0, 1e-2);
    // Well inside a square the colour is the chart's square's.
    const double fu = px.uv.x * s.checks - std::floor(px.uv.x * s.checks);
    const double fv = px.uv.y * s.checks - std::floor(px.uv.y * s.checks);
    const double margin = 0.02 * s.checks / std::min(px.sinTheta, 1.0);
    if (std::min(fu, 1 - fu) > margin && std::min(fv, 1 - fv) > margin) {
      EXPECT_EQ(isA, CheckerColor(s, px.uv) == s.colorA) << "pixel " << px.idx;
    }
  }
  EXPECT_GT(a, 150);
  EXPECT_GT(b, 150);

  // The other sphere and the background are as rendered, with uv 0.
  int others = 0;
  for (std::size_t idx = 0; idx < geometry.object.size(); ++idx) {
    if (geometry.object[idx] == 0) continue;
    others += geometry.object[idx] == 1;
    for (int c = 0; c < 4; ++c) EXPECT_EQ(frame.rgba[idx * 4 + c], geometry.rgba[idx * 4 + c]);
    EXPECT_EQ(frame.uv[idx * 2], 0.0f);
    EXPECT_EQ(frame.uv[idx * 2 + 1], 0.0f);
  }
  EXPECT_GT(others, 10);
  EXPECT_EQ(frame.rgba[0], 0.2f);  // the top-left corner is background
  EXPECT_EQ(frame.rgba[3], 0.0f);
}

double SrgbDecode(int code) {
  const double x = code / 255.0;
  return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
}

// 8-bit pixels, `channels` a pixel, rows from the top, written as a PNG.
void WritePng(const std::string& path, int w, int h, int channels,
              const std::vector<unsigned char>& pixels) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(path, OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  ASSERT_TRUE(out->close());
}

// A 64 × 64 image in four quadrants, written as 8-bit PNG.
struct Quadrants {
  int codes[4][3] = {{200, 40, 30}, {30, 60, 220}, {250, 230, 20}, {20, 140, 60}};

  // Quadrant of (s, t): left/right by s, top/bottom by t (row 0 at the top).
  static int Of(double s, double t) { return (s < 0.5 ? 0 : 1) + (t < 0.5 ? 0 : 2); }
  Vec3<double> Linear(int q) const {
    return {SrgbDecode(codes[q][0]), SrgbDecode(codes[q][1]), SrgbDecode(codes[q][2])};
  }

  void Write(const std::string& path) const {
    const int w = 64, h = 64;
    std::vector<unsigned char> pixels;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c)
          pixels.push_back((unsigned char)codes[Of((x + 0.5) / w, (y + 0.5) / h)][c]);
    WritePng(path, w, h, 3, pixels);
  }
};

TextureSource Image(const std::string& path) {
  TextureSource s;
  s.kind = TextureSource::Kind::Image;
  s.path = path;
  return s;
}

TEST(TexturePass, ImageIsLookedUpByUvAndDecodedFromSrgb) {
  test::TempDir dir;
  const std::string path = (dir / "quadrants.png").string();
  const Quadrants image;
  image.Write(path);
  const SceneData scene = BallScene(64, 48, Image(path));
  FrameBuffers frame = Geometry(scene);
  ApplyTextures(scene, frame, 2);

  int seen[4] = {0, 0, 0, 0};
  for (const Pixel& px : BallPixels(scene, frame)) {
    const double fu = px.uv.x - std::floor(px.uv.x * 2.0) * 0.5;  // within a half
    const double fv = px.uv.y - std::floor(px.uv.y * 2.0) * 0.5;
    // Away from the quadrants' edges (3 texels), from the pole and from the silhouette (where
    // the footprint rightly spans much of the image), the quadrant's colour.
    if (px.sinTheta < 0.5 || glm::dot(px.n, px.toEye) < 0.3 || std::min(fu, 0.5 - fu) < 0.05 ||
        std::min(fv, 0.5 - fv) < 0.05)
      continue;
    const int q = Quadrants::Of(px.uv.x, px.uv.y);
    ++seen[q];
    const Vec3<double> expected = Shaded(scene, px, image.Linear(q));
    const float* rgba = &frame.rgba[px.idx * 4];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgba[c], expected[c], 1e-3 * (1 + expected[c]));
    EXPECT_EQ(rgba[3], 1.0f);
  }
  // The camera sees both halves in u and in v (the equator is in view).
  for (int q = 0; q < 4; ++q) EXPECT_GT(seen[q], 40) << "quadrant " << q;
}

// The mean texture colour of the pixels of quadrant q well inside it (as the test above picks
// them), and how many there are.
Vec3<double> MeanInQuadrant(const SceneData& scene, const FrameBuffers& frame, int q, int& count) {
  Vec3<double> sum(0.0);
  count = 0;
  for (const Pixel& px : BallPixels(scene, frame)) {
    const double fu = px.uv.x - std::floor(px.uv.x * 2.0) * 0.5;
    const double fv = px.uv.y - std::floor(px.uv.y * 2.0) * 0.5;
    if (px.sinTheta < 0.5 || glm::dot(px.n, px.toEye) < 0.3 || std::min(fu, 0.5 - fu) < 0.05 ||
        std::min(fv, 0.5 - fv) < 0.05 || Quadrants::Of(px.uv.x, px.uv.y) != q)
      continue;
    const float* rgba = &frame.rgba[px.idx * 4];
    // The shading is affine in the colour: undo it.
    const Vec3<double> black = Shaded(scene, px, Vec3<double>(0.0));
    sum += (Vec3<double>(rgba[0], rgba[1], rgba[2]) - black) /
           (Shaded(scene, px, Vec3<double>(1.0)) - black);
    ++count;
  }
  return count > 0 ? sum / double(count) : sum;
}

// The pass on the scene's geometry: the mean texture colour of quadrant q's pixels well inside
// it, of which there must be more than 40.
Vec3<double> PassMeanInQuadrant(const SceneData& scene, int q) {
  FrameBuffers frame = Geometry(scene);
  ApplyTextures(scene, frame, 2);
  int count = 0;
  const Vec3<double> mean = MeanInQuadrant(scene, frame, q, count);
  EXPECT_GT(count, 40);
  return mean;
}

TEST(TexturePass, ImageIsReadAgainWhenTheFileChanges) {
  test::TempDir dir;
  const std::string path = (dir / "quadrants.png").string();
  Quadrants first;
  first.Write(path);
  const SceneData scene = BallScene(64, 48, Image(path));
  const Vec3<double> before = PassMeanInQuadrant(scene, 0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(before[c], first.Linear(0)[c], 1e-5);

  // The same name, other colours: the next pass reads the new file, not its cached copy.
  Quadrants second;
  for (int c = 0; c < 3; ++c) second.codes[0][c] = 255 - first.codes[0][c];
  second.Write(path);
  const Vec3<double> after = PassMeanInQuadrant(scene, 0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(after[c], second.Linear(0)[c], 1e-5);
}

TEST(TexturePass, GreyImageGivesGrey) {
  test::TempDir dir;
  const std::string path = (dir / "grey.png").string();
  WritePng(path, 32, 32, 1, std::vector<unsigned char>(32 * 32, 128));
  const Vec3<double> mean = PassMeanInQuadrant(BallScene(64, 48, Image(path)), 0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], SrgbDecode(128), 1e-5) << "channel " << c;
}

// Calls check(scene) on the 64×48 ball scene coloured by the checker, then by the quadrant image.
// Where the pixels' rays meet no triangle near the surface (the mesh shrunk to 0.8 of the
// sphere, 0.2 inside it, beyond 1.5 spacings), every pixel takes the lookup by nearest triangle
// and sample: its coordinates are UvLookup::At's at the hit point.
TEST(TexturePass, HitsThePixelsCannotPlaceTakeTheNearestSamples) {
  SceneData scene = BallScene(48, 36, Checker());
  for (Vec3<double>& p : scene.textured[0].mesh.positions) p *= 0.8;
  const FrameBuffers geometry = Geometry(scene);
  FrameBuffers frame = geometry;
  ApplyTextures(scene, frame, 2);
  const UvLookup nearest(scene.textured[0].mesh);
  const std::vector<Pixel> pixels = BallPixels(scene, frame);
  ASSERT_GT(pixels.size(), 300u);
  for (const Pixel& px : pixels) {
    const UvHit hit = nearest.At(px.p, px.n);
    ASSERT_TRUE(hit.found);
    ASSERT_NE(hit.source, UvSource::Triangle);
    EXPECT_EQ(frame.uv[px.idx * 2], float(hit.uv.x)) << "pixel " << px.idx;
    EXPECT_EQ(frame.uv[px.idx * 2 + 1], float(hit.uv.y)) << "pixel " << px.idx;
    EXPECT_TRUE(SameColor(&frame.rgba[px.idx * 4],
                          Shaded(scene, px, CheckerColor(scene.textured[0].source, hit.uv))));
  }
}

template <class Check> void ForCheckerAndImage(const Check& check) {
  test::TempDir dir;
  const std::string path = (dir / "quadrants.png").string();
  Quadrants().Write(path);
  for (const TextureSource& source : {Checker(), Image(path)}) check(BallScene(64, 48, source));
}

TEST(TexturePass, OutputDoesNotDependOnTheThreadCount) {
  ForCheckerAndImage([](const SceneData& scene) {
    const FrameBuffers geometry = Geometry(scene);
    FrameBuffers one = geometry;
    ApplyTextures(scene, one, 1);
    for (const int threads : {2, 3}) {
      FrameBuffers many = geometry;
      ApplyTextures(scene, many, threads);
      EXPECT_EQ(many.rgba, one.rgba) << threads << " threads";
      EXPECT_EQ(many.uv, one.uv) << threads << " threads";
    }
  });
}

// RenderFrame hands the pass the textured pixels as the tiles render them (TexturedHit), with no
// full-frame geometry buffers: the same bits as the pass on those buffers, whatever the threads
// and tiles, and no buffer the settings did not ask for.
TEST(TexturePass, RenderFrameTexturesAsThePassOnTheGeometryBuffers) {
  ForCheckerAndImage([](const SceneData& scene) {
    FrameBuffers expected = Geometry(scene);
    ApplyTextures(scene, expected, 2);
    for (const int threads : {1, 2, 3}) {
      for (const int tile : {7, 32}) {
        RenderSettings settings;
        settings.threads = threads;
        settings.tileSize = tile;
        settings.uv = true;
        const FrameBuffers f = RenderFrame(scene, settings);
        EXPECT_EQ(f.rgba, expected.rgba) << threads << " threads, tile " << tile;
        EXPECT_EQ(f.uv, expected.uv) << threads << " threads, tile " << tile;
        EXPECT_FALSE(f.HasDepth());
        EXPECT_FALSE(f.HasNormal());
        EXPECT_TRUE(f.object.empty());
        // Texture coordinates too are kept only when asked for; the colours do not change.
        settings.uv = false;
        const FrameBuffers beauty = RenderFrame(scene, settings);
        EXPECT_EQ(beauty.rgba, expected.rgba) << threads << " threads, tile " << tile;
        EXPECT_FALSE(beauty.HasUv());
      }
    }
  });
}

// A pass whose constructor leaves the lookups (as RenderFrame's does, to build them on one of
// its threads) is not ready until BuildLookups, and then colours as one built at once.
TEST(TexturePass, LookupsLeftToBuildLookupsColourAsThoseBuiltAtOnce) {
  ForCheckerAndImage([](const SceneData& scene) {
    const FrameBuffers geometry = Geometry(scene);
    FrameBuffers expected = geometry;
    ApplyTextures(scene, expected, 2);
    const std::vector<TexturedHit> hits = TexturedHitsOf(scene, geometry);
    ASSERT_GT(hits.size(), 300u);
    for (const bool explicitly : {true, false}) {
      FrameBuffers frame = geometry;
      TexturePass pass(scene, frame, 2, /*uv=*/true, /*buildNow=*/false);
      EXPECT_FALSE(pass.Ready());
      if (explicitly) {
        pass.BuildLookups();
        EXPECT_TRUE(pass.Ready());
        EXPECT_TRUE(pass.WaitReady());
      }
      pass.ColourAll(hits);  // builds them itself when they are not built
      EXPECT_TRUE(pass.Ready());
      EXPECT_EQ(frame.rgba, expected.rgba) << (explicitly ? "BuildLookups" : "ColourAll");
      EXPECT_EQ(frame.uv, expected.uv) << (explicitly ? "BuildLookups" : "ColourAll");
    }
  });
}

TEST(TexturePass, UnreadableImageThrowsIoErrorNamingIt) {
  test::TempDir dir;
  const std::string missing = (dir / "missing.png").string();
  const std::string garbage = (dir / "garbage.png").string();
  test::WriteText(garbage, "this is not a PNG file");
  for (const std::string& path : {missing, garbage}) {
    const SceneData scene = BallScene(16, 12, Image(path));
    const FrameBuffers geometry = Geometry(scene);
    FrameBuffers frame = geometry;
    try {
      ApplyTextures(scene, frame, 2);
      ADD_FAILURE() << "no IoError for " << path;
    } catch (const IoError& e) {
      EXPECT_EQ(e.Path(), path);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_EQ(frame.rgba, geometry.rgba);  // checked before any pixel changes
  }
}

TEST(TexturePass, MissingOrMisSizedBuffersThrowValueError) {
  const SceneData scene = BallScene(16, 12, Checker());
  const FrameBuffers geometry = Geometry(scene);
  {
    FrameBuffers frame = geometry;
    frame.object.clear();
    EXPECT_THROW(ApplyTextures(scene, frame), ValueError);
  }
  {
    FrameBuffers frame = geometry;
    frame.depth.clear();
    EXPECT_THROW(ApplyTextures(scene, frame), ValueError);
  }
  {
    FrameBuffers frame = geometry;
    frame.normal.resize(frame.normal.size() - 3);
    EXPECT_THROW(ApplyTextures(scene, frame), ValueError);
  }
  {
    SceneData other = scene;
    other.textured[0].object = 5;
    FrameBuffers frame = geometry;
    EXPECT_THROW(ApplyTextures(other, frame), ValueError);
  }
  {
    // A hit beyond the frame is refused before any pixel changes.
    FrameBuffers frame = geometry;
    TexturedHit beyond;
    beyond.pixel = std::uint32_t(16 * 12);
    beyond.object = 0;
    beyond.normal[2] = 1.0f;
    EXPECT_THROW(TextureHits(scene, {beyond}, frame), ValueError);
    EXPECT_EQ(frame.rgba, geometry.rgba);
  }
  // Without textured objects there is nothing to do and nothing is needed.
  SceneData plain = scene;
  plain.textured.clear();
  FrameBuffers frame;
  EXPECT_NO_THROW(ApplyTextures(plain, frame));
  EXPECT_TRUE(frame.uv.empty());
}

}  // namespace
}  // namespace fm
