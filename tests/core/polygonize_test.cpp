#include "core/polygonize.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/free_form.h"
#include "core/project.h"
#include "core/shapes.h"

namespace fm {
namespace {

double UnitSphere(Vec3<double> p) { return 1.0 - glm::dot(p, p); }
Vec3<double> UnitSphereGradient(Vec3<double> p) { return -2.0 * p; }

const Box<double> kSphereBox{Vec3<double>(-1.2), Vec3<double>(1.2)};

// Every undirected edge in exactly two triangles, once in each direction.
void ExpectClosedAndOriented(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    ASSERT_EQ(count, 1) << edge.first << "->" << edge.second;
    ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << edge.first << "-" << edge.second;
  }
}

TEST(Polygonize, SphereIsClosedOrientedAndOfGenusZero) {
  const TriangleMesh mesh = Polygonize(UnitSphere, kSphereBox, 0.1);
  ASSERT_FALSE(mesh.triangles.empty());
  ExpectClosedAndOriented(mesh);
  std::set<std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) edges.insert(std::minmax(t[e], t[(e + 1) % 3]));
  // Euler characteristic of a sphere.
  EXPECT_EQ(long(mesh.vertices.size()) - long(edges.size()) + long(mesh.triangles.size()), 2);
}

TEST(Polygonize, SphereVerticesNearRadiusAndNormalsOutward) {
  const TriangleMesh mesh = Polygonize(UnitSphere, kSphereBox, 0.1);
  for (const Vec3<double>& v : mesh.vertices) EXPECT_NEAR(glm::length(v), 1.0, 0.01);
  for (const auto& t : mesh.triangles) {
    const Vec3<double> a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Vec3<double> normal = glm::cross(b - a, c - a);
    // A crossing on a corner can make a triangle degenerate; the others must face out.
    if (glm::length(normal) > 1e-12) {
      EXPECT_GT(glm::dot(normal, a + b + c), 0);
    }
  }
}

TEST(Polygonize, SphereVertexCountScalesWithInverseSpacingSquared) {
  // Crossings of lattice edges of length ℓh with a surface of area A number about A ℓ / (2h²)
  // (the mean of |n·u| over directions is 1/2); the Freudenthal lattice has three axis edges,
  // three face diagonals and one body diagonal per corner: Σℓ = 3 + 3√2 + √3 ≈ 8.97, so
  // 4π · 8.97 / 2 ≈ 56.4 / h².
  const size_t coarse = Polygonize(UnitSphere, kSphereBox, 0.1).vertices.size();
  const size_t fine = Polygonize(UnitSphere, kSphereBox, 0.05).vertices.size();
  EXPECT_GT(coarse, 5000u);
  EXPECT_LT(coarse, 6300u);
  EXPECT_GT(fine, 20000u);
  EXPECT_LT(fine, 25200u);
  EXPECT_NEAR(double(fine) / double(coarse), 4.0, 0.2);
}

TEST(Polygonize, SameBitsOnEveryCall) {
  const TriangleMesh a = Polygonize(UnitSphere, kSphereBox, 0.1);
  const TriangleMesh b = Polygonize(UnitSphere, kSphereBox, 0.1);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(
      std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vec3<double>)),
      0);
}

TEST(Polygonize, BadSpacingOrTooManyCellsIsValueError) {
  EXPECT_THROW(Polygonize(UnitSphere, kSphereBox, 0.0), ValueError);
  EXPECT_THROW(Polygonize(UnitSphere, kSphereBox, -0.1), ValueError);
  EXPECT_THROW(Polygonize(UnitSphere, kSphereBox, std::nan("")), ValueError);
  // 2.4 / 0.009 → 267 cells per axis, 1.9e7 > 2^24.
  EXPECT_THROW(Polygonize(UnitSphere, kSphereBox, 0.009), ValueError);
}

TEST(ProjectToSurface, SphereVerticesLandOnTheSurface) {
  const TriangleMesh mesh = Polygonize(UnitSphere, kSphereBox, 0.1);
  for (Vec3<double> p : mesh.vertices) {
    const int steps = ProjectToSurface(UnitSphere, UnitSphereGradient, p, 20, 1e-12, 0.1);
    ASSERT_GE(steps, 0);
    ASSERT_LT(steps, 20);
    EXPECT_LT(Abs(UnitSphere(p)) / glm::length(UnitSphereGradient(p)), 1e-10);
  }
}

TEST(ProjectToSurface, FreeFormWithPerturbationsLandsOnTheSurface) {
  const std::vector<Perturbation<double>> perturbations = {
      {SphereQuadric({0.8, 0.0, 0.0}, 0.5), 3.0},
      {EllipsoidQuadric({-0.2, 0.5, 0.4}, {0.4, 0.3, 0.5}), -2.0}};
  const FreeFormView<double> ff{EllipsoidQuadric({0, 0, 0}, {1.0, 0.8, 0.6}),
                                perturbations.data(),
                                int(perturbations.size()),
                                3,
                                {},
                                0};
  const auto value = [&](Vec3<double> p) { return FreeFormValue(ff, p); };
  const auto gradient = [&](Vec3<double> p) { return FreeFormGradient(ff, p); };
  const TriangleMesh mesh = Polygonize(value, {Vec3<double>(-1.6), Vec3<double>(1.6)}, 0.1);
  ASSERT_GT(mesh.vertices.size(), 1000u);
  ExpectClosedAndOriented(mesh);
  for (Vec3<double> p : mesh.vertices) {
    ASSERT_GE(ProjectToSurface(value, gradient, p, 50, 1e-10, 0.05), 0);
    EXPECT_LT(Abs(value(p)) / glm::length(gradient(p)), 1e-8);
  }
}

TEST(ProjectToSurface, VanishingGradientReturnsMinusOne) {
  Vec3<double> p(0.0);
  EXPECT_EQ(ProjectToSurface(UnitSphere, UnitSphereGradient, p, 20, 1e-12, 0.1), -1);
  EXPECT_EQ(p, Vec3<double>(0.0));
}

TEST(ProjectToSurface, StepsAreClampedToTheMaximumLength) {
  // From r = 3 the Newton step is (r² − 1) / (2r) = 4/3; clamped, one step moves exactly 0.25.
  Vec3<double> p(3.0, 0.0, 0.0);
  EXPECT_EQ(ProjectToSurface(UnitSphere, UnitSphereGradient, p, 1, 1e-12, 0.25), 1);
  EXPECT_DOUBLE_EQ(p.x, 2.75);
}

}  // namespace
}  // namespace fm
