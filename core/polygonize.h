#pragma once
// Marching tetrahedra over a box: the triangle mesh that seeds texture-advection samples at the
// first frame (MATH.md §7). Host code; the mesh is only a starting point, its vertices are
// projected onto F = 0 afterwards (project.h), so linear interpolation along edges suffices.
#include <array>
#include <functional>
#include <vector>

#include "box.h"

namespace fm {

struct TriangleMesh {
  std::vector<Vec3<double>> vertices;
  // Each (a, b, c) has (b − a) × (c − a) pointing out of the solid, toward f < 0.
  std::vector<std::array<int, 3>> triangles;
};

// Largest grid accepted: beyond it the corner values alone would take gigabytes.
inline constexpr long long kMaxPolygonizeCells = 1LL << 24;

// Samples f at the corners of a grid over `box` whose cells are at most `spacing` wide and splits
// each cell into the six tetrahedra around its main diagonal (the Freudenthal split, identical in
// every cell, so neighbouring faces match and the mesh is closed wherever the surface stays inside
// the box). Solid is f >= 0. A vertex sits on each grid edge that changes sign and is shared by
// every triangle touching that edge. The output order depends only on the inputs. Throws
// ValueError for spacing <= 0 (or not finite), an empty box, or more than kMaxPolygonizeCells.
TriangleMesh Polygonize(const std::function<double(Vec3<double>)>& f, const Box<double>& box,
                        double spacing);

}  // namespace fm
