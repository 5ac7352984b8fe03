#include "anim/advection.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <unordered_map>

#include "core/error.h"
#include "core/polygonize.h"
#include "core/project.h"

namespace fm {
namespace {

using V3 = Vec3<double>;

// --- Checks --------------------------------------------------------------------------------------

void ValidateSettings(const AdvectionSettings& s) {
  const auto fail = [](const std::string& what) { throw ValueError("advection: " + what); };
  if (!(s.spacing > 0.0) || !IsFinite(s.spacing))
    fail("spacing must be positive and finite, got " + std::to_string(s.spacing));
  if (!(0.0 < s.mergeRatio && s.mergeRatio < 1.0))
    fail("mergeRatio must lie in (0, 1), got " + std::to_string(s.mergeRatio));
  if (!(1.0 < s.splitRatio && IsFinite(s.splitRatio)))
    fail("splitRatio must be finite and above 1, got " + std::to_string(s.splitRatio));
  if (!(s.mergeRatio <= s.seedMergeRatio && s.seedMergeRatio < 0.5 * s.splitRatio))
    fail("seedMergeRatio must lie in [mergeRatio, splitRatio / 2), got " +
         std::to_string(s.seedMergeRatio));
  if (!(s.splitRatio < s.tearRatio && IsFinite(s.tearRatio)))
    fail("tearRatio must be finite and above splitRatio, got " + std::to_string(s.tearRatio));
  if (!(s.maxGrowth >= 1.0))
    fail("maxGrowth must be at least 1, got " + std::to_string(s.maxGrowth));
  if (s.projectionSteps < 1)
    fail("projectionSteps must be at least 1, got " + std::to_string(s.projectionSteps));
  if (s.threads < 0)
    fail("threads must be 0 (one per hardware thread) or more, got " + std::to_string(s.threads));
}

void ValidateFrame(const AdvectionFrame& f) {
  const auto fail = [](const std::string& what) { throw ValueError("advection frame: " + what); };
  if (f.placements.size() != f.perturbations.size() + 1)
    fail("placements must list the base and each perturbation: " +
         std::to_string(f.placements.size()) + " for " + std::to_string(f.perturbations.size()) +
         " perturbations");
  if (f.degree < 1 || f.degree > kMaxDegree)
    fail("degree must lie in [1, " + std::to_string(kMaxDegree) + "], got " +
         std::to_string(f.degree));
  for (size_t i = 0; i < f.fields.size(); ++i) {
    const FieldParams& p = f.fields[i];
    const std::string at = "fields[" + std::to_string(i) + "]";
    if (p.kind == FieldKind::Twist && !(glm::length(p.axis) > 0.0 && IsFinite(glm::length(p.axis))))
      fail(at + ": twist axis must be nonzero and finite");
    // Outside [0, 1] the spring gains energy every frame.
    if (p.kind == FieldKind::Elastic && !(p.stiffness >= 0.0 && p.stiffness <= 1.0))
      fail(at + ": elastic stiffness must lie in [0, 1], got " + std::to_string(p.stiffness));
    if (p.kind == FieldKind::Elastic && !(p.damping >= 0.0 && p.damping <= 1.0))
      fail(at + ": elastic damping must lie in [0, 1], got " + std::to_string(p.damping));
    if (p.kind == FieldKind::Jitter && p.amplitude != 0.0 && !(p.scale > 0.0 && IsFinite(p.scale)))
      fail(at + ": jitter scale must be positive and finite, got " + std::to_string(p.scale));
  }
}

// Largest extent of the box: the object size that tolerances are relative to.
double BoxSize(const Box<double>& b, double fallback) {
  const V3 e = b.hi - b.lo;
  const double size = Max(e.x, Max(e.y, e.z));
  return size > 0.0 && IsFinite(size) ? size : fallback;
}

// --- The free form -------------------------------------------------------------------------------

FreeFormView<double> View(const AdvectionFrame& f) {
  return {f.base, f.perturbations.data(), int(f.perturbations.size()), f.degree, f.bounds, 0,
          V3(0.0)};
}

// A frame's free form with, per perturbation, a box outside which Q_i < 0: most perturbations
// are bumps that cover a small part of the surface, and a box test is cheaper than Q_i.
struct Form {
  const AdvectionFrame* frame = nullptr;
  std::vector<Box<double>> supports;
};

// The box around {Q >= 0} when that set is an ellipsoid (A negative definite): centre
// c = −A⁻¹L / 2, half-extents sqrt(Q(c) · ((−A)⁻¹)_kk), widened well beyond rounding. Otherwise
// (unbounded, or A too close to singular to trust) everything.
Box<double> Support(const Quadric<double>& q) {
  const Box<double> everything{V3(-Infinity<double>()), V3(Infinity<double>())};
  const Mat3<double> negA = -QuadraticMatrix(q);
  const double m1 = negA[0][0], m2 = negA[0][0] * negA[1][1] - negA[0][1] * negA[1][0];
  const double m3 = glm::determinant(negA);
  const double scale = Max(Abs(negA[0][0]), Max(Abs(negA[1][1]), Abs(negA[2][2])));
  if (!(m1 > 0.0 && m2 > 0.0 && m3 > 1e-9 * scale * scale * scale)) return everything;
  const Mat3<double> inv = glm::inverse(negA);
  const V3 c = 0.5 * (inv * LinearPart(q));
  const double qc = q.Value(c);
  if (!IsFinite(qc)) return everything;
  V3 half(0.0);
  for (int k = 0; k < 3; ++k) half[k] = Sqrt(Max(qc, 0.0) * Max(inv[k][k], 0.0));
  const V3 margin = 1e-6 * half + V3(1e-9 * (1.0 + glm::length(c)));
  const Box<double> box{c - half - margin, c + half + margin};
  if (!IsFinite(box.lo.x + box.lo.y + box.lo.z + box.hi.x + box.hi.y + box.hi.z)) return everything;
  return box;
}

Form Prepare(const AdvectionFrame& f) {
  Form form{&f, {}};
  form.supports.reserve(f.perturbations.size());
  for (const Perturbation<double>& p : f.perturbations) form.supports.push_back(Support(p.quadric));
  return form;
}

inline bool Outside(const Box<double>& b, V3 p) {
  return p.x < b.lo.x || p.x > b.hi.x || p.y < b.lo.y || p.y > b.hi.y || p.z < b.lo.z ||
         p.z > b.hi.z;
}

// FreeFormValue and FreeFormGradient in one pass over the perturbations, with the same operations
// in the same order (so the same bits), each Q_i evaluated once and only inside its box (outside
// it Q_i < 0 by far more than rounding). The evaluations of samples take most of a frame; GCC
// keeps Quadric's members out of line here unless told to flatten (9% of MoveSamples).
[[gnu::flatten]] double ValueAndGradient(const Form& form, V3 p, V3& gradient) {
  const AdvectionFrame& f = *form.frame;
  double value = f.base.Value(p);
  V3 g = f.base.Gradient(p);
  for (size_t i = 0; i < f.perturbations.size(); ++i) {
    if (Outside(form.supports[i], p)) continue;
    const Perturbation<double>& pi = f.perturbations[i];
    const double q = pi.quadric.Value(p);
    if (q > 0.0) {
      const double qk1 = PowInt(q, f.degree - 1);
      value += pi.factor * (qk1 * q);
      g += (pi.factor * double(f.degree) * qk1) * pi.quadric.Gradient(p);
    }
  }
  gradient = g;
  return value;
}

// ProjectToSurface on the frame's free form. The gradient is asked for at the point whose value
// was just taken; the fused evaluation hands it over instead of evaluating every Q_i again.
[[gnu::flatten]] int Project(const Form& f, V3& p, int steps, double tolerance, double maxStep) {
  V3 cachedAt(std::numeric_limits<double>::quiet_NaN()), cachedGradient(0.0);
  const auto value = [&](V3 q) {
    const double v = ValueAndGradient(f, q, cachedGradient);
    cachedAt = q;
    return v;
  };
  const auto gradient = [&](V3 q) {
    if (q == cachedAt) return cachedGradient;
    V3 g;
    ValueAndGradient(f, q, g);
    return g;
  };
  return ProjectToSurface(value, gradient, p, steps, tolerance, maxStep);
}

// Projects and says whether p ended within the tolerance of the surface.
bool ProjectConverged(const Form& f, V3& p, int steps, double tolerance, double maxStep) {
  const int taken = Project(f, p, steps, tolerance, maxStep);
  if (taken < 0) return false;
  if (taken < steps) return true;
  V3 g;
  const double v = ValueAndGradient(f, p, g);
  return Abs(v) < tolerance * glm::length(g);
}

// Moves a polygonized vertex onto the surface. Newton alone can walk off: where the linear
// interpolation of a steep perturbation put the vertex just outside the perturbation's support,
// the gradient there is the base's, and the steps head for the base's own sheet, however far.
// Then the root is bracketed instead along the gradient line within two cells of the vertex
// (nearest side first) and bisected; the vertex stays where it is if there is none.
void SeedProject(const Form& f, V3& v, double tolerance, double spacing) {
  V3 p = v;
  if (ProjectConverged(f, p, 50, tolerance, 0.5 * spacing) && glm::length(p - v) <= spacing) {
    v = p;
    return;
  }
  V3 g;
  const double f0 = ValueAndGradient(f, v, g);
  const double length = glm::length(g);
  if (!(length > 0.0) || !IsFinite(f0)) return;
  const V3 dir = g / length;
  const auto F = [&](double t) {
    V3 unused;
    return ValueAndGradient(f, v + t * dir, unused);
  };
  constexpr int kProbes = 16;
  double lo = 0.0, hi = 0.0, fLo = f0;
  bool bracketed = f0 == 0.0;
  for (int k = 1; k <= kProbes && !bracketed; ++k)
    for (double side : {1.0, -1.0}) {
      const double t = side * 2.0 * spacing * k / kProbes, ft = F(t);
      if ((ft >= 0.0) != (f0 >= 0.0)) {
        lo = side * 2.0 * spacing * (k - 1) / kProbes;
        fLo = F(lo);
        hi = t;
        bracketed = true;
        break;
      }
    }
  if (!bracketed) return;
  for (int i = 0; i < 80 && lo != hi; ++i) {
    const double mid = 0.5 * (lo + hi), fm = F(mid);
    if (mid == lo || mid == hi) break;
    if ((fm >= 0.0) == (fLo >= 0.0)) {
      lo = mid;
      fLo = fm;
    } else {
      hi = mid;
    }
  }
  p = v + lo * dir;
  Project(f, p, 8, tolerance, 0.0625 * spacing);  // polish to the tolerance
  v = p;
}

// --- Jitter noise --------------------------------------------------------------------------------

// splitmix64's finaliser: every input bit reaches every output bit.
inline std::uint64_t Mix(std::uint64_t h) {
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return h;
}

// Flow noise (Perlin and Neyret, 2001): 3D simplex noise whose lattice gradients turn with time,
// each at its own rate in its own plane, so the field changes smoothly and never repeats
// exactly. At one time the gradients are a table of 256 unit vectors, made once per frame; a
// lattice point's hash picks one per component. (4D simplex noise, time as the fourth axis,
// takes twice as long per sample for the same smoothness.)
struct NoiseGradients {
  V3 g[256];
};

NoiseGradients GradientsAt(double t, std::uint64_t seedKey) {
  NoiseGradients table;
  for (std::uint64_t k = 0; k < 256; ++k) {
    const std::uint64_t h = Mix(seedKey ^ Mix(k + 0x632be59bd9b4e019ULL));
    const auto Unit = [&](int shift) { return double((h >> shift) & 0xffff) / 65536.0; };
    // The plane's normal, uniform on the sphere; u, v span the plane.
    const double z = 2.0 * Unit(0) - 1.0, azimuth = kTwoPi * Unit(16);
    const double r = Sqrt(Max(1.0 - z * z, 0.0));
    const V3 normal(r * std::cos(azimuth), r * std::sin(azimuth), z);
    const V3 other = Abs(normal.z) < 0.9 ? V3(0.0, 0.0, 1.0) : V3(1.0, 0.0, 0.0);
    const V3 u = glm::normalize(glm::cross(normal, other)), v = glm::cross(normal, u);
    // About one radian per unit of t, at rates spread over [0.5, 1.5].
    const double angle = (0.5 + Unit(32)) * t + kTwoPi * Unit(48);
    table.g[k] = std::cos(angle) * u + std::sin(angle) * v;
  }
  return table;
}

// Makes the largest |component| about 1: over 4·10⁶ random points at 40 times and seeds the
// largest is 0.99 after this factor, the standard deviation 0.39.
constexpr double kNoiseScale = 107.0;

// Three independent components of the flow noise at p, each in about [−1, 1]: per point the four
// corners of its simplex, each contributing (r² − |d|²)⁴ (g · d). With r² = 1/2 no lattice point
// outside the simplex reaches the point, so the noise is C3 in space (the 0.6 of Gustavson's
// paper would break it), and the gradients make it smooth in time. Lattice coordinates are
// hashed with the seed, so the noise depends on nothing else. Branch-free: which corners reach
// the point, and how each steps, is data rather than control.
V3 Noise(V3 p, const NoiseGradients& gradients, std::uint64_t seedKey) {
  constexpr double kSkew = 1.0 / 3.0, kUnskew = 1.0 / 6.0;
  // Odd multipliers per axis: distinct lattice points give distinct sums for any cell a noise
  // of finite scale reaches, which Mix then spreads over every bit.
  constexpr std::uint64_t kAxis[3] = {0x9e3779b97f4a7c15ULL, 0xc2b2ae3d27d4eb4fULL,
                                      0x165667b19e3779f9ULL};
  const double x[3] = {p.x, p.y, p.z};
  const double skew = (x[0] + x[1] + x[2]) * kSkew;
  double cell[3], d0[3];
  std::uint64_t key = seedKey;
  for (int a = 0; a < 3; ++a) {
    // floor by truncation (std::floor is a library call on baseline x86-64); beyond 2^50 cells
    // the noise has nothing left to give, and NaN would be undefined.
    const double v = x[a] + skew;
    const std::int64_t i = Abs(v) < 0x1p50 ? std::int64_t(v) : 0;
    const std::int64_t floorI = i - std::int64_t(double(i) > v);
    cell[a] = double(floorI);
    key += std::uint64_t(floorI) * kAxis[a];
  }
  const double unskew = (cell[0] + cell[1] + cell[2]) * kUnskew;
  for (int a = 0; a < 3; ++a) d0[a] = x[a] - (cell[a] - unskew);
  // The simplex: corners step +1 along the axes in decreasing order of d0.
  int rank[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      const int aFirst = int(d0[a] > d0[b]);
      rank[a] += aFirst;
      rank[b] += 1 - aFirst;
    }
  double sum[3] = {0.0, 0.0, 0.0};
  for (int corner = 0; corner < 4; ++corner) {
    double d[3];
    std::uint64_t cornerKey = key;
    double r2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const int step = int(rank[a] >= 3 - corner);
      d[a] = d0[a] - double(step) + double(corner) * kUnskew;
      r2 += d[a] * d[a];
      cornerKey += std::uint64_t(step) * kAxis[a];
    }
    const double fall = Max(0.5 - r2, 0.0);
    const double fall2 = fall * fall, weight = fall2 * fall2;
    const std::uint64_t h = Mix(cornerKey);
    for (int c = 0; c < 3; ++c) {
      const V3& g = gradients.g[(h >> (8 * c)) & 255u];
      sum[c] += weight * ((g.x * d[0] + g.y * d[1]) + g.z * d[2]);
    }
  }
  return kNoiseScale * V3(sum[0], sum[1], sum[2]);
}

// --- Motion --------------------------------------------------------------------------------------

// How a quadric's placement carries a point over the frame: d(x) = linear x + offset, the move
// next · previous⁻¹ less the identity (so a small move is computed small, not as x' − x).
struct Carry {
  Mat3<double> linear{0.0};
  V3 offset{0.0};
  bool moves = false;

  V3 operator()(V3 x) const { return linear * x + offset; }
};

Carry CarryBetween(const Affine& previous, const Affine& next) {
  Carry c;
  if (previous.linear == next.linear && previous.offset == next.offset) return c;
  const Affine move = Compose(next, Inverse(previous));
  c.linear = move.linear - Mat3<double>(1.0);
  c.offset = move.offset;
  for (int i = 0; i < 3; ++i)
    if (!IsFinite(c.offset[i]) || !IsFinite(c.linear[i].x) || !IsFinite(c.linear[i].y) ||
        !IsFinite(c.linear[i].z))
      return Carry{};  // a placement that cannot be inverted carries nothing
  c.moves = true;
  return c;
}

// One field of the frame, with what every sample would otherwise recompute.
struct PreparedField {
  FieldKind kind;
  double weight;
  V3 center, axis;  // Twist: unit axis
  double radiansPerUnit;
  double stiffness, damping;
  double amplitude, invScale;
  std::uint64_t seedKey;
  const NoiseGradients* gradients;  // Jitter: at this frame's time
};

// Rodrigues' rotation of x about the line through `center` along the unit `axis`.
V3 RotateAbout(V3 x, V3 center, V3 axis, double radians) {
  const V3 r = x - center;
  const double c = std::cos(radians), s = std::sin(radians);
  const V3 rotated = r * c + glm::cross(axis, r) * s + axis * (glm::dot(axis, r) * (1.0 - c));
  return center + rotated;
}

struct MotionContext {
  Form previous, next;
  std::vector<Carry> carries;  // base, then each perturbation
  std::vector<PreparedField> fields;
  std::vector<NoiseGradients> gradients;  // per Jitter field
  bool anyCarry = false;
  bool elastic = false;
  bool jitter = false;
  int steps = 1;
  double tolerance = 0.0, maxStep = 0.0;
};

// The Stick displacement at x (see FieldParams) and, when asked, the previous frame's ∇F there.
// Most samples lie outside every perturbation's box; they follow the base, whatever its weight.
[[gnu::flatten]] V3 StickAndGradient(const MotionContext& m, V3 x, bool wantGradient,
                                     V3& gradient) {
  const AdvectionFrame& f = *m.previous.frame;
  V3 g = wantGradient ? f.base.Gradient(x) : V3(0.0);
  double weightSum = 0.0;
  V3 weighted(0.0);
  for (size_t i = 0; i < f.perturbations.size(); ++i) {
    if (Outside(m.previous.supports[i], x)) continue;
    const Perturbation<double>& pi = f.perturbations[i];
    const double q = pi.quadric.Value(x);
    if (!(q > 0.0)) continue;
    const double qk1 = PowInt(q, f.degree - 1);
    if (m.anyCarry) {
      const double w = Abs(pi.factor) * (qk1 * q);
      weightSum += w;
      if (m.carries[i + 1].moves) weighted += w * m.carries[i + 1](x);
    }
    if (wantGradient) g += (pi.factor * double(f.degree) * qk1) * pi.quadric.Gradient(x);
  }
  gradient = g;
  if (!m.anyCarry) return V3(0.0);
  const V3 base = m.carries[0].moves ? m.carries[0](x) : V3(0.0);
  if (weightSum == 0.0) return base;
  const double baseWeight = Abs(f.base.Value(x));
  weightSum += baseWeight;
  if (m.carries[0].moves) weighted += baseWeight * base;
  // Below this every weight is rounding (or underflows when multiplied by a displacement).
  constexpr double kNoWeight = 1e-200;
  if (!(weightSum > kNoWeight)) return base;
  return weighted / weightSum;
}

void MoveRange(const MotionContext& m, SampleSet& s, size_t begin, size_t end) {
  for (size_t i = begin; i < end; ++i) {
    V3 x = s.positions[i];
    V3 gradient;
    const V3 stick = StickAndGradient(m, x, m.jitter, gradient);
    V3 rest = s.rest[i] + stick;
    V3 velocity = s.velocity[i];
    V3 total(0.0);
    for (const PreparedField& p : m.fields) {
      switch (p.kind) {
        case FieldKind::Stick:
          total += p.weight * stick;
          break;
        case FieldKind::Twist: {
          const double radians = p.radiansPerUnit * glm::dot(x - p.center, p.axis);
          total += p.weight * (RotateAbout(x, p.center, p.axis, radians) - x);
          break;
        }
        case FieldKind::Elastic:
          velocity = velocity + p.stiffness * (rest - x) - p.damping * velocity;
          total += p.weight * velocity;
          break;
        case FieldKind::Jitter: {
          const double length = glm::length(gradient);
          if (!(length > 0.0)) break;  // no tangent plane
          const V3 normal = gradient / length;
          const V3 n = Noise(x * p.invScale, *p.gradients, p.seedKey);
          total += (p.weight * p.amplitude) * (n - glm::dot(n, normal) * normal);
          break;
        }
      }
    }
    // Adding an exact zero would still turn −0 into +0.
    if (total != V3(0.0)) x += total;
    Project(m.next, x, m.steps, m.tolerance, m.maxStep);
    if (m.elastic) Project(m.next, rest, m.steps, m.tolerance, m.maxStep);
    s.positions[i] = x;
    s.rest[i] = rest;
    s.velocity[i] = velocity;
  }
}

// --- Mesh ----------------------------------------------------------------------------------------

inline int Next(int e) { return e == 2 ? 0 : e + 1; }
inline int Prev(int e) { return e == 0 ? 2 : e - 1; }

// An edge to look at: half-edge h from a to b, and its squared length (or, for a flip, how far it
// is from Delaunay).
struct EdgeCandidate {
  double length2;
  int a, b, h;
};

// A flip must gain this much in cot α + cot β (α + β above π by about a tenth of a radian for
// angles near 90°): an edge near the Delaunay boundary that a slow shear crosses back and forth
// does not flip each time, and rounding never makes one flip.
constexpr double kFlipMargin = 0.1;
// cos² of kFlipAngle = 100°: the flip test is made only opposite an angle above it.
constexpr double kFlipCos2 = 0.030153689607045803;

// What a scan of triangles found: edges to split (or tear), to merge and to flip.
struct Candidates {
  std::vector<EdgeCandidate> longEdges, shortEdges, flips;

  bool Empty() const { return longEdges.empty() && shortEdges.empty() && flips.empty(); }
  void Append(const Candidates& o) {
    longEdges.insert(longEdges.end(), o.longEdges.begin(), o.longEdges.end());
    shortEdges.insert(shortEdges.end(), o.shortEdges.begin(), o.shortEdges.end());
    flips.insert(flips.end(), o.flips.begin(), o.flips.end());
  }
};

// Ascending by key, then by half-edge: a total order, so the edits do not depend on how the
// candidates were gathered.
void SortCandidates(std::vector<EdgeCandidate>& v, bool descending) {
  std::sort(v.begin(), v.end(), [descending](const EdgeCandidate& x, const EdgeCandidate& y) {
    if (x.length2 != y.length2) return descending ? x.length2 > y.length2 : x.length2 < y.length2;
    return x.h < y.h;
  });
}

size_t ThreadCount(int setting, size_t work, size_t minPerThread) {
  const size_t wanted =
      setting > 0 ? size_t(setting) : Max<size_t>(1, std::thread::hardware_concurrency());
  return Max<size_t>(1, Min(wanted, work / minPerThread));
}

// The pieces the parallel steps hand out: samples to move, triangles to scan for edits, and
// triangles to move into place when compacting.
constexpr size_t kMovePiece = 1024;
constexpr size_t kScanPiece = 8192;
constexpr size_t kCompactPiece = 16384;

// Runs body(piece, begin, end) over [0, n) in pieces of `size` items, piece k holding
// [k·size, (k + 1)·size), on `threads` threads (the calling thread among them), each taking the
// next piece when it is done with one: a thread on a busier core takes fewer. For bodies whose
// results do not depend on which thread ran a piece.
template <class Body>
void SharedPieces(size_t threads, size_t n, size_t size, const Body& body) {
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k; (k = next.fetch_add(1)) * size < n;) body(k, k * size, Min(n, (k + 1) * size));
  };
  std::vector<std::thread> workers;
  for (size_t k = 1; k < threads; ++k) workers.emplace_back(work);
  work();
  for (std::thread& w : workers) w.join();
}

// The Advection's buffers for the editor (see Advection::EditBuffers).
struct EditBufferRefs {
  std::vector<char>&dead, &dirtyMark, &used;
  std::vector<int>&dirty, &newIndex, &newTriangle;
  std::vector<std::array<int, 3>>& spareTriangles;
  std::vector<int>& spareTwins;
};

// Splits, tears, flips and merges on one sample set; positions of the samples already in place.
// After the first scan of every triangle, only the triangles an edit touched (and their
// neighbours) are scanned again.
class MeshEditor {
 public:
  MeshEditor(SampleSet& s, std::vector<int>& twins, const EditBufferRefs& buffers,
             const AdvectionFrame& frame, const AdvectionSettings& settings, double tolerance,
             size_t sampleLimit, bool hasLoose)
      : s_(s),
        twins_(twins),
        form_(Prepare(frame)),
        settings_(settings),
        tolerance_(tolerance),
        sampleLimit_(sampleLimit),
        hasLoose_(hasLoose),
        dead_(buffers.dead),
        dirtyMark_(buffers.dirtyMark),
        dirty_(buffers.dirty),
        newIndex_(buffers.newIndex),
        newTriangle_(buffers.newTriangle),
        used_(buffers.used),
        spareTriangles_(buffers.spareTriangles),
        spareTwins_(buffers.spareTwins) {
    split2_ = Square(settings.splitRatio * settings.spacing);
    tear2_ = Square(settings.tearRatio * settings.spacing);
    merge2_ = Square(settings.mergeRatio * settings.spacing);
  }

  // True if anything changed.
  bool Run(int passes) {
    Candidates c;
    ScanAll(c);
    if (c.Empty() && !hasLoose_) return false;
    dead_.assign(s_.positions.size(), 0);
    dirtyMark_.assign(s_.triangles.size(), 0);
    dirty_.clear();
    for (int pass = 0; pass < passes && !c.longEdges.empty(); ++pass) {
      SortCandidates(c.longEdges, true);
      SplitPass(c.longEdges);
      c.longEdges.clear();
      ScanDirty(c);
    }
    // Flips before merges: a sliver left by anisotropic motion has short edges whose collapse
    // would leave long ones, and only a flip turns it into triangles that can merge.
    FlipPasses(c, passes);
    for (int pass = 0; pass < passes && !c.shortEdges.empty(); ++pass) {
      SortCandidates(c.shortEdges, false);
      MergePass(c.shortEdges);
      c.shortEdges.clear();
      ScanDirty(c);
    }
    FlipPasses(c, passes);
    if (tore_ || hasLoose_) DropCrowdedLoose();
    if (deaths_ > 0) Compact();
    return edits_.Total() > 0;
  }

  bool HasLoose() const { return hasLoose_; }
  const MeshEdits& Edits() const { return edits_; }

 private:
  static double Square(double x) { return x * x; }

  int Vertex(int h) const { return s_.triangles[size_t(h / 3)][size_t(h % 3)]; }
  bool Alive(int t) const { return s_.triangles[size_t(t)][0] >= 0; }

  // cot α + cot β of the angles opposite half-edge h's edge, times the two triangles' doubled
  // areas (so that a degenerate triangle needs no division): negative where α + β > π, the edge
  // is not locally Delaunay and its flip gives better-shaped triangles.
  double DelaunayScore(int h, int twin, double& areas) const {
    const auto& p = s_.positions;
    const int t1 = h / 3, e = h % 3, t2 = twin / 3, e2 = twin % 3;
    const V3 pa = p[Vertex(h)], pb = p[Vertex(3 * t1 + Next(e))];
    const V3 pc = p[Vertex(3 * t1 + Prev(e))], pd = p[Vertex(3 * t2 + Prev(e2))];
    const double area1 = glm::length(glm::cross(pa - pc, pb - pc));
    const double area2 = glm::length(glm::cross(pa - pd, pb - pd));
    areas = area1 * area2;
    return glm::dot(pa - pc, pb - pc) * area2 + glm::dot(pa - pd, pb - pd) * area1;
  }

  // Edges of triangle t out of the spacing, and its edge to flip if any. With `once`, an edge is
  // listed from the triangle that holds its lower half-edge only. Every triangle of the mesh
  // passes here each frame, so the common case (nothing to do) takes no branch that depends on
  // the data: edges out of the spacing are rare, and the flip test, which needs the
  // neighbouring triangle, is reserved for an angle above kFlipAngle opposite the edge, which
  // the squared lengths tell (of two triangles that are not Delaunay, one has an angle above
  // 90°; above 100° leaves alone near-rectangles that gain little from a flip).
  void ScanTriangle(size_t t, bool once, Candidates& out) const {
    const std::array<int, 3>& tri = s_.triangles[t];
    if (tri[0] < 0) return;
    const auto& p = s_.positions;
    const V3 p0 = p[size_t(tri[0])], p1 = p[size_t(tri[1])], p2 = p[size_t(tri[2])];
    const V3 d0 = p1 - p0, d1 = p2 - p1, d2 = p0 - p2;
    const double l2[3] = {glm::dot(d0, d0), glm::dot(d1, d1), glm::dot(d2, d2)};
    for (int e = 0; e < 3; ++e) {
      if (!(l2[e] > split2_) && !(l2[e] < merge2_)) continue;
      const int h = int(3 * t) + e, twin = twins_[size_t(h)];
      if (once && twin >= 0 && twin < h) continue;
      const EdgeCandidate c{l2[e], tri[size_t(e)], tri[size_t(Next(e))], h};
      (l2[e] > split2_ ? out.longEdges : out.shortEdges).push_back(c);
    }
    // −2ab cos γ for the angle γ opposite each edge: γ > kFlipAngle where it is positive and its
    // square exceeds 4 cos²(kFlipAngle) a²b². At most one angle can be above 90°.
    unsigned wide = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = l2[k] - l2[Next(k)] - l2[Prev(k)];
      wide |= unsigned((x > 0.0) & (x * x > 4.0 * kFlipCos2 * (l2[Next(k)] * l2[Prev(k)]))) << k;
    }
    if (wide == 0) return;
    const int e = wide & 1u ? 0 : wide & 2u ? 1 : 2;
    const int h = int(3 * t) + e, twin = twins_[size_t(h)];
    if (twin < 0) return;
    double areas;
    const double score = DelaunayScore(h, twin, areas);
    if (score < -kFlipMargin * areas)
      out.flips.push_back({score / Max(areas, 1e-300), tri[size_t(e)], tri[size_t(Next(e))], h});
  }

  void ScanAll(Candidates& out) const {
    const size_t n = s_.triangles.size();
    // Each piece's candidates apart, then put together in the pieces' order: the triangles'.
    std::vector<Candidates> parts((n + kScanPiece - 1) / kScanPiece);
    SharedPieces(ThreadCount(settings_.threads, n, 16384), n, kScanPiece,
                 [&](size_t piece, size_t begin, size_t end) {
                   for (size_t t = begin; t < end; ++t) ScanTriangle(t, true, parts[piece]);
                 });
    out = Candidates{};
    for (const Candidates& part : parts) out.Append(part);
  }

  // Appends what the touched triangles now hold; candidates already listed that an edit made
  // stale are skipped when their turn comes (Current).
  void ScanDirty(Candidates& out) {
    std::sort(dirty_.begin(), dirty_.end());
    for (int t : dirty_) {
      dirtyMark_[size_t(t)] = 0;
      ScanTriangle(size_t(t), false, out);
    }
    dirty_.clear();
  }

  void Touch(int t) {
    if (t < 0 || dirtyMark_[size_t(t)]) return;
    dirtyMark_[size_t(t)] = 1;
    dirty_.push_back(t);
  }

  // A triangle and its neighbours: an edge's flip test looks at both of its triangles.
  void TouchAround(int t) {
    Touch(t);
    for (int e = 0; e < 3; ++e) {
      const int twin = twins_[size_t(3 * t + e)];
      if (twin >= 0) Touch(twin / 3);
    }
  }

  // The half-edge still runs from a to b (it may have been rewritten by an earlier edit).
  bool Current(const EdgeCandidate& c) const {
    const int t = c.h / 3;
    return Alive(t) && Vertex(c.h) == c.a && Vertex(3 * t + Next(c.h % 3)) == c.b;
  }

  void Link(int x, int y) {
    if (x >= 0) twins_[size_t(x)] = y;
    if (y >= 0) twins_[size_t(y)] = x;
  }

  void Kill(int t) {
    for (int e = 0; e < 3; ++e) {
      const int twin = twins_[size_t(3 * t + e)];
      if (twin >= 0) twins_[size_t(twin)] = -1;
      twins_[size_t(3 * t + e)] = -1;
    }
    s_.triangles[size_t(t)] = {-1, -1, -1};
    ++deaths_;
  }

  // The neighbours are scanned again: an edge listed from the side that went must still be
  // looked at from theirs.
  void Tear(int h) {
    const int twin = twins_[size_t(h)];
    TouchAround(h / 3);
    if (twin >= 0) TouchAround(twin / 3);
    Kill(h / 3);
    if (twin >= 0) Kill(twin / 3);
    tore_ = true;
  }

  int NewTriangle(std::array<int, 3> v) {
    s_.triangles.push_back(v);
    twins_.insert(twins_.end(), {-1, -1, -1});
    dirtyMark_.push_back(0);
    return int(s_.triangles.size()) - 1;
  }

  int NewSample(int a, int b, V3 position) {
    s_.positions.push_back(position);
    const double period = s_.chartList[size_t(s_.charts[size_t(a)])].UPeriod();
    s_.uvs.push_back(MidpointUv(s_.uvs[size_t(a)], s_.uvs[size_t(b)], period));
    s_.charts.push_back(s_.charts[size_t(a)]);
    s_.rest.push_back(0.5 * (s_.rest[size_t(a)] + s_.rest[size_t(b)]));
    s_.velocity.push_back(0.5 * (s_.velocity[size_t(a)] + s_.velocity[size_t(b)]));
    dead_.push_back(0);
    return int(s_.positions.size()) - 1;
  }

  // Splits the edge of half-edge h (a → b in t1 = (a, b, c), b → a in t2 = (b, a, d)) at sample
  // m: (a, m, c), (m, b, c), (b, m, d), (m, a, d), orientation kept.
  void Split(int h, V3 position) {
    const int t1 = h / 3, e = h % 3;
    const int a = Vertex(h), b = Vertex(3 * t1 + Next(e)), c = Vertex(3 * t1 + Prev(e));
    const int outBc = twins_[size_t(3 * t1 + Next(e))], outCa = twins_[size_t(3 * t1 + Prev(e))];
    const int h2 = twins_[size_t(h)];
    int t2 = -1, d = -1, outAd = -1, outDb = -1, t4 = -1;
    if (h2 >= 0) {
      t2 = h2 / 3;
      const int e2 = h2 % 3;
      d = Vertex(3 * t2 + Prev(e2));
      outAd = twins_[size_t(3 * t2 + Next(e2))];
      outDb = twins_[size_t(3 * t2 + Prev(e2))];
    }
    const int m = NewSample(a, b, position);
    s_.triangles[size_t(t1)] = {a, m, c};
    const int t3 = NewTriangle({m, b, c});
    Link(3 * t1 + 1, 3 * t3 + 2);
    Link(3 * t1 + 2, outCa);
    Link(3 * t3 + 1, outBc);
    twins_[size_t(3 * t1)] = twins_[size_t(3 * t3)] = -1;
    if (t2 >= 0) {
      s_.triangles[size_t(t2)] = {b, m, d};
      t4 = NewTriangle({m, a, d});
      Link(3 * t2 + 0, 3 * t3 + 0);
      Link(3 * t4 + 0, 3 * t1 + 0);
      Link(3 * t2 + 1, 3 * t4 + 2);
      Link(3 * t2 + 2, outDb);
      Link(3 * t4 + 1, outAd);
    }
    for (int t : {t1, t2, t3, t4})
      if (t >= 0) TouchAround(t);
    ++edits_.splits;
  }

  // Two triangles that share more than the edge (a fold) are torn rather than split.
  bool Splittable(int h) const {
    const int t1 = h / 3, h2 = twins_[size_t(h)];
    const int t2 = h2 >= 0 ? h2 / 3 : -1;
    for (int t : {t1, t2}) {
      if (t < 0) continue;
      for (int e = 0; e < 3; ++e) {
        const int twin = twins_[size_t(3 * t + e)];
        if (3 * t + e == h || 3 * t + e == h2 || twin < 0) continue;
        if (twin / 3 == t1 || twin / 3 == t2) return false;
      }
    }
    if (t2 >= 0 && Vertex(3 * t1 + Prev(h % 3)) == Vertex(3 * t2 + Prev(h2 % 3))) return false;
    return true;
  }

  void SplitPass(const std::vector<EdgeCandidate>& edges) {
    const int steps = Max(settings_.projectionSteps, 16);
    for (const EdgeCandidate& c : edges) {
      if (!Current(c)) continue;
      if (c.length2 > tear2_ || !Splittable(c.h) || s_.positions.size() >= sampleLimit_) {
        Tear(c.h);
        ++edits_.tears;
        continue;
      }
      const V3 mid = 0.5 * (s_.positions[size_t(c.a)] + s_.positions[size_t(c.b)]);
      V3 projected = mid;
      const bool ok = ProjectConverged(form_, projected, steps, tolerance_, settings_.spacing);
      const V3 moved = projected - mid;
      if (!ok || glm::dot(moved, moved) > 0.25 * c.length2) {
        Tear(c.h);
        ++edits_.tears;
        continue;
      }
      Split(c.h, projected);
    }
  }

  // The one-ring of v walking from the half-edge `start` leaving v: the triangles and the
  // neighbour each half-edge leads to. False at a boundary (or a fan too large to be sane).
  bool Ring(int start, std::vector<int>& tris, std::vector<int>& neighbours) const {
    tris.clear();
    neighbours.clear();
    int h = start;
    do {
      const int t = h / 3, e = h % 3;
      tris.push_back(t);
      neighbours.push_back(Vertex(3 * t + Next(e)));
      h = twins_[size_t(3 * t + Prev(e))];
      if (h < 0 || tris.size() > 256) return false;
    } while (h != start);
    return true;
  }

  // Whether the vertex that half-edge `start` leaves has more than three triangles around it
  // without a boundary among the first three: the walk Ring makes, cut short.
  bool MoreThanThreeAround(int start) const {
    int h = start;
    for (int k = 0; k < 3; ++k) {
      h = twins_[size_t(3 * (h / 3) + Prev(h % 3))];
      if (h < 0 || h == start) return false;
    }
    return true;
  }

  static bool Contains(const std::vector<int>& v, int x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  }

  static bool Distinct(std::vector<int>& v, std::vector<int>& scratch) {
    scratch = v;
    std::sort(scratch.begin(), scratch.end());
    return std::adjacent_find(scratch.begin(), scratch.end()) == scratch.end();
  }

  V3 Normal(const std::array<int, 3>& t, int replace, int with) const {
    const auto P = [&](int v) { return s_.positions[size_t(v == replace ? with : v)]; };
    return glm::cross(P(t[1]) - P(t[0]), P(t[2]) - P(t[0]));
  }

  // Replaces the edge of half-edge h (a → b in t1 = (a, b, c), b → a in t2 = (b, a, d)) by c–d:
  // (a, d, c) and (d, b, c). Not when c and d are already joined, a or b would keep only two
  // neighbours, the new edge would be long enough to split, or the quad is not convex seen along
  // its normal.
  bool Flip(int h) {
    const int twin = twins_[size_t(h)];
    if (twin < 0) return false;
    const int t1 = h / 3, e = h % 3, t2 = twin / 3, e2 = twin % 3;
    const int a = Vertex(h), b = Vertex(3 * t1 + Next(e)), c = Vertex(3 * t1 + Prev(e));
    const int d = Vertex(3 * t2 + Prev(e2));
    if (c == d) return false;
    double areas;
    if (!(DelaunayScore(h, twin, areas) < -kFlipMargin * areas)) return false;
    const auto P = [&](int v) { return s_.positions[size_t(v)]; };
    const V3 cd = P(d) - P(c);
    if (glm::dot(cd, cd) > split2_) return false;
    const V3 before = glm::cross(P(b) - P(a), P(c) - P(a)) + glm::cross(P(a) - P(b), P(d) - P(b));
    if (!(glm::dot(glm::cross(P(d) - P(a), P(c) - P(a)), before) > 0.0) ||
        !(glm::dot(glm::cross(P(b) - P(d), P(c) - P(d)), before) > 0.0))
      return false;
    if (!MoreThanThreeAround(h) || !MoreThanThreeAround(twin)) return false;
    if (!Ring(3 * t1 + Prev(e), scratchTris_, scratch_) || Contains(scratch_, d)) return false;
    const int outBc = twins_[size_t(3 * t1 + Next(e))], outCa = twins_[size_t(3 * t1 + Prev(e))];
    const int outAd = twins_[size_t(3 * t2 + Next(e2))], outDb = twins_[size_t(3 * t2 + Prev(e2))];
    s_.triangles[size_t(t1)] = {a, d, c};
    s_.triangles[size_t(t2)] = {d, b, c};
    Link(3 * t1 + 0, outAd);
    Link(3 * t1 + 1, 3 * t2 + 2);
    Link(3 * t1 + 2, outCa);
    Link(3 * t2 + 0, outDb);
    Link(3 * t2 + 1, outBc);
    TouchAround(t1);
    TouchAround(t2);
    ++edits_.flips;
    return true;
  }

  void FlipPasses(Candidates& c, int passes) {
    for (int pass = 0; pass < passes && !c.flips.empty(); ++pass) {
      SortCandidates(c.flips, false);  // worst first
      for (const EdgeCandidate& f : c.flips)
        if (Current(f)) Flip(f.h);
      c.flips.clear();
      ScanDirty(c);
    }
  }

  // Merges b into a along half-edge h (a → b): a keeps its position and coordinates, the two
  // triangles of the edge go, the others around b take a. Only between interior vertices, when
  // the neighbours common to a and b are exactly the edge's two opposite vertices (the link
  // condition: the mesh stays a manifold), c and d keep three neighbours, no triangle turns
  // over, and no edge of the result is long enough to be split again.
  bool Collapse(int h) {
    const int t1 = h / 3, e = h % 3, h2 = twins_[size_t(h)];
    if (h2 < 0) return false;
    const int t2 = h2 / 3, e2 = h2 % 3;
    const int a = Vertex(h), b = Vertex(3 * t1 + Next(e)), c = Vertex(3 * t1 + Prev(e));
    const int d = Vertex(3 * t2 + Prev(e2));
    if (c == d) return false;
    if (!Ring(3 * t1 + Next(e), ringTrisB_, ringB_) || !Ring(h, ringTrisA_, ringA_)) return false;
    if (!Distinct(ringA_, scratch_) || !Distinct(ringB_, scratch_)) return false;
    if (ringA_.size() + ringB_.size() < 7) return false;  // a would be left with two neighbours
    for (int x : ringB_)
      if (x != a && x != c && x != d && Contains(ringA_, x)) return false;
    if (!MoreThanThreeAround(3 * t1 + Prev(e)) || !MoreThanThreeAround(3 * t2 + Prev(e2)))
      return false;
    const V3 pa = s_.positions[size_t(a)];
    for (int x : ringB_) {
      const V3 dx = s_.positions[size_t(x)] - pa;
      if (x != a && glm::dot(dx, dx) > split2_) return false;
    }
    V3 reference(0.0);
    for (int t : ringTrisB_) reference += Normal(s_.triangles[size_t(t)], -1, -1);
    for (int t : ringTrisB_) {
      if (t == t1 || t == t2) continue;
      const V3 before = Normal(s_.triangles[size_t(t)], -1, -1);
      const V3 after = Normal(s_.triangles[size_t(t)], b, a);
      const V3 ref = glm::dot(before, before) > 1e-24 * Square(merge2_) ? before : reference;
      if (!(glm::dot(after, ref) > 0.0)) return false;
    }
    const int outBc = twins_[size_t(3 * t1 + Next(e))], outCa = twins_[size_t(3 * t1 + Prev(e))];
    const int outAd = twins_[size_t(3 * t2 + Next(e2))], outDb = twins_[size_t(3 * t2 + Prev(e2))];
    for (int out : {outBc, outCa, outAd, outDb})
      if (out < 0 || out / 3 == t1 || out / 3 == t2) return false;
    Link(outBc, outCa);
    Link(outAd, outDb);
    for (int t : ringTrisB_) {
      if (t == t1 || t == t2) continue;
      for (int& v : s_.triangles[size_t(t)])
        if (v == b) v = a;
    }
    for (int t : {t1, t2}) {
      for (int k = 0; k < 3; ++k) twins_[size_t(3 * t + k)] = -1;
      s_.triangles[size_t(t)] = {-1, -1, -1};
    }
    deaths_ += 3;
    dead_[size_t(b)] = 1;
    for (int t : ringTrisB_)
      if (t != t1 && t != t2) TouchAround(t);
    ++edits_.merges;
    return true;
  }

  void MergePass(const std::vector<EdgeCandidate>& edges) {
    for (const EdgeCandidate& c : edges) {
      if (!Current(c) || dead_[size_t(c.a)] || dead_[size_t(c.b)]) continue;
      // The lower index survives; the other way round if that one is refused.
      const int twin = twins_[size_t(c.h)];
      if (twin < 0) continue;
      const int first = c.a < c.b ? c.h : twin, second = c.a < c.b ? twin : c.h;
      if (!Collapse(first)) Collapse(second);
    }
  }

  // Samples in no triangle, in index order, are dropped while another sample that stays lies
  // within the merge distance: a tear leaves them behind, and they would otherwise pile up.
  void DropCrowdedLoose() {
    const size_t n = s_.positions.size();
    std::vector<char> used(n, 0);
    for (const auto& t : s_.triangles)
      if (t[0] >= 0)
        for (int v : t) used[size_t(v)] = 1;
    std::vector<int> loose;
    for (size_t i = 0; i < n; ++i)
      if (!used[i] && !dead_[i]) loose.push_back(int(i));
    hasLoose_ = !loose.empty();
    if (loose.empty()) return;
    const double r = settings_.mergeRatio * settings_.spacing;
    const auto Key = [&](V3 p, long long dx, long long dy, long long dz) {
      const V3 c = glm::floor(p / r);
      return Mix(std::uint64_t((long long)c.x + dx) * 0x9e3779b97f4a7c15ULL ^
                 Mix(std::uint64_t((long long)c.y + dy) * 0xc2b2ae3d27d4eb4fULL ^
                     std::uint64_t((long long)c.z + dz)));
    };
    // The cells within one of each loose sample's, with the loose samples near them.
    std::unordered_map<std::uint64_t, std::vector<size_t>> near;
    for (size_t k = 0; k < loose.size(); ++k)
      for (long long dz = -1; dz <= 1; ++dz)
        for (long long dy = -1; dy <= 1; ++dy)
          for (long long dx = -1; dx <= 1; ++dx)
            near[Key(s_.positions[size_t(loose[k])], dx, dy, dz)].push_back(k);
    std::vector<std::vector<int>> crowders(loose.size());
    for (size_t j = 0; j < n; ++j) {
      if (dead_[j]) continue;
      const auto it = near.find(Key(s_.positions[j], 0, 0, 0));
      if (it == near.end()) continue;
      for (size_t k : it->second) {
        const size_t l = size_t(loose[k]);
        const V3 d = s_.positions[j] - s_.positions[l];
        if (l != j && glm::dot(d, d) < r * r) crowders[k].push_back(int(j));
      }
    }
    for (size_t k = 0; k < loose.size(); ++k)
      for (int j : crowders[k])
        if (!dead_[size_t(j)]) {
          dead_[size_t(loose[k])] = 1;
          ++deaths_;
          ++edits_.dropped;
          break;
        }
  }

  // Removes dead samples and triangles, keeping the order of the rest. The samples' arrays are
  // one piece of work, the triangles (moved into the spare arrays, then swapped in) pieces of
  // kCompactPiece more, taken by whichever thread is free when there are threads for it.
  void Compact() {
    const size_t n = s_.positions.size();
    std::vector<int>& newIndex = newIndex_;
    newIndex.assign(n, -1);
    int kept = 0;
    for (size_t i = 0; i < n; ++i)
      if (!dead_[i]) newIndex[i] = kept++;
    const size_t tn = s_.triangles.size();
    std::vector<int>& newTriangle = newTriangle_;
    newTriangle.assign(tn, -1);
    int keptTriangles = 0;
    for (size_t t = 0; t < tn; ++t)
      if (s_.triangles[t][0] >= 0) newTriangle[t] = keptTriangles++;
    spareTriangles_.resize(size_t(keptTriangles));
    spareTwins_.resize(3 * size_t(keptTriangles));
    std::vector<char>& used = used_;
    used.assign(size_t(kept), 0);

    const auto MoveSamples = [&] {
      if (size_t(kept) == n) return;
      const auto Keep = [&](auto& v) {
        for (size_t i = 0; i < n; ++i)
          if (newIndex[i] >= 0) v[size_t(newIndex[i])] = v[i];
        v.resize(size_t(kept));
      };
      Keep(s_.positions);
      Keep(s_.uvs);
      Keep(s_.charts);
      Keep(s_.rest);
      Keep(s_.velocity);
    };
    const auto MoveTriangles = [&](size_t begin, size_t end) {
      for (size_t t = begin; t < end; ++t) {
        const int nt = newTriangle[t];
        if (nt < 0) continue;
        std::array<int, 3> tri = s_.triangles[t];
        for (int& v : tri) {
          v = newIndex[size_t(v)];
          // Pieces on other threads may mark the same sample: each writes the same 1.
          std::atomic_ref<char>(used[size_t(v)]).store(1, std::memory_order_relaxed);
        }
        spareTriangles_[size_t(nt)] = tri;
        for (int e = 0; e < 3; ++e) {
          const int twin = twins_[3 * t + size_t(e)];
          const int other = twin < 0 ? -1 : newTriangle[size_t(twin / 3)];
          spareTwins_[3 * size_t(nt) + size_t(e)] = other < 0 ? -1 : 3 * other + twin % 3;
        }
      }
    };
    const size_t trianglePieces = (tn + kCompactPiece - 1) / kCompactPiece;
    SharedPieces(ThreadCount(settings_.threads, n, 16384), trianglePieces + 1, 1,
                 [&](size_t piece, size_t, size_t) {
                   if (piece == 0) return MoveSamples();
                   const size_t begin = (piece - 1) * kCompactPiece;
                   MoveTriangles(begin, Min(tn, begin + kCompactPiece));
                 });
    s_.triangles.swap(spareTriangles_);
    twins_.swap(spareTwins_);
    hasLoose_ = std::find(used.begin(), used.end(), 0) != used.end();
  }

  SampleSet& s_;
  std::vector<int>& twins_;
  const Form form_;
  const AdvectionSettings& settings_;
  double tolerance_;
  size_t sampleLimit_;
  double split2_, tear2_, merge2_;
  bool hasLoose_;
  bool tore_ = false;
  MeshEdits edits_;
  long long deaths_ = 0;  // samples and triangles waiting for Compact
  // Buffers kept by the Advection from frame to frame (a frame allocates nothing new).
  std::vector<char>& dead_;       // per sample
  std::vector<char>& dirtyMark_;  // per triangle: listed in dirty_
  std::vector<int>& dirty_;
  std::vector<int>&newIndex_, &newTriangle_;  // Compact's
  std::vector<char>& used_;
  std::vector<std::array<int, 3>>& spareTriangles_;
  std::vector<int>& spareTwins_;
  std::vector<int> ringA_, ringB_, ringTrisA_, ringTrisB_, scratch_, scratchTris_;
};

// Newton from a sample moved by a frame's fields gets there in one or two steps; the seed goes to
// kSeedTolerance so that its samples are within the tolerance of any later frame that does not
// move them.
constexpr double kTolerance = 1e-10, kSeedTolerance = 1e-12;

double Tolerance(const AdvectionFrame& f, double seedSize) {
  return kTolerance * BoxSize(f.bounds, seedSize);
}

}  // namespace

// --- Advection -----------------------------------------------------------------------------------

Advection::Advection(const AdvectionFrame& first, const ChartSpec& spec,
                     const AdvectionSettings& settings)
    : previous_(first), settings_(settings) {
  ValidateSettings(settings);
  ValidateFrame(first);
  if (first.bounds.Empty()) throw ValueError("advection: empty bounds");
  seedSize_ = BoxSize(first.bounds, 1.0);
  // A margin keeps the surface strictly inside the grid, so the polygonized pieces are closed.
  Box<double> box = first.bounds;
  const V3 margin(0.5 * settings.spacing + 1e-6 * seedSize_);
  box.lo -= margin;
  box.hi += margin;
  const Form form = Prepare(first);
  const auto value = [&](V3 p) {
    V3 g;
    return ValueAndGradient(form, p, g);
  };
  TriangleMesh mesh = Polygonize(value, box, settings.spacing);
  if (mesh.vertices.empty())
    throw ValueError("advection: the surface has no vertex at spacing " +
                     std::to_string(settings.spacing));
  const double tolerance = kSeedTolerance * seedSize_;
  for (V3& v : mesh.vertices) SeedProject(form, v, tolerance, settings.spacing);

  // Connected pieces by shared vertices, numbered in the order of their first vertex.
  const size_t n = mesh.vertices.size();
  std::vector<int> parent(n);
  for (size_t i = 0; i < n; ++i) parent[i] = int(i);
  const auto Find = [&](int v) {
    while (parent[size_t(v)] != v) v = parent[size_t(v)] = parent[size_t(parent[size_t(v)])];
    return v;
  };
  for (const auto& t : mesh.triangles)
    for (int e = 1; e < 3; ++e) {
      const int r0 = Find(t[0]), r1 = Find(t[e]);
      if (r0 != r1) parent[size_t(Max(r0, r1))] = Min(r0, r1);
    }
  std::vector<int> pieceOfRoot(n, -1);
  std::vector<int> piece(n);
  std::vector<V3> centroid;
  std::vector<int> count;
  for (size_t i = 0; i < n; ++i) {
    const int root = Find(int(i));
    if (pieceOfRoot[size_t(root)] < 0) {
      pieceOfRoot[size_t(root)] = int(centroid.size());
      centroid.push_back(V3(0.0));
      count.push_back(0);
    }
    piece[i] = pieceOfRoot[size_t(root)];
    centroid[size_t(piece[i])] += spec.frame(mesh.vertices[i]);
    ++count[size_t(piece[i])];
  }
  for (size_t c = 0; c < centroid.size(); ++c)
    samples_.chartList.push_back(MakeChart(spec, centroid[c] / double(count[c])));

  samples_.positions = std::move(mesh.vertices);
  samples_.charts = std::move(piece);
  samples_.triangles = std::move(mesh.triangles);
  const auto ResetAttributes = [&] {
    const size_t m = samples_.positions.size();
    samples_.uvs.resize(m);
    for (size_t i = 0; i < m; ++i)
      samples_.uvs[i] =
          ChartUv(samples_.chartList[size_t(samples_.charts[i])], samples_.positions[i]);
    samples_.rest = samples_.positions;
    samples_.velocity.assign(m, V3(0.0));
  };
  ResetAttributes();
  twins_ = HalfEdgeTwins(samples_.triangles);
  // To a fixed point with the seeding's merges, then with Step's, so that the first frame that
  // does not move anything changes nothing.
  for (const double mergeRatio : {settings.seedMergeRatio, settings.mergeRatio})
    for (int round = 0; round < 16 && MaintainMesh(first, 64, mergeRatio); ++round) {
    }
  // Every sample is still where it was seeded or a projected midpoint: give each its own chart
  // coordinates rather than averages.
  ResetAttributes();
  lastEdits_ = {};
  sampleLimit_ = size_t(Min(settings.maxGrowth * double(samples_.positions.size()), 1e18));
}

bool Advection::MaintainMesh(const AdvectionFrame& frame, int passes, double mergeRatio) {
  const EditBufferRefs buffers{buffers_.dead,           buffers_.dirtyMark, buffers_.used,
                               buffers_.dirty,          buffers_.newIndex,  buffers_.newTriangle,
                               buffers_.spareTriangles, buffers_.spareTwins};
  const size_t limit = sampleLimit_ > 0 ? sampleLimit_ : std::numeric_limits<size_t>::max();
  AdvectionSettings settings = settings_;
  settings.mergeRatio = mergeRatio;
  MeshEditor editor(samples_, twins_, buffers, frame, settings, Tolerance(frame, seedSize_), limit,
                    hasLoose_);
  const bool changed = editor.Run(passes);
  hasLoose_ = editor.HasLoose();
  lastEdits_ = editor.Edits();
  return changed;
}

void Advection::MoveSamples(const AdvectionFrame& next) {
  MotionContext m;
  m.previous = Prepare(previous_);
  m.next = Prepare(next);
  const size_t components = next.placements.size();
  m.carries.resize(components);
  if (previous_.placements.size() == components)
    for (size_t c = 0; c < components; ++c) {
      m.carries[c] = CarryBetween(previous_.placements[c], next.placements[c]);
      m.anyCarry |= m.carries[c].moves;
    }
  // Stick weights and the jitter's normal come from the previous frame's perturbations; with a
  // different count the correspondence is gone, and the samples follow nothing but the fields.
  if (previous_.perturbations.size() + 1 != components) {
    m.carries.assign(previous_.perturbations.size() + 1, Carry{});
    m.anyCarry = false;
  }
  constexpr double kRadians = std::numbers::pi / 180.0;
  for (const FieldParams& p : next.fields) {
    PreparedField f{};
    f.kind = p.kind;
    f.weight = p.weight;
    switch (p.kind) {
      case FieldKind::Stick:
        break;
      case FieldKind::Twist:
        f.center = p.center;
        f.axis = glm::normalize(p.axis);
        f.radiansPerUnit = p.rate * kRadians;
        break;
      case FieldKind::Elastic:
        f.stiffness = p.stiffness;
        f.damping = p.damping;
        m.elastic = true;
        break;
      case FieldKind::Jitter:
        if (p.amplitude == 0.0 || p.weight == 0.0) continue;
        f.amplitude = p.amplitude;
        f.invScale = 1.0 / p.scale;
        f.seedKey = Mix(p.seed ^ 0x6a09e667f3bcc909ULL);
        f.gradients = nullptr;  // set below, once the tables stop moving
        m.gradients.push_back(GradientsAt(double(frames_) * p.speed, f.seedKey));
        m.jitter = true;
        break;
    }
    m.fields.push_back(f);
  }
  for (size_t k = 0, j = 0; k < m.fields.size(); ++k)
    if (m.fields[k].kind == FieldKind::Jitter) m.fields[k].gradients = &m.gradients[j++];
  m.steps = settings_.projectionSteps;
  m.tolerance = Tolerance(next, seedSize_);
  m.maxStep = settings_.spacing;

  // Each sample's result is its own: the pieces only decide who computes it.
  const size_t n = samples_.positions.size();
  SharedPieces(ThreadCount(settings_.threads, n, 256), n, kMovePiece,
               [&](size_t, size_t begin, size_t end) { MoveRange(m, samples_, begin, end); });
}

void Advection::Step(const AdvectionFrame& next) {
  ValidateFrame(next);
  MoveSamples(next);
  MaintainMesh(next, 8, settings_.mergeRatio);
  previous_ = next;
  ++frames_;
}

double SurfaceDistance(const AdvectionFrame& frame, Vec3<double> x) {
  const FreeFormView<double> view = View(frame);
  const double length = glm::length(FreeFormGradient(view, x));
  if (!(length > 0.0)) return Infinity<double>();
  return Abs(FreeFormValue(view, x)) / length;
}

Vec2<double> MidpointUv(Vec2<double> a, Vec2<double> b, double uPeriod) {
  Vec2<double> m(0.5 * (a.x + Unwrap(b.x, a.x, uPeriod)), 0.5 * (a.y + b.y));
  if (uPeriod > 0.0) {
    m.x -= uPeriod * std::floor(m.x / uPeriod);
    if (m.x >= uPeriod) m.x = 0.0;  // a tiny negative u rounds up to the period itself
  }
  return m;
}

TextureMesh ToTextureMesh(const SampleSet& samples, const std::vector<int>& twins,
                          const Affine& worldFromLocal, double spacing) {
  TextureMesh mesh;
  mesh.positions.reserve(samples.positions.size());
  for (const V3& p : samples.positions) mesh.positions.push_back(worldFromLocal(p));
  mesh.uvs = samples.uvs;
  mesh.charts = samples.charts;
  mesh.triangles = samples.triangles;
  if (twins.size() == 3 * samples.triangles.size()) mesh.twins = twins;
  for (const Chart& c : samples.chartList) mesh.uPeriods.push_back(c.UPeriod());
  mesh.spacing = spacing * std::cbrt(Abs(glm::determinant(worldFromLocal.linear)));
  return mesh;
}

}  // namespace fm
