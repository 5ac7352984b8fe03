// Texture advection (MATH.md §7): seeding, the four fields, projection back onto F = 0, and the
// mesh kept at its spacing by splits, tears and merges.
#include "anim/advection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/shapes.h"

namespace fm {
namespace {

using V = Vec3<double>;

// A free form given by placements of canonical quadrics: the unit sphere 1 − |x|² placed by
// placements[0] is the base, each further one a perturbation with its factor.
struct Shape {
  std::vector<Affine> placements;
  std::vector<double> factors;  // per perturbation
  int degree = 3;
  Box<double> bounds{V(-2.0), V(2.0)};
};

const Quadric<double> kUnitSphere = SphereQuadric(V(0.0), 1.0);

Affine Scaled(V scale, V translate = V(0.0)) { return AffineFromTrs(translate, V(0.0), scale); }

AdvectionFrame Frame(const Shape& s, std::vector<FieldParams> fields) {
  AdvectionFrame f;
  f.base = ToWorld(kUnitSphere, s.placements[0]);
  for (size_t i = 1; i < s.placements.size(); ++i)
    f.perturbations.push_back({ToWorld(kUnitSphere, s.placements[i]), s.factors[i - 1]});
  f.degree = s.degree;
  f.placements = s.placements;
  f.bounds = s.bounds;
  f.fields = std::move(fields);
  return f;
}

FieldParams Field(FieldKind kind) {
  FieldParams p;
  p.kind = kind;
  return p;
}

// An ellipsoid with a bump and a dent.
Shape Blob() {
  Shape s;
  s.placements = {Scaled(V(1.0, 0.7, 0.5)), Scaled(V(0.35), V(0.9, 0.0, 0.1)),
                  Scaled(V(0.3), V(-0.3, 0.6, 0.2))};
  s.factors = {4.0, -3.0};
  return s;
}

ChartSpec SphericalChart() { return ChartSpec{}; }

AdvectionSettings Settings(double spacing) {
  AdvectionSettings s;
  s.spacing = spacing;
  return s;
}

// What a step projects to (advection.h): 1e-10 of the frame's largest extent.
double StepTolerance(const AdvectionFrame& f) {
  const V e = f.bounds.hi - f.bounds.lo;
  return 1e-10 * std::max({e.x, e.y, e.z});
}

double MaxSurfaceDistance(const AdvectionFrame& f, const SampleSet& s) {
  double d = 0.0;
  for (const V& p : s.positions) d = std::max(d, SurfaceDistance(f, p));
  return d;
}

// The length of every edge of every triangle (an edge two triangles share, twice), shortest first.
std::vector<double> EdgeLengths(const SampleSet& s) {
  std::vector<double> lengths;
  for (const auto& t : s.triangles)
    for (int e = 0; e < 3; ++e)
      lengths.push_back(glm::length(s.positions[t[e]] - s.positions[t[(e + 1) % 3]]));
  std::sort(lengths.begin(), lengths.end());
  return lengths;
}

double MaxEdge(const SampleSet& s) {
  const std::vector<double> lengths = EdgeLengths(s);
  return lengths.empty() ? 0.0 : lengths.back();
}

// Every undirected edge in exactly two triangles, once in each direction; returns V − E + F.
long ExpectClosedAndOriented(const SampleSet& s) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : s.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << edge.first << "->" << edge.second;
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << edge.first << "-" << edge.second;
  }
  return long(s.positions.size()) - long(directed.size() / 2) + long(s.triangles.size());
}

bool Identical(const SampleSet& a, const SampleSet& b) {
  return a.positions == b.positions && a.uvs == b.uvs && a.charts == b.charts && a.rest == b.rest &&
         a.velocity == b.velocity && a.triangles == b.triangles &&
         a.chartList.size() == b.chartList.size();
}

double CircularDistance(double u, double w, double period) {
  const double d = std::fmod(std::fabs(u - w), period);
  return std::min(d, period - d);
}

TEST(Advection, SeedsOnTheSurfaceWithChartCoordinates) {
  const AdvectionFrame f = Frame(Blob(), {});
  const Advection adv(f, SphericalChart(), Settings(0.1));
  const SampleSet& s = adv.Samples();
  ASSERT_GT(s.positions.size(), 500u);
  EXPECT_LT(MaxSurfaceDistance(f, s), StepTolerance(f));
  ASSERT_EQ(s.chartList.size(), 1u);
  for (size_t i = 0; i < s.positions.size(); ++i) {
    EXPECT_EQ(s.charts[i], 0);
    EXPECT_EQ(s.uvs[i], ChartUv(s.chartList[0], s.positions[i]));
    EXPECT_EQ(s.rest[i], s.positions[i]);
    EXPECT_EQ(s.velocity[i], V(0.0));
  }
  EXPECT_EQ(ExpectClosedAndOriented(s), 2);  // one sphere-like piece
  EXPECT_LE(MaxEdge(s), 2.0 * 0.1);
}

TEST(Advection, SeededEdgesAreAboutTheSpacing) {
  // Marching tetrahedra leaves edges from a tenth of the spacing up; the seeding merges those
  // below seedMergeRatio · spacing, and with them half the vertices.
  const AdvectionFrame f = Frame(Blob(), {});
  const double spacing = 0.05;
  const Advection even(f, SphericalChart(), Settings(spacing));
  AdvectionSettings dense = Settings(spacing);
  dense.seedMergeRatio = dense.mergeRatio;
  const Advection raw(f, SphericalChart(), dense);
  const std::vector<double> lengths = EdgeLengths(even.Samples());
  ASSERT_GT(lengths.size(), 3000u);
  const auto Quantile = [&](double q) {
    return lengths[std::size_t(q * double(lengths.size() - 1))];
  };
  EXPECT_GT(Quantile(0.5), 0.9 * spacing);
  EXPECT_LT(Quantile(0.5), 1.1 * spacing);
  // Below half a spacing only the edges whose collapse the editor refuses (it would fold the
  // mesh or break the link condition): one in a hundred at most.
  EXPECT_GT(Quantile(0.01), 0.5 * spacing);
  EXPECT_LE(lengths.back(), 2.0 * spacing);
  const std::vector<double> rawLengths = EdgeLengths(raw.Samples());
  EXPECT_LT(rawLengths[rawLengths.size() / 2], 0.8 * spacing);
  EXPECT_LT(rawLengths.front(), 0.35 * spacing);
  EXPECT_LT(double(even.Samples().positions.size()), 0.6 * double(raw.Samples().positions.size()));
  EXPECT_EQ(ExpectClosedAndOriented(even.Samples()), 2);
  EXPECT_EQ(even.Twins(), HalfEdgeTwins(even.Samples().triangles));
  for (std::size_t i = 0; i < even.Samples().positions.size(); ++i)
    EXPECT_EQ(even.Samples().uvs[i],
              ChartUv(even.Samples().chartList[0], even.Samples().positions[i]));
}

TEST(Advection, EachPieceGetsItsOwnChart) {
  // A sphere and, far from it, a blob made by a strong perturbation alone.
  Shape s;
  s.placements = {Scaled(V(1.0)), Scaled(V(0.5), V(3.0, 0.0, 0.0))};
  s.factors = {2000.0};
  s.bounds = {V(-1.1), V(3.6, 1.1, 1.1)};
  const AdvectionFrame f = Frame(s, {});
  ChartSpec spec;
  spec.centerOnComponent = true;
  const Advection adv(f, spec, Settings(0.1));
  const SampleSet& samples = adv.Samples();
  ASSERT_EQ(samples.chartList.size(), 2u);
  for (size_t i = 0; i < samples.positions.size(); ++i) {
    const int expected = samples.positions[i].x > 1.5 ? 1 : 0;  // the sphere's vertices come first
    ASSERT_EQ(samples.charts[i], expected) << i;
    EXPECT_EQ(samples.uvs[i], ChartUv(samples.chartList[size_t(expected)], samples.positions[i]));
  }
  for (const auto& t : samples.triangles)
    EXPECT_TRUE(samples.charts[t[0]] == samples.charts[t[1]] &&
                samples.charts[t[1]] == samples.charts[t[2]]);
  // Each chart is centred on its piece: the sphere at 0, the blob (symmetric in y and z, steeper
  // on the far side of the sphere's field) near (3, 0, 0).
  EXPECT_LT(glm::length(samples.chartList[0].toChart.offset), 1e-2);
  const V blob = -samples.chartList[1].toChart.offset;
  EXPECT_NEAR(blob.x, 3.0, 0.1);
  EXPECT_NEAR(blob.y, 0.0, 1e-2);
  EXPECT_NEAR(blob.z, 0.0, 1e-2);
}

TEST(Advection, UnchangedFramesLeaveEverySampleBitIdentical) {
  const AdvectionFrame f = Frame(Blob(), {Field(FieldKind::Stick)});
  Advection adv(f, SphericalChart(), Settings(0.1));
  const SampleSet seeded = adv.Samples();
  for (int frame = 0; frame < 1000; ++frame) adv.Step(f);
  EXPECT_EQ(adv.FramesAdvanced(), 1000);
  EXPECT_TRUE(Identical(adv.Samples(), seeded));
}

TEST(Advection, RigidMotionOfTheWholeFormIsFollowedExactly) {
  const Shape seed = Blob();
  const auto Moved = [&](int frame) {
    const Affine move = AffineFromTrs(double(frame) * V(1e-3, -5e-4, 2e-3),
                                      double(frame) * V(0.05, 0.03, 0.07), V(1.0));
    Shape s = seed;
    for (Affine& p : s.placements) p = Compose(move, p);
    return std::pair(Frame(s, {Field(FieldKind::Stick)}), move);
  };
  Advection adv(Moved(0).first, SphericalChart(), Settings(0.1));
  const SampleSet seeded = adv.Samples();
  for (int frame = 1; frame <= 1000; ++frame) adv.Step(Moved(frame).first);
  const auto [last, move] = Moved(1000);
  const SampleSet& s = adv.Samples();
  ASSERT_EQ(s.positions.size(), seeded.positions.size());
  EXPECT_EQ(s.triangles, seeded.triangles);
  double worst = 0.0;
  for (size_t i = 0; i < s.positions.size(); ++i)
    worst = std::max(worst, glm::length(s.positions[i] - move(seeded.positions[i])));
  EXPECT_LT(worst, 1e-9);                         // the object is about 2 across
  EXPECT_LT(MaxSurfaceDistance(last, s), 1e-11);  // never needed projecting
  EXPECT_EQ(s.uvs, seeded.uvs);
}

TEST(Advection, JitterKeepsSamplesOnTheSurface) {
  const AdvectionFrame f = [] {
    FieldParams jitter = Field(FieldKind::Jitter);
    jitter.amplitude = 0.01 * 2.0;
    jitter.scale = 0.4;
    jitter.speed = 0.05;
    jitter.seed = 17;
    return Frame(Blob(), {jitter});
  }();
  Advection adv(f, SphericalChart(), Settings(0.12));
  const SampleSet seeded = adv.Samples();
  double worst = 0.0;
  for (int frame = 0; frame < 1000; ++frame) {
    adv.Step(f);
    worst = std::max(worst, MaxSurfaceDistance(f, adv.Samples()));
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(MaxSurfaceDistance(f, adv.Samples()), StepTolerance(f));
  // And the noise did move them, tangentially, by more than a seed spacing on average.
  double moved = 0.0;
  const size_t n = std::min(seeded.positions.size(), adv.Samples().positions.size());
  for (size_t i = 0; i < n; ++i)
    moved += glm::length(adv.Samples().positions[i] - seeded.positions[i]);
  EXPECT_GT(moved / double(n), 0.12);
}

TEST(Advection, JitterNoiseIsSmoothAndBounded) {
  // One frame of jitter: the displacement is a smooth function of position, so neighbouring
  // samples move alike (Lipschitz in units of amplitude per feature size), and never by more
  // than about the amplitude (√3 at most for three components within [−1, 1]).
  FieldParams jitter = Field(FieldKind::Jitter);
  jitter.amplitude = 1e-3;
  jitter.scale = 0.5;
  const AdvectionFrame f = Frame(Blob(), {jitter});
  AdvectionSettings settings = Settings(0.1);
  settings.splitRatio = 100.0;  // keep the mesh as it is
  settings.tearRatio = 200.0;
  settings.mergeRatio = 1e-3;
  Advection adv(f, SphericalChart(), settings);
  const SampleSet before = adv.Samples();
  adv.Step(f);
  const SampleSet& after = adv.Samples();
  ASSERT_EQ(after.positions.size(), before.positions.size());
  double largest = 0.0, steepest = 0.0;
  for (const auto& t : before.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      const V da = after.positions[a] - before.positions[a];
      const V db = after.positions[b] - before.positions[b];
      largest = std::max(largest, glm::length(da));
      const double apart = glm::length(before.positions[a] - before.positions[b]) / jitter.scale;
      steepest = std::max(steepest, glm::length(da - db) / (jitter.amplitude * apart));
    }
  EXPECT_GT(largest, 0.5e-3);
  EXPECT_LT(largest, 1.75e-3);
  EXPECT_GT(steepest, 0.5);  // it does vary
  EXPECT_LT(steepest, 15.0);
}

TEST(Advection, MidpointCoordinatesNeverCrossTheSeam) {
  const Vec2<double> across = MidpointUv({0.99, 0.2}, {0.01, 0.4}, 1.0);
  EXPECT_EQ(across.x, 0.0);  // 0.99 and 1.01 averaged, brought back into [0, 1); never 0.5
  EXPECT_DOUBLE_EQ(across.y, 0.3);
  EXPECT_NEAR(MidpointUv({0.97, 0.0}, {0.01, 0.0}, 1.0).x, 0.99, 1e-15);
  EXPECT_NEAR(MidpointUv({0.01, 0.0}, {0.97, 0.0}, 1.0).x, 0.99, 1e-15);
  EXPECT_NEAR(MidpointUv({1.98, 0.0}, {0.06, 0.0}, 2.0).x, 0.02, 1e-15);  // u scaled by 2
  EXPECT_NEAR(MidpointUv({0.99, 0.0}, {0.01, 0.0}, 0.0).x, 0.5, 1e-15);   // planar: no seam
  EXPECT_NEAR(MidpointUv({0.2, 0.0}, {0.4, 0.0}, 1.0).x, 0.3, 1e-15);
}

TEST(Advection, SplitSamplesOnTheSeamTakeSeamCoordinates) {
  // A sphere stretched along y: edges across the seam (the half-plane y = 0, x < 0, where u goes
  // from 1 back to 0) lengthen and split.
  const auto Stretched = [](double sy) {
    Shape s;
    s.placements = {Scaled(V(1.0, sy, 1.0))};
    s.bounds = {V(-1.1, -1.1 * sy, -1.1), V(1.1, 1.1 * sy, 1.1)};
    return std::pair(Frame(s, {Field(FieldKind::Stick)}), sy);
  };
  AdvectionSettings settings = Settings(0.1);
  settings.mergeRatio = 1e-3;
  Advection adv(Stretched(1.0).first, SphericalChart(), settings);
  const size_t seeded = adv.Samples().positions.size();
  double sy = 1.0;
  for (int frame = 1; frame <= 30; ++frame) {
    sy = 1.0 + 2.5 * frame / 30.0;
    adv.Step(Stretched(sy).first);
  }
  const SampleSet& s = adv.Samples();
  ASSERT_GT(s.positions.size(), seeded + 100);
  int onSeam = 0;
  for (size_t i = 0; i < s.positions.size(); ++i) {
    const V unstretched(s.positions[i].x, s.positions[i].y / sy, s.positions[i].z);
    const Vec2<double> expected = ChartUv(s.chartList[0], unstretched);
    if (std::fabs(expected.y - 0.5) > 0.4) continue;  // u means nothing at the poles
    ASSERT_LT(CircularDistance(s.uvs[i].x, expected.x, 1.0), 0.02) << i;
    EXPECT_NEAR(s.uvs[i].y, expected.y, 0.02);
    if (i >= seeded && (s.uvs[i].x < 0.03 || s.uvs[i].x > 0.97)) ++onSeam;
  }
  EXPECT_GT(onSeam, 3);
}

TEST(Advection, SmoothFourfoldStretchRefinesAndStaysClosed) {
  const auto Stretched = [](double sx) {
    Shape s;
    s.placements = {Scaled(V(sx, 1.0, 1.0))};
    s.bounds = {V(-1.1 * sx, -1.1, -1.1), V(1.1 * sx, 1.1, 1.1)};
    return Frame(s, {Field(FieldKind::Stick)});
  };
  const double spacing = 0.15;
  Advection adv(Stretched(1.0), SphericalChart(), Settings(spacing));
  const size_t seeded = adv.Samples().positions.size();
  AdvectionFrame last;
  for (int frame = 1; frame <= 40; ++frame) {
    last = Stretched(std::pow(4.0, frame / 40.0));
    adv.Step(last);
  }
  const SampleSet& s = adv.Samples();
  // Split only beyond twice the spacing, the samples grow less than the area (3.2 times).
  EXPECT_GT(s.positions.size(), seeded * 11 / 10);
  EXPECT_LE(MaxEdge(s), 2.0 * spacing);
  EXPECT_EQ(ExpectClosedAndOriented(s), 2);
  // The twins kept through the splits and flips pair the edges as a fresh pairing does.
  EXPECT_EQ(adv.Twins(), HalfEdgeTwins(s.triangles));
  std::vector<char> used(s.positions.size(), 0);
  for (const auto& t : s.triangles)
    for (int v : t) used[size_t(v)] = 1;
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);
  EXPECT_LT(MaxSurfaceDistance(last, s), StepTolerance(last));
}

TEST(Advection, SuddenFourfoldStretchIsRefinedInOneStep) {
  // Edges up to 1.7 spacings become up to 7: with tearing beyond 10, every one is split, pass
  // after pass, within the frame.
  const auto Stretched = [](double sx) {
    Shape s;
    s.placements = {Scaled(V(sx, 1.0, 1.0))};
    s.bounds = {V(-1.1 * sx, -1.1, -1.1), V(1.1 * sx, 1.1, 1.1)};
    return Frame(s, {Field(FieldKind::Stick)});
  };
  const double spacing = 0.15;
  AdvectionSettings settings = Settings(spacing);
  settings.tearRatio = 10.0;
  Advection adv(Stretched(1.0), SphericalChart(), settings);
  const size_t seeded = adv.Samples().positions.size();
  adv.Step(Stretched(4.0));
  const SampleSet& s = adv.Samples();
  EXPECT_GT(s.positions.size(), seeded * 3 / 2);
  EXPECT_LE(MaxEdge(s), 2.0 * spacing);
  EXPECT_EQ(ExpectClosedAndOriented(s), 2);
  EXPECT_EQ(adv.LastEdits().tears, 0);
  EXPECT_GT(adv.LastEdits().splits, int(seeded) / 2);
  EXPECT_LT(MaxSurfaceDistance(Stretched(4.0), s), StepTolerance(Stretched(4.0)));
}

TEST(Advection, SuddenStretchTearsButKeepsTheSamples) {
  const auto Stretched = [](double sx) {
    Shape s;
    s.placements = {Scaled(V(sx, 1.0, 1.0))};
    s.bounds = {V(-1.1 * sx, -1.1, -1.1), V(1.1 * sx, 1.1, 1.1)};
    return Frame(s, {Field(FieldKind::Stick)});
  };
  const double spacing = 0.15;
  Advection adv(Stretched(1.0), SphericalChart(), Settings(spacing));
  const size_t seeded = adv.Samples().positions.size();
  const size_t triangles = adv.Samples().triangles.size();
  adv.Step(Stretched(10.0));
  const SampleSet& s = adv.Samples();
  EXPECT_GE(s.positions.size(), seeded);
  EXPECT_LT(s.triangles.size(), triangles * 10);
  EXPECT_LE(MaxEdge(s), 6.0 * spacing);
  // Torn: some edges now have one triangle.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : s.triangles)
    for (int e = 0; e < 3; ++e) ++edges[std::minmax(t[e], t[(e + 1) % 3])];
  EXPECT_GT(std::count_if(edges.begin(), edges.end(), [](auto& e) { return e.second == 1; }), 10);
  EXPECT_EQ(adv.Twins(), HalfEdgeTwins(s.triangles));  // the torn edges are borders
  EXPECT_LT(MaxSurfaceDistance(Stretched(10.0), s), StepTolerance(Stretched(10.0)));
  // Samples left in no triangle stay, unless they crowd another one.
  std::vector<char> used(s.positions.size(), 0);
  for (const auto& t : s.triangles)
    for (int v : t) used[size_t(v)] = 1;
  int loose = 0;
  for (size_t i = 0; i < s.positions.size(); ++i) {
    if (used[i]) continue;
    ++loose;
    for (size_t j = 0; j < s.positions.size(); ++j) {
      if (j == i) continue;
      ASSERT_GE(glm::length(s.positions[i] - s.positions[j]), 0.3 * spacing) << i;
    }
  }
  EXPECT_GT(loose, 0);
}

TEST(Advection, ScramblingJitterCannotMultiplyTheSamplesWithoutBound) {
  // Jitter of three spacings per frame over features of one spacing tears the mesh apart every
  // frame; without a limit the splits would triple the samples each time.
  FieldParams jitter = Field(FieldKind::Jitter);
  jitter.amplitude = 3 * 0.15;
  jitter.scale = 0.15;
  const AdvectionFrame f = Frame(Blob(), {jitter});
  AdvectionSettings settings = Settings(0.15);
  settings.maxGrowth = 4.0;
  Advection adv(f, SphericalChart(), settings);
  const size_t seeded = adv.Samples().positions.size();
  size_t most = 0;
  for (int frame = 0; frame < 6; ++frame) {
    adv.Step(f);
    most = std::max(most, adv.Samples().positions.size());
  }
  EXPECT_GT(most, 2 * seeded);  // it does try
  EXPECT_LE(most, 4 * seeded + 1);
  EXPECT_LT(MaxSurfaceDistance(f, adv.Samples()), 1e-4);
}

TEST(Advection, CompressionMergesSamples) {
  const auto Squashed = [](double sx) {
    Shape s;
    s.placements = {Scaled(V(sx, 1.0, 1.0))};
    return Frame(s, {Field(FieldKind::Stick)});
  };
  const double spacing = 0.1;
  // Seeded as usual (edges about one spacing), and as marching tetrahedra leaves the mesh (many
  // edges just above mergeRatio · spacing, which any squash takes below it).
  AdvectionSettings dense = Settings(spacing);
  dense.seedMergeRatio = dense.mergeRatio;
  for (const AdvectionSettings& settings : {Settings(spacing), dense}) {
    const bool even = settings.seedMergeRatio > settings.mergeRatio;
    SCOPED_TRACE(even ? "edges of one spacing" : "marching tetrahedra's edges");
    Advection adv(Squashed(1.0), SphericalChart(), settings);
    const size_t seeded = adv.Samples().positions.size();
    int merges = 0;
    for (int frame = 1; frame <= 20; ++frame) {
      adv.Step(Squashed(1.0 - 0.8 * frame / 20.0));
      merges += adv.LastEdits().merges;
    }
    const SampleSet& s = adv.Samples();
    // The area is 0.55 times the sphere's; edges across the squash shrink fivefold and merge,
    // those along it keep their length: none is left shorter than mergeRatio · spacing.
    EXPECT_GE(EdgeLengths(s).front(), 0.3 * spacing);
    EXPECT_GT(merges, int(seeded) / 10);
    EXPECT_LT(s.positions.size(), even ? seeded * 9 / 10 : seeded * 4 / 5);
    EXPECT_EQ(ExpectClosedAndOriented(s), 2);
    EXPECT_EQ(adv.Twins(), HalfEdgeTwins(s.triangles));  // kept through the merges
    EXPECT_LT(MaxSurfaceDistance(Squashed(0.2), s), StepTolerance(Squashed(0.2)));
    // Merged samples keep the coordinates they were seeded with: the chart's at the unsquashed
    // position.
    for (size_t i = 0; i < s.positions.size(); ++i) {
      const V unsquashed(s.positions[i].x / 0.2, s.positions[i].y, s.positions[i].z);
      const Vec2<double> expected = ChartUv(s.chartList[0], unsquashed);
      if (std::fabs(expected.y - 0.5) > 0.4) continue;
      EXPECT_LT(CircularDistance(s.uvs[i].x, expected.x, 1.0), 1e-9);
    }
  }
}

TEST(Advection, TwistTurnsEachSampleByRateTimesHeight) {
  Shape shape;
  shape.placements = {Scaled(V(1.0, 1.0, 3.0))};
  shape.bounds = {V(-1.1, -1.1, -3.1), V(1.1, 1.1, 3.1)};
  FieldParams twist = Field(FieldKind::Twist);
  twist.center = V(0.0, 0.0, 0.5);
  twist.axis = V(0.0, 0.0, 2.0);  // not unit
  twist.rate = 0.5;               // degrees per frame per unit height
  const AdvectionFrame f = Frame(shape, {twist});
  AdvectionSettings settings = Settings(0.15);
  settings.splitRatio = 100.0;  // no refinement: the samples keep their indices
  settings.tearRatio = 200.0;
  settings.mergeRatio = 1e-3;
  Advection adv(f, SphericalChart(), settings);
  const SampleSet seeded = adv.Samples();
  const int frames = 40;
  for (int frame = 0; frame < frames; ++frame) adv.Step(f);
  const SampleSet& s = adv.Samples();
  ASSERT_EQ(s.positions.size(), seeded.positions.size());
  double worst = 0.0;
  for (size_t i = 0; i < s.positions.size(); ++i) {
    const V p0 = seeded.positions[i];
    const double degrees = frames * 0.5 * (p0.z - 0.5);
    const V expected = AffineFromTrs(V(0.0), V(0.0, 0.0, degrees), V(1.0))(p0);
    worst = std::max(worst, glm::length(s.positions[i] - expected));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(MaxSurfaceDistance(f, s), StepTolerance(f));
}

TEST(Advection, ElasticSamplesLagAndSpringBackToRest) {
  // A bump slides along the ellipsoid for 20 frames, then stops; the samples only spring.
  const auto Bumped = [](int frame) {
    Shape s;
    const double x = 0.3 * std::min(frame, 20) / 20.0;
    s.placements = {Scaled(V(1.0, 0.8, 0.8)), Scaled(V(0.5), V(x, 0.0, 0.8))};
    s.factors = {3.0};
    FieldParams elastic = Field(FieldKind::Elastic);
    elastic.stiffness = 0.1;
    elastic.damping = 0.2;
    return Frame(s, {elastic});
  };
  Advection adv(Bumped(0), SphericalChart(), Settings(0.1));
  const auto Lag = [&] {
    const SampleSet& s = adv.Samples();
    double m = 0.0;
    for (size_t i = 0; i < s.positions.size(); ++i)
      m = std::max(m, glm::length(s.positions[i] - s.rest[i]));
    return m;
  };
  for (int frame = 1; frame <= 20; ++frame) adv.Step(Bumped(frame));
  const double peak = Lag();
  EXPECT_GT(peak, 0.01);  // the rest positions moved with the bump, the samples behind them
  for (int frame = 21; frame <= 40; ++frame) adv.Step(Bumped(frame));
  const double after20 = Lag();
  for (int frame = 41; frame <= 140; ++frame) adv.Step(Bumped(frame));
  const double after120 = Lag();
  EXPECT_LT(after20, 0.5 * peak);
  EXPECT_LT(after120, 1e-3 * peak);
  EXPECT_LT(MaxSurfaceDistance(Bumped(140), adv.Samples()), StepTolerance(Bumped(140)));
}

TEST(Advection, StickFollowsAMovingPerturbationWeightedByItsShare) {
  // Where only the base is active a sample stays; where the moving bump is active it moves with
  // (on the surface) half the bump's motion plus half the base's, which here is nothing.
  const auto Bumped = [](double x) {
    Shape s;
    s.placements = {Scaled(V(1.0)), Scaled(V(0.5), V(x, 0.0, 1.0))};
    s.factors = {2.0};
    return Frame(s, {Field(FieldKind::Stick)});
  };
  AdvectionSettings settings = Settings(0.1);
  settings.splitRatio = 100.0;
  settings.tearRatio = 200.0;
  settings.mergeRatio = 1e-3;
  Advection adv(Bumped(0.0), SphericalChart(), settings);
  const SampleSet before = adv.Samples();
  const AdvectionFrame first = Bumped(0.0);
  adv.Step(Bumped(1e-4));
  const SampleSet& after = adv.Samples();
  ASSERT_EQ(after.positions.size(), before.positions.size());
  int inside = 0;
  for (size_t i = 0; i < before.positions.size(); ++i) {
    const V p = before.positions[i];
    const double q = first.perturbations[0].quadric.Value(p);
    const V moved = after.positions[i] - p;
    if (q <= 0.0) {
      EXPECT_EQ(moved, V(0.0)) << i;
    } else if (q > 0.2) {
      ++inside;
      // Before projection the move is (0.5e-4, 0, 0); projection only moves along the normal.
      const V n = glm::normalize(FreeFormGradient(
          FreeFormView<double>{first.base, first.perturbations.data(), 1, 3, {}, 0}, p));
      const V tangential = moved - glm::dot(moved, n) * n;
      const V expected = V(0.5e-4, 0.0, 0.0) - glm::dot(V(0.5e-4, 0.0, 0.0), n) * n;
      EXPECT_LT(glm::length(tangential - expected), 2e-6) << i;
    }
  }
  EXPECT_GT(inside, 10);
}

// The samples after `frames` steps of a blob whose perturbation moves `speed` a frame, carried
// by stick and jitter (and, with `elastic`, an elastic field at half weight), advected on 1, 2
// and 3 threads; `triangles` is the seed mesh's triangle count.
std::vector<SampleSet> OnOneTwoAndThreeThreads(double spacing, int frames, double speed,
                                               bool elastic, std::size_t& triangles) {
  const auto Moving = [&](int frame) {
    Shape s = Blob();
    s.placements[1] = Scaled(V(0.35), V(0.9, speed * frame, 0.1));
    FieldParams jitter = Field(FieldKind::Jitter);
    jitter.amplitude = 0.01;
    jitter.scale = 0.3;
    jitter.seed = 5;
    std::vector<FieldParams> fields = {Field(FieldKind::Stick), jitter};
    if (elastic) {
      fields.push_back(Field(FieldKind::Elastic));
      fields.back().weight = 0.5;
    }
    return Frame(s, fields);
  };
  std::vector<SampleSet> results;
  for (int threads : {1, 2, 3}) {
    AdvectionSettings settings = Settings(spacing);
    settings.threads = threads;
    Advection adv(Moving(0), SphericalChart(), settings);
    triangles = adv.Samples().triangles.size();
    int edits = 0;
    for (int frame = 1; frame <= frames; ++frame) {
      adv.Step(Moving(frame));
      edits += adv.LastEdits().Total();
    }
    EXPECT_GT(edits, 0) << threads << " threads";
    results.push_back(adv.Samples());
  }
  return results;
}

TEST(Advection, ResultDoesNotDependOnTheThreadCount) {
  std::size_t triangles = 0;
  const std::vector<SampleSet> results = OnOneTwoAndThreeThreads(0.05, 50, 0.01, true, triangles);
  ASSERT_GT(triangles, 6000u);
  EXPECT_TRUE(Identical(results[0], results[1]));
  EXPECT_TRUE(Identical(results[0], results[2]));
}

TEST(Advection, LargeMeshesGiveTheSameResultOnAnyThreadCount) {
  // Enough triangles that the editor's scan runs in several pieces on two and three threads
  // (and the samples' moves in many).
  std::size_t triangles = 0;
  const std::vector<SampleSet> results = OnOneTwoAndThreeThreads(0.018, 8, 0.03, false, triangles);
  ASSERT_GT(triangles, 3u * 16384u);
  EXPECT_TRUE(Identical(results[0], results[1]));
  EXPECT_TRUE(Identical(results[0], results[2]));
}

TEST(Advection, BadSettingsAndFramesThrowValueError) {
  const AdvectionFrame f = Frame(Blob(), {});
  const auto Throws = [&](AdvectionSettings s, const std::string& name) {
    try {
      const Advection adv(f, SphericalChart(), s);
    } catch (const ValueError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << name << " accepted";
  };
  AdvectionSettings s = Settings(0.1);
  s.spacing = 0.0;
  Throws(s, "spacing");
  s.spacing = std::numeric_limits<double>::infinity();
  Throws(s, "spacing");
  s = Settings(0.1);
  s.mergeRatio = 1.0;
  Throws(s, "mergeRatio");
  s = Settings(0.1);
  s.seedMergeRatio = 0.2;  // below mergeRatio
  Throws(s, "seedMergeRatio");
  s.seedMergeRatio = 1.0;  // a split's halves would merge again
  Throws(s, "seedMergeRatio");
  s = Settings(0.1);
  s.splitRatio = 0.9;
  Throws(s, "splitRatio");
  s = Settings(0.1);
  s.tearRatio = 1.5;
  Throws(s, "tearRatio");
  s = Settings(0.1);
  s.maxGrowth = 0.5;
  Throws(s, "maxGrowth");
  s = Settings(0.1);
  s.projectionSteps = 0;
  Throws(s, "projectionSteps");
  s = Settings(0.1);
  s.threads = -1;
  Throws(s, "threads");

  AdvectionFrame noPlacement = f;
  noPlacement.placements.pop_back();
  EXPECT_THROW({ const Advection adv(noPlacement, SphericalChart(), Settings(0.1)); }, ValueError);
  AdvectionFrame nothing = f;  // F < 0 everywhere: no surface to seed
  nothing.base = QuadricFromParts(Mat3<double>(0.0), V(0.0), -1.0);
  nothing.perturbations.clear();
  nothing.placements.resize(1);
  EXPECT_THROW({ const Advection adv(nothing, SphericalChart(), Settings(0.1)); }, ValueError);

  Advection adv(f, SphericalChart(), Settings(0.1));
  AdvectionFrame badTwist = f;
  badTwist.fields = {Field(FieldKind::Twist)};
  badTwist.fields[0].axis = V(0.0);
  EXPECT_THROW(adv.Step(badTwist), ValueError);
  AdvectionFrame badSpring = f;
  badSpring.fields = {Field(FieldKind::Elastic)};
  badSpring.fields[0].damping = -0.1;  // would gain energy every frame
  EXPECT_THROW(adv.Step(badSpring), ValueError);
  EXPECT_EQ(adv.FramesAdvanced(), 0);
}

TEST(Advection, SurfaceDistanceIsFirstOrder) {
  Shape s;
  s.placements = {Scaled(V(1.0))};
  const AdvectionFrame f = Frame(s, {});
  EXPECT_DOUBLE_EQ(SurfaceDistance(f, V(2.0, 0.0, 0.0)), 0.75);  // |1 − 4| / |(−4, 0, 0)|
  EXPECT_EQ(SurfaceDistance(f, V(1.0, 0.0, 0.0)), 0.0);
  EXPECT_EQ(SurfaceDistance(f, V(0.0)), std::numeric_limits<double>::infinity());
}

TEST(Advection, TextureMeshIsInWorldUnits) {
  const AdvectionFrame f = Frame(Blob(), {});
  const Advection adv(f, SphericalChart(), Settings(0.1));
  const Affine worldFromLocal = AffineFromTrs(V(5.0, 0.0, -1.0), V(10.0, 20.0, 30.0), V(2.0));
  const TextureMesh mesh = ToTextureMesh(adv.Samples(), adv.Twins(), worldFromLocal, 0.1);
  EXPECT_NEAR(mesh.spacing, 0.2, 1e-15);
  ASSERT_EQ(mesh.positions.size(), adv.Samples().positions.size());
  EXPECT_EQ(mesh.positions[7], worldFromLocal(adv.Samples().positions[7]));
  EXPECT_EQ(mesh.uvs, adv.Samples().uvs);
  EXPECT_EQ(mesh.triangles, adv.Samples().triangles);
  // The twins come along, and pair the triangles' edges as a fresh pairing does.
  EXPECT_EQ(mesh.twins, HalfEdgeTwins(mesh.triangles));
  EXPECT_EQ(mesh.twins.size(), 3 * mesh.triangles.size());
  EXPECT_EQ(mesh.uPeriods, std::vector<double>{1.0});
}

}  // namespace
}  // namespace fm
