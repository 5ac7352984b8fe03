#include "core/texture_lookup.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace fm {
namespace {

// Grid cells at most: beyond it the cells grow (a 2^20-cell grid costs 8 MB of offsets).
constexpr double kMaxCells = double(1 << 20);

// Pieces of the triangles whose cell overlaps a parallel build tests at once: a few per thread,
// so that unequal pieces even out.
constexpr std::size_t kBuildPieces = 32;
// The rasterisation tests every pixel of a triangle's bounds, row by row, when they span fewer
// columns than this: fewer operations than finding each row's span first.
constexpr int kNarrowColumns = 8;
// The walks of the pixels the rasterisation leaves: at most this many steps toward a hit point.
constexpr int kWalkSteps = 64;
// Triangles at most each way round a vertex when the walk looks about where it stopped.
constexpr int kFan = 8;
// What a triangle's record in the pixels' lookup holds: not made yet, being made by a walk, made
// for an intact triangle, or found not intact.
constexpr unsigned char kRecordNone = 0, kRecordMaking = 1, kRecordIntact = 2, kRecordBroken = 3;
// Point queries up to this many are each tested against the triangles the marks leave.
constexpr std::size_t kFewPoints = 64;

// Vertex normals within about 73° of the query's (face normals within 60°, kTriangleAgreement):
// the guards that keep the far side of a thin sheet from lending its coordinates.
constexpr double kVertexAgreement = 0.3;

// Four floats in one register, GCC's and Clang's vector extension: the arithmetic is lane by lane,
// rounded as the scalar expression would be.
typedef float Float4 __attribute__((vector_size(16)));
typedef double Double2 __attribute__((vector_size(16)));
typedef std::int64_t Long2 __attribute__((vector_size(16)));
typedef std::int32_t Int4 __attribute__((vector_size(16)));
constexpr Int4 kAbsFirst = {0x7fffffff, -1, -1, -1};  // the bits of |x| in the first lane only

Float4 Load(const float (&lanes)[4]) {
  Float4 v;
  std::memcpy(&v, lanes, sizeof v);
  return v;
}

void Store(float (&lanes)[4], Float4 v) { std::memcpy(lanes, &v, sizeof v); }

Float4 Broadcast(float x) { return Float4{x, x, x, x}; }

// Lane by lane a < b ? b : a, as Max: b where a is NaN.
Float4 Max4(Float4 a, Float4 b) { return a < b ? b : a; }

// The float planes' values at x' (x, y, z in every lane), each lane rounding as its scalar
// expression would: the height in the first lane, the distances beyond the edges in the others.
// Less the slack they are at most the exact ones; one below 0, or unknown (NaN), bounds nothing:
// 0.
Float4 PlaneDistances(const float (&dx)[4], const float (&dy)[4], const float (&dz)[4],
                      const float (&at)[4], Float4 x, Float4 y, Float4 z, Float4 slack) {
  const Float4 value = Load(dx) * x + Load(dy) * y + Load(dz) * z + Load(at);
  return Max4(Float4{}, Float4(Int4(value) & kAbsFirst) - slack);
}

bool Finite(Vec3<double> v) { return IsFinite(v.x) && IsFinite(v.y) && IsFinite(v.z); }

// Whether vertex v of the mesh can carry coordinates: finite, with a uv and a chart.
bool Usable(const TextureMesh& mesh, std::size_t v) {
  return Finite(mesh.positions[v]) && v < mesh.uvs.size() && v < mesh.charts.size();
}

// Barycentric coordinates of the point of triangle abc nearest to p (Ericson, Real-Time
// Collision Detection §5.1.5): by Voronoi region, vertices, then edges, then the face.
Vec3<double> ClosestBarycentric(Vec3<double> p, Vec3<double> a, Vec3<double> b, Vec3<double> c) {
  const Vec3<double> ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
  const Vec3<double> bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double s = d1 / (d1 - d3);
    return {1.0 - s, s, 0.0};
  }
  const Vec3<double> cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double s = d2 / (d2 - d6);
    return {1.0 - s, 0.0, s};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0, 1.0 - s, s};
  }
  const double inv = 1.0 / (va + vb + vc);
  const double s = vb * inv, t = vc * inv;
  return {1.0 - s - t, s, t};
}

// The spacing to index by: the mesh's, else the mean edge length of its triangles, else the box
// over the square root of the vertex count.
double SpacingOf(const TextureMesh& mesh, const std::vector<char>& usable, Vec3<double> lo,
                 Vec3<double> hi, int usableCount) {
  if (mesh.spacing > 0.0 && IsFinite(mesh.spacing)) return mesh.spacing;
  double sum = 0.0;
  long long edges = 0;
  const int n = int(mesh.positions.size());
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      if (a < 0 || a >= n || b < 0 || b >= n || !usable[a] || !usable[b]) continue;
      sum += glm::length(mesh.positions[b] - mesh.positions[a]);
      ++edges;
    }
  }
  if (edges > 0 && sum > 0.0 && IsFinite(sum)) return sum / double(edges);
  const double s = glm::length(hi - lo) / std::sqrt(double(std::max(usableCount, 1)));
  return s > 0.0 && IsFinite(s) ? s : 1.0;
}

}  // namespace

void UvLookup::Grid::Fit(Vec3<double> lo, Vec3<double> hi, double cellSize) {
  origin = lo;
  cell = cellSize;
  const Vec3<double> extent = hi - lo;
  for (;;) {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) total *= std::max(1.0, std::ceil(extent[a] / cell));
    if (total <= kMaxCells) break;
    cell *= 1.01 * std::cbrt(total / kMaxCells);
  }
  for (int a = 0; a < 3; ++a) dims[a] = std::max(1, int(std::ceil(extent[a] / cell)));
}

UvLookup::CellRange UvLookup::Grid::Cells(Vec3<double> lo, Vec3<double> hi, int split) const {
  CellRange r;
  const double perCell = split / cell;
  for (int a = 0; a < 3; ++a) {
    const double last = double(dims[a] * split - 1);
    const double l = std::floor((lo[a] - origin[a]) * perCell);
    const double h = std::floor((hi[a] - origin[a]) * perCell);
    if (!(h >= 0.0 && l <= last)) {  // outside the grid, or NaN
      r.lo[0] = 1;
      r.hi[0] = 0;
      return r;
    }
    r.lo[a] = int(std::max(l, 0.0));
    r.hi[a] = int(std::min(h, last));
  }
  return r;
}

UvLookup::CellRange UvLookup::Grid::CellOf(Vec3<double> p, int split) const {
  // floor(x) ≥ 0 exactly when x ≥ 0, floor(x) ≤ last when x < last + 1, and then it is x
  // truncated.
  CellRange r;
  const double perCell = split / cell;
  for (int a = 0; a < 3; ++a) {
    const double at = (p[a] - origin[a]) * perCell;
    if (!(at >= 0.0 && at < double(dims[a] * split))) {  // outside the grid, or NaN
      r.lo[0] = 1;
      r.hi[0] = 0;
      return r;
    }
    r.lo[a] = r.hi[a] = int(at);
  }
  return r;
}

// Counting sort of (cell, item) pairs: count per cell, prefix sums, place; items stay in index
// order within a cell. `visit(place)` calls place(cell) for every pair.
template <class Visit>
void FillCells(std::size_t cells, std::vector<int>& start, std::vector<int>& items,
               const Visit& visit) {
  start.assign(cells + 1, 0);
  visit([&](std::size_t k, int) { ++start[k + 1]; });
  for (std::size_t k = 0; k < cells; ++k) start[k + 1] += start[k];
  items.resize(std::size_t(start[cells]));
  visit([&](std::size_t k, int item) { items[std::size_t(start[k]++)] = item; });
  // Placing advanced each start to the next cell's: shift back.
  for (std::size_t k = cells; k > 0; --k) start[k] = start[k - 1];
  start[0] = 0;
}

namespace {

// How many pieces a build splits `count` items into: a few per thread when it has threads.
int PieceCount(const ParallelFor& parallel, std::size_t count) {
  return parallel ? int(std::clamp<std::size_t>(count, 1, kBuildPieces)) : 1;
}

// Calls work(piece, first, last) for the `pieces` runs of consecutive items of [0, count), on
// the caller's threads when there is more than one.
template <class Work>
void RunPieces(const ParallelFor& parallel, int pieces, std::size_t count, const Work& work) {
  auto run = [&](int piece) {
    work(piece, count * std::size_t(piece) / std::size_t(pieces),
         count * std::size_t(piece + 1) / std::size_t(pieces));
  };
  if (pieces > 1) {
    parallel(pieces, run);
  } else {
    run(0);
  }
}

}  // namespace

void UvLookup::Build(const TextureMesh& mesh) {
  Build(mesh, Vec3<double>(-Infinity<double>()), Vec3<double>(Infinity<double>()));
}

void UvLookup::Build(const TextureMesh& mesh, Vec3<double> queryLo, Vec3<double> queryHi,
                     const ParallelFor& parallel) {
  BuildNear(mesh, queryLo, queryHi, nullptr, parallel);
}

void UvLookup::Build(const TextureMesh& mesh, const std::vector<Vec3<double>>& queries,
                     const ParallelFor& parallel) {
  // The box of the finite points; without one, an empty box (a finite one no query is in).
  Vec3<double> lo(Infinity<double>()), hi(-Infinity<double>());
  for (const Vec3<double>& p : queries)
    if (Finite(p)) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  if (!(lo.x <= hi.x)) lo = hi = Vec3<double>(0.0);
  BuildNear(mesh, lo, hi, &queries, parallel);
}

bool UvLookup::NearQueries(const std::array<int, 3>& t) const {
  const int n = int(mesh_->positions.size());
  for (int k = 0; k < 3; ++k)
    if (t[k] < 0 || t[k] >= n || !usable_[std::size_t(t[k])]) return false;
  // The box of its corners' vertex cells: the fine cells the build would give it (its box grown
  // by near_) lie in it or a cell beside it, which the marks' margin covers.
  const std::array<int, 3>&a = vertexCell_[std::size_t(t[0])], &b = vertexCell_[std::size_t(t[1])],
                        &c = vertexCell_[std::size_t(t[2])];
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min(a[k], std::min(b[k], c[k]));
    hi[k] = std::max(a[k], std::max(b[k], c[k]));
  }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x)
        if (nearQuery_[vertexGrid_.Index(x, y, z)]) return true;
  return false;
}

void UvLookup::BuildNear(const TextureMesh& mesh, Vec3<double> queryLo, Vec3<double> queryHi,
                         const std::vector<Vec3<double>>* queries, const ParallelFor& parallel) {
  mesh_ = &mesh;
  Vec3<double> lo, hi;
  const int usableCount = MarkUsable(lo, hi);
  triangles_.clear();
  planes_.clear();
  triangleUvs_.clear();
  ranges_.clear();
  keptTriangles_.clear();
  vertexNormals_.assign(mesh.positions.size(), Vec3<double>(0.0));
  triangleCells_.items.clear();
  vertexGrid_.items.clear();
  std::fill(request_, request_ + 4, 0);  // no pixel: every AtPixel is outside
  if (usableCount == 0) return;

  const double spacing = SpacingOf(mesh, usable_, lo, hi, usableCount);
  reach_ = 1.5 * spacing;
  radius_ = 2.0 * spacing;
  vertexGrid_.Fit(lo - Vec3<double>(radius_), hi + Vec3<double>(radius_), 2.0 * spacing);
  near_ = 0.2 * vertexGrid_.cell / kSplit;  // a tenth of the spacing unless the grid had to grow
  nearLimit_ = FloatLimit(near_ * near_);
  // At looks in the fine cells meeting p ± (limit − near_), limit ≤ reach_; Cells is monotone in
  // its bounds, so those of every p in the query box lie in these (a cell more each side spares
  // the argument any rounding).
  const Vec3<double> grow(reach_ - near_);
  const bool bounded =
      IsFinite(queryLo.x + queryLo.y + queryLo.z + queryHi.x + queryHi.y + queryHi.z);
  if (bounded) {
    window_ = vertexGrid_.Cells(queryLo - grow, queryHi + grow, kSplit);
  } else {  // no box: every fine cell (Cells would convert infinities to cell indices)
    for (int a = 0; a < 3; ++a) {
      window_.lo[a] = 0;
      window_.hi[a] = vertexGrid_.dims[a] * kSplit - 1;
    }
  }
  if (bounded && !window_.Empty()) {
    for (int a = 0; a < 3; ++a) {
      window_.lo[a] = std::max(window_.lo[a] - 1, 0);
      window_.hi[a] = std::min(window_.hi[a] + 1, vertexGrid_.dims[a] * kSplit - 1);
    }
  }

  // With point queries, the vertex cells about them. A query at p reads the fine cells within
  // reach_ − near_ of p and a fine cell more (as the window), and the vertices within radius_ of
  // p with their normals, which sum the triangles at them. A triangle with a fine cell that a
  // query reads has a corner's vertex cell within a cell of it, and one at such a vertex has
  // that vertex's cell: marked when the marks reach a cell and a half beyond both. A triangle
  // with no marked corner cell is read by no query, and neither is a fine cell in a vertex cell
  // not marked: both are left out, and what the queries read is the same without them.
  if (queries) {
    vertexCell_.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      if (!usable_[v]) continue;
      const CellRange r = vertexGrid_.CellOf(mesh.positions[v]);
      vertexCell_[v] = {r.lo[0], r.lo[1], r.lo[2]};  // in the grid: it was fitted about them
    }
    nearQuery_.assign(vertexGrid_.Count(), 0);
    const Vec3<double> grow(Max(reach_, radius_) + 1.5 * vertexGrid_.cell);
    for (const Vec3<double>& p : *queries) {
      if (!Finite(p)) continue;
      const CellRange r = vertexGrid_.Cells(p - grow, p + grow);
      if (r.Empty()) continue;
      for (int z = r.lo[2]; z <= r.hi[2]; ++z)
        for (int y = r.lo[1]; y <= r.hi[1]; ++y)
          std::fill_n(nearQuery_.begin() + std::ptrdiff_t(vertexGrid_.Index(r.lo[0], y, z)),
                      r.hi[0] - r.lo[0] + 1, char(1));
    }
    // Which triangles they may read, in pieces that may run at once. The marks' cells are wide;
    // when the points are few, a triangle must also have its box within `within` of one of
    // them. A fine cell a query reads lies within reach_ − near_ of it, one listing the triangle
    // within near_ of its box, so that the two are within reach_ and a fine cell (a second for
    // rounding); a vertex whose normal it reads is in the triangle's box and within radius_.
    const bool exact = queries->size() <= kFewPoints;
    std::vector<Vec3<double>> few;
    if (exact)
      for (const Vec3<double>& p : *queries)
        if (Finite(p)) few.push_back(p);
    const double within = Max(reach_, radius_) + 2.0 * vertexGrid_.cell / kSplit;
    auto reaches = [&](const std::array<int, 3>& t) {
      const Vec3<double> a = mesh.positions[std::size_t(t[0])],
                         b = mesh.positions[std::size_t(t[1])],
                         c = mesh.positions[std::size_t(t[2])];
      const Vec3<double> lo = glm::min(a, glm::min(b, c)) - Vec3<double>(within),
                         hi = glm::max(a, glm::max(b, c)) + Vec3<double>(within);
      for (const Vec3<double>& p : few)
        if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z)
          return true;
      return false;
    };
    nearTriangle_.resize(mesh.triangles.size());
    RunPieces(parallel, PieceCount(parallel, mesh.triangles.size()), mesh.triangles.size(),
              [&](int, std::size_t first, std::size_t last) {
                for (std::size_t t = first; t < last; ++t) {
                  const std::array<int, 3>& tri = mesh.triangles[t];
                  nearTriangle_[t] = NearQueries(tri) && (!exact || reaches(tri));
                }
              });
  }

  // Intact triangles and the area-weighted vertex normals they give, in the mesh's order; then
  // what the queries read of the triangles they may find, in pieces that may run at once.
  for (int index = 0; index < int(mesh.triangles.size()); ++index) {
    if (queries && !nearTriangle_[std::size_t(index)]) continue;
    Vec3<double> cross;  // twice the area, outward
    if (!Intact(index, cross)) continue;
    const auto& t = mesh.triangles[std::size_t(index)];
    const Vec3<double> a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    for (int k = 0; k < 3; ++k) vertexNormals_[t[k]] += cross;
    // Its fine cells, those of its box grown by near_ that queries in the box visit; a triangle
    // in none of them is never a candidate, and the lists of the others are the same without it.
    CellRange r = vertexGrid_.Cells(glm::min(a, glm::min(b, c)) - Vec3<double>(near_),
                                    glm::max(a, glm::max(b, c)) + Vec3<double>(near_), kSplit);
    for (int k = 0; k < 3 && !r.Empty(); ++k) {
      r.lo[k] = std::max(r.lo[k], window_.lo[k]);
      r.hi[k] = std::min(r.hi[k], window_.hi[k]);
      if (r.lo[k] > r.hi[k] || window_.Empty()) r = CellRange{{1, 0, 0}, {0, 0, 0}};
    }
    if (r.Empty()) continue;
    ranges_.push_back(r);
    keptTriangles_.push_back(index);
  }
  FillRecords(parallel);
  for (Vec3<double>& m : vertexNormals_) {
    const double length = glm::length(m);
    m = length > 0.0 && IsFinite(length) ? m / length : Vec3<double>(0.0);
  }
  FillVertices();
  FillTriangles(parallel, queries != nullptr);
}

int UvLookup::MarkUsable(Vec3<double>& lo, Vec3<double>& hi) {
  const TextureMesh& mesh = *mesh_;
  const int n = int(mesh.positions.size());
  usable_.assign(mesh.positions.size(), 0);
  lo = Vec3<double>(Infinity<double>());
  hi = Vec3<double>(-Infinity<double>());
  int usableCount = 0;
  for (int v = 0; v < n; ++v) {
    if (!Usable(mesh, std::size_t(v))) continue;
    usable_[v] = 1;
    ++usableCount;
    lo = glm::min(lo, mesh.positions[v]);
    hi = glm::max(hi, mesh.positions[v]);
  }
  return usableCount;
}

bool UvLookup::Intact(int index, Vec3<double>& cross) const {
  const TextureMesh& mesh = *mesh_;
  const int n = int(mesh.positions.size());
  const auto& t = mesh.triangles[std::size_t(index)];
  bool valid = true;
  for (int k = 0; k < 3; ++k) valid = valid && t[k] >= 0 && t[k] < n && usable_[t[k]];
  return valid && OneChartNotFlat(t, cross);
}

bool UvLookup::OneChartNotFlat(const std::array<int, 3>& t, Vec3<double>& cross) const {
  const TextureMesh& mesh = *mesh_;
  if (!OneChart(t)) return false;
  const Vec3<double> a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
  cross = glm::cross(b - a, c - a);
  const double n2 = glm::dot(cross, cross);
  return n2 > 0.0 && IsFinite(n2);
}

void UvLookup::FillRecord(int index, Vec3<double> cross, Triangle& tri, TriangleUv& uv) const {
  const TextureMesh& mesh = *mesh_;
  const auto& t = mesh.triangles[std::size_t(index)];
  const Vec3<double> a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
  const double n2 = glm::dot(cross, cross);
  // The gradients of the barycentric coordinates: (e2 × N, N × e1) / |N|², N = e1 × e2 (by
  // reciprocals: two divisions a record rather than nine).
  const double inverse = 1.0 / n2;
  tri.a = a;
  tri.normal = cross * (1.0 / std::sqrt(n2));
  tri.g1 = glm::cross(c - a, cross) * inverse;
  tri.g2 = glm::cross(cross, b - a) * inverse;
  for (int k = 0; k < 3; ++k) uv.v[k] = t[k];
  uv.chart = mesh.charts[std::size_t(t[0])];
  uv.period = Period(uv.chart);
  uv.ua = mesh.uvs[std::size_t(t[0])];
  const Vec2<double> ub = mesh.uvs[std::size_t(t[1])], uc = mesh.uvs[std::size_t(t[2])];
  uv.db = {Unwrap(ub.x, uv.ua.x, uv.period) - uv.ua.x, ub.y - uv.ua.y};
  uv.dc = {Unwrap(uc.x, uv.ua.x, uv.period) - uv.ua.x, uc.y - uv.ua.y};
}

void UvLookup::FillRecords(const ParallelFor& parallel) {
  const TextureMesh& mesh = *mesh_;
  const std::size_t kept = keptTriangles_.size();
  triangles_.resize(kept);
  planes_.resize(kept);
  triangleUvs_.resize(kept);
  const int pieces = PieceCount(parallel, kept);
  // Per piece, the most of planeReach_ and of the heights' ratio, the most 1 − l_y − l_z can
  // magnify the rounding of l_y, l_z: maxima, the same whichever piece found them.
  std::vector<double> reaches(std::size_t(pieces), 0.0), ratios(std::size_t(pieces), 0.0);
  RunPieces(parallel, pieces, kept, [&](int piece, std::size_t first, std::size_t last) {
    double reach = 0.0, ratio = 0.0;  // kept apart until the end: neighbours share cache lines
    for (std::size_t i = first; i < last; ++i) {
      Triangle& tri = triangles_[i];
      const auto& t = mesh.triangles[std::size_t(keptTriangles_[i])];
      const Vec3<double> a = mesh.positions[t[0]];
      FillRecord(keptTriangles_[i], glm::cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a),
                 tri, triangleUvs_[i]);
      tri.heights[0] = 1.0 / glm::length(tri.g1 + tri.g2);
      tri.heights[1] = 1.0 / glm::length(tri.g1);
      tri.heights[2] = 1.0 / glm::length(tri.g2);
      const Vec3<double> fromOrigin = vertexGrid_.origin - a;
      const Vec3<double> gradients[4] = {tri.normal, (tri.g1 + tri.g2) * tri.heights[0],
                                         -tri.g1 * tri.heights[1], -tri.g2 * tri.heights[2]};
      const double at[4] = {glm::dot(tri.normal, fromOrigin),
                            tri.heights[0] * (glm::dot(tri.g1 + tri.g2, fromOrigin) - 1.0),
                            -tri.heights[1] * glm::dot(tri.g1, fromOrigin),
                            -tri.heights[2] * glm::dot(tri.g2, fromOrigin)};
      TrianglePlanes& planes = planes_[i];
      for (int k = 0; k < 4; ++k) {
        planes.dx[k] = float(gradients[k].x);
        planes.dy[k] = float(gradients[k].y);
        planes.dz[k] = float(gradients[k].z);
        planes.at[k] = float(at[k]);
      }
      reach =
          Max(reach, std::fabs(fromOrigin.x) + std::fabs(fromOrigin.y) + std::fabs(fromOrigin.z) +
                         Max(tri.heights[0], Max(tri.heights[1], tri.heights[2])));
      ratio = Max(ratio, tri.heights[0] / tri.heights[1] + tri.heights[0] / tri.heights[2]);
    }
    reaches[std::size_t(piece)] = reach;
    ratios[std::size_t(piece)] = ratio;
  });
  planeReach_ = *std::max_element(reaches.begin(), reaches.end());
  const double ratio = *std::max_element(ratios.begin(), ratios.end());
  // Float rounding of the planes, x' and their arithmetic, some 6 units in the last place of the
  // magnitudes (doubled); and the exact bound's own, through the cancellation in l_x.
  slack_ = 16.0 * 0x1p-24 + 0x1p-48 * (2.0 + ratio);
}

void UvLookup::FillVertices() {
  const std::vector<Vec3<double>>& positions = mesh_->positions;
  FillCells(vertexGrid_.Count(), vertexGrid_.start, vertexGrid_.items, [&](const auto& place) {
    for (int v = 0; v < int(positions.size()); ++v) {
      if (!usable_[std::size_t(v)]) continue;
      const CellRange r = vertexGrid_.CellOf(positions[std::size_t(v)]);
      place(vertexGrid_.Index(r.lo[0], r.lo[1], r.lo[2]), v);
    }
  });
}

// The fine cells of triangle t's grown box that the triangle itself comes within near_ of: each
// cell grown by near_ is tested against the triangle by separating axes (Akenine-Möller: the
// box's axes, which the range already settles, the triangle's normal and the nine crosses of
// edge and axis), so that a cell lists the triangles that may be within near_ of a point in it
// and few others. Every test has a margin for rounding: it may keep a triangle it could drop,
// never the reverse.
template <class Visit>
void UvLookup::ForEachCellOfTriangle(int t, const Visit& visit) const {
  const CellRange& r = ranges_[std::size_t(t)];
  if (r.Empty()) return;
  const Triangle& tri = triangles_[std::size_t(t)];
  const int* corners = triangleUvs_[std::size_t(t)].v;
  const std::vector<Vec3<double>>& positions = mesh_->positions;
  const double size = vertexGrid_.cell / kSplit;
  const double half = 0.5 * size + near_;  // the grown cell's half width
  const Vec3<double> n = tri.normal;
  const double within = half * (std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z)) * (1.0 + 1e-9);
  // Vertices relative to the first cell's centre; edges.
  const Vec3<double> first = vertexGrid_.origin + Vec3<double>(0.5 * size) +
                             size * Vec3<double>(r.lo[0], r.lo[1], r.lo[2]);
  const Vec3<double> v[3] = {positions[std::size_t(corners[0])] - first,
                             positions[std::size_t(corners[1])] - first,
                             positions[std::size_t(corners[2])] - first};
  const Vec3<double> e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  // Axis a = e × unit(k): the triangle projects onto [lo, hi] about the first cell's centre, the
  // cell at offset c onto c·a ± radius.
  struct Axis {
    Vec3<double> a;
    double lo, hi, radius;
  };
  Axis axes[9];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      Vec3<double> unit(0.0);
      unit[k] = 1.0;
      Axis& x = axes[3 * i + k];
      x.a = glm::cross(e[i], unit);
      const double p0 = glm::dot(v[0], x.a), p1 = glm::dot(v[1], x.a), p2 = glm::dot(v[2], x.a);
      const double slack = 1e-9 * (std::fabs(p0) + std::fabs(p1) + std::fabs(p2) + 1e-300);
      x.lo = std::min({p0, p1, p2}) - slack;
      x.hi = std::max({p0, p1, p2}) + slack;
      x.radius = half * (std::fabs(x.a.x) + std::fabs(x.a.y) + std::fabs(x.a.z)) * (1.0 + 1e-9);
    }
  const double planeAt = glm::dot(v[0], n);  // the plane: dot(x, n) = planeAt
  for (int z = r.lo[2]; z <= r.hi[2]; ++z)
    for (int y = r.lo[1]; y <= r.hi[1]; ++y)
      for (int x = r.lo[0]; x <= r.hi[0]; ++x) {
        // Without a block (a vertex cell no query reads), no list.
        if (triangleCells_.blockOf[vertexGrid_.Index(x / kSplit, y / kSplit, z / kSplit)] < 0)
          continue;
        const Vec3<double> c = size * Vec3<double>(x - r.lo[0], y - r.lo[1], z - r.lo[2]);
        if (std::fabs(glm::dot(c, n) - planeAt) > within) continue;
        bool separated = false;
        for (const Axis& a : axes) {
          const double at = glm::dot(c, a.a);
          if (at - a.radius > a.hi || at + a.radius < a.lo) {
            separated = true;
            break;
          }
        }
        if (!separated) visit(FineCell(x, y, z));
      }
}

void UvLookup::FillTriangles(const ParallelFor& parallel, bool marked) {
  // Blocks for the vertex cells the triangles' fine cells fall in, numbered in cell order.
  std::vector<int>& blockOf = triangleCells_.blockOf;
  blockOf.assign(vertexGrid_.Count(), -1);
  for (const CellRange& r : ranges_) {
    for (int z = r.lo[2] / kSplit; z <= r.hi[2] / kSplit; ++z)
      for (int y = r.lo[1] / kSplit; y <= r.hi[1] / kSplit; ++y)
        for (int x = r.lo[0] / kSplit; x <= r.hi[0] / kSplit; ++x) {
          const std::size_t k = vertexGrid_.Index(x, y, z);
          if (!marked || nearQuery_[k]) blockOf[k] = 0;
        }
  }
  int blocks = 0;
  for (int& b : blockOf)
    if (b >= 0) b = blocks++;
  // The overlap tests once, their (cell, triangle) pairs kept for the two passes of the sort; in
  // pieces of consecutive triangles that may run at once, read back in order, so that the lists
  // are the same however many ran.
  const int pieces = PieceCount(parallel, triangles_.size());
  pairs_.resize(std::size_t(pieces));
  RunPieces(
      parallel, pieces, triangles_.size(), [&](int piece, std::size_t first, std::size_t last) {
        // Filled apart and put back, its storage kept: the pieces' vectors share cache
        // lines, which pushing to them in place would make the threads fight over.
        std::vector<std::pair<std::uint32_t, int>> out = std::move(pairs_[std::size_t(piece)]);
        out.clear();
        for (int t = int(first); t < int(last); ++t)
          ForEachCellOfTriangle(t, [&](std::size_t k) { out.push_back({std::uint32_t(k), t}); });
        pairs_[std::size_t(piece)] = std::move(out);
      });
  FillCells(std::size_t(blocks) * kBlock, triangleCells_.start, triangleCells_.items,
            [&](const auto& place) {
              for (int piece = 0; piece < pieces; ++piece)
                for (const auto& [k, t] : pairs_[std::size_t(piece)]) place(std::size_t(k), t);
            });
}

void UvLookup::BuildForPixels(const TextureMesh& mesh, const CameraView<double>& camera, int x0,
                              int y0, int x1, int y1, const ParallelFor& parallel) {
  mesh_ = &mesh;
  camera_ = camera;
  // Pixels have no negative column or row: the rectangle starts at 0 at least.
  rect_[0] = std::max(x0, 0);
  rect_[1] = std::max(y0, 0);
  rect_[2] = std::max(rect_[0], x1);
  rect_[3] = std::max(rect_[1], y1);
  std::fill(request_, request_ + 4, 0);  // until the build is done, no pixel is asked for
  // The records are not cleared: they are resized to the kept triangles and written over, so
  // that a rebuild touches only what it writes.
  if (rect_[0] == rect_[2] || rect_[1] == rect_[3]) {
    rect_[2] = rect_[0];  // no pixel: every AtPixel is outside
    return;
  }
  // The usable vertices and where they project, in pieces that may run
  // at once; a triangle with a corner behind a perspective camera is left out (its projection has
  // no finite hull).
  const std::size_t vertexCount = mesh.positions.size();
  usable_.resize(vertexCount);
  projected_.resize(vertexCount);
  const int vertexPieces = PieceCount(parallel, vertexCount);
  pieceStart_.assign(std::size_t(vertexPieces), 0);
  RunPieces(parallel, vertexPieces, vertexCount,
            [&](int piece, std::size_t first, std::size_t last) {
              std::size_t count = 0;
              for (std::size_t v = first; v < last; ++v) {
                const bool usable = Usable(mesh, v);
                usable_[v] = usable;
                count += usable;
                double i, j;
                projected_[v] = usable && ProjectToPixel(camera, mesh.positions[v], i, j)
                                    ? Vec2<double>(i, j)
                                    : Vec2<double>(Infinity<double>());
              }
              pieceStart_[std::size_t(piece)] = count;
            });
  std::size_t usableCount = 0;
  for (const std::size_t count : pieceStart_) usableCount += count;
  if (usableCount == 0) {
    rect_[2] = rect_[0];
    return;
  }
  // The spacing the mesh gives, else one from its edges or its box (which only then is needed).
  double spacing = mesh.spacing;
  if (!(spacing > 0.0 && IsFinite(spacing))) {
    Vec3<double> lo, hi;
    MarkUsable(lo, hi);
    spacing = SpacingOf(mesh, usable_, lo, hi, int(usableCount));
  }
  reach_ = 1.5 * spacing;
  pixelNear_ = 0.1 * spacing;

  // Intact triangles facing the camera whose projection's pixel bounds meet the rectangle, in the
  // order of their first pixel centres by block of the rectangle's pixels, by PlaceInBlock
  // within a block (in the mesh's order where they share a centre): the order in which the
  // renderer asks for the pixels, so that it reads the records about as they lie rather than
  // strewn over the whole mesh. Which triangles they are, each one's block and place in it, and how
  // many each piece of the mesh has at each place; then the triangles by place (each piece writing
  // its own runs), then, one pass, by block (keeping their order in one).
  const std::size_t triangleCount = mesh.triangles.size();
  const int pieces = PieceCount(parallel, triangleCount);
  blockColumns_ = (rect_[2] - rect_[0] + kPixelBlock - 1) / kPixelBlock;
  const std::size_t blocks = std::size_t(blockColumns_) *
                             std::size_t((rect_[3] - rect_[1] + kPixelBlock - 1) / kPixelBlock);
  keptBlock_.resize(triangleCount);
  keptPlace_.resize(triangleCount);
  placeCursor_.assign(std::size_t(pieces) * kPixelsPerBlock, 0);
  RunPieces(parallel, pieces, triangleCount, [&](int piece, std::size_t first, std::size_t last) {
    KeepForPixels(first, last, &placeCursor_[std::size_t(piece) * kPixelsPerBlock]);
  });
  // Each piece's count at a place becomes where its first triangle there goes.
  std::size_t kept = 0;
  for (std::size_t place = 0; place < kPixelsPerBlock; ++place)
    for (int piece = 0; piece < pieces; ++piece) {
      std::size_t& cursor = placeCursor_[std::size_t(piece) * kPixelsPerBlock + place];
      const std::size_t count = cursor;
      cursor = kept;
      kept += count;
    }
  if (kept == 0) {
    rect_[2] = rect_[0];
    return;
  }
  byPlace_.resize(kept);
  RunPieces(parallel, pieces, triangleCount, [&](int piece, std::size_t first, std::size_t last) {
    std::size_t* cursor = &placeCursor_[std::size_t(piece) * kPixelsPerBlock];
    for (std::size_t index = first; index < last; ++index)
      if (keptBlock_[index] >= 0) byPlace_[cursor[keptPlace_[index]]++] = int(index);
  });
  blockStart_.assign(blocks + 1, 0);
  for (const int index : byPlace_) ++blockStart_[std::size_t(keptBlock_[std::size_t(index)]) + 1];
  for (std::size_t block = 0; block < blocks; ++block) blockStart_[block + 1] += blockStart_[block];
  keptTriangles_.resize(kept);
  for (const int index : byPlace_)
    keptTriangles_[blockStart_[std::size_t(keptBlock_[std::size_t(index)])]++] = index;
  pixelTriangles_.resize(kept);
  triangles_.resize(kept);
  triangleUvs_.resize(kept);
  // Per piece, its triangles' pixels (as rect_, inclusive): the rectangle shrinks to theirs, since
  // the rest can hold no triangle.
  const int fillPieces = PieceCount(parallel, kept);
  pieceBounds_.resize(std::size_t(fillPieces));
  RunPieces(parallel, fillPieces, kept, [&](int piece, std::size_t first, std::size_t last) {
    std::array<int, 4> bounds = {rect_[2], rect_[3], rect_[0] - 1, rect_[1] - 1};
    for (std::size_t k = first; k < last; ++k) {
      PixelTriangle& triangle = pixelTriangles_[k];
      FillPixelTriangle(keptTriangles_[k], triangle, triangles_[k], triangleUvs_[k]);
      for (int a = 0; a < 2; ++a) {
        bounds[std::size_t(a)] = std::min(bounds[std::size_t(a)], triangle.bounds.lo[a]);
        bounds[std::size_t(a) + 2] = std::max(bounds[std::size_t(a) + 2], triangle.bounds.hi[a]);
      }
    }
    pieceBounds_[std::size_t(piece)] = bounds;
  });
  int bounds[4] = {rect_[2], rect_[3], rect_[0] - 1, rect_[1] - 1};
  for (const std::array<int, 4>& b : pieceBounds_)
    for (int a = 0; a < 2; ++a) {
      bounds[a] = std::min(bounds[a], b[std::size_t(a)]);
      bounds[a + 2] = std::max(bounds[a + 2], b[std::size_t(a) + 2]);
    }
  // The rays of every pixel asked for: the walks serve those beyond the triangles' pixels too.
  rays_ = PixelRays(camera, rect_[0], rect_[1], rect_[2], rect_[3]);
  const int asked[4] = {rect_[0], rect_[1], rect_[2], rect_[3]};
  for (int a = 0; a < 2; ++a) {
    rect_[a] = bounds[a];
    rect_[a + 2] = bounds[a + 2] + 1;
  }
  // The pixels' hits by the blocks that hold the rectangle (those of the pixels asked for).
  pixelBlocks_.origin[0] = asked[0];
  pixelBlocks_.origin[1] = asked[1];
  for (int a = 0; a < 2; ++a) pixelBlocks_.first[a] = (rect_[a] - asked[a]) / kPixelBlock;
  pixelBlocks_.across = (rect_[2] - 1 - asked[0]) / kPixelBlock - pixelBlocks_.first[0] + 1;
  const int blockRows = (rect_[3] - 1 - asked[1]) / kPixelBlock - pixelBlocks_.first[1] + 1;
  // Storage kept from an earlier build is not cleared here (a resize fills only what it adds):
  // each band of Rasterise clears its own blocks.
  pixelHits_.resize(std::size_t(pixelBlocks_.across) * std::size_t(blockRows) * kPixelsPerBlock);
  pixelBlocks_.Place(rect_[2] - asked[0], rect_[3] - asked[1]);
  Rasterise(parallel, blockRows);
  // For the pixels the rasterisation leaves, walks across the mesh: the triangles across each
  // edge, and each triangle's records as a walk first reaches it.
  if (mesh.twins.size() == 3 * mesh.triangles.size()) {
    twinsOf_ = &mesh.twins;
  } else {
    twins_ = HalfEdgeTwins(mesh.triangles);
    twinsOf_ = &twins_;
  }
  if (recordCapacity_ < triangleCount) {
    recordCapacity_ = triangleCount;
    recordState_ = std::make_unique<std::atomic<unsigned char>[]>(triangleCount);
  }
  for (std::size_t t = 0; t < triangleCount; ++t)
    recordState_[t].store(kRecordNone, std::memory_order_relaxed);
  records_.resize(triangleCount);
  std::copy(asked, asked + 4, request_);
}

void UvLookup::PixelBlocks::Place(int columns, int rows) {
  // PlaceInBlock(x, y) is x's part plus y's: ((y / s)·(b / s) + x / s)·s² + (y % s)·s + x % s,
  // for blocks of b and subblocks of s pixels.
  const std::ptrdiff_t perBlock = std::ptrdiff_t(kPixelsPerBlock);
  column.assign(std::size_t(origin[0] + std::max(columns, 0)), 0);
  row.assign(std::size_t(origin[1] + std::max(rows, 0)), 0);
  for (int x = 0; x < columns; ++x)
    column[std::size_t(origin[0] + x)] =
        std::ptrdiff_t(x / kPixelBlock - first[0]) * perBlock + PlaceInBlock(x % kPixelBlock, 0);
  for (int y = 0; y < rows; ++y)
    row[std::size_t(origin[1] + y)] =
        std::ptrdiff_t(y / kPixelBlock - first[1]) * across * perBlock +
        PlaceInBlock(0, y % kPixelBlock);
}

namespace {

// Along one axis, the first pixel centre of [first, last] at or beyond `least` (⌈least⌉, or
// `first`): false where it lies beyond `greatest` or `last`.
inline bool FirstCentre(double least, double greatest, double first, double last, double& at) {
  at = Max(CeilOf(least), first);
  return at <= greatest && at <= last;
}

// The pixel centres of the rectangle [rect[0], rect[2]) × [rect[1], rect[3]) within the bounds of
// the projected corners (inclusive, lo/hi [0] columns, [1] rows): false where there is none.
inline bool CentresWithin(const Vec2<double>& pa, const Vec2<double>& pb, const Vec2<double>& pc,
                          const int* rect, int lo[2], int hi[2]) {
  const double least[2] = {Min(pa.x, Min(pb.x, pc.x)), Min(pa.y, Min(pb.y, pc.y))};
  const double greatest[2] = {Max(pa.x, Max(pb.x, pc.x)), Max(pa.y, Max(pb.y, pc.y))};
  for (int a = 0; a < 2; ++a) {
    const double last = double(rect[a + 2] - 1);
    double at;
    if (!FirstCentre(least[a], greatest[a], double(rect[a]), last, at)) return false;
    lo[a] = int(at);
    hi[a] = int(Min(FloorOf(greatest[a]), last));
  }
  return true;
}

// Twice the signed area of the projected triangle, in pixels: negative for one facing the camera
// (pixel rows run down).
double ProjectedArea(const Vec2<double>& pa, const Vec2<double>& pb, const Vec2<double>& pc) {
  return (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
}

}  // namespace

void UvLookup::KeepForPixels(std::size_t first, std::size_t last, std::size_t* counts) {
  // What every triangle's test reads, in locals: the stores of the blocks, places and counts would
  // otherwise make each test load them again.
  const TextureMesh& mesh = *mesh_;
  const std::array<int, 3>* triangles = mesh.triangles.data();
  const Vec2<double>* projected = projected_.data();
  const int n = int(mesh.positions.size());
  const double column0 = double(rect_[0]), columnLast = double(rect_[2] - 1);
  const double row0 = double(rect_[1]), rowLast = double(rect_[3] - 1);
  const bool orthographic = camera_.orthographic;
  const Vec3<double> eye = camera_.position, back = -camera_.forward;
  const int x0 = rect_[0], y0 = rect_[1], blockColumns = blockColumns_;
  int* block = keptBlock_.data();
  std::uint16_t* place = keptPlace_.data();
  for (std::size_t index = first; index < last; ++index) {
    block[index] = -1;
    const std::array<int, 3>& t = triangles[index];
    if (t[0] < 0 || t[0] >= n || t[1] < 0 || t[1] >= n || t[2] < 0 || t[2] >= n) continue;
    // On the projection first, which costs less than the tests in space. Its area is
    // dot((b − a) × (c − a), eye − a) times a negative factor (a positive one over the three
    // depths, for a perspective camera): one positive by far more than the projection's
    // rounding is a face turned away, which the test in space below would find.
    const Vec2<double> pa = projected[t[0]], pb = projected[t[1]], pc = projected[t[2]];
    if (!(IsFinite(pa.x) && IsFinite(pb.x) && IsFinite(pc.x))) continue;
    const double area = ProjectedArea(pa, pb, pc);
    if (!(area != 0.0) || !IsFinite(area)) continue;
    const double extent = std::fabs(pb.x - pa.x) + std::fabs(pb.y - pa.y) + std::fabs(pc.x - pa.x) +
                          std::fabs(pc.y - pa.y);
    // Far more than the projection's rounding, either way.
    const double decided = 1e-6 * extent * extent;
    if (area > decided) continue;
    // A pixel centre of the rectangle within its bounds, across and down (CentresWithin's test,
    // without the range it goes on to find).
    double column, row;
    if (!FirstCentre(Min(pa.x, Min(pb.x, pc.x)), Max(pa.x, Max(pb.x, pc.x)), column0, columnLast,
                     column) ||
        !FirstCentre(Min(pa.y, Min(pb.y, pc.y)), Max(pa.y, Max(pb.y, pc.y)), row0, rowLast, row))
      continue;
    // Intact (its corners are usable, since they project) and facing the camera. An area
    // negative by far more than the projection's rounding (some 1e-13 pixels at these
    // coordinates, times the extent) is a face turned toward the camera and not flat, which
    // the test in space would find; only its charts are left to test.
    if (area < -decided && extent > 1e-4) {
      if (!OneChart(t)) continue;
    } else {
      Vec3<double> cross;
      if (!OneChartNotFlat(t, cross)) continue;
      const Vec3<double> toward = orthographic ? back : eye - mesh.positions[std::size_t(t[0])];
      if (!(glm::dot(cross, toward) > 0.0)) continue;
    }
    const int across = int(column) - x0, down = int(row) - y0;
    block[index] = (down / kPixelBlock) * blockColumns + across / kPixelBlock;
    const int at = PlaceInBlock(across % kPixelBlock, down % kPixelBlock);
    place[index] = std::uint16_t(at);
    ++counts[at];
  }
}

void UvLookup::FillPixelTriangle(int index, PixelTriangle& kept, Triangle& tri,
                                 TriangleUv& uv) const {
  const TextureMesh& mesh = *mesh_;
  const auto& t = mesh.triangles[std::size_t(index)];
  const Vec3<double> a = mesh.positions[t[0]];
  FillRecord(index, glm::cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a), tri, uv);
  const Vec2<double> pa = projected_[t[0]], pb = projected_[t[1]], pc = projected_[t[2]];
  CentresWithin(pa, pb, pc, rect_, kept.bounds.lo, kept.bounds.hi);
  kept.bounds.lo[2] = kept.bounds.hi[2] = 0;
  // Its edge functions over pixel centres, each ≥ 0 on the inner side (an edge two triangles
  // share counts for both).
  const double sign = ProjectedArea(pa, pb, pc) > 0.0 ? 1.0 : -1.0;
  const Vec2<double> corners[3] = {pa, pb, pc};
  PixelEdges& edges = kept.edges;
  for (int e = 0; e < 3; ++e) {
    const Vec2<double> from = corners[e], to = corners[(e + 1) % 3];
    edges.di[e] = -sign * (to.y - from.y);
    edges.dj[e] = sign * (to.x - from.x);
    edges.at[e] = -(edges.di[e] * from.x + edges.dj[e] * from.y);
  }
}

// Bands of the rectangle's rows of blocks, each on its own: every kept triangle over the band's
// pixels within its bounds whose centres its edge functions put inside, at the parameter where
// the pixel's ray meets its plane. A pixel keeps the least parameter, of equals the one first in
// the mesh: the same in any order and however the rows are banded.
void UvLookup::Rasterise(const ParallelFor& parallel, int blockRows) {
  const int y0 = rect_[1];
  // The first pixel row of block row `b` (from the first) within the rectangle's.
  const int firstRow = pixelBlocks_.origin[1] + pixelBlocks_.first[1] * kPixelBlock;
  auto topOf = [&](std::size_t b) { return std::max(firstRow + int(b) * kPixelBlock, y0); };
  const std::size_t rows = std::size_t(blockRows);
  // The triangles of each band, in index order (a band reads only its own); one band, on one
  // thread, reads them all.
  const int bands = PieceCount(parallel, rows);
  const int count = int(triangles_.size());
  if (bands > 1) {
    std::vector<int> bandOfRow(std::size_t(rect_[3] - y0));
    for (int b = 0; b < bands; ++b) {
      const int from = topOf(rows * std::size_t(b) / std::size_t(bands));
      const int to = topOf(rows * std::size_t(b + 1) / std::size_t(bands));
      for (int y = from; y < std::min(to, rect_[3]); ++y) bandOfRow[std::size_t(y - y0)] = b;
    }
    FillCells(std::size_t(bands), bandStart_, bandTriangles_, [&](const auto& place) {
      for (int t = 0; t < count; ++t) {
        const CellRange& r = pixelTriangles_[std::size_t(t)].bounds;
        for (int b = bandOfRow[std::size_t(r.lo[1] - y0)];
             b <= bandOfRow[std::size_t(r.hi[1] - y0)]; ++b)
          place(std::size_t(b), t);
      }
    });
  }
  const std::size_t blockRow = std::size_t(pixelBlocks_.across) * kPixelsPerBlock;
  RunPieces(parallel, bands, rows, [&](int band, std::size_t first, std::size_t last) {
    std::fill(pixelHits_.begin() + std::ptrdiff_t(first * blockRow),
              pixelHits_.begin() + std::ptrdiff_t(last * blockRow),
              PixelHit{Infinity<double>(), -1});
    const int top = topOf(first);
    const int bottom = std::min(firstRow + int(last) * kPixelBlock, rect_[3]) - 1;
    // What every triangle reads, in locals: the stores to the pixels' hits would otherwise make
    // each triangle load them again.
    const Vec3<double> right = camera_.right, up = camera_.up, forward = camera_.forward;
    const Vec3<double> position = camera_.position;
    const bool orthographic = camera_.orthographic;
    const PixelTriangle* pixelTriangles = pixelTriangles_.data();
    const Triangle* triangles = triangles_.data();
    const int* kept = keptTriangles_.data();
    PixelHit* hits = pixelHits_.data();
    const std::ptrdiff_t* columnPlace = pixelBlocks_.column.data();
    const std::ptrdiff_t* rowPlace = pixelBlocks_.row.data();
    const int items = bands > 1 ? bandStart_[std::size_t(band) + 1] : count;
    for (int item = bands > 1 ? bandStart_[std::size_t(band)] : 0; item < items; ++item) {
      const int t = bands > 1 ? bandTriangles_[std::size_t(item)] : item;
      const CellRange& r = pixelTriangles[t].bounds;
      const int j0 = std::max(r.lo[1], top), j1 = std::min(r.hi[1], bottom);
      const Triangle& tri = triangles[t];
      const PixelEdges& e = pixelTriangles[t].edges;
      const int index = kept[t];  // equals go to the lower one in the mesh
      // The ray's parameter at the plane, dot(a − origin, N) / dot(direction, N), from
      // the pixel's terms along the camera's axes: per row, then a product per pixel.
      const double alongRight = glm::dot(right, tri.normal);
      const double alongUp = glm::dot(up, tri.normal);
      const double alongForward = glm::dot(forward, tri.normal);
      const double toPlane = glm::dot(tri.a - position, tri.normal);
      const bool narrow = r.hi[0] - r.lo[0] < kNarrowColumns;
      // For a wide one, the edges' reciprocal slopes, which give each row's span.
      double inverse[3] = {0.0, 0.0, 0.0};
      if (!narrow)
        for (int k = 0; k < 3; ++k) inverse[k] = 1.0 / e.di[k];
      for (int j = j0; j <= j1; ++j) {
        const double rowTerm = rays_.DownScale(j) * alongUp;
        const std::ptrdiff_t rowAt = rowPlace[j];
        // The row's span within a pixel of where the edges cross it, or its bounds for a
        // narrow triangle (the test below decides).
        double first = r.lo[0], last = r.hi[0];
        if (!narrow) {
          for (int k = 0; k < 3; ++k) {
            const double cross = -(e.dj[k] * j + e.at[k]) * inverse[k];
            if (e.di[k] > 0.0) first = Max(first, CeilOf(cross) - 1.0);
            if (e.di[k] < 0.0) last = Min(last, FloorOf(cross) + 1.0);
          }
          if (!(first <= last)) continue;  // then both lie within the bounds
        }
        auto consider = [&](int i) {
          const double columnTerm = rays_.AcrossScale(i) * alongRight;
          const double s = orthographic ? (toPlane - rowTerm - columnTerm) / alongForward
                                        : toPlane / (alongForward + rowTerm + columnTerm);
          if (!(s > 0.0) || !IsFinite(s)) return;
          PixelHit& hit = hits[rowAt + columnPlace[i]];
          if (s < hit.depth || (s == hit.depth && kept[hit.triangle] > index)) {
            hit.depth = s;
            hit.triangle = t;
          }
        };
        // Two pixels at a time, each edge function evaluated as di·i + dj·j + at (lane by lane,
        // rounded as the scalar expression is), whatever the order of the pixels.
        const double dj[3] = {e.dj[0] * j, e.dj[1] * j, e.dj[2] * j};
        for (int i = int(first); i <= int(last); i += 2) {
          const Double2 x = Double2{double(i), double(i) + 1.0};
          const Long2 inside = (Double2{e.di[0], e.di[0]} * x + dj[0] + e.at[0] >= 0.0) &
                               (Double2{e.di[1], e.di[1]} * x + dj[1] + e.at[1] >= 0.0) &
                               (Double2{e.di[2], e.di[2]} * x + dj[2] + e.at[2] >= 0.0);
          if (inside[0]) consider(i);
          if (inside[1] && i + 1 <= int(last)) consider(i + 1);
        }
      }
    }
  });
}

bool UvLookup::AtPixel(int i, int j, Vec3<double> p, Vec3<double> n, UvHit& hit) const {
  if (i < request_[0] || i >= request_[2] || j < request_[1] || j >= request_[3]) return false;
  Vec3<double> origin, direction;
  rays_.Unnormalised(i, j, origin, direction);
  return AtPixel(i, j, origin, direction, p, n, hit);
}

bool UvLookup::AtPixelAround(int i, int j, const Vec3<double>& origin,
                             const Vec3<double>& direction, const Vec3<double>& p,
                             const Vec3<double>& n, int own, UvHit& hit) const {
  auto facing = [&](int t) {
    return glm::dot(triangles_[std::size_t(t)].normal, n) > kTriangleAgreement;
  };
  // The triangles of the pixels about it: the nearest point of each that faces n.
  constexpr int kAround = 2;
  int seen[(2 * kAround + 1) * (2 * kAround + 1)];
  int seenCount = 0;
  double best2 = reach_ * reach_;
  int nearest = -1;
  Vec3<double> barycentric(0.0);
  for (int y = std::max(j - kAround, rect_[1]); y <= std::min(j + kAround, rect_[3] - 1); ++y)
    for (int x = std::max(i - kAround, rect_[0]); x <= std::min(i + kAround, rect_[2] - 1); ++x) {
      const int t = pixelHits_[pixelBlocks_.Index(x, y)].triangle;
      if (t < 0 || std::find(seen, seen + seenCount, t) != seen + seenCount) continue;
      seen[seenCount++] = t;
      if (!facing(t)) continue;
      Vec3<double> w;
      const double d2 = ClosestOn(triangleUvs_[std::size_t(t)].v, p, w);
      if (d2 < best2 || (d2 == best2 && nearest >= 0 &&
                         keptTriangles_[std::size_t(t)] < keptTriangles_[std::size_t(nearest)])) {
        best2 = d2;
        nearest = t;
        barycentric = w;
      }
    }
  if (nearest >= 0) {
    FromTriangle(nearest, barycentric, hit);
    return true;
  }
  // Else a walk across the mesh from the pixel's triangle (or the first about it) toward p.
  const int from = own >= 0 ? own : seenCount > 0 ? seen[0] : -1;
  if (from < 0) return false;
  return BelowHit(keptTriangles_[std::size_t(from)], origin, direction, p, n, hit);
}

const UvLookup::PixelRecord* UvLookup::RecordOf(int t, PixelRecord& own) const {
  std::atomic<unsigned char>& state = recordState_[std::size_t(t)];
  const unsigned char now = state.load(std::memory_order_acquire);
  if (now == kRecordIntact) return &records_[std::size_t(t)];
  if (now == kRecordBroken) return nullptr;
  unsigned char expected = kRecordNone;
  Vec3<double> cross;
  const bool intact = Intact(t, cross);
  if (now == kRecordNone &&
      state.compare_exchange_strong(expected, kRecordMaking, std::memory_order_acquire)) {
    PixelRecord& kept = records_[std::size_t(t)];
    if (intact) FillRecord(t, cross, kept.tri, kept.uv);
    state.store(intact ? kRecordIntact : kRecordBroken, std::memory_order_release);
    return intact ? &kept : nullptr;
  }
  // Another walk is making them.
  if (!intact) return nullptr;
  FillRecord(t, cross, own.tri, own.uv);
  return &own;
}

namespace {

// The edge opposite the least of barycentric coordinates (x, y, z): 1 (from corner 1 to 2) for
// x, 2 for y, 0 for z.
int EdgeBeyond(double x, double y, double z, double& least) {
  if (x <= y && x <= z) {
    least = x;
    return 1;
  }
  if (y <= z) {
    least = y;
    return 2;
  }
  least = z;
  return 0;
}

}  // namespace

int UvLookup::Across(int t, int edge) const {
  const int twin = (*twinsOf_)[std::size_t(3 * t + edge)];
  return twin >= 0 && std::size_t(twin) < twinsOf_->size() ? twin / 3 : -1;
}

template <class Least>
int UvLookup::Through(int from, int broken, const Least& least, PixelRecord& own,
                      const PixelRecord*& record) const {
  int best = -1;
  double bestLeast = -Infinity<double>();
  for (int e = 0; e < 3; ++e) {
    const int t = Across(broken, e);
    if (t < 0 || t == from) continue;
    const PixelRecord* r = RecordOf(t, own);
    if (!r) continue;
    const double l = least(r->tri);
    if (best < 0 || l > bestLeast || (l == bestLeast && t < best)) {
      bestLeast = l;
      best = t;
    }
  }
  if (best >= 0) record = RecordOf(best, own);
  return best;
}

int UvLookup::WalkToward(int start, const Vec3<double>& p) const {
  // The last triangles it crossed: one it comes back to closes a loop (p lies beyond the edge
  // between two from both sides, or beyond a vertex on every side, as over the edges of a convex
  // mesh), and the walk stops there.
  constexpr int kRemembered = 16;
  int crossed[kRemembered];
  PixelRecord own;
  const PixelRecord* record = RecordOf(start, own);
  if (!record) return -1;
  auto coordinates = [&](const Triangle& tri) {
    const Vec3<double> ap = p - tri.a;
    const double ly = glm::dot(ap, tri.g1), lz = glm::dot(ap, tri.g2);
    return Vec3<double>(1.0 - ly - lz, ly, lz);
  };
  auto least = [&](const Triangle& tri) {
    const Vec3<double> l = coordinates(tri);
    return Min(l.x, Min(l.y, l.z));
  };
  int t = start;
  for (int step = 0; step < kWalkSteps; ++step) {
    const Vec3<double> l = coordinates(record->tri);
    if (!IsFinite(l.x + l.y + l.z)) return -1;
    double lowest;
    const int edge = EdgeBeyond(l.x, l.y, l.z, lowest);
    if (lowest >= 0.0) return t;
    int next = Across(t, edge);
    if (next < 0) return -1;  // a border: the lookup by nearest triangle knows what lies beyond
    record = RecordOf(next, own);
    // A triangle that is not intact (degenerate, or across charts) is crossed to the better of
    // the two beyond it.
    if (!record) next = Through(t, next, least, own, record);
    if (next < 0) return -1;
    const int remembered = std::min(step, kRemembered);
    if (std::find(crossed, crossed + remembered, next) != crossed + remembered) return t;
    crossed[step % kRemembered] = t;
    t = next;
  }
  return -1;
}

bool UvLookup::MeetsPlane(const Triangle& tri, const Vec3<double>& origin,
                          const Vec3<double>& direction, Vec3<double>& l, double& s) {
  s = glm::dot(tri.a - origin, tri.normal) / glm::dot(direction, tri.normal);
  const Vec3<double> aq = origin + s * direction - tri.a;
  const double ly = glm::dot(aq, tri.g1), lz = glm::dot(aq, tri.g2);
  l = {1.0 - ly - lz, ly, lz};
  return IsFinite(s + l.x + ly + lz);
}

bool UvLookup::BelowHit(int start, const Vec3<double>& origin, const Vec3<double>& direction,
                        const Vec3<double>& p, const Vec3<double>& n, UvHit& hit) const {
  const int below = WalkToward(start, p);
  if (below < 0) return false;
  // The triangles about the corners of the one below p (a fold may leave that one facing away).
  const std::array<int, 3>& corners = mesh_->triangles[std::size_t(below)];
  int around[3 * kFan + 1], count = 0;
  around[count++] = below;
  for (const int v : corners) {
    // Both ways round v from `below`, across the edges at v, until a border, a full turn or
    // kFan triangles.
    for (int way = 0; way < 2; ++way) {
      int t = below;
      for (int step = 0; step < kFan && count < 3 * kFan + 1; ++step) {
        const std::array<int, 3>& c = mesh_->triangles[std::size_t(t)];
        const int k = c[0] == v ? 0 : c[1] == v ? 1 : 2;
        t = Across(t, way == 0 ? k : (k + 2) % 3);
        if (t < 0 || t == below) break;
        if (std::find(around, around + count, t) == around + count) around[count++] = t;
      }
    }
  }
  std::sort(around, around + count);  // ties go to the lower index
  PixelRecord own;
  // The first of them the ray meets inside, when that one faces n and the meeting is within a
  // tenth of the spacing of p; else the nearest point to p of those facing n, within reach.
  double first = Infinity<double>();
  int met = -1;
  Vec3<double> l, metAt(0.0);
  double s;
  for (int k = 0; k < count; ++k) {
    const PixelRecord* record = RecordOf(around[k], own);
    if (record && MeetsPlane(record->tri, origin, direction, l, s) && s > 0.0 && s < first &&
        l.x >= 0.0 && l.y >= 0.0 && l.z >= 0.0) {
      first = s;
      met = around[k];
      metAt = l;
    }
  }
  if (met >= 0) {
    const PixelRecord* record = RecordOf(met, own);
    const Vec3<double> d = origin + first * direction - p;
    if (glm::dot(record->tri.normal, n) > kTriangleAgreement &&
        glm::dot(d, d) < pixelNear_ * pixelNear_) {
      FromRecord(record->tri, record->uv, metAt, hit);
      return true;
    }
  }
  double best2 = reach_ * reach_;
  int nearest = -1;
  Vec3<double> barycentric(0.0);
  for (int k = 0; k < count; ++k) {
    const PixelRecord* record = RecordOf(around[k], own);
    if (!record || !(glm::dot(record->tri.normal, n) > kTriangleAgreement)) continue;
    Vec3<double> w;
    const double d2 = ClosestOn(record->uv.v, p, w);
    if (d2 < best2) {
      best2 = d2;
      nearest = around[k];
      barycentric = w;
    }
  }
  if (nearest < 0) return false;
  const PixelRecord* record = RecordOf(nearest, own);
  FromRecord(record->tri, record->uv, barycentric, hit);
  return true;
}

double UvLookup::Period(int chart) const {
  const std::vector<double>& periods = mesh_->uPeriods;
  return chart >= 0 && chart < int(periods.size()) ? periods[std::size_t(chart)] : 0.0;
}

bool UvLookup::NormalAgrees(int vertex, Vec3<double> n) const {
  const Vec3<double>& m = vertexNormals_[std::size_t(vertex)];
  if (m.x == 0.0 && m.y == 0.0 && m.z == 0.0) return true;  // no intact triangle: no evidence
  return glm::dot(m, n) > kVertexAgreement;
}

UvLookup::Probe UvLookup::ProbeOf(Vec3<double> p, Vec3<double> n) const {
  Probe probe;
  probe.p = p;
  probe.n = n;
  const Vec3<double> x = p - vertexGrid_.origin;
  for (int a = 0; a < 3; ++a) Store(probe.x[a], Broadcast(float(x[a])));
  const double slack = slack_ * (std::fabs(x.x) + std::fabs(x.y) + std::fabs(x.z) + planeReach_);
  Store(probe.slack, Broadcast(float(slack)));
  return probe;
}

inline UvLookup::Bound UvLookup::BoundOf(const Probe& probe, int t) const {
  const Triangle& tri = triangles_[std::size_t(t)];
  if (!(glm::dot(tri.normal, probe.n) > kTriangleAgreement)) return {Infinity<double>(), false, {}};
  const Vec3<double> ap = probe.p - tri.a;
  const double h = glm::dot(ap, tri.normal);
  const double ly = glm::dot(ap, tri.g1), lz = glm::dot(ap, tri.g2);
  const double lx = 1.0 - ly - lz;
  const double beyond =
      Max(Max(-lx * tri.heights[0], -ly * tri.heights[1]), Max(-lz * tri.heights[2], 0.0));
  return {h * h + beyond * beyond, beyond == 0.0, {lx, ly, lz}};
}

float UvLookup::LeastDistance(const Probe& probe, int t) const {
  const TrianglePlanes& tp = planes_[std::size_t(t)];
  const Float4 d = PlaneDistances(tp.dx, tp.dy, tp.dz, tp.at, Load(probe.x[0]), Load(probe.x[1]),
                                  Load(probe.x[2]), Load(probe.slack));
  const Float4 m = Max4(d, __builtin_shufflevector(d, d, 2, 3, 0, 1));
  return Max4(m, __builtin_shufflevector(m, m, 1, 0, 3, 2))[0];
}

float UvLookup::FloatLimit(double squared) {
  // LeastDistance is m = max(h, e), h and e at most the height and distance beyond the edges
  // BoundOf computes, so BoundOf's squared, their squares summed and rounded, is at least
  // m²(1 − 2⁻⁵¹). m above the limit, at least √squared·(1 + 2⁻²⁰) (rounded up to a float), makes
  // that exceed `squared`.
  const double r = std::sqrt(squared) * (1.0 + 0x1p-19);
  if (!(r < double(std::numeric_limits<float>::max()))) return Infinity<float>();
  const float limit = float(r);  // rounded up: the next float where rounding went down
  return double(limit) < r ? std::bit_cast<float>(std::bit_cast<std::uint32_t>(limit) + 1) : limit;
}

void UvLookup::SearchCell(std::size_t k, const Probe& probe, Search& search) const {
  // A batch at a time: the float distances without a branch on them, then the exact bound of
  // the least, which is nearly always the nearest; the others only when the next least float
  // distance does not show them farther. Ties go to the lower index, so that the answer does not
  // depend on the visiting order.
  auto consider = [&](int t) {
    const Bound b = BoundOf(probe, t);
    if (b.squared < search.best2 || (b.squared == search.best2 && t < search.nearest)) {
      search.best2 = b.squared;
      search.beyond = FloatLimit(search.best2);
      search.nearest = t;
      search.least = b;
    }
  };
  const int* items = triangleCells_.items.data();
  for (const int *t = items + triangleCells_.start[k], *end = items + triangleCells_.start[k + 1];
       t < end;) {
    constexpr int kBatch = 16;
    float distance[kBatch];
    const int count = int(std::min<std::ptrdiff_t>(end - t, kBatch));
    // The least float distance, at `first`, and the next least (never NaN).
    float least1 = Infinity<float>(), least2 = Infinity<float>();
    int first = 0;
    for (int i = 0; i < count; ++i) {
      const float d = distance[i] = LeastDistance(probe, t[i]);
      least2 = Min(least2, Max(least1, d));
      first = d < least1 ? i : first;
      least1 = Min(least1, d);
    }
    if (least1 <= search.beyond) {
      consider(t[first]);
      if (least2 <= search.beyond) {
        for (int i = 0; i < count; ++i)
          if (i != first && distance[i] <= search.beyond) consider(t[i]);
      }
    }
    t += count;
  }
}

int UvLookup::NearestTriangle(const CellRange& cells, const Probe& probe, double limit,
                              Vec3<double>& barycentric) const {
  Search search;
  search.best2 = limit * limit;
  search.beyond = FloatLimit(search.best2);
  ForEachFineCell(cells, [&](std::size_t k) { SearchCell(k, probe, search); });
  int nearest = search.nearest;
  if (nearest < 0) return -1;
  barycentric = search.least.l;
  if (search.least.inside) return nearest;
  // The least bound is not a distance: measure, then measure every triangle whose bound is
  // below the distance found (rare: p projects into none of them, as beside a crease).
  auto exact = [&](int t, Vec3<double>& w) {
    return ClosestOn(triangleUvs_[std::size_t(t)].v, probe.p, w);
  };
  double best2 = exact(nearest, barycentric);
  const int first = nearest;
  const TriangleCells& tc = triangleCells_;
  ForEachFineCell(cells, [&](std::size_t k) {
    for (int item = tc.start[k]; item < tc.start[k + 1]; ++item) {
      const int t = tc.items[std::size_t(item)];
      if (t == first || BoundOf(probe, t).squared > best2) continue;
      Vec3<double> w;
      const double d2 = exact(t, w);
      if (d2 < best2 || (d2 == best2 && t < nearest)) {
        best2 = d2;
        nearest = t;
        barycentric = w;
      }
    }
  });
  return best2 < limit * limit ? nearest : -1;
}

int UvLookup::NearestInOwnCell(const Probe& probe, Vec3<double>& barycentric) const {
  const CellRange cell = vertexGrid_.CellOf(probe.p, kSplit);
  if (cell.Empty()) return -1;
  const int x = cell.lo[0], y = cell.lo[1], z = cell.lo[2];
  if (triangleCells_.blockOf[vertexGrid_.Index(x / kSplit, y / kSplit, z / kSplit)] < 0) return -1;
  Search search;
  search.best2 = near_ * near_;
  search.beyond = nearLimit_;
  SearchCell(FineCell(x, y, z), probe, search);
  if (search.nearest < 0) return -1;
  if (!search.least.inside) return NearestTriangle(cell, probe, near_, barycentric);
  barycentric = search.least.l;
  return search.nearest;
}

UvHit UvLookup::At(Vec3<double> p, Vec3<double> n) const {
  if (vertexGrid_.items.empty() || !Finite(p)) return {};
  if (!triangles_.empty()) {
    // Nearly always settled in p's own fine cell; else within 3, 9, … times near_, up to reach_:
    // a triangle within L of p is listed in a cell meeting the box p ± (L − near_).
    const Probe probe = ProbeOf(p, n);
    Vec3<double> w;
    for (double limit = near_;; limit = std::min(3.0 * limit, reach_)) {
      const Vec3<double> grow(limit - near_);
      int t;
      if (limit == near_) {
        t = NearestInOwnCell(probe, w);
      } else {
        const CellRange cells = vertexGrid_.Cells(p - grow, p + grow, kSplit);
        t = cells.Empty() ? -1 : NearestTriangle(cells, probe, limit, w);
      }
      if (t >= 0) {
        UvHit hit;
        FromTriangle(t, w, hit);
        return hit;
      }
      if (limit >= reach_) break;
    }
  }
  return FromSamples(p, n);
}

double UvLookup::ClosestOn(const int* v, const Vec3<double>& p, Vec3<double>& w) const {
  const std::vector<Vec3<double>>& positions = mesh_->positions;
  const Vec3<double> a = positions[std::size_t(v[0])], b = positions[std::size_t(v[1])],
                     c = positions[std::size_t(v[2])];
  w = ClosestBarycentric(p, a, b, c);
  const Vec3<double> d = p - (a + w.y * (b - a) + w.z * (c - a));
  return glm::dot(d, d);
}

void UvLookup::FromTriangle(int t, Vec3<double> w, UvHit& hit) const {
  FromRecord(triangles_[std::size_t(t)], triangleUvs_[std::size_t(t)], w, hit);
}

UvHit UvLookup::FromSamples(Vec3<double> p, Vec3<double> n) const {
  const double r2 = radius_ * radius_;
  const CellRange r = vertexGrid_.Cells(p - Vec3<double>(radius_), p + Vec3<double>(radius_));
  if (r.Empty()) return FromNearest(p);
  auto forEach = [&](auto&& visit) {
    for (int z = r.lo[2]; z <= r.hi[2]; ++z)
      for (int y = r.lo[1]; y <= r.hi[1]; ++y)
        for (int x = r.lo[0]; x <= r.hi[0]; ++x) {
          const std::size_t k = vertexGrid_.Index(x, y, z);
          for (int item = vertexGrid_.start[k]; item < vertexGrid_.start[k + 1]; ++item) {
            const int v = vertexGrid_.items[std::size_t(item)];
            const Vec3<double> d = mesh_->positions[std::size_t(v)] - p;
            const double d2 = glm::dot(d, d);
            if (d2 < r2 && NormalAgrees(v, n)) visit(v, d, d2);
          }
        }
  };
  // The nearest sample facing the right way picks the chart and the u the others unwrap to.
  double best2 = Infinity<double>();
  int nearest = -1;
  forEach([&](int v, Vec3<double>, double d2) {
    if (d2 < best2 || (d2 == best2 && v < nearest)) {
      best2 = d2;
      nearest = v;
    }
  });
  if (nearest < 0) return FromNearest(p);
  const int chart = mesh_->charts[std::size_t(nearest)];
  const double period = Period(chart);
  const Vec2<double> reference = mesh_->uvs[std::size_t(nearest)];

  // Weights (1 − d²/R²)², and the moments of a weighted least-squares plane for the gradient, in
  // tangent coordinates about p and coordinates relative to the reference.
  const Vec3<double> axis = std::fabs(n.x) < 0.9 ? Vec3<double>(1, 0, 0) : Vec3<double>(0, 1, 0);
  const Vec3<double> t1 = glm::normalize(glm::cross(n, axis)), t2 = glm::cross(n, t1);
  double sw = 0, sa = 0, sb = 0, saa = 0, sab = 0, sbb = 0;
  double su = 0, sua = 0, sub = 0, sv = 0, sva = 0, svb = 0;
  forEach([&](int v, Vec3<double> d, double d2) {
    if (mesh_->charts[std::size_t(v)] != chart) return;
    const double q = 1.0 - d2 / r2, w = q * q;
    const Vec2<double> uv = mesh_->uvs[std::size_t(v)];
    const double du = Unwrap(uv.x, reference.x, period) - reference.x, dv = uv.y - reference.y;
    const double a = glm::dot(d, t1), b = glm::dot(d, t2);
    sw += w;
    sa += w * a;
    sb += w * b;
    saa += w * a * a;
    sab += w * a * b;
    sbb += w * b * b;
    su += w * du;
    sua += w * du * a;
    sub += w * du * b;
    sv += w * dv;
    sva += w * dv * a;
    svb += w * dv * b;
  });
  UvHit hit;
  hit.found = true;
  hit.source = UvSource::Samples;
  hit.chart = chart;
  hit.uv = {WrapU(reference.x + su / sw, period), reference.y + sv / sw};
  const double caa = saa - sa * sa / sw, cab = sab - sa * sb / sw, cbb = sbb - sb * sb / sw;
  const double det = caa * cbb - cab * cab;
  if (det > 1e-6 * (caa + cbb) * (caa + cbb)) {  // samples not all on one line
    auto gradient = [&](double s, double sx, double sy) {
      const double cx = sx - s * sa / sw, cy = sy - s * sb / sw;
      return ((cbb * cx - cab * cy) / det) * t1 + ((caa * cy - cab * cx) / det) * t2;
    };
    hit.dUdP = gradient(su, sua, sub);
    hit.dVdP = gradient(sv, sva, svb);
  }
  return hit;
}

UvHit UvLookup::FromNearest(Vec3<double> p) const {
  // Rings of cells about the cell nearest p, until the next ring cannot hold anything nearer:
  // a point of ring k + 1 is at least k cells from the clamped p, and no nearer to p itself.
  const Grid& g = vertexGrid_;
  // The cell of p clamped into the grid (a point beyond its far side belongs to the last cell).
  int start[3];
  for (int a = 0; a < 3; ++a) {
    const double at = std::floor((p[a] - g.origin[a]) / g.cell);
    start[a] = at >= double(g.dims[a]) ? g.dims[a] - 1 : at > 0.0 ? int(at) : 0;
  }
  double best2 = Infinity<double>();
  int nearest = -1;
  auto visit = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= g.dims[0] || y >= g.dims[1] || z >= g.dims[2]) return;
    const std::size_t k = g.Index(x, y, z);
    for (int item = g.start[k]; item < g.start[k + 1]; ++item) {
      const int v = g.items[std::size_t(item)];
      const Vec3<double> d = mesh_->positions[std::size_t(v)] - p;
      const double d2 = glm::dot(d, d);
      if (d2 < best2 || (d2 == best2 && v < nearest)) {
        best2 = d2;
        nearest = v;
      }
    }
  };
  const int maxRing = std::max({g.dims[0], g.dims[1], g.dims[2]});
  for (int ring = 0; ring <= maxRing; ++ring) {
    const int x0 = start[0], y0 = start[1], z0 = start[2];
    for (int dz = -ring; dz <= ring; ++dz) {
      for (int dy = -ring; dy <= ring; ++dy) {
        if (std::abs(dz) == ring || std::abs(dy) == ring) {
          for (int dx = -ring; dx <= ring; ++dx) visit(x0 + dx, y0 + dy, z0 + dz);
        } else {
          visit(x0 - ring, y0 + dy, z0 + dz);
          if (ring > 0) visit(x0 + ring, y0 + dy, z0 + dz);
        }
      }
    }
    const double reached = double(ring) * g.cell;
    if (nearest >= 0 && best2 <= reached * reached) break;
  }
  UvHit hit;
  if (nearest < 0) return hit;
  hit.found = true;
  hit.source = UvSource::Nearest;
  hit.chart = mesh_->charts[std::size_t(nearest)];
  const Vec2<double> uv = mesh_->uvs[std::size_t(nearest)];
  hit.uv = {WrapU(uv.x, Period(hit.chart)), uv.y};
  return hit;
}

}  // namespace fm
