#pragma once
// Texture coordinates on free forms (MATH.md §7, the project's reconstruction of the seed's
// texture advection): charts that give a point its (u, v) when samples are seeded, the advected
// sample mesh a frame is textured from, and what colours it. Host code.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "affine.h"

namespace fm {

enum class ChartKind {
  Planar,      // u, v = x, y of the chart frame
  Spherical,   // u = longitude about z / 2π in [0, 1), v = polar angle from +z / π in [0, 1]
  Cylindrical  // u = angle about z / 2π in [0, 1), v = z
};

// A chart as the scene chooses it. `frame` maps object-local points into the chart's frame
// (for a base chart: the base quadric's own frame, where an ellipsoid is the unit sphere and a
// cylinder the unit cylinder about z). With `centerOnComponent`, each connected piece of the
// seeded surface gets its own chart, centred on the piece's centroid (taken in the chart frame).
// (u, v) is then scaled by `scale`: the number of texture repeats around and along.
struct ChartSpec {
  ChartKind kind = ChartKind::Spherical;
  Affine frame;
  bool centerOnComponent = false;
  Vec2<double> scale{1.0};
};

// One chart of one seeded piece: object-local point to (u, v).
struct Chart {
  ChartKind kind = ChartKind::Spherical;
  Affine toChart;  // object-local to the chart frame, centring included
  Vec2<double> scale{1.0};

  // The period of u: scale.x for the angular charts, 0 (none) for planar.
  double UPeriod() const { return kind == ChartKind::Planar ? 0.0 : scale.x; }
};

inline Chart MakeChart(const ChartSpec& spec, Vec3<double> centroidInChartFrame) {
  Chart c{spec.kind, spec.frame, spec.scale};
  if (spec.centerOnComponent) c.toChart.offset -= centroidInChartFrame;
  return c;
}

inline constexpr double kTwoPi = 6.283185307179586476925286766559;

inline Vec2<double> ChartUv(const Chart& chart, Vec3<double> local) {
  const Vec3<double> p = chart.toChart(local);
  Vec2<double> uv(0.0);
  switch (chart.kind) {
    case ChartKind::Planar:
      uv = {p.x, p.y};
      break;
    case ChartKind::Spherical: {
      const double r = glm::length(p);
      uv.x = std::atan2(p.y, p.x) / kTwoPi + 0.5;
      uv.y = r > 0.0 ? std::acos(std::clamp(p.z / r, -1.0, 1.0)) / (0.5 * kTwoPi) : 0.5;
      break;
    }
    case ChartKind::Cylindrical:
      uv = {std::atan2(p.y, p.x) / kTwoPi + 0.5, p.z};
      break;
  }
  if (uv.x >= 1.0) uv.x = 0.0;  // atan2 = π exactly
  return uv * chart.scale;
}

// u moved by whole periods to lie within half a period of `reference`: coordinates on either
// side of a seam (0.99 and 0.01) are interpolated as neighbours (0.99 and 1.01), never across
// the whole chart. A period of 0 means no seam.
inline double Unwrap(double u, double reference, double period) {
  if (!(period > 0.0)) return u;
  return u - period * RoundOf((u - reference) / period);
}

// The advected samples of one textured object at one frame, in world coordinates. Every vertex
// belongs to one chart; a triangle joins three vertices of the same chart and is listed only
// while intact (not torn apart by the motion).
struct TextureMesh {
  std::vector<Vec3<double>> positions;
  std::vector<Vec2<double>> uvs;
  std::vector<int> charts;          // per vertex
  std::vector<double> uPeriods;     // per chart: Chart::UPeriod
  std::vector<std::array<int, 3>> triangles;
  // Per half-edge 3 t + e (triangle t's edge from corner e to corner e + 1): the half-edge of the
  // other triangle along it (HalfEdgeTwins), or −1 on a border. Empty when not known: a lookup
  // then pairs them itself.
  std::vector<int> twins;
  double spacing = 0.0;             // the seeding spacing, in world units
};

// Pairs each half-edge of `triangles` with the one running the other way along the same edge;
// an edge that is not shared by exactly two oppositely oriented triangles is a border on every
// side (−1).
std::vector<int> HalfEdgeTwins(const std::vector<std::array<int, 3>>& triangles);

// What colours a textured object: an image (read through OpenImageIO's TextureSystem, filtered
// by MipTexture; wrapping in u, clamped in v on a sphere's chart), or a checker of `checks` squares per unit of u and v.
struct TextureSource {
  enum class Kind { Checker, Image } kind = Kind::Checker;
  std::string path;  // Image: as the loader resolved it
  double checks = 8.0;
  Vec3<double> colorA{0.9}, colorB{0.1};  // Checker: linear RGB
};

// Colour of the built-in checker at (u, v).
inline Vec3<double> CheckerColor(const TextureSource& s, Vec2<double> uv) {
  const long long a = (long long)std::floor(uv.x * s.checks);
  const long long b = (long long)std::floor(uv.y * s.checks);
  return ((a + b) & 1) ? s.colorB : s.colorA;
}

// A free-form object of the scene with a texture: SceneData::objects[object] is coloured by
// `source` at the (u, v) that `mesh` gives its surface points.
struct TexturedObject {
  int object = 0;
  TextureSource source;
  TextureMesh mesh;
};

}  // namespace fm
