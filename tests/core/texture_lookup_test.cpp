#include "core/texture_lookup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <thread>

#include "core/polygonize.h"

namespace fm {
namespace {

// A flat sheet of nx × ny vertices spaced h apart in x and y from `origin`, two triangles per
// square, facing +z (or −z when `down`), every vertex in `chart` with uv = uvOf(position).
void AddSheet(TextureMesh& mesh, Vec3<double> origin, int nx, int ny, double h, int chart,
              bool down, const std::function<Vec2<double>(Vec3<double>)>& uvOf) {
  const int first = int(mesh.positions.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec3<double> p = origin + Vec3<double>(i * h, j * h, 0.0);
      mesh.positions.push_back(p);
      mesh.uvs.push_back(uvOf(p));
      mesh.charts.push_back(chart);
    }
  auto at = [&](int i, int j) { return first + j * nx + i; };
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (down) {
        mesh.triangles.push_back({a, c, b});
        mesh.triangles.push_back({a, d, c});
      } else {
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
      }
    }
}

const Vec3<double> kUp(0.0, 0.0, 1.0);

// The unit sphere polygonized at spacing 0.1, vertices pushed onto it, in the spherical chart
// about the origin (u = longitude, period 1; v = polar angle).
TextureMesh UnitSphere() {
  const TriangleMesh sphere = Polygonize([](Vec3<double> p) { return 1.0 - glm::dot(p, p); },
                                         {Vec3<double>(-1.2), Vec3<double>(1.2)}, 0.1);
  TextureMesh mesh;
  mesh.spacing = 0.1;
  mesh.uPeriods = {Chart{}.UPeriod()};
  for (const Vec3<double>& v : sphere.vertices) {
    const Vec3<double> p = glm::normalize(v);
    mesh.positions.push_back(p);
    mesh.uvs.push_back(ChartUv(Chart{}, p));
    mesh.charts.push_back(0);
  }
  mesh.triangles = sphere.triangles;
  return mesh;
}

// The unit sphere as an icosahedron subdivided four times (edges of about 0.066, the spacing
// given), in the same chart: a closed mesh without the degenerate triangles marching tetrahedra
// leave, whose every edge two triangles share.
TextureMesh IcoSphere() {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3<double>> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                 {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                 {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vec3<double>& p : v) p = glm::normalize(p);
  for (int level = 0; level < 4; ++level) {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = middle.find(key);
      if (found != middle.end()) return found->second;
      v.push_back(glm::normalize(v[std::size_t(a)] + v[std::size_t(b)]));
      return middle[key] = int(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& t : f) {
      const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    f = std::move(finer);
  }
  TextureMesh mesh;
  mesh.spacing = 0.066;
  mesh.uPeriods = {Chart{}.UPeriod()};
  for (const Vec3<double>& p : v) {
    mesh.positions.push_back(p);
    mesh.uvs.push_back(ChartUv(Chart{}, p));
    mesh.charts.push_back(0);
  }
  mesh.triangles = f;
  return mesh;
}

// The blend FromSamples must give where no triangle is used, by brute force: the nearest sample
// within R = 2·spacing picks chart and reference u; weights (1 − d²/R²)² over that chart.
Vec2<double> BruteForceBlend(const TextureMesh& mesh, Vec3<double> p,
                             const std::function<bool(int)>& accepted) {
  const double r = 2.0 * mesh.spacing;
  int nearest = -1;
  double best = r;
  for (int v = 0; v < int(mesh.positions.size()); ++v) {
    const double d = glm::length(mesh.positions[v] - p);
    if (d < best && accepted(v)) {
      best = d;
      nearest = v;
    }
  }
  EXPECT_GE(nearest, 0);
  const int chart = mesh.charts[nearest];
  const double period = mesh.uPeriods[chart];
  const Vec2<double> ref = mesh.uvs[nearest];
  double sw = 0, su = 0, sv = 0;
  for (int v = 0; v < int(mesh.positions.size()); ++v) {
    const double d = glm::length(mesh.positions[v] - p);
    if (!(d < r) || mesh.charts[v] != chart || !accepted(v)) continue;
    const double w = (1 - d * d / (r * r)) * (1 - d * d / (r * r));
    double u = mesh.uvs[v].x;
    if (period > 0) u -= period * std::round((u - ref.x) / period);
    sw += w;
    su += w * u;
    sv += w * mesh.uvs[v].y;
  }
  double u = su / sw;
  if (period > 0) u -= period * std::floor(u / period);
  return {u, sv / sw};
}

TEST(UvLookup, EmptyMeshFindsNothing) {
  const TextureMesh empty;
  const UvLookup lookup(empty);
  EXPECT_FALSE(lookup.At({0, 0, 0}, kUp).found);
  TextureMesh nonFinite;
  nonFinite.positions = {Vec3<double>(std::nan(""), 0.0, 0.0)};
  nonFinite.uvs = {Vec2<double>(0.5)};
  nonFinite.charts = {0};
  EXPECT_FALSE(UvLookup(nonFinite).At({0, 0, 0}, kUp).found);
}

TEST(UvLookup, PlanarChartInterpolatesExactly) {
  TextureMesh mesh;
  mesh.spacing = 0.1;
  mesh.uPeriods = {0.0};
  AddSheet(mesh, {0, 0, 0}, 11, 11, 0.1, 0, false,
           [](Vec3<double> p) { return Vec2<double>(p.x, p.y); });
  const UvLookup lookup(mesh);
  for (const Vec3<double> p : {Vec3<double>(0.234, 0.567, 0.0), Vec3<double>(0.5, 0.5, 0.0),
                               Vec3<double>(0.91, 0.07, 0.03), Vec3<double>(0.33, 0.77, -0.04)}) {
    const UvHit hit = lookup.At(p, kUp);
    ASSERT_TRUE(hit.found);
    EXPECT_EQ(hit.source, UvSource::Triangle);
    EXPECT_EQ(hit.chart, 0);
    // The point of the sheet nearest p is (x, y, 0), whose uv is (x, y).
    EXPECT_NEAR(hit.uv.x, p.x, 1e-14);
    EXPECT_NEAR(hit.uv.y, p.y, 1e-14);
    EXPECT_NEAR(hit.dUdP.x, 1.0, 1e-12);
    EXPECT_NEAR(hit.dUdP.y, 0.0, 1e-12);
    EXPECT_NEAR(hit.dUdP.z, 0.0, 1e-12);
    EXPECT_NEAR(hit.dVdP.x, 0.0, 1e-12);
    EXPECT_NEAR(hit.dVdP.y, 1.0, 1e-12);
  }
  // Beyond the edge but within reach: the edge's coordinates; beyond reach, the samples.
  EXPECT_EQ(lookup.At({1.1, 0.5, 0.0}, kUp).source, UvSource::Triangle);
  EXPECT_NEAR(lookup.At({1.1, 0.5, 0.0}, kUp).uv.x, 1.0, 1e-14);
  EXPECT_EQ(lookup.At({1.17, 0.5, 0.0}, kUp).source, UvSource::Samples);
}

TEST(UvLookup, PlanarChartFarFromTheOrigin) {
  const Vec3<double> origin(1.0e4, -3.0e3, 50.0);
  TextureMesh mesh;
  mesh.spacing = 0.01;
  mesh.uPeriods = {0.0};
  AddSheet(mesh, origin, 21, 21, 0.01, 0, false,
           [&](Vec3<double> p) { return Vec2<double>(p.x - origin.x, p.y - origin.y); });
  const UvLookup lookup(mesh);
  const UvHit hit = lookup.At(origin + Vec3<double>(0.1234, 0.0567, 0.0), kUp);
  ASSERT_EQ(hit.source, UvSource::Triangle);
  EXPECT_NEAR(hit.uv.x, 0.1234, 1e-9);
  EXPECT_NEAR(hit.uv.y, 0.0567, 1e-9);
  EXPECT_NEAR(hit.dUdP.x, 1.0, 1e-7);
}

TEST(UvLookup, FacingAwayFromEveryTriangleFallsBackToSamples) {
  TextureMesh mesh;
  mesh.spacing = 0.1;
  mesh.uPeriods = {0.0};
  AddSheet(mesh, {0, 0, 0}, 11, 11, 0.1, 0, false,
           [](Vec3<double> p) { return Vec2<double>(p.x, p.y); });
  const UvLookup lookup(mesh);
  // Every vertex normal is +z, so with n = −z no sample passes the guard: the nearest one.
  const UvHit hit = lookup.At({0.52, 0.31, 0.0}, -kUp);
  EXPECT_EQ(hit.source, UvSource::Nearest);
  EXPECT_NEAR(hit.uv.x, 0.5, 1e-15);
  EXPECT_NEAR(hit.uv.y, 0.3, 1e-15);
}

TEST(UvLookup, FarPointTakesTheNearestSample) {
  TextureMesh mesh;
  mesh.spacing = 0.1;
  mesh.uPeriods = {0.0};
  AddSheet(mesh, {0, 0, 0}, 11, 11, 0.1, 0, false,
           [](Vec3<double> p) { return Vec2<double>(p.x, p.y); });
  const UvLookup lookup(mesh);
  for (const Vec3<double> p : {Vec3<double>(7.0, 0.64, 3.0), Vec3<double>(-40.0, -2.0, 0.0),
                               Vec3<double>(0.26, 0.81, 0.5)}) {
    const UvHit hit = lookup.At(p, kUp);
    EXPECT_EQ(hit.source, UvSource::Nearest);
    int nearest = 0;
    for (int v = 1; v < int(mesh.positions.size()); ++v)
      if (glm::length(mesh.positions[v] - p) < glm::length(mesh.positions[nearest] - p))
        nearest = v;
    EXPECT_EQ(hit.uv, mesh.uvs[nearest]) << p.x << " " << p.y << " " << p.z;
  }
}

// u = 0.9, 0.91, …, 0.99, then 0.01, …, 0.1 along x (period 1); v = y.
TextureMesh SeamStrip() {
  TextureMesh mesh;
  mesh.spacing = 0.1;
  mesh.uPeriods = {1.0};
  AddSheet(mesh, {0, 0, 0}, 20, 2, 0.1, 0, false, [](Vec3<double> p) {
    const int k = int(std::lround(p.x / 0.1));
    return Vec2<double>(k < 10 ? 0.9 + 0.01 * k : 0.01 * (k - 9), p.y);
  });
  return mesh;
}

void ExpectNoSeamBlend(const UvLookup& lookup, UvSource source) {
  for (int s = 0; s <= 190; ++s) {
    const UvHit hit = lookup.At({0.01 * s, 0.05, 0.0}, kUp);
    ASSERT_TRUE(hit.found);
    EXPECT_EQ(hit.source, source);
    EXPECT_FALSE(hit.uv.x > 0.2 && hit.uv.x < 0.8) << "x " << 0.01 * s << " u " << hit.uv.x;
    EXPECT_GE(hit.uv.x, 0.0);
    EXPECT_LT(hit.uv.x, 1.0);
  }
  // Midway between u = 0.99 and u = 0.01: u = 1 ≡ 0.
  const double u = lookup.At({0.95, 0.05, 0.0}, kUp).uv.x;
  EXPECT_LT(std::min(u, 1.0 - u), 1e-12) << u;
}

TEST(UvLookup, SeamIsInterpolatedThroughNotAcross) {
  const TextureMesh mesh = SeamStrip();
  const UvLookup lookup(mesh);
  ExpectNoSeamBlend(lookup, UvSource::Triangle);
  // Away from the seam the strip interpolates linearly: u(x) = 0.9 + 0.1 x.
  EXPECT_NEAR(lookup.At({0.37, 0.05, 0.0}, kUp).uv.x, 0.937, 1e-14);
  EXPECT_NEAR(lookup.At({1.37, 0.05, 0.0}, kUp).uv.x, 0.047, 1e-14);
  // The gradient across the seam is the unwrapped one: 0.2 per unit of x, not −9.8.
  EXPECT_NEAR(lookup.At({0.95, 0.05, 0.0}, kUp).dUdP.x, 0.2, 1e-12);
}

TEST(UvLookup, SeamGuardHoldsWithoutTriangles) {
  TextureMesh mesh = SeamStrip();
  mesh.triangles.clear();
  const UvLookup lookup(mesh);
  ExpectNoSeamBlend(lookup, UvSource::Samples);
  for (const double x : {0.37, 0.95, 1.0, 1.52}) {
    const Vec3<double> p(x, 0.05, 0.0);
    const Vec2<double> expected = BruteForceBlend(mesh, p, [](int) { return true; });
    const UvHit hit = lookup.At(p, kUp);
    EXPECT_NEAR(Unwrap(hit.uv.x, expected.x, 1.0), expected.x, 1e-12) << x;
    EXPECT_NEAR(hit.uv.y, expected.y, 1e-12) << x;
  }
  // Where u = 0.9 + 0.1 x and v = y are linear in the samples, the least-squares gradient is
  // exact.
  const UvHit hit = lookup.At({0.52, 0.05, 0.0}, kUp);
  EXPECT_NEAR(hit.dUdP.x, 0.1, 1e-12);
  EXPECT_NEAR(hit.dUdP.y, 0.0, 1e-12);
  EXPECT_NEAR(hit.dVdP.x, 0.0, 1e-12);
  EXPECT_NEAR(hit.dVdP.y, 1.0, 1e-12);
}

// Chart 0 covers x in [−1, 0.1], chart 1 x in [−0.1, 1], both in the plane z = 0.
TextureMesh TwoCharts() {
  TextureMesh mesh;
  mesh.spacing = 0.05;
  mesh.uPeriods = {1.0, 0.0};
  AddSheet(mesh, {-1.0, 0.0, 0.0}, 23, 11, 0.05, 0, false,
           [](Vec3<double>) { return Vec2<double>(0.1, 0.1); });
  AddSheet(mesh, {-0.1, 0.0, 0.0}, 23, 11, 0.05, 1, false,
           [](Vec3<double>) { return Vec2<double>(0.9, 0.9); });
  return mesh;
}

void ExpectOneChartOnly(const UvLookup& lookup) {
  for (int s = -100; s <= 100; ++s) {
    for (const double y : {0.0, 0.13, 0.25}) {
      const UvHit hit = lookup.At({0.005 * s, y, 0.0}, kUp);
      ASSERT_TRUE(hit.found);
      const Vec2<double> own = hit.chart == 0 ? Vec2<double>(0.1) : Vec2<double>(0.9);
      EXPECT_NEAR(hit.uv.x, own.x, 1e-15) << "x " << 0.005 * s;
      EXPECT_NEAR(hit.uv.y, own.y, 1e-15) << "x " << 0.005 * s;
    }
  }
  EXPECT_EQ(lookup.At({-0.5, 0.2, 0.0}, kUp).chart, 0);
  EXPECT_EQ(lookup.At({0.5, 0.2, 0.0}, kUp).chart, 1);
}

TEST(UvLookup, ChartsNeverBlend) {
  const TextureMesh mesh = TwoCharts();
  ExpectOneChartOnly(UvLookup(mesh));
}

TEST(UvLookup, ChartsNeverBlendWithoutTriangles) {
  TextureMesh mesh = TwoCharts();
  mesh.triangles.clear();
  const UvLookup lookup(mesh);
  EXPECT_EQ(lookup.At({0.0, 0.2, 0.0}, kUp).source, UvSource::Samples);
  ExpectOneChartOnly(lookup);
}

// Sheet A at z = 0 facing +z with uv = (x, y); sheet B 0.1·spacing below facing −z with
// uv = (x + 0.5, y + 3). One chart, so only the normals tell them apart.
TextureMesh ThinSheet() {
  TextureMesh mesh;
  mesh.spacing = 0.1;
  mesh.uPeriods = {0.0};
  AddSheet(mesh, {0, 0, 0}, 11, 11, 0.1, 0, false,
           [](Vec3<double> p) { return Vec2<double>(p.x, p.y); });
  AddSheet(mesh, {0, 0, -0.01}, 11, 11, 0.1, 0, true,
           [](Vec3<double> p) { return Vec2<double>(p.x + 0.5, p.y + 3.0); });
  return mesh;
}

TEST(UvLookup, ThinSheetResolvesByNormal) {
  const TextureMesh mesh = ThinSheet();
  const UvLookup lookup(mesh);
  for (const double z : {0.0, -0.005, -0.01}) {
    const UvHit top = lookup.At({0.43, 0.61, z}, kUp);
    EXPECT_NEAR(top.uv.x, 0.43, 1e-14);
    EXPECT_NEAR(top.uv.y, 0.61, 1e-14);
    const UvHit bottom = lookup.At({0.43, 0.61, z}, -kUp);
    EXPECT_NEAR(bottom.uv.x, 0.93, 1e-14);
    EXPECT_NEAR(bottom.uv.y, 3.61, 1e-14);
  }
}

TEST(UvLookup, ThinSheetTornOnOneSideKeepsItsOwnSamples) {
  TextureMesh mesh = ThinSheet();
  const int sheetVertices = 11 * 11;
  // A's triangles gone: its samples have no normal, B's face −z and fail the guard for +z.
  mesh.triangles.erase(mesh.triangles.begin(), mesh.triangles.begin() + 200);
  const UvLookup lookup(mesh);
  const Vec3<double> p(0.43, 0.61, 0.0);
  const UvHit top = lookup.At(p, kUp);
  EXPECT_EQ(top.source, UvSource::Samples);
  const Vec2<double> expected = BruteForceBlend(mesh, p, [&](int v) { return v < sheetVertices; });
  EXPECT_NEAR(top.uv.x, expected.x, 1e-12);
  EXPECT_NEAR(top.uv.y, expected.y, 1e-12);
  EXPECT_LT(top.uv.y, 1.0);  // nothing of B's v ≥ 3
  // B is intact: it answers for −z.
  const UvHit bottom = lookup.At(p, -kUp);
  EXPECT_EQ(bottom.source, UvSource::Triangle);
  EXPECT_NEAR(bottom.uv.x, 0.93, 1e-14);
}

TEST(UvLookup, SphereFollowsTheSphericalChart) {
  const Chart chart;  // spherical about the origin, scale 1
  const TextureMesh mesh = UnitSphere();
  const UvLookup lookup(mesh);

  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  int checked = 0;
  double gradientError = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3<double> p = glm::normalize(Vec3<double>(gauss(rng), gauss(rng), gauss(rng)));
    const double sinTheta = std::hypot(p.x, p.y);
    if (sinTheta < 0.3) continue;  // u is singular at the poles
    const UvHit hit = lookup.At(p, p);
    ASSERT_EQ(hit.source, UvSource::Triangle);
    const Vec2<double> expected = ChartUv(chart, p);
    // As arc lengths on the unit sphere: a step in u moves 2π sinθ, one in v moves π. Linear
    // interpolation over the polygonizer's triangles (side ≤ 0.1, some slivers) stays within
    // 1% of a side.
    EXPECT_NEAR((Unwrap(hit.uv.x, expected.x, 1.0) - expected.x) * kTwoPi * sinTheta, 0.0, 8e-3)
        << p.x << " " << p.y << " " << p.z;
    EXPECT_NEAR((hit.uv.y - expected.y) * 0.5 * kTwoPi, 0.0, 8e-3);
    EXPECT_GE(hit.uv.x, 0.0);
    EXPECT_LT(hit.uv.x, 1.0);
    // ∇u = (−y, x, 0) / (2π (x² + y²)). A sliver's gradient can be off by half; on average the
    // triangles' gradients are close.
    const Vec3<double> gradient = Vec3<double>(-p.y, p.x, 0.0) / (kTwoPi * sinTheta * sinTheta);
    const double error = glm::length(hit.dUdP - gradient) / glm::length(gradient);
    EXPECT_LT(error, 0.6);
    gradientError += error;
    ++checked;
  }
  EXPECT_LT(gradientError / checked, 0.1);
  EXPECT_GT(checked, 1500);
}

// Where a triangle answers, it is the nearest of all the mesh's intact triangles facing within
// 60° of n, found here by brute force over every triangle with closest points computed another
// way (projection, else the nearest point of the three edges): the lookup's (u, v) is that
// point's, so no nearer triangle was missed from the cell lists. Points are scattered off the
// surface by more than a spacing, normals tilted.
TEST(UvLookup, TriangleAnswersAreTheNearestFacingTriangleOfTheWholeMesh) {
  const TextureMesh mesh = UnitSphere();
  const UvLookup lookup(mesh);
  // The nearest point of triangle abc to p as barycentric weights, and its distance.
  auto nearest = [](Vec3<double> p, Vec3<double> a, Vec3<double> b, Vec3<double> c,
                    Vec3<double>& w) {
    const Vec3<double> n = glm::normalize(glm::cross(b - a, c - a));
    const Vec3<double> q = p - glm::dot(p - a, n) * n;
    const double area = glm::dot(glm::cross(b - a, c - a), n);
    const double wa = glm::dot(glm::cross(c - b, q - b), n) / area;
    const double wb = glm::dot(glm::cross(a - c, q - c), n) / area;
    const double wc = glm::dot(glm::cross(b - a, q - a), n) / area;
    if (wa >= 0.0 && wb >= 0.0 && wc >= 0.0) {
      w = {wa, wb, wc};
      return std::fabs(glm::dot(p - a, n));
    }
    double best = Infinity<double>();
    const Vec3<double> corner[3] = {a, b, c};
    for (int e = 0; e < 3; ++e) {
      const Vec3<double> s = corner[e], f = corner[(e + 1) % 3];
      const double t = std::clamp(glm::dot(p - s, f - s) / glm::dot(f - s, f - s), 0.0, 1.0);
      const double d = glm::length(p - (s + t * (f - s)));
      if (d < best) {
        best = d;
        w = Vec3<double>(0.0);
        w[e] = 1.0 - t;
        w[(e + 1) % 3] = t;
      }
    }
    return best;
  };
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> offset(-0.12, 0.12);
  int answered = 0, off = 0;
  for (int k = 0; k < 1500; ++k) {
    const Vec3<double> s = glm::normalize(Vec3<double>(gauss(rng), gauss(rng), gauss(rng)));
    if (std::hypot(s.x, s.y) < 0.2) continue;  // u is singular at the poles
    const Vec3<double> p = s * (1.0 + offset(rng));
    const Vec3<double> n =
        glm::normalize(s + 0.5 * Vec3<double>(gauss(rng), gauss(rng), gauss(rng)));
    const double reach = 1.5 * mesh.spacing;
    double best = reach;
    Vec2<double> expected(0.0);
    for (const auto& t : mesh.triangles) {
      const Vec3<double> a = mesh.positions[t[0]], b = mesh.positions[t[1]],
                         c = mesh.positions[t[2]];
      const Vec3<double> cross = glm::cross(b - a, c - a);
      if (!(glm::dot(cross, cross) > 0.0) || !(glm::dot(glm::normalize(cross), n) > 0.5))
        continue;
      Vec3<double> w;
      const double d = nearest(p, a, b, c, w);
      if (d < best) {
        best = d;
        const Vec2<double> ua = mesh.uvs[t[0]];
        const double ub = Unwrap(mesh.uvs[t[1]].x, ua.x, 1.0);
        const double uc = Unwrap(mesh.uvs[t[2]].x, ua.x, 1.0);
        expected = {WrapU(w.x * ua.x + w.y * ub + w.z * uc, 1.0),
                    w.x * ua.y + w.y * mesh.uvs[t[1]].y + w.z * mesh.uvs[t[2]].y};
      }
    }
    const UvHit hit = lookup.At(p, n);
    if (best < reach * (1.0 - 1e-9)) {
      ASSERT_EQ(hit.source, UvSource::Triangle) << k << ": a triangle " << best << " away";
      EXPECT_NEAR(Unwrap(hit.uv.x, expected.x, 1.0), expected.x, 1e-9) << k;
      EXPECT_NEAR(hit.uv.y, expected.y, 1e-9) << k;
      ++answered;
      off += best > 0.02;
    } else if (best >= reach * (1.0 + 1e-9)) {
      EXPECT_NE(hit.source, UvSource::Triangle) << k;
    }
  }
  EXPECT_GT(answered, 1000);
  EXPECT_GT(off, 300);  // many answered from well off the surface, beyond the first cell
}

TEST(UvLookup, RebuildAnswersAsAFreshLookup) {
  TextureMesh seam = SeamStrip(), charts = TwoCharts();
  UvLookup reused(charts);
  reused.Build(seam);
  const UvLookup fresh(seam);
  for (int s = 0; s <= 190; s += 7) {
    const Vec3<double> p(0.01 * s, 0.05, 0.001 * (s % 5));
    const UvHit a = reused.At(p, kUp), b = fresh.At(p, kUp);
    EXPECT_EQ(a.uv, b.uv);
    EXPECT_EQ(a.dUdP, b.dUdP);
    EXPECT_EQ(a.source, b.source);
  }
  // And back to a smaller mesh, whose cells are fewer.
  reused.Build(charts);
  EXPECT_EQ(reused.At({0.5, 0.2, 0.0}, kUp).uv, Vec2<double>(0.9));
}

TEST(UvLookup, QueryBoxBuildAnswersAsAFullOneInsideTheBox) {
  // A sphere seen from +z: queries only on the front cap, off the surface by up to a spacing.
  const TextureMesh mesh = UnitSphere();
  const Vec3<double> lo(-0.6, -0.5, 0.55), hi(0.5, 0.6, 1.1);
  const UvLookup full(mesh);
  UvLookup boxed;
  boxed.Build(mesh, lo, hi);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int triangles = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3<double> p = lo + Vec3<double>(unit(rng), unit(rng), unit(rng)) * (hi - lo);
    const Vec3<double> n = k % 7 == 0 ? -glm::normalize(p) : glm::normalize(p);
    const UvHit a = full.At(p, n), b = boxed.At(p, n);
    ASSERT_EQ(a.source, b.source) << k;
    EXPECT_EQ(a.uv, b.uv);
    EXPECT_EQ(a.dUdP, b.dUdP);
    EXPECT_EQ(a.dVdP, b.dVdP);
    triangles += a.source == UvSource::Triangle;
  }
  EXPECT_GT(triangles, 300);  // the triangle rule, not only the fallbacks, is compared
  // On the far side, outside the box, the boxed lookup has no triangle to offer.
  EXPECT_EQ(full.At({0, 0, -1}, {0, 0, -1}).source, UvSource::Triangle);
  EXPECT_NE(boxed.At({0, 0, -1}, {0, 0, -1}).source, UvSource::Triangle);
}

// A ParallelFor that runs the pieces last to first, on three threads taking every third,
// counting its calls and the most pieces one asked for.
ParallelFor Backwards(int& calls, int& largest) {
  return [&calls, &largest](int count, const std::function<void(int)>& work) {
    ++calls;
    largest = std::max(largest, count);
    std::vector<std::thread> threads;
    for (int t = 0; t < 3; ++t)
      threads.emplace_back([&, t] {
        for (int k = count - 1 - t; k >= 0; k -= 3) work(k);
      });
    for (std::thread& t : threads) t.join();
  };
}

// A build handed threads answers as one built alone, whatever order its pieces ran in.
TEST(UvLookup, ParallelBuildAnswersAsASerialOne) {
  const TextureMesh mesh = UnitSphere();
  const Vec3<double> lo(-1.2), hi(1.2);
  UvLookup serial;
  serial.Build(mesh, lo, hi);
  int calls = 0, largest = 0;
  const ParallelFor backwards = Backwards(calls, largest);
  UvLookup parallel;
  parallel.Build(mesh, lo, hi, backwards);
  EXPECT_GE(calls, 1);
  EXPECT_GT(largest, 3);  // split into pieces, more than the threads
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.1, 1.1);
  for (int k = 0; k < 3000; ++k) {
    const Vec3<double> p(unit(rng), unit(rng), unit(rng));
    const Vec3<double> n = glm::normalize(k % 5 == 0 ? -p : p);
    const UvHit a = serial.At(p, n), b = parallel.At(p, n);
    ASSERT_EQ(a.source, b.source) << k;
    EXPECT_EQ(a.uv, b.uv);
    EXPECT_EQ(a.dUdP, b.dUdP);
    EXPECT_EQ(a.dVdP, b.dVdP);
  }
}

// A lookup built for scattered points answers as the full one at each of them, by every rule:
// the nearest triangle, the blend of samples (whose vertex normals sum the triangles at them) and
// the nearest sample; away from them it has none of the mesh's triangles.
TEST(UvLookup, PointQueryBuildAnswersAsAFullOneAtItsPoints) {
  const TextureMesh mesh = UnitSphere();
  const UvLookup full(mesh);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec3<double>> points, normals;
  while (points.size() < 90) {
    const Vec3<double> d(unit(rng), unit(rng), unit(rng));
    if (glm::length(d) > 1.0 || glm::length(d) < 0.1) continue;
    const Vec3<double> out = glm::normalize(d);
    if (out.z < 0.2) continue;  // the upper cap only, spread over it
    // Off the surface by up to a spacing; the normal along it, tilted 70° (past the triangles'
    // 60°, within the vertices' 73°) or turned back (past both).
    const Vec3<double> tangent = glm::normalize(glm::cross(out, Vec3<double>(0.3, 0.5, 0.8)));
    const int rule = int(points.size() % 3);
    const double pi = std::acos(-1.0);
    const double tilt = rule == 0 ? 0.0 : rule == 1 ? 70.0 * pi / 180.0 : pi;
    points.push_back(out * (1.0 + 0.1 * unit(rng)));
    normals.push_back(std::cos(tilt) * out + std::sin(tilt) * tangent);
  }
  // All 90 (the marks alone choose the triangles), and the first 45 (few enough for each
  // triangle to be tested against every point as well).
  for (const std::size_t count : {std::size_t(90), std::size_t(45)}) {
    const std::vector<Vec3<double>> some(points.begin(), points.begin() + std::ptrdiff_t(count));
    int calls = 0, largest = 0;
    UvLookup pointed;
    pointed.Build(mesh, some, Backwards(calls, largest));
    EXPECT_GE(calls, 1);  // its pieces ran on the threads it was lent
    int bySource[4] = {0, 0, 0, 0};
    for (std::size_t k = 0; k < count; ++k) {
      const UvHit a = full.At(points[k], normals[k]), b = pointed.At(points[k], normals[k]);
      ASSERT_EQ(a.source, b.source) << count << " points, " << k;
      EXPECT_EQ(a.uv, b.uv) << count << " points, " << k;
      EXPECT_EQ(a.dUdP, b.dUdP) << count << " points, " << k;
      EXPECT_EQ(a.dVdP, b.dVdP) << count << " points, " << k;
      ++bySource[int(a.source)];
    }
    EXPECT_GT(bySource[int(UvSource::Triangle)], 10);
    EXPECT_GT(bySource[int(UvSource::Samples)], 5);
    EXPECT_GT(bySource[int(UvSource::Nearest)], 5);
    EXPECT_EQ(full.At({0, 0, -1}, {0, 0, -1}).source, UvSource::Triangle);
    EXPECT_NE(pointed.At({0, 0, -1}, {0, 0, -1}).source, UvSource::Triangle);
  }
  // No point: no triangle anywhere, and no failure.
  UvLookup none;
  none.Build(mesh, std::vector<Vec3<double>>{});
  EXPECT_NE(none.At({0, 0, 1}, {0, 0, 1}).source, UvSource::Triangle);
}

// The pixel lookup, against ray casts through every triangle of the mesh.

// Where the ray from o along unit d first meets an intact triangle of `mesh` facing back along
// it (Möller–Trumbore): its index, the parameter and the barycentric weights; −1 if none.
int CastRay(const TextureMesh& mesh, Vec3<double> o, Vec3<double> d, double& t, Vec3<double>& w) {
  int found = -1;
  t = Infinity<double>();
  for (int k = 0; k < int(mesh.triangles.size()); ++k) {
    const auto& tri = mesh.triangles[std::size_t(k)];
    const Vec3<double> a = mesh.positions[tri[0]], b = mesh.positions[tri[1]],
                       c = mesh.positions[tri[2]];
    const Vec3<double> e1 = b - a, e2 = c - a;
    if (!(glm::dot(glm::cross(e1, e2), d) < 0.0)) continue;  // faces away, or degenerate
    const Vec3<double> pv = glm::cross(d, e2);
    const double det = glm::dot(e1, pv);
    const Vec3<double> tv = o - a;
    const double u = glm::dot(tv, pv) / det;
    const Vec3<double> qv = glm::cross(tv, e1);
    const double v = glm::dot(d, qv) / det;
    const double s = glm::dot(e2, qv) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0 || !(s > 0.0) || s >= t) continue;
    t = s;
    w = {1.0 - u - v, u, v};
    found = k;
  }
  return found;
}

// Triangle k's coordinates at barycentric weights w, u unwrapped next to its first vertex's.
Vec2<double> UvOn(const TextureMesh& mesh, int k, Vec3<double> w) {
  const auto& t = mesh.triangles[std::size_t(k)];
  const Vec2<double> ua = mesh.uvs[t[0]];
  const double ub = Unwrap(mesh.uvs[t[1]].x, ua.x, 1.0), uc = Unwrap(mesh.uvs[t[2]].x, ua.x, 1.0);
  return {w.x * ua.x + w.y * ub + w.z * uc,
          w.x * ua.y + w.y * mesh.uvs[t[1]].y + w.z * mesh.uvs[t[2]].y};
}

Vec3<double> FaceNormal(const TextureMesh& mesh, int k) {
  const auto& t = mesh.triangles[std::size_t(k)];
  return glm::normalize(glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                   mesh.positions[t[2]] - mesh.positions[t[0]]));
}

// Where the ray first meets the sphere of `radius` about the origin, or false.
bool OnSphere(const Ray<double>& ray, double radius, Vec3<double>& p) {
  const double b = glm::dot(ray.origin, ray.direction);
  const double c = glm::dot(ray.origin, ray.origin) - radius * radius;
  const double disc = b * b - c;
  if (!(disc > 0.0)) return false;
  p = ray.origin + (-b - std::sqrt(disc)) * ray.direction;
  return true;
}

// Where the ray leaves the sphere of `radius` about the origin, or false.
bool LeavesSphere(const Ray<double>& ray, double radius, Vec3<double>& p) {
  const double b = glm::dot(ray.origin, ray.direction);
  const double c = glm::dot(ray.origin, ray.origin) - radius * radius;
  const double disc = b * b - c;
  if (!(disc > 0.0)) return false;
  p = ray.origin + (-b + std::sqrt(disc)) * ray.direction;
  return true;
}

std::vector<CameraView<double>> SphereCameras(int width, int height) {
  return {MakeCamera({0.4, -3.1, 1.0}, {0.0, 0.0, 0.0}, kUp, false, 45.0, 0.0, width, height),
          MakeCamera({2.5, -2.0, 0.8}, {0.0, 0.0, 0.0}, kUp, true, 0.0, 2.6, width, height)};
}

// Pixel (i, j), its ray meeting the surface at p with normal n, takes its coordinates from mesh
// triangle k at barycentric coordinates w.
void ExpectOnTriangle(const UvLookup& lookup, const TextureMesh& mesh, int i, int j, Vec3<double> p,
                      Vec3<double> n, int k, Vec3<double> w) {
  UvHit hit;
  ASSERT_TRUE(lookup.AtPixel(i, j, p, n, hit)) << i << ", " << j;
  EXPECT_EQ(hit.source, UvSource::Triangle) << i << ", " << j;
  const Vec2<double> expected = UvOn(mesh, k, w);
  EXPECT_NEAR(Unwrap(hit.uv.x, expected.x, 1.0), expected.x, 1e-9) << i << ", " << j;
  EXPECT_NEAR(hit.uv.y, expected.y, 1e-9) << i << ", " << j;
}

TEST(UvLookup, PixelsInterpolateWhereTheirRaysMeetTheMesh) {
  const TextureMesh mesh = IcoSphere();
  // Triangles a few pixels wide (72 × 54), and about ten (240 × 180, every third pixel checked):
  // the rasterisation tests narrow ones at every pixel of their bounds and finds a span per row
  // for the others.
  for (const auto [width, height, stride] : {std::array<int, 3>{72, 54, 1}, {240, 180, 3}})
    for (const CameraView<double>& camera : SphereCameras(width, height)) {
      UvLookup lookup;
      lookup.BuildForPixels(mesh, camera, 0, 0, camera.width, camera.height);
      int answered = 0;
      for (int j = 0; j < camera.height; j += stride)
        for (int i = 0; i < camera.width; i += stride) {
          const Ray<double> ray = CameraRay(camera, i, j);
          Vec3<double> p;
          double t;
          Vec3<double> w;
          if (!OnSphere(ray, 1.0, p)) continue;
          const int k = CastRay(mesh, ray.origin, ray.direction, t, w);
          const Vec3<double> n = glm::normalize(p);
          const Vec3<double> q = ray.origin + t * ray.direction;
          // Away from the guards' limits (a tenth of the spacing, 60°), where the rule is plain.
          if (k < 0 || !(glm::length(q - p) < 0.9 * 0.1 * mesh.spacing) ||
              !(glm::dot(FaceNormal(mesh, k), n) > 0.55))
            continue;
          if (std::hypot(p.x, p.y) < 0.2) continue;  // u is singular at the poles
          ASSERT_NO_FATAL_FAILURE(ExpectOnTriangle(lookup, mesh, i, j, p, n, k, w));
          ++answered;
        }
      EXPECT_GT(answered, 1200) << (camera.orthographic ? "orthographic " : "perspective ")
                                << width;
    }
}

TEST(UvLookup, GrazingPixelsInterpolateWherePointsProjectOntoTheirTriangle) {
  // Toward the silhouette a ray meets its triangle's plane far from the surface point p, though
  // p lies close over the triangle: there p's own projection on the triangle gives the pixel's
  // coordinates.
  const TextureMesh mesh = IcoSphere();
  const double near = 0.1 * mesh.spacing;
  int answered = 0;
  for (const CameraView<double>& camera : SphereCameras(240, 180)) {
    UvLookup lookup;
    lookup.BuildForPixels(mesh, camera, 0, 0, camera.width, camera.height);
    for (int j = 0; j < camera.height; ++j)
      for (int i = 0; i < camera.width; ++i) {
        const Ray<double> ray = CameraRay(camera, i, j);
        Vec3<double> p;
        double t;
        Vec3<double> w;
        if (!OnSphere(ray, 1.0, p)) continue;
        const Vec3<double> n = glm::normalize(p);
        if (glm::dot(n, -ray.direction) > 0.5) continue;  // the rays that meet the plane near p
        const int k = CastRay(mesh, ray.origin, ray.direction, t, w);
        if (k < 0 || !(glm::length(ray.origin + t * ray.direction - p) > 1.1 * near)) continue;
        const Vec3<double> normal = FaceNormal(mesh, k);
        if (!(glm::dot(normal, n) > 0.55)) continue;
        // p's projection on triangle k, well inside it and well within a tenth of the spacing.
        const auto& corners = mesh.triangles[std::size_t(k)];
        const Vec3<double> a = mesh.positions[corners[0]], b = mesh.positions[corners[1]],
                           c = mesh.positions[corners[2]];
        const double height = glm::dot(p - a, normal);
        const Vec3<double> x = p - height * normal;
        const double area = glm::dot(glm::cross(b - a, c - a), normal);
        const Vec3<double> l(glm::dot(glm::cross(c - b, x - b), normal) / area,
                             glm::dot(glm::cross(a - c, x - c), normal) / area,
                             glm::dot(glm::cross(b - a, x - a), normal) / area);
        if (!(std::fabs(height) < 0.9 * near) || !(std::min({l.x, l.y, l.z}) > 1e-6)) continue;
        if (std::hypot(p.x, p.y) < 0.2) continue;  // u is singular at the poles
        ASSERT_NO_FATAL_FAILURE(ExpectOnTriangle(lookup, mesh, i, j, p, n, k, l));
        ++answered;
      }
  }
  EXPECT_GT(answered, 100);
}

TEST(UvLookup, PixelOffItsTriangleTakesTheNearestOfItsNeighbours) {
  // The surface a little outside the mesh: no pixel's own triangle is near enough, so each
  // takes the nearest point of the triangles its neighbours' rays meet (2 pixels about it).
  const TextureMesh mesh = UnitSphere();
  const CameraView<double> camera = SphereCameras(48, 36)[0];
  UvLookup lookup;
  lookup.BuildForPixels(mesh, camera, 0, 0, camera.width, camera.height);
  auto nearestOf = [&](int k, Vec3<double> p, Vec3<double>& w) {
    const auto& t = mesh.triangles[std::size_t(k)];
    const Vec3<double> a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    // Sampled finely: the nearest of a 200-step barycentric grid, within its spacing of exact.
    double best = Infinity<double>();
    for (int x = 0; x <= 200; ++x)
      for (int y = 0; x + y <= 200; ++y) {
        const Vec3<double> v(1.0 - (x + y) / 200.0, x / 200.0, y / 200.0);
        const double d = glm::length(p - (v.x * a + v.y * b + v.z * c));
        if (d < best) {
          best = d;
          w = v;
        }
      }
    return best;
  };
  int answered = 0;
  for (int j = 4; j < camera.height - 4; j += 3)
    for (int i = 4; i < camera.width - 4; i += 3) {
      const Ray<double> ray = CameraRay(camera, i, j);
      Vec3<double> p;
      if (!OnSphere(ray, 1.03, p)) continue;
      const Vec3<double> n = glm::normalize(p);
      if (std::hypot(n.x, n.y) < 0.3 || glm::dot(n, -ray.direction) < 0.5) continue;
      double bestDistance = Infinity<double>();
      Vec2<double> expected(0.0);
      for (int y = j - 2; y <= j + 2; ++y)
        for (int x = i - 2; x <= i + 2; ++x) {
          const Ray<double> r = CameraRay(camera, x, y);
          double t;
          Vec3<double> w;
          const int k = CastRay(mesh, r.origin, r.direction, t, w);
          if (k < 0 || !(glm::dot(FaceNormal(mesh, k), n) > 0.5)) continue;
          const double d = nearestOf(k, p, w);
          if (d < bestDistance) {
            bestDistance = d;
            expected = UvOn(mesh, k, w);
          }
        }
      if (!(bestDistance < 0.15)) continue;
      UvHit hit;
      ASSERT_TRUE(lookup.AtPixel(i, j, p, n, hit)) << i << ", " << j;
      // Within what the grid of the reference can tell apart (the coordinates change by about
      // 0.1 over a triangle).
      EXPECT_NEAR(Unwrap(hit.uv.x, expected.x, 1.0), expected.x, 2e-3) << i << ", " << j;
      EXPECT_NEAR(hit.uv.y, expected.y, 2e-3) << i << ", " << j;
      ++answered;
    }
  EXPECT_GT(answered, 40);
}

TEST(UvLookup, PixelNoTriangleAboutItPlacesIsPlacedByAWalk) {
  // A hit on the far side of a sphere a little outside the mesh, its normal facing away from
  // the camera: no triangle the rays about the pixel meet faces its way, and the ray meets none
  // near the hit, so a walk across the mesh from the pixel's own triangle to the one below the
  // hit places it at the nearest point, as the lookup by nearest triangle does.
  const TextureMesh mesh = IcoSphere();
  const CameraView<double> camera = SphereCameras(48, 36)[0];
  UvLookup pixels;
  pixels.BuildForPixels(mesh, camera, 0, 0, camera.width, camera.height);
  const UvLookup nearest(mesh);
  int placed = 0;
  for (int j = 0; j < camera.height; j += 2)
    for (int i = 0; i < camera.width; i += 2) {
      const Ray<double> ray = CameraRay(camera, i, j);
      Vec3<double> p;
      if (!LeavesSphere(ray, 1.03, p)) continue;
      const Vec3<double> n = glm::normalize(p);
      if (std::hypot(n.x, n.y) < 0.3 || glm::dot(n, ray.direction) < 0.5) continue;
      UvHit hit;
      if (!pixels.AtPixel(i, j, p, n, hit)) continue;  // a walk longer than it may go
      const UvHit expected = nearest.At(p, n);
      ASSERT_EQ(expected.source, UvSource::Triangle);
      EXPECT_NEAR(Unwrap(hit.uv.x, expected.uv.x, 1.0), expected.uv.x, 1e-12) << i << ", " << j;
      EXPECT_NEAR(hit.uv.y, expected.uv.y, 1e-12) << i << ", " << j;
      ++placed;
    }
  EXPECT_GT(placed, 40);
}

TEST(UvLookup, PixelsTakeTheTriangleFirstInTheMeshOfEqualOnes) {
  // Two sheets in the plane z = 0, one of large triangles and one of small, in charts 0 and 1:
  // every pixel's ray meets both at the same parameter, bit for bit (each triangle's normal is
  // +z exactly, its sides being powers of 2), so each pixel takes the one first in the mesh,
  // whichever sheet's triangles begin nearer the frame's first pixels.
  const CameraView<double> camera =
      MakeCamera({0.1, 0.2, 3.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, false, 60.0, 0.0, 80, 72);
  for (const int first : {0, 1}) {
    TextureMesh mesh;
    mesh.spacing = 0.05;
    mesh.uPeriods = {0.0, 0.0};
    auto uv = [](Vec3<double> p) { return Vec2<double>(p.x, p.y); };
    for (const int chart : {first, 1 - first}) {
      if (chart == 0) AddSheet(mesh, {-3.0, -3.0, 0.0}, 7, 7, 1.0, 0, false, uv);
      if (chart == 1) AddSheet(mesh, {-3.0, -3.0, 0.0}, 97, 97, 0.0625, 1, false, uv);
    }
    UvLookup lookup;
    lookup.BuildForPixels(mesh, camera, 0, 0, camera.width, camera.height);
    int answered = 0;
    for (int j = 0; j < camera.height; ++j)
      for (int i = 0; i < camera.width; ++i) {
        const Ray<double> ray = CameraRay(camera, i, j);
        const Vec3<double> p = ray.origin - ray.origin.z / ray.direction.z * ray.direction;
        UvHit hit;
        ASSERT_TRUE(lookup.AtPixel(i, j, p, kUp, hit)) << i << ", " << j;
        EXPECT_EQ(hit.chart, first) << i << ", " << j;
        EXPECT_NEAR(hit.uv.x, p.x, 1e-9);
        ++answered;
      }
    EXPECT_EQ(answered, camera.width * camera.height);
  }
}

TEST(UvLookup, PixelFindsNothingFacingAwayFarOrOutsideItsRectangle) {
  const TextureMesh mesh = IcoSphere();
  const CameraView<double> camera = SphereCameras(48, 36)[0];
  UvLookup lookup;
  lookup.BuildForPixels(mesh, camera, 8, 6, 40, 30);
  const int i = 24, j = 18;  // the middle of the sphere's image
  Vec3<double> p;
  ASSERT_TRUE(OnSphere(CameraRay(camera, i, j), 1.0, p));
  const Vec3<double> n = glm::normalize(p);
  UvHit hit;
  ASSERT_TRUE(lookup.AtPixel(i, j, p, n, hit));
  const UvHit before = hit;
  // The far side of a thin sheet: no triangle about the pixel faces its way.
  EXPECT_FALSE(lookup.AtPixel(i, j, p, -n, hit));
  // A point more than 1.5 spacings from every triangle about the pixel.
  EXPECT_FALSE(lookup.AtPixel(i, j, p * 1.2, n, hit));
  // Pixels beyond the rectangle the lookup was built for.
  EXPECT_FALSE(lookup.AtPixel(7, j, p, n, hit));
  EXPECT_FALSE(lookup.AtPixel(i, 30, p, n, hit));
  EXPECT_EQ(hit.uv, before.uv);  // untouched by the misses
}

// Asks every lookup about each pixel of `camera` whose ray meets the unit sphere, at the hit
// point with the sphere's normal (or, when `far`, where it leaves the sphere of radius 1.03,
// which only walks place), and expects the same answers, bit for bit, as the first's; the
// number of pixels the first answers.
int ExpectSamePixelAnswers(const std::vector<const UvLookup*>& lookups,
                           const CameraView<double>& camera, bool far = false) {
  int found = 0;
  for (int j = 0; j < camera.height; ++j)
    for (int i = 0; i < camera.width; ++i) {
      const Ray<double> ray = CameraRay(camera, i, j);
      Vec3<double> p;
      if (!(far ? LeavesSphere(ray, 1.03, p) : OnSphere(ray, 1.0, p))) continue;
      const Vec3<double> n = glm::normalize(p);
      UvHit first;
      const bool answered = lookups[0]->AtPixel(i, j, p, n, first);
      for (std::size_t k = 1; k < lookups.size(); ++k) {
        UvHit other;
        EXPECT_EQ(answered, lookups[k]->AtPixel(i, j, p, n, other)) << k << ": " << i << ", " << j;
        EXPECT_EQ(first.uv, other.uv) << k << ": " << i << ", " << j;
        EXPECT_EQ(first.dUdP, other.dUdP) << k;
        EXPECT_EQ(first.dVdP, other.dVdP) << k;
      }
      found += answered;
    }
  return found;
}

TEST(UvLookup, ParallelPixelBuildAnswersAsASerialOne) {
  const TextureMesh mesh = IcoSphere();
  const CameraView<double> camera = SphereCameras(64, 48)[0];
  UvLookup serial, parallel;
  serial.BuildForPixels(mesh, camera, 0, 0, 64, 48);
  int calls = 0, largest = 0;
  const ParallelFor backwards = Backwards(calls, largest);
  parallel.BuildForPixels(mesh, camera, 0, 0, 64, 48, backwards);
  EXPECT_GT(largest, 3);
  EXPECT_GT(ExpectSamePixelAnswers({&serial, &parallel}, camera), 900);
}

TEST(UvLookup, PixelRectangleBeforeTheFirstColumnStartsAtIt) {
  // Pixels have no negative column or row: a rectangle from (−5, −3) is the one from (0, 0),
  // answering the same pixels with the same bits, and none before them. The camera is close
  // enough for the sphere to fill the frame, so that the pixels left of column 0 and above row 0
  // would have triangles of their own if the rectangle held them.
  const TextureMesh mesh = IcoSphere();
  const CameraView<double> camera =
      MakeCamera({0.2, -1.4, 0.1}, {0.0, 0.0, 0.0}, kUp, false, 60.0, 0.0, 64, 48);
  UvLookup fromZero, fromBefore;
  fromZero.BuildForPixels(mesh, camera, 0, 0, 64, 48);
  fromBefore.BuildForPixels(mesh, camera, -5, -3, 64, 48);
  EXPECT_GT(ExpectSamePixelAnswers({&fromZero, &fromBefore}, camera), 2500);
  for (const auto [i, j, answered] :
       {std::array<int, 3>{0, 24, 1}, {-1, 24, 0}, {32, 0, 1}, {32, -1, 0}}) {
    Vec3<double> p;
    ASSERT_TRUE(OnSphere(CameraRay(camera, i, j), 1.0, p)) << i << ", " << j;
    UvHit hit;
    EXPECT_EQ(fromBefore.AtPixel(i, j, p, glm::normalize(p), hit), answered != 0)
        << i << ", " << j;
  }
}

TEST(UvLookup, LookupBuiltAgainAnswersAsAFreshOne) {
  // A lookup keeps its storage from one build to the next (the texture pass reuses them frame
  // after frame): whatever it was built for before, it answers as one built only now.
  const TextureMesh mesh = IcoSphere();
  const std::vector<CameraView<double>> cameras = SphereCameras(64, 48);
  UvLookup reused;
  auto expectFresh = [&](const CameraView<double>& camera, int x0, int y0, int x1, int y1,
                         const char* what) {
    UvLookup fresh;
    fresh.BuildForPixels(mesh, camera, x0, y0, x1, y1);
    reused.BuildForPixels(mesh, camera, x0, y0, x1, y1);
    int found = 0;
    for (int j = 0; j < camera.height; ++j)
      for (int i = 0; i < camera.width; ++i) {
        Vec3<double> p;
        if (!OnSphere(CameraRay(camera, i, j), 1.0, p)) continue;
        UvHit a, b;
        const bool fa = fresh.AtPixel(i, j, p, glm::normalize(p), a);
        ASSERT_EQ(fa, reused.AtPixel(i, j, p, glm::normalize(p), b))
            << what << ' ' << i << ", " << j;
        if (!fa) continue;
        EXPECT_EQ(a.uv, b.uv) << what;
        EXPECT_EQ(a.dUdP, b.dUdP) << what;
        ++found;
      }
    EXPECT_GT(found, 200) << what;
  };
  expectFresh(cameras[0], 0, 0, 64, 48, "first");
  expectFresh(cameras[1], 8, 6, 40, 30, "other camera, smaller rectangle");
  expectFresh(cameras[0], 0, 0, 64, 48, "larger rectangle again");
  // Built for points alone, it answers no pixel, as a lookup never built for pixels.
  reused.Build(mesh);
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 64; ++i) {
      Vec3<double> p;
      if (!OnSphere(CameraRay(cameras[0], i, j), 1.0, p)) continue;
      UvHit hit;
      ASSERT_FALSE(reused.AtPixel(i, j, p, glm::normalize(p), hit)) << i << ", " << j;
    }
  expectFresh(cameras[1], 0, 0, 64, 48, "after a build for points");
}

TEST(UvLookup, PixelAnswersDoNotDependOnWhoAsksFirst) {
  // The walks make their triangles' records as the pixels ask for them: asked in raster order,
  // backwards, or from four threads at once, the lookup gives the same bits.
  const TextureMesh mesh = IcoSphere();
  const CameraView<double> camera = SphereCameras(96, 72)[0];
  struct Query {
    int i, j;
    Vec3<double> p;
  };
  // Every pixel's hit on the sphere, and where its ray leaves the sphere of radius 1.03, which
  // walks place.
  std::vector<Query> queries;
  for (int j = 0; j < camera.height; ++j)
    for (int i = 0; i < camera.width; ++i) {
      const Ray<double> ray = CameraRay(camera, i, j);
      Vec3<double> p;
      if (OnSphere(ray, 1.0, p)) queries.push_back({i, j, p});
      if (LeavesSphere(ray, 1.03, p)) queries.push_back({i, j, p});
    }
  ASSERT_GT(queries.size(), 4000u);
  auto answer = [&](const UvLookup& lookup, std::size_t q, UvHit& hit) {
    return lookup.AtPixel(queries[q].i, queries[q].j, queries[q].p, glm::normalize(queries[q].p),
                          hit);
  };
  UvLookup inOrder, backwards, threaded;
  for (UvLookup* l : {&inOrder, &backwards, &threaded})
    l->BuildForPixels(mesh, camera, 0, 0, camera.width, camera.height);
  std::vector<UvHit> expected(queries.size()), reversed(queries.size()), shared(queries.size());
  std::vector<char> found(queries.size()), foundBackwards(queries.size()),
      foundThreaded(queries.size());
  for (std::size_t q = 0; q < queries.size(); ++q) found[q] = answer(inOrder, q, expected[q]);
  for (std::size_t q = queries.size(); q-- > 0;)
    foundBackwards[q] = answer(backwards, q, reversed[q]);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t q = std::size_t(t); q < queries.size(); q += 4)
        foundThreaded[q] = answer(threaded, q, shared[q]);
    });
  for (std::thread& t : threads) t.join();
  int answered = 0;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    ASSERT_EQ(found[q], foundBackwards[q]) << q;
    ASSERT_EQ(found[q], foundThreaded[q]) << q;
    if (!found[q]) continue;
    ++answered;
    for (const UvHit* other : {&reversed[q], &shared[q]}) {
      EXPECT_EQ(expected[q].uv, other->uv) << q;
      EXPECT_EQ(expected[q].dUdP, other->dUdP) << q;
      EXPECT_EQ(expected[q].dVdP, other->dVdP) << q;
      EXPECT_EQ(expected[q].chart, other->chart) << q;
    }
  }
  EXPECT_GT(answered, int(queries.size()) * 9 / 10);
}

TEST(UvLookup, PixelLookupPairsTheTwinsWhenTheMeshHasNone) {
  // The walks cross edges by the mesh's twins; without them (or with a list that does not fit
  // the triangles) the lookup pairs the edges itself, and answers the same.
  TextureMesh withTwins = IcoSphere();
  withTwins.twins = HalfEdgeTwins(withTwins.triangles);
  TextureMesh without = IcoSphere(), misfit = IcoSphere();
  misfit.twins = {0, 1, 2};
  const CameraView<double> camera = SphereCameras(64, 48)[1];
  UvLookup a, b, c;
  a.BuildForPixels(withTwins, camera, 0, 0, 64, 48);
  b.BuildForPixels(without, camera, 0, 0, 64, 48);
  c.BuildForPixels(misfit, camera, 0, 0, 64, 48);
  EXPECT_GT(ExpectSamePixelAnswers({&a, &b, &c}, camera), 900);
  EXPECT_GT(ExpectSamePixelAnswers({&a, &b, &c}, camera, /*far=*/true), 300);
}

TEST(UvLookup, PixelBesideAFoldTakesTheLayerItsHitIsOn) {
  // Two spheres in one mesh, one before the other from the camera: where the near one's rim
  // hides part of the far one, the triangles about a pixel that sees the far sphere include the
  // near sphere's. Such a pixel still gets the far sphere's coordinates (or none, for the lookup
  // by nearest triangle to give); a pixel of the near sphere gets the near one's.
  const TextureMesh unit = IcoSphere();
  TextureMesh mesh;
  mesh.spacing = 0.05;
  mesh.uPeriods = {1.0, 1.0};
  const Vec3<double> centres[2] = {{0.0, 0.0, 0.6}, {0.45, 0.1, -0.6}};
  for (int s = 0; s < 2; ++s) {
    const int first = int(mesh.positions.size());
    for (std::size_t v = 0; v < unit.positions.size(); ++v) {
      mesh.positions.push_back(centres[s] + 0.5 * unit.positions[v]);
      mesh.uvs.push_back(unit.uvs[v]);
      mesh.charts.push_back(s);
    }
    for (const auto& t : unit.triangles)
      mesh.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
  }
  const CameraView<double> camera =
      MakeCamera({0.0, 0.0, 5.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, false, 30.0, 0.0, 96, 96);
  UvLookup lookup;
  lookup.BuildForPixels(mesh, camera, 0, 0, 96, 96);
  int far = 0, near = 0;
  for (int j = 0; j < 96; ++j)
    for (int i = 0; i < 96; ++i) {
      const Ray<double> ray = CameraRay(camera, i, j);
      // The first of the two spheres along the ray.
      int sphere = -1;
      double best = Infinity<double>();
      Vec3<double> p;
      for (int s = 0; s < 2; ++s) {
        const Ray<double> local{(ray.origin - centres[s]) / 0.5, ray.direction};
        Vec3<double> q;
        if (!OnSphere(local, 1.0, q)) continue;
        const Vec3<double> world = centres[s] + 0.5 * q;
        const double t = glm::dot(world - ray.origin, ray.direction);
        if (t < best) {
          best = t;
          sphere = s;
          p = world;
        }
      }
      if (sphere < 0) continue;
      const Vec3<double> n = glm::normalize(p - centres[sphere]);
      if (glm::dot(n, -ray.direction) < 0.3) continue;  // away from the rims
      UvHit hit;
      if (!lookup.AtPixel(i, j, p, n, hit)) continue;
      EXPECT_EQ(hit.chart, sphere) << i << ", " << j;
      // Within a few pixels of the near sphere's rim.
      const Vec3<double> toNear = glm::normalize(centres[0] - ray.origin);
      if (sphere == 1 && glm::dot(toNear, ray.direction) > std::cos(0.14)) ++far;
      near += sphere == 0;
    }
  EXPECT_GT(far, 60);
  EXPECT_GT(near, 500);
}

}  // namespace
}  // namespace fm
