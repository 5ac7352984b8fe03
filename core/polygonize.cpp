#include "core/polygonize.h"

#include <string>
#include <unordered_map>

#include "core/error.h"

namespace fm {
namespace {

// A triangle of a tetrahedron case, each vertex named by the grid edge (two local cube corners)
// it lies on.
struct EdgeTriangle {
  std::array<std::array<int, 2>, 3> edges;
};

struct TetCase {
  std::vector<EdgeTriangle> triangles;
};

// Local cube corner c has offset (c & 1, c >> 1 & 1, c >> 2 & 1).
Vec3<double> CornerOffset(int c) { return Vec3<double>(c & 1, (c >> 1) & 1, (c >> 2) & 1); }

// The six tetrahedra 0 → e_a → e_a + e_b → 7, one per order of the axes.
constexpr std::array<std::array<int, 4>, 6> kTets = {
    {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}}};

// Orients a polygon whose vertices lie on the given edges so that its normal points from the
// inside corners toward the outside ones. The orientation of such a polygon does not change while
// its vertices slide along their open edges, so deciding it at the edge midpoints of the unit
// cube decides it for every crossing; a per-axis positive scaling of the cell keeps it too.
void Orient(std::vector<std::array<int, 2>>& polygon, Vec3<double> inToOut) {
  std::vector<Vec3<double>> mid;
  for (const auto& e : polygon) mid.push_back(0.5 * (CornerOffset(e[0]) + CornerOffset(e[1])));
  Vec3<double> normal(0.0);
  for (size_t i = 1; i + 1 < mid.size(); ++i)
    normal += glm::cross(mid[i] - mid[0], mid[i + 1] - mid[0]);
  if (glm::dot(normal, inToOut) < 0) std::swap(polygon[1], polygon.back());
}

// Triangles for every tetrahedron and every inside/outside pattern of its four corners.
std::array<std::array<TetCase, 16>, 6> BuildCases() {
  std::array<std::array<TetCase, 16>, 6> cases;
  for (int t = 0; t < 6; ++t) {
    for (int mask = 0; mask < 16; ++mask) {
      std::vector<int> in, out;
      Vec3<double> inToOut(0.0);
      for (int v = 0; v < 4; ++v) {
        const int c = kTets[t][v];
        if (mask >> v & 1) {
          in.push_back(c);
          inToOut -= CornerOffset(c);
        } else {
          out.push_back(c);
          inToOut += CornerOffset(c);
        }
      }
      std::vector<std::array<int, 2>> polygon;  // edges as (inside corner, outside corner)
      if (in.size() == 1 || in.size() == 3) {
        const bool oneIn = in.size() == 1;
        const int apex = oneIn ? in[0] : out[0];
        for (int c : oneIn ? out : in)
          polygon.push_back(oneIn ? std::array<int, 2>{apex, c} : std::array<int, 2>{c, apex});
      } else if (in.size() == 2) {
        // A cycle around the tetrahedron: consecutive edges share a corner.
        polygon = {{in[0], out[0]}, {in[0], out[1]}, {in[1], out[1]}, {in[1], out[0]}};
      } else {
        continue;
      }
      Orient(polygon, inToOut);
      for (size_t i = 1; i + 1 < polygon.size(); ++i)
        cases[t][mask].triangles.push_back({{polygon[0], polygon[i], polygon[i + 1]}});
    }
  }
  return cases;
}

}  // namespace

TriangleMesh Polygonize(const std::function<double(Vec3<double>)>& f, const Box<double>& box,
                        double spacing) {
  if (!(spacing > 0) || !IsFinite(spacing))
    throw ValueError("polygonize: spacing must be positive, got " + std::to_string(spacing));
  if (box.Empty()) throw ValueError("polygonize: empty box");
  const Vec3<double> extent = box.hi - box.lo;
  std::array<long long, 3> n{};
  double cells = 1;
  for (int axis = 0; axis < 3; ++axis) {
    const double count = Max(1.0, std::ceil(extent[axis] / spacing));
    cells *= count;  // in double: the per-axis counts alone may overflow an integer product
    if (!(cells <= double(kMaxPolygonizeCells)))
      throw ValueError("polygonize: more than 2^24 grid cells at spacing " +
                       std::to_string(spacing));
    n[axis] = (long long)count;
  }
  const long long nx = n[0] + 1, ny = n[1] + 1, nz = n[2] + 1;
  const auto Index = [&](long long i, long long j, long long k) { return (k * ny + j) * nx + i; };
  // Corners at lo + extent · i / n, so the grid ends exactly on hi.
  const auto Corner = [&](long long i, long long j, long long k) {
    return box.lo + extent * Vec3<double>(double(i) / n[0], double(j) / n[1], double(k) / n[2]);
  };

  std::vector<double> values(size_t(nx * ny * nz));
  for (long long k = 0; k < nz; ++k)
    for (long long j = 0; j < ny; ++j)
      for (long long i = 0; i < nx; ++i) values[size_t(Index(i, j, k))] = f(Corner(i, j, k));

  static const std::array<std::array<TetCase, 16>, 6> kCases = BuildCases();
  TriangleMesh mesh;
  std::unordered_map<unsigned long long, int> edgeVertex;
  const unsigned long long cornerCount = (unsigned long long)(nx * ny * nz);
  for (long long k = 0; k + 1 < nz; ++k) {
    for (long long j = 0; j + 1 < ny; ++j) {
      for (long long i = 0; i + 1 < nx; ++i) {
        std::array<long long, 8> index;
        std::array<bool, 8> inside;
        for (int c = 0; c < 8; ++c) {
          index[c] = Index(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1));
          inside[c] = values[size_t(index[c])] >= 0;  // NaN counts as outside
        }
        for (int t = 0; t < 6; ++t) {
          int mask = 0;
          for (int v = 0; v < 4; ++v) mask |= int(inside[kTets[t][v]]) << v;
          for (const EdgeTriangle& tri : kCases[t][mask].triangles) {
            std::array<int, 3> out;
            for (int v = 0; v < 3; ++v) {
              const int cIn = tri.edges[v][0], cOut = tri.edges[v][1];
              const unsigned long long a = index[cIn], b = index[cOut];
              const unsigned long long key = a < b ? a * cornerCount + b : b * cornerCount + a;
              auto [it, added] = edgeVertex.try_emplace(key, int(mesh.vertices.size()));
              if (added) {
                // fIn >= 0 > fOut, so the denominator is positive and s lies in [0, 1).
                const double fIn = values[a], fOut = values[b];
                const double s = fIn / (fIn - fOut);
                const Vec3<double> pIn =
                    Corner(i + (cIn & 1), j + (cIn >> 1 & 1), k + (cIn >> 2 & 1));
                const Vec3<double> pOut =
                    Corner(i + (cOut & 1), j + (cOut >> 1 & 1), k + (cOut >> 2 & 1));
                mesh.vertices.push_back(pIn + s * (pOut - pIn));
              }
              out[v] = it->second;
            }
            mesh.triangles.push_back(out);
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace fm
