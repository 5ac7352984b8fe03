#pragma once
// The texture coordinate of a surface point from a textured object's advected samples (MATH.md
// §7, the project's reconstruction): for a frame's pixels, interpolated where the pixel's ray
// meets the sample mesh (rasterised from the camera); for any point, interpolated on the nearest
// intact triangle facing the same way, else blended from nearby samples with compactly supported
// weights under chart, normal and seam guards. Host code; built once per frame and object, then
// queried per pixel from any number of threads without allocating.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "camera.h"
#include "pixel_rays.h"
#include "texture.h"

namespace fm {

// Where a UvHit's coordinates came from.
enum class UvSource {
  None,      // empty mesh
  Triangle,  // barycentric interpolation on an intact triangle
  Samples,   // weighted blend of the samples of one chart within 2·spacing
  Nearest    // no usable sample within 2·spacing: the nearest sample's coordinates
};

struct UvHit {
  bool found = false;
  UvSource source = UvSource::None;
  Vec2<double> uv{0.0};  // u in [0, period) when the chart has a period
  int chart = -1;
  // Gradients of u (unwrapped) and v with respect to position along the surface: du = dUdP·dP
  // for a step dP in the tangent plane. From the triangle, or a weighted least-squares fit of
  // the blended samples; 0 where neither is known.
  Vec3<double> dUdP{0.0}, dVdP{0.0};
};

// u moved by whole periods into [0, period); unchanged when period is 0. A u already in range
// is returned at once, as the division would give it, so that most pixels' coordinates do not
// wait on a division.
inline double WrapU(double u, double period) {
  if (!(period > 0.0) || (u >= 0.0 && u < period)) return u;
  const double w = u - period * FloorOf(u / period);
  return w < period ? w : 0.0;  // a tiny negative u rounds up to the period itself
}

// Runs work(k) for every k in [0, count), in any order and on any number of threads, and returns
// once all have run: how a caller lends its threads to work in core, which has none of its own.
using ParallelFor = std::function<void(int count, const std::function<void(int)>& work)>;

class UvLookup {
 public:
  UvLookup() = default;
  explicit UvLookup(const TextureMesh& mesh) { Build(mesh); }
  explicit UvLookup(TextureMesh&&) = delete;  // the lookup keeps a pointer to the mesh

  // Indexes `mesh` (world coordinates), which must outlive the lookup and not change while it is
  // used. A lookup built before keeps its storage, so a rebuild each frame allocates little.
  void Build(const TextureMesh& mesh);
  void Build(TextureMesh&&) = delete;
  // The same, for queries at points within the box [queryLo, queryHi] only: triangles are indexed
  // only where such a query looks for them (a frame's visible hit points need a fraction of the
  // mesh), and At answers bit for bit as after Build(mesh) for every p in the box. Outside the
  // box At may miss triangles.
  // `parallel`, when given, runs the build's independent pieces on the caller's threads; the
  // lookup is the same whatever it does.
  void Build(const TextureMesh& mesh, Vec3<double> queryLo, Vec3<double> queryHi,
             const ParallelFor& parallel = nullptr);
  void Build(TextureMesh&&, Vec3<double>, Vec3<double>, const ParallelFor& = nullptr) = delete;
  // The same, for queries at the points `queries` only (with any normal): only the triangles and
  // vertex normals such a query may read are made, so that a few scattered queries cost one
  // light pass over the mesh rather than a whole build. At answers bit for bit as after
  // Build(mesh) at each of the points.
  void Build(const TextureMesh& mesh, const std::vector<Vec3<double>>& queries,
             const ParallelFor& parallel = nullptr);
  void Build(TextureMesh&&, const std::vector<Vec3<double>>&,
             const ParallelFor& = nullptr) = delete;

  // The coordinates at surface point p with unit outward normal n: interpolated on the nearest
  // triangle within 1.5·spacing that faces within 60° of n; else the (1 − d²/R²)² blend,
  // R = 2·spacing, of the samples of the nearest sample's chart whose normals face within 73°
  // of n (those without an intact triangle count as facing), u unwrapped next to the nearest
  // one's; else the nearest sample's. Found unless the mesh has no finite vertex.
  UvHit At(Vec3<double> p, Vec3<double> n) const;

  // For the pixels of one camera instead: indexes the intact triangles of `mesh` that face the
  // camera by the pixels of [x0, x1) × [y0, y1) (columns and rows from 0: a negative x0 or y0
  // counts as 0) whose centres' rays meet them, each pixel keeping the first one along its ray
  // (the lower index of equals). At is not to be used after this.
  void BuildForPixels(const TextureMesh& mesh, const CameraView<double>& camera, int x0, int y0,
                      int x1, int y1, const ParallelFor& parallel = nullptr);
  void BuildForPixels(TextureMesh&&, const CameraView<double>&, int, int, int, int,
                      const ParallelFor& = nullptr) = delete;
  // The coordinates where pixel (i, j)'s ray meets the surface at p with unit outward normal n:
  // interpolated where the ray meets the pixel's triangle, when that faces within 60° of n and
  // the meeting is within a tenth of the spacing of p; else, when p lies within a tenth of the
  // spacing of that triangle's plane and projects inside it, at the projection (as a grazing ray
  // meets the plane far from p); else on the nearest point of the triangles of the pixels up to
  // 2 away (across and down) that face within 60° of n, when one is within 1.5·spacing. Else a walk
  // across the mesh's edges from the pixel's triangle (or the first of those about it) toward p, on
  // the triangles' planes, stops at the triangle p lies over (or where it comes back to one it
  // crossed, p lying beyond their edges); of the triangles about that one's corners, the first
  // along the ray that it meets inside, facing within 60° of n within a tenth of the spacing of p,
  // else the one nearest p among those facing within 60° of n within 1.5·spacing, gives the
  // coordinates. A walk passes through a triangle that is not intact to the better of those beyond
  // it, and gives up at a border, where none beyond is intact, or after 64 steps. False, `hit`
  // untouched, where nothing gives coordinates: then a lookup built by Build answers the query. The
  // mesh's twins give the triangles across each edge (when it has none that fit, they are paired
  // here). The answer depends on the pixel, the point and the normal alone, never on which pixels
  // were asked before.
  bool AtPixel(int i, int j, Vec3<double> p, Vec3<double> n, UvHit& hit) const;
  // The same, given the pixel's ray as PixelRays::Unnormalised gives it for the camera of the
  // build (which the other works out itself).
  // Inline: the pixel's own triangle settles nearly every pixel, so that the pass's work at a
  // pixel stays in one function.
  bool AtPixel(int i, int j, const Vec3<double>& origin, const Vec3<double>& direction,
               const Vec3<double>& p, const Vec3<double>& n, UvHit& hit) const;

 private:
  // How BuildForPixels keeps its pixels' records: in the order of their first pixels, by square
  // blocks of the pixels, each by square subblocks, each row by row, the order the CPU renderer
  // asks for them in, by its cells and subcells (core/cell_scene.h).
  static constexpr int kPixelBlock = 32;
  static constexpr int kPixelSubblock = 8;
  static constexpr std::size_t kPixelsPerBlock = std::size_t(kPixelBlock) * kPixelBlock;
  // The place of pixel (x, y) of a block in that order.
  static constexpr int PlaceInBlock(int x, int y) {
    constexpr int across = kPixelBlock / kPixelSubblock;
    return ((y / kPixelSubblock) * across + x / kPixelSubblock) * kPixelSubblock * kPixelSubblock +
           (y % kPixelSubblock) * kPixelSubblock + x % kPixelSubblock;
  }
  // Face normals within 60° of the query's: the guard that keeps the far side of a thin sheet
  // from lending its coordinates.
  static constexpr double kTriangleAgreement = 0.5;

  // What the exact bound reads of a triangle; what only the answer reads is in TriangleUv.
  struct Triangle {
    Vec3<double> a;       // the first vertex
    Vec3<double> normal;  // unit, (b − a) × (c − a)
    // In the plane, the barycentric coordinates of b and c are g1·(x − a) and g2·(x − a); each
    // vertex lies heights[i] from the line of the opposite edge.
    Vec3<double> g1, g2;
    double heights[3];
  };
  // The height over the plane and the signed distances beyond the lines of the three edges
  // (where −l_i·heights[i] > 0), functions of x with unit gradients, in float about the vertex
  // grid's origin: value[i] = dx[i]·x' + dy[i]·y' + dz[i]·z' + at[i], x' = x − origin. Lane 0's
  // gradient is the normal. A bound from them costs a candidate one cache line and float
  // arithmetic, and is at most the exact one: most candidates go no further.
  struct alignas(64) TrianglePlanes {
    float dx[4], dy[4], dz[4], at[4];
  };
  struct TriangleUv {
    int v[3];
    int chart;
    double period;
    // a's coordinates; b's and c's less a's, u unwrapped next to a's (a triangle across the seam
    // interpolates through it).
    Vec2<double> ua, db, dc;
  };
  struct CellRange {
    int lo[3], hi[3];  // inclusive; empty when lo[0] > hi[0]
    bool Empty() const { return lo[0] > hi[0]; }
  };
  // A uniform grid of cubes over a box, each cell listing items in increasing index order (cell
  // k holds items[start[k]] to items[start[k + 1] − 1]).
  struct Grid {
    Vec3<double> origin{0.0};
    double cell = 1.0;
    int dims[3] = {0, 0, 0};
    std::vector<int> start, items;

    void Fit(Vec3<double> lo, Vec3<double> hi, double cellSize);
    // The cells meeting the box, in a grid `split` times finer.
    CellRange Cells(Vec3<double> lo, Vec3<double> hi, int split = 1) const;
    // Cells(p, p, split), without its floors.
    CellRange CellOf(Vec3<double> p, int split = 1) const;
    std::size_t Index(int x, int y, int z) const {
      return (std::size_t(z) * std::size_t(dims[1]) + std::size_t(y)) * std::size_t(dims[0]) +
             std::size_t(x);
    }
    std::size_t Count() const { return std::size_t(dims[0]) * std::size_t(dims[1]) * dims[2]; }
  };
  // Triangles in cells kSplit times finer than the vertex grid's, stored only in blocks of
  // kSplit³ under the vertex cells some triangle reaches: fine cells without the memory of a
  // fine grid over the whole box.
  static constexpr int kSplit = 4;
  static constexpr int kBlock = kSplit * kSplit * kSplit;
  struct TriangleCells {
    std::vector<int> blockOf;       // per vertex-grid cell: its block, or −1
    std::vector<int> start, items;  // per fine cell of the blocks, as Grid's
  };
  // Calls visit(k) with the index k in TriangleCells::start of every fine cell in `r` whose
  // vertex cell has a block.
  template <class Visit>
  void ForEachFineCell(const CellRange& r, const Visit& visit) const {
    for (int cz = r.lo[2] / kSplit; cz <= r.hi[2] / kSplit; ++cz)
      for (int cy = r.lo[1] / kSplit; cy <= r.hi[1] / kSplit; ++cy)
        for (int cx = r.lo[0] / kSplit; cx <= r.hi[0] / kSplit; ++cx) {
          const int b = triangleCells_.blockOf[vertexGrid_.Index(cx, cy, cz)];
          if (b < 0) continue;
          const int x0 = std::max(r.lo[0] - cx * kSplit, 0);
          const int x1 = std::min(r.hi[0] - cx * kSplit, kSplit - 1);
          const int y0 = std::max(r.lo[1] - cy * kSplit, 0);
          const int y1 = std::min(r.hi[1] - cy * kSplit, kSplit - 1);
          const int z0 = std::max(r.lo[2] - cz * kSplit, 0);
          const int z1 = std::min(r.hi[2] - cz * kSplit, kSplit - 1);
          const std::size_t base = std::size_t(b) * kBlock;
          for (int z = z0; z <= z1; ++z)
            for (int y = y0; y <= y1; ++y)
              for (int x = x0; x <= x1; ++x)
                visit(base + std::size_t((z * kSplit + y) * kSplit + x));
        }
  }

  // The index in TriangleCells::start of fine cell (x, y, z), whose vertex cell has a block.
  std::size_t FineCell(int x, int y, int z) const {
    const int b = triangleCells_.blockOf[vertexGrid_.Index(x / kSplit, y / kSplit, z / kSplit)];
    return std::size_t(b) * kBlock +
           std::size_t(((z % kSplit) * kSplit + y % kSplit) * kSplit + x % kSplit);
  }
  template <class Visit>
  void ForEachCellOfTriangle(int t, const Visit& visit) const;
  // Build's work: for queries in [queryLo, queryHi], and when `queries` is given, only at those
  // points.
  void BuildNear(const TextureMesh& mesh, Vec3<double> queryLo, Vec3<double> queryHi,
                 const std::vector<Vec3<double>>* queries, const ParallelFor& parallel);
  // Whether mesh triangle t's fine cells lie in a vertex cell marked near a query (false for a
  // triangle with a corner that is not usable, which is not intact either).
  bool NearQueries(const std::array<int, 3>& t) const;
  // Marks the usable vertices and the box about them; their number.
  int MarkUsable(Vec3<double>& lo, Vec3<double>& hi);
  // Whether mesh triangle `index` is intact (usable corners of one chart, not degenerate), and
  // then (b − a) × (c − a).
  bool Intact(int index, Vec3<double>& cross) const;
  // Whether the corners of triangle t (known to be vertices of the mesh) share a chart.
  bool OneChart(const std::array<int, 3>& t) const {
    const std::vector<int>& charts = mesh_->charts;
    return charts[std::size_t(t[1])] == charts[std::size_t(t[0])] &&
           charts[std::size_t(t[2])] == charts[std::size_t(t[0])];
  }
  // Intact's test of a triangle whose corners are known to be usable.
  bool OneChartNotFlat(const std::array<int, 3>& t, Vec3<double>& cross) const;
  // The records of the triangles in keptTriangles_ (Triangle with its heights, TriangleUv,
  // TrianglePlanes) and the slack, in pieces that may run at once.
  void FillRecords(const ParallelFor& parallel);
  // Intact mesh triangle `index`'s Triangle (less the heights) and TriangleUv, from its
  // (b − a) × (c − a).
  void FillRecord(int index, Vec3<double> cross, Triangle& tri, TriangleUv& uv) const;
  void FillVertices();
  // Lists the kept triangles in their fine cells; when `marked`, only in vertex cells marked near
  // a point query.
  void FillTriangles(const ParallelFor& parallel, bool marked);
  // `blockRows`: the rows of blocks that pixelHits_ holds.
  void Rasterise(const ParallelFor& parallel, int blockRows);
  double Period(int chart) const;
  bool NormalAgrees(int vertex, Vec3<double> n) const;
  // A query point and normal, and what the float test takes of them, each in four lanes (one
  // per plane): p less the vertex grid's origin in float, the slack of the planes' values there.
  struct Probe {
    Vec3<double> p, n;
    alignas(16) float x[3][4];
    alignas(16) float slack[4];
  };
  Probe ProbeOf(Vec3<double> p, Vec3<double> n) const;
  // A lower bound of the squared distance from the probe's point to triangle t, exact (`inside`)
  // when the point projects into it: the height over the plane and, within the plane, the
  // distance to the line of the edge the projection is beyond; l, the projection's barycentric
  // coordinates. Infinite for a triangle facing away.
  struct Bound {
    double squared;
    bool inside;
    Vec3<double> l;
  };
  Bound BoundOf(const Probe& probe, int t) const;
  // From the float planes, the greater of the height and the distance beyond the edges, less
  // their slack: at most the root of BoundOf(probe, t).squared, so that a value above
  // FloatLimit(s) shows BoundOf(probe, t).squared > s. Whether the triangle faces n is left to
  // BoundOf.
  float LeastDistance(const Probe& probe, int t) const;
  static float FloatLimit(double squared);
  // The nearest triangle so far of a search, its bound, and the float distance beyond which a
  // candidate cannot beat it.
  struct Search {
    double best2 = 0.0;
    float beyond = 0.0f;  // FloatLimit(best2)
    int nearest = -1;
    Bound least{};
  };
  // Brings the search up to date with the triangles listed in fine cell k (an index in
  // TriangleCells::start).
  void SearchCell(std::size_t k, const Probe& probe, Search& search) const;
  // The nearest triangle facing n among those listed in the fine cells `cells`, strictly within
  // `limit`, or −1.
  int NearestTriangle(const CellRange& cells, const Probe& probe, double limit,
                      Vec3<double>& barycentric) const;
  // The same for the cells CellOf(probe.p, kSplit) and limit near_, the first and nearly always
  // the last search of At.
  int NearestInOwnCell(const Probe& probe, Vec3<double>& barycentric) const;
  // Sets every field of `hit` (written in place: a returned UvHit would be copied over it).
  void FromTriangle(int t, Vec3<double> barycentric, UvHit& hit) const;
  UvHit FromSamples(Vec3<double> p, Vec3<double> n) const;
  UvHit FromNearest(Vec3<double> p) const;

  const TextureMesh* mesh_ = nullptr;
  std::vector<char> usable_;                 // per vertex: finite, with uv and chart
  std::vector<Vec3<double>> vertexNormals_;  // unit, area-weighted; 0 without an intact triangle
  // The intact, non-degenerate ones that a query in the box may find, in the mesh's order (after
  // BuildForPixels, the kept ones, by the block of their first pixel centre and its place there,
  // in the mesh's order where they share it)
  std::vector<Triangle> triangles_;
  std::vector<TrianglePlanes> planes_;       // theirs, by the same index
  std::vector<TriangleUv> triangleUvs_;
  // How far the planes' float values may be from those the exact bound computes: slack_·(|x'|₁ +
  // planeReach_).
  double slack_ = 0.0, planeReach_ = 0.0;
  std::vector<CellRange> ranges_;            // per triangle: its fine cells (while building)
  std::vector<int> keptTriangles_;           // per triangle: its index in the mesh (while building)
  // (fine cell, triangle) pairs, in pieces of consecutive triangles (while building)
  std::vector<std::vector<std::pair<std::uint32_t, int>>> pairs_;
  CellRange window_;                         // the fine cells queries in the query box visit
  // Per vertex cell, with point queries: whether one of the points comes within
  // max(reach_, radius_) and a cell and a half of it (while building).
  std::vector<char> nearQuery_;
  std::vector<std::array<int, 3>> vertexCell_;  // per usable vertex, with point queries: its cell
  std::vector<char> nearTriangle_;  // per mesh triangle, with point queries: NearQueries

  double reach_ = 0.0, radius_ = 0.0;
  // Vertices by position, in cells about 2·spacing wide; triangles by their boxes grown by near_
  // (a tenth of the spacing) in the fine cells, so that p's own fine cell lists every triangle
  // within near_ of p, which settles nearly every query.
  double near_ = 0.0;
  float nearLimit_ = 0.0f;  // FloatLimit(near_²)
  Grid vertexGrid_;
  TriangleCells triangleCells_;

  // The squared distance from p to the nearest point of the triangle with corners v[0..2], and
  // that point's barycentric coordinates `w`.
  double ClosestOn(const int* v, const Vec3<double>& p, Vec3<double>& w) const;
  // FromTriangle's answer from a triangle's records.
  static void FromRecord(const Triangle& tri, const TriangleUv& uv, const Vec3<double>& barycentric,
                         UvHit& hit) {
    hit.found = true;
    hit.source = UvSource::Triangle;
    hit.chart = uv.chart;
    const Vec2<double> at = uv.ua + barycentric.y * uv.db + barycentric.z * uv.dc;
    hit.uv = {WrapU(at.x, uv.period), at.y};
    // The linear function with values 0, d1, d2 at a, b, c has gradient d1 g1 + d2 g2.
    hit.dUdP = uv.db.x * tri.g1 + uv.dc.x * tri.g2;
    hit.dVdP = uv.db.y * tri.g1 + uv.dc.y * tri.g2;
  }
  // AtPixel beyond the pixel's own triangle (`own`, or −1): the triangles about it, then a walk.
  bool AtPixelAround(int i, int j, const Vec3<double>& origin, const Vec3<double>& direction,
                     const Vec3<double>& p, const Vec3<double>& n, int own, UvHit& hit) const;

  // BuildForPixels: per pixel of the rectangle (a PixelHit, where pixelBlocks_ says), the
  // triangle its ray meets first, or −1, and the ray's parameter there along CameraDirection
  // (perspective) or CameraView::forward (orthographic) from the pixel's origin; per kept
  // triangle, its pixels' bounds (inclusive).
  CameraView<double> camera_{};
  PixelRays rays_;
  int rect_[4] = {0, 0, 0, 0};     // x0, y0, x1, y1: the kept triangles' pixels
  int request_[4] = {0, 0, 0, 0};  // the pixels asked for; none until a build for pixels
  double pixelNear_ = 0.0;         // a tenth of the spacing
  struct PixelHit {
    double depth;
    int triangle;
  };
  // Where pixel (x, y) of the rectangle keeps its PixelHit: by square blocks of pixels from
  // `origin` (the first pixel asked for), those from block `first` (across, down) on, `across` to
  // a row of them, each block by PlaceInBlock. That place is a column's part plus a row's, each
  // worked out once per build (`column`, `row`, by the pixel's column and row in the frame).
  struct PixelBlocks {
    int origin[2] = {0, 0}, first[2] = {0, 0};
    int across = 0;
    std::vector<std::ptrdiff_t> column, row;
    // Fills `column` and `row` for `columns` × `rows` pixels from the origin.
    void Place(int columns, int rows);
    std::size_t Index(int x, int y) const {
      return std::size_t(column[std::size_t(x)] + row[std::size_t(y)]);
    }
  };
  PixelBlocks pixelBlocks_;
  std::vector<PixelHit> pixelHits_;
  // Per kept triangle, its edge functions di·i + dj·j + at at pixel centres (ProjectToPixel's
  // coordinates), all three ≥ 0 inside, and its pixels' bounds (inclusive, lo/hi [0] columns,
  // [1] rows).
  struct PixelEdges {
    double di[3], dj[3], at[3];
  };
  struct PixelTriangle {
    CellRange bounds;
    PixelEdges edges;
  };
  // Gives in keptBlock_ and keptPlace_ each mesh triangle of [first, last) that the
  // rasterisation keeps (intact, facing the camera, and with a pixel centre of the rectangle
  // within their projection's bounds) the block of its first such centre and the centre's place
  // in the block, −1 as the block of the others, and counts the kept ones per place in `counts`.
  void KeepForPixels(std::size_t first, std::size_t last, std::size_t* counts);
  // A kept triangle's records and what the rasterisation needs of it.
  void FillPixelTriangle(int index, PixelTriangle& kept, Triangle& tri, TriangleUv& uv) const;
  std::vector<Vec2<double>> projected_;  // per vertex: its pixel coordinates, or infinite
  std::vector<PixelTriangle> pixelTriangles_;
  // (While building) per piece of the vertices, how many are usable; per mesh triangle, the
  // block of pixels it is kept in (−1 where it is not) and its place there; per piece of the
  // mesh and place (piece by piece), its kept triangles there, then where the next of them goes;
  // the kept triangles by place; per block, where its first kept triangle goes, then its next;
  // per piece of the records, their pixels. The blocks are the rectangle's, kPixelBlock pixels
  // square, row by row, blockColumns_ to a row; a place is a pixel's within its block, as
  // PlaceInBlock orders them.
  std::vector<std::size_t> pieceStart_;
  std::vector<int> keptBlock_;
  std::vector<std::uint16_t> keptPlace_;
  std::vector<std::size_t> placeCursor_;
  std::vector<int> byPlace_;
  std::vector<std::size_t> blockStart_;
  int blockColumns_ = 0;
  std::vector<std::array<int, 4>> pieceBounds_;
  // The kept triangles by band of rows of blocks, as Grid's cells.
  std::vector<int> bandStart_, bandTriangles_;

  // The walks of the pixels the rasterisation leaves: the twins they cross by (the mesh's, or
  // twins_ paired here).
  const std::vector<int>* twinsOf_ = nullptr;
  std::vector<int> twins_;
  // Per mesh triangle, its records once a walk reached it (the same whichever walk does), and
  // their state: none, being made, intact, not intact.
  struct PixelRecord {
    Triangle tri;
    TriangleUv uv;
  };
  mutable std::vector<PixelRecord> records_;
  mutable std::unique_ptr<std::atomic<unsigned char>[]> recordState_;
  std::size_t recordCapacity_ = 0;
  // Triangle t's records, or null where it is not intact. Made in `own` when no walk made them
  // before, and kept for the others unless one is making them meanwhile.
  const PixelRecord* RecordOf(int t, PixelRecord& own) const;
  // The triangle across edge `edge` of triangle t, or −1.
  int Across(int t, int edge) const;
  // From triangle `start`, crossing the edge opposite the least barycentric coordinate of p's
  // projection on the plane (through a triangle that is not intact to the better of those
  // beyond it) until the projection lies inside: the triangle it stops at, or where it comes
  // back to one it crossed; −1 at a border, where neither beyond is intact, or after kWalkSteps
  // steps.
  int WalkToward(int start, const Vec3<double>& p) const;
  // From `start`, the coordinates the walk toward p gives (as AtPixel says), or false.
  bool BelowHit(int start, const Vec3<double>& origin, const Vec3<double>& direction,
                const Vec3<double>& p, const Vec3<double>& n, UvHit& hit) const;
  // Beyond triangle `broken` (not intact), reached from triangle `from`: the intact one of its
  // other neighbours whose least(Triangle) is greater (the lower index of equals), its records in
  // `record` (in `own` or kept); −1 where neither is intact.
  template <class Least>
  int Through(int from, int broken, const Least& least, PixelRecord& own,
              const PixelRecord*& record) const;
  // Where the ray from `origin` along `direction` meets the triangle's plane: its parameter `s`
  // and the barycentric coordinates `l`; false where they are not finite.
  static bool MeetsPlane(const Triangle& tri, const Vec3<double>& origin,
                         const Vec3<double>& direction, Vec3<double>& l, double& s);
};

inline bool UvLookup::AtPixel(int i, int j, const Vec3<double>& origin,
                              const Vec3<double>& direction, const Vec3<double>& p,
                              const Vec3<double>& n, UvHit& hit) const {
  if (i < request_[0] || i >= request_[2] || j < request_[1] || j >= request_[3]) return false;
  // A pixel beyond the triangles' pixels has none of its own, but may have some about it.
  const bool within = i >= rect_[0] && i < rect_[2] && j >= rect_[1] && j < rect_[3];
  const PixelHit own = within ? pixelHits_[pixelBlocks_.Index(i, j)] : PixelHit{0.0, -1};
  if (own.triangle >= 0) {
    const Triangle& tri = triangles_[std::size_t(own.triangle)];
    if (glm::dot(tri.normal, n) > kTriangleAgreement) {
      const Vec3<double> q = origin + own.depth * direction, d = q - p;
      // Where the ray meets the plane, or where p projects onto it when that is far from p (a
      // grazing ray), if p lies close over the triangle.
      const bool meets = glm::dot(d, d) < pixelNear_ * pixelNear_;
      const Vec3<double> fromA = (meets ? q : p) - tri.a;
      const double ly = glm::dot(fromA, tri.g1), lz = glm::dot(fromA, tri.g2);
      if (meets || (std::fabs(glm::dot(fromA, tri.normal)) < pixelNear_ && ly >= 0.0 && lz >= 0.0 &&
                    ly + lz <= 1.0)) {
        FromRecord(tri, triangleUvs_[std::size_t(own.triangle)], {1.0 - ly - lz, ly, lz}, hit);
        return true;
      }
    }
  }
  return AtPixelAround(i, j, origin, direction, p, n, own.triangle, hit);
}

}  // namespace fm
