#include "core/tree.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/bounds.h"
#include "core/intersect.h"
#include "core/prune.h"
#include "core/shapes.h"

namespace fm {
namespace {

// A tree over free forms without perturbations, owning its storage.
struct TestTree {
  std::vector<Quadric<double>> bases;
  std::vector<Perturbation<double>> perturbations;  // leaf 0's, when any
  std::vector<TreeNode<double>> nodes;
  std::vector<FreeFormView<double>> leaves;
  Box<double> bounds{Vec3<double>(-10), Vec3<double>(10)};

  TreeView<double> View() {
    leaves.clear();
    for (std::size_t i = 0; i < bases.size(); ++i) {
      const bool first = i == 0;
      leaves.push_back({bases[i], first ? perturbations.data() : nullptr,
                        first ? int(perturbations.size()) : 0, 3, bounds, 0});
    }
    return {nodes.data(), int(nodes.size()), leaves.data(), int(leaves.size()), bounds, 0};
  }
};

TreeNode<double> Leaf(int i) { return {BlendOp<double>{NodeOp::Leaf, {0, 0, 0}}, i}; }
TreeNode<double> Op(NodeOp op, double p0 = 0, double p1 = 0, double p2 = 0) {
  return {BlendOp<double>{op, {p0, p1, p2}}, -1};
}

// Two unit spheres, centres 3 apart on x.
TestTree TwoSpheres(NodeOp op) {
  TestTree t;
  t.bases = {SphereQuadric({-1.5, 0, 0}, 1.0), SphereQuadric({1.5, 0, 0}, 1.0)};
  t.nodes = {Leaf(0), Leaf(1), Op(op)};
  return t;
}

double SphereValue(Vec3<double> p, Vec3<double> c, double r) {
  const Vec3<double> d = (p - c) / r;
  return 1.0 - glm::dot(d, d);
}

TEST(Tree, HardOperatorsAreMaxMinAndMinOfNegated) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  TestTree uni = TwoSpheres(NodeOp::Union), inter = TwoSpheres(NodeOp::Intersection),
           sub = TwoSpheres(NodeOp::Subtraction);
  for (int i = 0; i < 1000; ++i) {
    const Vec3<double> p(u(rng), u(rng), u(rng));
    const double a = SphereValue(p, {-1.5, 0, 0}, 1), b = SphereValue(p, {1.5, 0, 0}, 1);
    EXPECT_NEAR(TreeValue(uni.View(), p), std::max(a, b), 1e-12);
    EXPECT_NEAR(TreeValue(inter.View(), p), std::min(a, b), 1e-12);
    EXPECT_NEAR(TreeValue(sub.View(), p), std::min(a, -b), 1e-12);
  }
}

TEST(Tree, GradientFollowsTheChainRule) {
  // A morph at s = 0.25 of the two spheres: ∇ = 0.75 ∇a + 0.25 ∇b, with ∇ of 1 − |p − c|² being
  // −2(p − c).
  TestTree t = TwoSpheres(NodeOp::Morph);
  t.nodes[2].op.p[0] = 0.25;
  const Vec3<double> p(0.3, -0.4, 0.5);
  const ValueGradient<double> vg = TreeValueGradient(t.View(), p);
  const Vec3<double> ga = -2.0 * (p - Vec3<double>(-1.5, 0, 0));
  const Vec3<double> gb = -2.0 * (p - Vec3<double>(1.5, 0, 0));
  const Vec3<double> expected = 0.75 * ga + 0.25 * gb;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(vg.gradient[k], expected[k], 1e-12);
  EXPECT_NEAR(vg.value, 0.75 * SphereValue(p, {-1.5, 0, 0}, 1) + 0.25 * SphereValue(p, {1.5, 0, 0}, 1),
              1e-12);
}

TEST(Tree, NormalOfAFlatRegionIsZero) {
  // Both clamps of a superelliptic union active: the value is the constant −1, no normal.
  TestTree t = TwoSpheres(NodeOp::SuperellipticUnion);
  t.nodes[2].op.p[0] = t.nodes[2].op.p[1] = 0.5;
  t.nodes[2].op.p[2] = 2.0;
  const Vec3<double> far(0, 5, 0);  // both spheres' values are far below −0.5 here
  EXPECT_EQ(TreeValue(t.View(), far), -1.0);
  const Vec3<double> n = OutwardNormal(t.View(), far);
  EXPECT_EQ(n, Vec3<double>(0.0));
}

// Analytic first hit of the nearer of the two spheres along o + t d.
double NearestSphereHit(Vec3<double> o, Vec3<double> d) {
  double best = Infinity<double>();
  for (double cx : {-1.5, 1.5}) {
    const Vec3<double> oc = o - Vec3<double>(cx, 0, 0);
    const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - 1.0;
    const double disc = b * b - c;
    if (disc < 0) continue;
    const double t = -b - std::sqrt(disc);
    if (t >= 0) best = std::min(best, t);
  }
  return best;
}

TEST(IntersectTree, UnionOfSpheresMatchesAnalyticForEveryMethod) {
  TestTree t = TwoSpheres(NodeOp::Union);
  t.bounds = {{-2.6, -1.1, -1.1}, {2.6, 1.1, 1.1}};
  const TreeView<double> view = t.View();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TraceSettings exact, interval, march;
  interval.method = Method::Interval;
  interval.interval.tolerance = 1e-7;
  march.method = Method::March;
  march.march.steps = 512;
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3<double> o(u(rng) * 3, u(rng) * 1.5, 6.0);
    const Vec3<double> target(u(rng) * 3, u(rng) * 1.2, 0.0);
    const Vec3<double> d = glm::normalize(target - o);
    const double expected = NearestSphereHit(o, d);
    double te = 0, ti = 0, tm = 0;
    const bool he = Intersect(view, exact, o, d, 0.0, Infinity<double>(), te);
    const bool hi = Intersect(view, interval, o, d, 0.0, Infinity<double>(), ti);
    if (!std::isfinite(expected)) {
      // No tangent rays among these: a miss by more than the tolerance is a miss.
      EXPECT_FALSE(he) << i;
      continue;
    }
    ++hits;
    ASSERT_TRUE(he) << i;
    ASSERT_TRUE(hi) << i;
    EXPECT_NEAR(te, expected, 1e-9 * 20) << i;
    EXPECT_NEAR(ti, expected, 1e-7 * 20) << i;
    if (Intersect(view, march, o, d, 0.0, Infinity<double>(), tm)) EXPECT_NEAR(tm, expected, 1e-5);
  }
  EXPECT_GT(hits, 500);
}

// A perturbation far smaller than the step between march samples: exact and interval find it,
// uniform marching steps over it. This is the case the `march` method cannot guarantee.
TEST(IntersectTree, IntervalFindsWhatMarchingStepsOver) {
  // Base: an empty set (−1 everywhere). One perturbation: a sphere of radius 0.01 at x = 0.33,
  // factor 2e6 so that inside it F' = −1 + 2e6·Q³ reaches 2e6 − 1.
  Quadric<double> empty;
  empty.c[k0] = -1.0;
  const std::vector<Perturbation<double>> bump = {
      {SphereQuadric({0.33, 0, 0}, 0.01), 2e6}};
  const Box<double> box{{-1, -1, -1}, {1, 1, 1}};
  const FreeFormView<double> ff{empty, bump.data(), 1, 3, box, 0};
  const Vec3<double> o(-2, 0, 0), d(1, 0, 0);
  TraceSettings march;
  march.method = Method::March;
  march.march.steps = 16;
  TraceSettings interval;
  interval.method = Method::Interval;
  double t = 0;
  EXPECT_FALSE(Intersect(ff, march, o, d, 0.0, Infinity<double>(), t));
  ASSERT_TRUE(Intersect(ff, interval, o, d, 0.0, Infinity<double>(), t));
  // F' = 0 where Q = 2e6^(−1/3): |x − 0.33| = 0.01·sqrt(1 − 2e6^(−1/3)). The 16 samples over
  // x in [−1, 1] fall at multiples of 0.125, the nearest 0.045 from the bump's centre.
  const double expected = 2.0 + 0.33 - 0.01 * std::sqrt(1.0 - std::pow(2e6, -1.0 / 3.0));
  EXPECT_NEAR(t, expected, 1e-5 * 4.0);
  ASSERT_TRUE(Intersect(ff, TraceSettings{}, o, d, 0.0, Infinity<double>(), t));
  EXPECT_NEAR(t, expected, 1e-12);
}

TEST(IntersectInterval, NeverMissesAnExactHitOnAPerturbedEllipsoid) {
  const Quadric<double> base = EllipsoidQuadric({0, 0, 0}, {1.0, 0.8, 0.6});
  std::vector<Perturbation<double>> ps;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 8; ++i)
    ps.push_back({SphereQuadric({u(rng), u(rng) * 0.8, u(rng) * 0.6}, 0.3), i % 2 ? 4.0 : -3.0});
  const Box<double> box = AutomaticBounds(base, ps).value();
  const FreeFormView<double> ff{base, ps.data(), int(ps.size()), 3, box, 0};
  TraceSettings interval;
  interval.method = Method::Interval;
  interval.interval.tolerance = 1e-6;
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3<double> o(u(rng) * 1.5, u(rng) * 1.5, 5.0);
    const Vec3<double> d = glm::normalize(Vec3<double>(u(rng), u(rng), 0.0) - o);
    double te = 0, ti = 0;
    const bool he = Intersect(ff, TraceSettings{}, o, d, 0.0, Infinity<double>(), te);
    const bool hi = Intersect(ff, interval, o, d, 0.0, Infinity<double>(), ti);
    if (!he) continue;
    ++hits;
    ASSERT_TRUE(hi) << i;
    // The span inside the box is under 4 long: the reported midpoint is within tolerance · span.
    EXPECT_NEAR(ti, te, 1e-6 * 4.0) << i;
  }
  EXPECT_GT(hits, 1000);
}

CameraView<double> TestCamera() {
  return MakeCamera({0, 0, 8}, {0, 0, 0}, {0, 1, 0}, false, 40.0, 2.0, 64, 64);
}

// Exact equality of doubles, NaN-safe, as bits.
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(PruneTree, UnionDecidedToOneSphereKeepsOnlyThatLeaf) {
  TestTree t = TwoSpheres(NodeOp::Union);
  const TreeView<double> view = t.View();
  const CameraView<double> cam = TestCamera();
  // A slab around the left sphere's centre, where a >= 0.9 and b <= −3.
  const Box<double> slab{{-1.7, -0.2, -0.2}, {-1.3, 0.2, 0.2}};
  std::vector<TreeNode<double>> nodes(view.nodeCount);
  std::vector<FreeFormView<double>> leaves(view.leafCount);
  std::vector<Perturbation<double>> ps(1);
  std::vector<const Box<double>*> supports(view.leafCount, nullptr);
  int used = 0;
  const TreeView<double> pruned = PruneTree(view, supports.data(), cam, {0, 0, 64, 64}, slab,
                                            nodes.data(), leaves.data(), ps.data(), used);
  ASSERT_EQ(pruned.nodeCount, 1);
  EXPECT_EQ(pruned.nodes[0].op.op, NodeOp::Leaf);
  EXPECT_EQ(pruned.nodes[0].leaf, 0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 1000; ++i) {
    const Vec3<double> p = slab.lo + Vec3<double>(u(rng), u(rng), u(rng)) * (slab.hi - slab.lo);
    EXPECT_TRUE(SameBits(TreeValue(pruned, p), TreeValue(view, p)));
  }
}

TEST(PruneTree, SubtractionDecidedToItsSecondSideKeepsItNegated) {
  // min(a, −b) with a >= 0.9 and −b <= −0.2 over the slab: −b everywhere.
  TestTree t;
  t.bases = {SphereQuadric({0, 0, 0}, 4.0), SphereQuadric({0, 0, 0}, 1.0)};
  t.nodes = {Leaf(0), Leaf(1), Op(NodeOp::Subtraction)};
  const TreeView<double> view = t.View();
  const Box<double> slab{{-0.3, -0.3, -0.3}, {0.3, 0.3, 0.3}};
  std::vector<TreeNode<double>> nodes(3);
  std::vector<FreeFormView<double>> leaves(2);
  std::vector<const Box<double>*> supports(2, nullptr);
  int used = 0;
  const TreeView<double> pruned = PruneTree(view, supports.data(), TestCamera(), {0, 0, 64, 64},
                                            slab, nodes.data(), leaves.data(),
                                            static_cast<Perturbation<double>*>(nullptr), used);
  ASSERT_EQ(pruned.nodeCount, 2);
  EXPECT_EQ(pruned.nodes[0].leaf, 1);
  EXPECT_EQ(pruned.nodes[1].op.op, NodeOp::Negate);
  for (double x : {-0.3, -0.1, 0.0, 0.2, 0.3}) {
    const Vec3<double> p(x, 0.5 * x, -x);
    EXPECT_TRUE(SameBits(TreeValue(pruned, p), TreeValue(view, p)));
  }
}

TEST(PruneFreeForm, DropsNegativeAndMarksPositivePerturbations) {
  const Quadric<double> base = SphereQuadric({0, 0, 0}, 2.0);
  const std::vector<Perturbation<double>> ps = {
      {SphereQuadric({0, 0, 0}, 1.0), 0.5},   // positive over the slab
      {SphereQuadric({5, 0, 0}, 1.0), 0.5},   // negative over it
      {SphereQuadric({0.4, 0, 0}, 0.3), 0.5}, // changes sign in it
  };
  std::vector<Box<double>> supports;
  for (const auto& p : ps) supports.push_back(BoundsOfQuadricSet(p.quadric).box);
  const Box<double> box{Vec3<double>(-2), Vec3<double>(2)};
  const FreeFormView<double> ff{base, ps.data(), 3, 3, box, 0};
  const Box<double> slab{Vec3<double>(-0.3), Vec3<double>(0.3)};
  std::vector<Perturbation<double>> out(3);
  const FreeFormView<double> pruned =
      PruneFreeForm(ff, supports.data(), TestCamera(), {0, 0, 64, 64}, slab, out.data());
  ASSERT_EQ(pruned.perturbationCount, 2);
  EXPECT_TRUE(pruned.perturbations[0].positive);
  EXPECT_FALSE(pruned.perturbations[1].positive);
  EXPECT_EQ(pruned.perturbations[1].quadric.c[kX], ps[2].quadric.c[kX]);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int i = 0; i < 1000; ++i) {
    const Vec3<double> p(u(rng), u(rng), u(rng));
    EXPECT_TRUE(SameBits(FreeFormValue(pruned, p), FreeFormValue(ff, p)));
    const Vec3<double> g0 = FreeFormGradient(pruned, p), g1 = FreeFormGradient(ff, p);
    EXPECT_TRUE(SameBits(g0.x, g1.x) && SameBits(g0.y, g1.y) && SameBits(g0.z, g1.z));
  }
}

TEST(FrustumBox, ContainsEveryPixelRayOfTheRectangle) {
  for (bool ortho : {false, true}) {
    const CameraView<double> cam =
        MakeCamera({0.3, 0.2, 7}, {0, 0, 0}, {0, 1, 0}, ortho, 50.0, 3.0, 96, 54);
    const PixelRect rect{16, 8, 48, 40};
    const Box<double> box = FrustumBox(cam, rect, 2.0, 9.0);
    for (int j = rect.y0; j < rect.y1; ++j) {
      for (int i = rect.x0; i < rect.x1; ++i) {
        const Ray<double> r = CameraRay(cam, i, j);
        // Depth z along the view axis is t · (d · forward).
        for (double z : {2.0, 4.5, 9.0}) {
          const Vec3<double> p = r.origin + (z / glm::dot(r.direction, cam.forward)) * r.direction;
          for (int k = 0; k < 3; ++k) {
            EXPECT_GE(p[k], box.lo[k]);
            EXPECT_LE(p[k], box.hi[k]);
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace fm

namespace fm {
namespace {

// Random trees over every operator: three levels, leaves random ellipsoids with a perturbation.
struct RandomTree {
  std::vector<Perturbation<double>> perturbations;
  std::vector<TreeNode<double>> nodes;
  std::vector<FreeFormView<double>> leaves;

  RandomTree(std::mt19937& rng, int degree) {
    std::uniform_real_distribution<double> u(-1, 1), r(0.3, 1.2);
    const int leafCount = 8;
    perturbations.reserve(leafCount);
    const Box<double> box{Vec3<double>(-4), Vec3<double>(4)};
    for (int i = 0; i < leafCount; ++i) {
      perturbations.push_back({SphereQuadric({u(rng), u(rng), u(rng)}, r(rng)), 3 * u(rng)});
      leaves.push_back({EllipsoidQuadric({u(rng), u(rng), u(rng)}, {r(rng), r(rng), r(rng)}),
                        &perturbations.back(), 1, degree, box, 0});
    }
    // Postfix of a balanced binary tree over the eight leaves.
    std::uniform_int_distribution<int> pick(int(NodeOp::Union), int(NodeOp::SmoothIntersection));
    auto op = [&] {
      BlendOp<double> b{NodeOp(pick(rng)), {0, 0, 0}};
      switch (b.op) {
        case NodeOp::Morph: b.p[0] = 0.5 * (u(rng) + 1); break;
        case NodeOp::RUnion: case NodeOp::RIntersection: b.p[0] = 0.9 * u(rng); break;
        case NodeOp::R0mUnion: case NodeOp::R0mIntersection: b.p[0] = 1 + (u(rng) > 0); break;
        case NodeOp::RicciUnion: case NodeOp::RicciIntersection: b.p[0] = 0.5 + 8 * r(rng); break;
        case NodeOp::PaskoUnion: case NodeOp::PaskoIntersection:
          b.p[0] = u(rng), b.p[1] = r(rng), b.p[2] = r(rng);
          break;
        case NodeOp::SuperellipticUnion: case NodeOp::SuperellipticIntersection:
        case NodeOp::LimingUnion: case NodeOp::LimingIntersection:
          b.p[0] = r(rng), b.p[1] = r(rng);
          b.p[2] = b.op == NodeOp::LimingUnion || b.op == NodeOp::LimingIntersection
                       ? 0.05 + 0.4 * r(rng) / 1.2
                       : 1 + 2 * r(rng);
          break;
        case NodeOp::SmoothUnion: case NodeOp::SmoothIntersection: b.p[0] = r(rng); break;
        default: break;
      }
      return TreeNode<double>{b, -1};
    };
    for (int pair = 0; pair < 2; ++pair) {
      for (int q = 0; q < 2; ++q) {
        nodes.push_back(Leaf(4 * pair + 2 * q));
        nodes.push_back(Leaf(4 * pair + 2 * q + 1));
        nodes.push_back(op());
      }
      nodes.push_back(op());
    }
    nodes.push_back(op());
  }

  TreeView<double> View() const {
    return {nodes.data(), int(nodes.size()), leaves.data(), int(leaves.size()),
            {Vec3<double>(-4), Vec3<double>(4)}, 0};
  }
};

TEST(TreeRange, ContainsEverySampledValueOverRandomBoxes) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.5, 1.5), w(0.0, 0.8), s(0, 1);
  int outside = 0, undecided = 0;
  for (int i = 0; i < 10000; ++i) {
    const RandomTree tree(rng, 1 + i % 8);
    const TreeView<double> view = tree.View();
    const Vec3<double> lo(u(rng), u(rng), u(rng));
    const Box<double> box{lo, lo + Vec3<double>(w(rng), w(rng), w(rng))};
    const Interval<double> range = TreeRange(view, box);
    undecided += range.maybeNaN || !IsFinite(range.lo) || !IsFinite(range.hi);
    for (int k = 0; k < 16; ++k) {
      const Vec3<double> p = box.lo + Vec3<double>(s(rng), s(rng), s(rng)) * (box.hi - box.lo);
      const double v = TreeValue(view, p);
      if (!range.Contains(v) && !range.maybeNaN) ++outside;
    }
  }
  EXPECT_EQ(outside, 0);
  EXPECT_LT(undecided, 100);  // a bound that is everything would pass trivially
}

TEST(TreeRange, ContainsEverySampledValueAlongRandomRaySegments) {
  // The mean-value form along a ray: the bound that interval bisection trusts.
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1, 1), len(0.0, 1.0), s(0, 1);
  int outside = 0, undecided = 0;
  for (int i = 0; i < 10000; ++i) {
    const RandomTree tree(rng, 1 + i % 8);
    const TreeView<double> view = tree.View();
    const Vec3<double> o = 4.0 * glm::normalize(Vec3<double>(u(rng), u(rng), u(rng)));
    const Vec3<double> d = glm::normalize(Vec3<double>(u(rng), u(rng), u(rng)) - o);
    const double ta = 2.0 + 3.0 * s(rng);
    const double tb = ta + len(rng) * std::pow(10.0, -4.0 * s(rng));
    const Interval<double> range = TreeSegmentRange(view, o, d, ta, tb);
    undecided += range.maybeNaN || !IsFinite(range.lo) || !IsFinite(range.hi);
    for (int k = 0; k < 16; ++k) {
      const double t = ta + s(rng) * (tb - ta);
      const double v = TreeValue(view, o + t * d);
      // The point is evaluated in 3D, the bound along the ray: both round, so allow the
      // difference of their roundings.
      const double slack = 1e-12 * (1.0 + std::abs(v));
      if (!range.maybeNaN && (v < range.lo - slack || v > range.hi + slack)) ++outside;
    }
  }
  EXPECT_EQ(outside, 0);
  EXPECT_LT(undecided, 100);
}

}  // namespace
}  // namespace fm
