// Description structs to world-space SceneData: named shapes against their analytic
// coefficients, transforms against transformed sample points, defaults, materials, lights,
// bounds, and the scenes the documentation shows.
#include "anim/scene_build.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "anim/scene_loader.h"
#include "core/bounds.h"
#include "doc_examples.h"

namespace fm {
namespace {

using V = Vec3<double>;

// Relative to the size of the terms that meet in the value.
void ExpectClose(double actual, double expected, double scale, const std::string& what = {}) {
  EXPECT_NEAR(actual, expected, 1e-12 * (1.0 + std::fabs(scale))) << what;
}

// Points are moved by explicit formulas, not by AffineFromTrs, so that the test checks the
// documented order: scale, then rotate about x, then y, then z (degrees), then translate.
V RotateX(V p, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  return {p.x, c * p.y - s * p.z, s * p.y + c * p.z};
}
V RotateY(V p, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  return {c * p.x + s * p.z, p.y, -s * p.x + c * p.z};
}
V RotateZ(V p, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  return {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
}
V Apply(const TransformDesc& t, V p) {
  p *= t.scale;
  p = RotateZ(RotateY(RotateX(p, t.rotateDegrees.x), t.rotateDegrees.y), t.rotateDegrees.z);
  return p + t.translate;
}

V RandomPoint(std::mt19937_64& rng, double extent) {
  std::uniform_real_distribution<double> u(-extent, extent);
  return {u(rng), u(rng), u(rng)};
}

ShapeDesc Sphere(V center, double radius) {
  ShapeDesc s;
  s.kind = ShapeKind::Sphere;
  s.center = center;
  s.radius = radius;
  return s;
}

ObjectDesc SphereObject(V center, double radius) {
  ObjectDesc o;
  o.name = "ball";
  o.freeform.base = Sphere(center, radius);
  return o;
}

SceneDesc OneObjectScene(const ObjectDesc& o) {
  SceneDesc d;
  d.objects.push_back(o);
  return d;
}

// ---- Named shapes against the analytic coefficients (MATH.md §2)

TEST(SceneBuild, SphereCoefficientsMatchTheFormula) {
  // 1 - |p - c|²/r²: qxx = qyy = qzz = -1/r², q_i = 2 c_i/r², q0 = 1 - |c|²/r².
  const V c(0.5, -2.0, 3.25);
  const double r = 0.75, w = 1.0 / (r * r);
  const Quadric<double> q = ShapeQuadric(Sphere(c, r));
  const double expected[kQuadricCoeffs] = {
      -w, -w, -w, 0, 0, 0, 2 * c.x * w, 2 * c.y * w, 2 * c.z * w, 1 - glm::dot(c, c) * w};
  for (int i = 0; i < kQuadricCoeffs; ++i) ExpectClose(q.c[i], expected[i], expected[i]);
  EXPECT_DOUBLE_EQ(q.Value(c), 1.0);
  EXPECT_NEAR(q.Value(c + V(0, r, 0)), 0.0, 1e-14);
}

TEST(SceneBuild, EllipsoidCoefficientsMatchTheFormula) {
  // 1 - Σ ((p_i - c_i)/r_i)².
  ShapeDesc s;
  s.kind = ShapeKind::Ellipsoid;
  s.center = V(-1.0, 0.25, 4.0);
  s.radii = V(1.0, 0.8, 0.6);
  const Quadric<double> q = ShapeQuadric(s);
  const V w = 1.0 / (s.radii * s.radii);
  const V c = s.center;
  const double expected[kQuadricCoeffs] = {
      -w.x,
      -w.y,
      -w.z,
      0,
      0,
      0,
      2 * c.x * w.x,
      2 * c.y * w.y,
      2 * c.z * w.z,
      1 - (c.x * c.x * w.x + c.y * c.y * w.y + c.z * c.z * w.z)};
  for (int i = 0; i < kQuadricCoeffs; ++i) ExpectClose(q.c[i], expected[i], expected[i]);
  // The seed's Fig. 2 base, radii 1, 0.8, 0.6 at the origin: [-1, -1.5625, -2.777…, 0…, 1].
  s.center = V(0.0);
  const Quadric<double> fig2 = ShapeQuadric(s);
  EXPECT_DOUBLE_EQ(fig2.c[kXX], -1.0);
  EXPECT_DOUBLE_EQ(fig2.c[kYY], -1.5625);
  EXPECT_NEAR(fig2.c[kZZ], -2.777778, 1e-6);
  EXPECT_DOUBLE_EQ(fig2.c[k0], 1.0);
}

TEST(SceneBuild, OtherShapesMatchTheirFormulasAtSamplePoints) {
  std::mt19937_64 rng(20240611);
  ShapeDesc plane;
  plane.kind = ShapeKind::Plane;
  plane.normal = V(1, 2, 2);  // unit normal (1, 2, 2)/3
  plane.offset = 0.5;
  ShapeDesc cylinder;
  cylinder.kind = ShapeKind::Cylinder;
  cylinder.center = V(1, 0, -1);
  cylinder.axis = V(0, 3, 0);
  cylinder.radius = 0.5;
  ShapeDesc cone;
  cone.kind = ShapeKind::Cone;
  cone.apex = V(0, 0, 1);
  cone.axis = V(0, 0, -2);
  cone.angleDegrees = 30;
  ShapeDesc paraboloid;
  paraboloid.kind = ShapeKind::Paraboloid;
  paraboloid.vertex = V(0, -1, 0);
  paraboloid.axis = V(0, 1, 0);
  paraboloid.radius = 2;
  ShapeDesc hyperboloid;
  hyperboloid.kind = ShapeKind::Hyperboloid;
  hyperboloid.center = V(0.5, 0, 0);
  hyperboloid.axis = V(1, 0, 0);
  hyperboloid.radius = 0.5;
  hyperboloid.height = 2;
  const Quadric<double> qPlane = ShapeQuadric(plane), qCylinder = ShapeQuadric(cylinder),
                        qCone = ShapeQuadric(cone), qParaboloid = ShapeQuadric(paraboloid);
  hyperboloid.sheets = 1;
  const Quadric<double> qHyper1 = ShapeQuadric(hyperboloid);
  hyperboloid.sheets = 2;
  const Quadric<double> qHyper2 = ShapeQuadric(hyperboloid);
  const double cos30 = std::cos(std::numbers::pi / 6);
  for (int i = 0; i < 200; ++i) {
    const V p = RandomPoint(rng, 3.0);
    ExpectClose(qPlane.Value(p), 0.5 - glm::dot(V(1, 2, 2) / 3.0, p), 3.0, "plane");
    const V dc = p - cylinder.center;
    ExpectClose(qCylinder.Value(p), 1.0 - (dc.x * dc.x + dc.z * dc.z) / 0.25, 40.0, "cylinder");
    const V da = p - cone.apex;
    ExpectClose(qCone.Value(p), da.z * da.z - cos30 * cos30 * glm::dot(da, da), 20.0, "cone");
    const V dv = p - paraboloid.vertex;
    ExpectClose(qParaboloid.Value(p), dv.y - (dv.x * dv.x + dv.z * dv.z) / 4.0, 10.0, "paraboloid");
    const V dh = p - hyperboloid.center;
    const double h2 = dh.x * dh.x / 4.0, r2 = (dh.y * dh.y + dh.z * dh.z) / 0.25;
    ExpectClose(qHyper1.Value(p), 1.0 + h2 - r2, 80.0, "hyperboloid, one sheet");
    ExpectClose(qHyper2.Value(p), h2 - r2 - 1.0, 80.0, "hyperboloid, two sheets");
  }
}

// ---- Transforms against transformed sample points

TEST(SceneBuild, ObjectAndPerturbationTransformsAgreeWithMovedPoints) {
  std::mt19937_64 rng(7);
  ObjectDesc o;
  o.name = "moved";
  o.transform = {V(1.5, -2.0, 0.25), V(30, -45, 60), V(1.5, 0.5, 2.0)};
  ShapeDesc base;
  base.kind = ShapeKind::Ellipsoid;
  base.center = V(0.1, 0.2, -0.3);
  base.radii = V(1.0, 0.8, 0.6);
  base.transform = {V(0.0, 0.5, 0.0), V(0, 0, 20), V(1.2)};
  o.freeform.base = base;
  PerturbationDesc p0{Sphere(V(0.5, 0, 0), 0.3), 2.5, {}};
  p0.shape.transform = {V(0.1, 0.2, 0.3), V(10, 20, 30), V(0.5, 1.0, 1.5)};
  PerturbationDesc p1;
  p1.factor = -1.0;
  p1.shape.kind = ShapeKind::Quadric;
  p1.shape.coefficients = {-4, -3, -2, 0.5, -0.25, 0.125, 1, 2, 3, -0.5};
  p1.shape.transform = {V(-0.5, 0.0, 1.0), V(-90, 45, 0), V(-1.0, 2.0, 1.0)};
  o.freeform.perturbations = {p0, p1};

  const WorldFreeForm w = ObjectInWorld(o);
  ASSERT_EQ(w.perturbations.size(), 2u);
  EXPECT_EQ(w.perturbations[0].factor, 2.5);
  EXPECT_EQ(w.perturbations[1].factor, -1.0);

  // The local quadrics, before any transform.
  auto local = [](ShapeDesc s) {
    s.transform = {};
    return ShapeQuadric(s);
  };
  const Quadric<double> baseLocal = local(base);
  const Quadric<double> p0Local = local(p0.shape), p1Local = local(p1.shape);
  for (int i = 0; i < 500; ++i) {
    const V x = RandomPoint(rng, 2.0);
    // The shape's own transform first, then the object's.
    const V worldBase = Apply(o.transform, Apply(base.transform, x));
    ExpectClose(w.base.Value(worldBase), baseLocal.Value(x), 10.0, "base");
    const V world0 = Apply(o.transform, Apply(p0.shape.transform, x));
    ExpectClose(w.perturbations[0].quadric.Value(world0), p0Local.Value(x), 50.0, "sphere");
    const V world1 = Apply(o.transform, Apply(p1.shape.transform, x));
    ExpectClose(w.perturbations[1].quadric.Value(world1), p1Local.Value(x), 50.0, "quadric");
    // ShapeQuadric is the shape in its object frame: its own transform applied.
    const V object0 = Apply(p0.shape.transform, x);
    ExpectClose(ShapeQuadric(p0.shape).Value(object0), p0Local.Value(x), 50.0, "object frame");
  }
}

TEST(SceneBuild, RotationTurnsXTowardYAboutZ) {
  // A sphere at +x, rotated 90° about z, lands at +y.
  ObjectDesc o = SphereObject(V(2, 0, 0), 0.5);
  o.transform.rotateDegrees = V(0, 0, 90);
  const WorldFreeForm w = ObjectInWorld(o);
  EXPECT_NEAR(w.base.Value(V(0, 2, 0)), 1.0, 1e-12);
  EXPECT_NEAR(w.bounds.lo.y, 1.5, 1e-9);
  EXPECT_NEAR(w.bounds.hi.y, 2.5, 1e-9);
  EXPECT_NEAR(w.bounds.lo.x, -0.5, 1e-9);
}

TEST(SceneBuild, TransformsFromTheFileMatchTheHandMadeOnes) {
  const SceneDesc d = LoadSceneText(R"(format: 1
objects:
  - translate: [1, 2, 3]
    rotate: [10, 20, 30]
    scale: [1, 2, 0.5]
    freeform:
      base: {shape: sphere, center: [0.5, 0, 0], radius: 1, scale: 2}
)",
                                    "t.yaml");
  ObjectDesc o = SphereObject(V(0.5, 0, 0), 1.0);
  o.transform = {V(1, 2, 3), V(10, 20, 30), V(1, 2, 0.5)};
  o.freeform.base.transform.scale = V(2.0);
  const Quadric<double> fromFile = ObjectInWorld(d.objects[0]).base;
  const Quadric<double> byHand = ObjectInWorld(o).base;
  for (int i = 0; i < kQuadricCoeffs; ++i) EXPECT_EQ(fromFile.c[i], byHand.c[i]) << i;
}

// ---- Defaults, lights, materials, camera

TEST(SceneBuild, DefaultsReachTheBuiltScene) {
  const SceneData s = BuildScene(LoadSceneText(R"(format: 1
objects:
  - freeform: {base: {shape: sphere, radius: 1}}
)",
                                               "d.yaml"));
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  EXPECT_EQ(s.background, V(0.0));
  EXPECT_EQ(s.backgroundAlpha, 0.0);
  EXPECT_FALSE(s.camera.orthographic);
  EXPECT_EQ(s.camera.position, V(0, 0, 4));
  EXPECT_EQ(s.camera.forward, V(0, 0, -1));
  EXPECT_EQ(s.camera.right, V(1, 0, 0));
  EXPECT_EQ(s.camera.up, V(0, 1, 0));
  EXPECT_DOUBLE_EQ(s.camera.tanHalfFovY, std::tan(20.0 * std::numbers::pi / 180.0));
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_EQ(s.camera.height, 480);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].kind, LightKind::Directional);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(s.lights[0].vector[i], -1.0 / std::sqrt(3.0));
  EXPECT_EQ(s.lights[0].radiance, V(1.0));
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].color, V(0.8));
  EXPECT_EQ(s.materials[0].ambient, 0.1);
  EXPECT_EQ(s.materials[0].diffuse, 0.8);
  EXPECT_EQ(s.materials[0].specular, 0.4);
  EXPECT_EQ(s.materials[0].shininess, 32.0);
  ASSERT_EQ(s.objects.size(), 1u);
  const FreeFormData& ff = s.objects[0];
  EXPECT_EQ(ff.name, "object0");
  EXPECT_EQ(ff.degree, 3);
  EXPECT_EQ(ff.material, 0);
  EXPECT_TRUE(ff.perturbations.empty());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ff.bounds.lo[i], -1.0, 1e-9);
    EXPECT_NEAR(ff.bounds.hi[i], 1.0, 1e-9);
    EXPECT_LE(ff.bounds.lo[i], -1.0);  // padded outward, never cutting the surface
    EXPECT_GE(ff.bounds.hi[i], 1.0);
  }
}

TEST(SceneBuild, LightRadianceIsColourTimesIntensity) {
  SceneDesc d = OneObjectScene(SphereObject(V(0.0), 1.0));
  LightDesc point;
  point.kind = LightKind::Point;
  point.position = V(2, 3, 4);
  point.color = V(1.0, 0.5, 0.25);
  point.intensity = 20;
  LightDesc sun;
  sun.direction = V(0, -2, 0);
  sun.intensity = 0.5;
  d.lights = {point, sun};
  const SceneData s = BuildScene(d);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].kind, LightKind::Point);
  EXPECT_EQ(s.lights[0].vector, V(2, 3, 4));
  EXPECT_EQ(s.lights[0].radiance, V(20, 10, 5));
  EXPECT_EQ(s.lights[1].kind, LightKind::Directional);
  EXPECT_EQ(s.lights[1].vector, V(0, -1, 0));
  EXPECT_EQ(s.lights[1].radiance, V(0.5));
}

TEST(SceneBuild, NamedMaterialsComeFirstAndAreShared) {
  const SceneData s = BuildScene(LoadSceneText(R"(format: 1
materials:
  red: {color: [0.8, 0.1, 0.1]}
  blue: {color: [0.1, 0.1, 0.8], shininess: 5}
objects:
  - material: blue
    freeform: {base: {shape: sphere, radius: 1}}
  - material: {color: [0, 1, 0]}
    freeform: {base: {shape: sphere, radius: 1}}
  - freeform: {base: {shape: sphere, radius: 1}}
  - material: blue
    freeform: {base: {shape: sphere, radius: 1}}
)",
                                               "m.yaml"));
  ASSERT_EQ(s.materials.size(), 4u);
  EXPECT_EQ(s.materials[0].color, V(0.8, 0.1, 0.1));
  EXPECT_EQ(s.materials[1].shininess, 5.0);
  EXPECT_EQ(s.objects[0].material, 1);
  EXPECT_EQ(s.objects[1].material, 2);
  EXPECT_EQ(s.materials[2].color, V(0, 1, 0));
  EXPECT_EQ(s.objects[2].material, 3);
  EXPECT_EQ(s.materials[3].color, V(0.8));
  EXPECT_EQ(s.objects[3].material, 1);
}

TEST(SceneBuild, OrthographicCameraSeesItsHeight) {
  SceneDesc d = OneObjectScene(SphereObject(V(0.0), 1.0));
  d.camera.projection = Projection::Orthographic;
  d.camera.position = V(0, 5, 0);
  d.camera.up = V(0, 0, -1);
  d.camera.height = 3;
  d.image = {100, 50};
  const SceneData s = BuildScene(d);
  EXPECT_TRUE(s.camera.orthographic);
  EXPECT_EQ(s.camera.halfHeight, 1.5);
  EXPECT_EQ(s.camera.forward, V(0, -1, 0));
  EXPECT_EQ(s.camera.up, V(0, 0, -1));
  EXPECT_EQ(s.camera.width, 100);
  EXPECT_EQ(s.camera.height, 50);
}

// ---- Bounds

TEST(SceneBuild, FileBoundsAreIntersectedWithTheAutomaticBox) {
  ObjectDesc o = SphereObject(V(0.0), 1.0);
  o.bounds = Box<double>{V(-2, -2, 0), V(2, 0.5, 2)};
  const WorldFreeForm w = ObjectInWorld(o);
  ASSERT_EQ(w.problem, ObjectProblem::None);
  EXPECT_NEAR(w.bounds.lo.x, -1.0, 1e-9);
  EXPECT_EQ(w.bounds.lo.z, 0.0);
  EXPECT_EQ(w.bounds.hi.y, 0.5);
  EXPECT_NEAR(w.bounds.hi.z, 1.0, 1e-9);
}

TEST(SceneBuild, UnboundedObjectsTakeTheFileBox) {
  ObjectDesc o;
  o.freeform.base.kind = ShapeKind::Cylinder;
  o.freeform.base.radius = 1;
  EXPECT_EQ(ObjectInWorld(o).problem, ObjectProblem::Unbounded);
  o.bounds = Box<double>{V(-3, -3, -1), V(3, 3, 1)};
  const WorldFreeForm w = ObjectInWorld(o);
  ASSERT_EQ(w.problem, ObjectProblem::None);
  EXPECT_EQ(w.bounds.lo, V(-3, -3, -1));
  EXPECT_EQ(w.bounds.hi, V(3, 3, 1));
}

TEST(SceneBuild, OnlyPositivePerturbationsWidenTheBox) {
  ObjectDesc o = SphereObject(V(0.0), 1.0);
  o.freeform.perturbations = {{Sphere(V(1.5, 0, 0), 0.5), 2.0, {}},
                              {Sphere(V(0, -1.5, 0), 1.0), -2.0, {}}};
  const WorldFreeForm w = ObjectInWorld(o);
  ASSERT_EQ(w.problem, ObjectProblem::None);
  EXPECT_NEAR(w.bounds.hi.x, 2.0, 1e-9);
  EXPECT_NEAR(w.bounds.lo.y, -1.0, 1e-9);
  // A positive unbounded perturbation leaves no box.
  ShapeDesc plane;
  plane.kind = ShapeKind::Plane;
  o.freeform.perturbations.push_back({plane, 1.0, {}});
  EXPECT_EQ(ObjectInWorld(o).problem, ObjectProblem::Unbounded);
  o.freeform.perturbations.back().factor = -1.0;
  EXPECT_EQ(ObjectInWorld(o).problem, ObjectProblem::None);
}

TEST(SceneBuild, DescriptionsTheLoaderWouldRefuseThrowValueError) {
  ObjectDesc cylinder;
  cylinder.freeform.base.kind = ShapeKind::Cylinder;
  EXPECT_THROW(BuildScene(OneObjectScene(cylinder)), ValueError);
  ObjectDesc named = SphereObject(V(0.0), 1.0);
  named.materialName = "missing";
  EXPECT_THROW(BuildScene(OneObjectScene(named)), ValueError);
  SceneDesc blind = OneObjectScene(SphereObject(V(0.0), 1.0));
  blind.camera.up = V(0, 0, 1);  // along the default view direction
  EXPECT_THROW(BuildScene(blind), ValueError);
  EXPECT_EQ(CheckCamera(blind.camera), CameraProblem::UpParallel);
  blind.camera.lookAt = blind.camera.position;
  EXPECT_EQ(CheckCamera(blind.camera), CameraProblem::NoViewDirection);
}

// ---- Whole scenes

// The scene of the format's description, every section given.
const char* kExample = R"(format: 1
image: {width: 640, height: 480}
background: [0.02, 0.02, 0.03]
background_alpha: 0
camera:
  type: perspective
  position: [0, 0, 4]
  look_at: [0, 0, 0]
  up: [0, 1, 0]
  fov_y: 40
lights:
  - {type: directional, direction: [-1, -1, -1], color: [1, 1, 1], intensity: 1}
  - {type: point, position: [2, 3, 4], color: [1, 1, 1], intensity: 20}
materials:
  red: {color: [0.8, 0.1, 0.1], ambient: 0.1, diffuse: 0.8, specular: 0.4, shininess: 32}
objects:
  - name: drop
    material: red
    translate: [0, 0, 0]
    rotate: [0, 0, 0]
    scale: 1
    bounds: {min: [-2, -2, -2], max: [2, 2, 2]}
    freeform:
      base: [-1, -1.5625, -2.777778, 0, 0, 0, 0, 0, 0, 1]
      degree: 3
      perturbations:
        - {quadric: [-4, -4, -4, 0, 0, 0, 6.4, 0, 0, -1.56], factor: 3.0}
        - {shape: sphere, center: [0.5, 0, 0], radius: 0.3, factor: -2, translate: [0, 0.1, 0], rotate: [0, 0, 15], scale: 1.2}
)";

TEST(SceneBuild, TheFormatsExampleLoadsAndBuilds) {
  const SceneDesc d = LoadSceneText(kExample, "example.yaml");
  const SceneData s = BuildScene(d);
  EXPECT_EQ(s.background, V(0.02, 0.02, 0.03));
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[1].radiance, V(20.0));
  ASSERT_EQ(s.materials.size(), 1u);
  ASSERT_EQ(s.objects.size(), 1u);
  const FreeFormData& ff = s.objects[0];
  EXPECT_EQ(ff.name, "drop");
  EXPECT_EQ(ff.material, 0);
  EXPECT_EQ(ff.degree, 3);
  ASSERT_EQ(ff.perturbations.size(), 2u);
  // The coefficients as written, untouched by an identity transform.
  EXPECT_EQ(ff.base.c[kYY], -1.5625);
  EXPECT_EQ(ff.base.c[kZZ], -2.777778);
  EXPECT_EQ(ff.perturbations[0].quadric.c[kX], 6.4);
  EXPECT_EQ(ff.perturbations[0].factor, 3.0);
  EXPECT_EQ(ff.perturbations[1].factor, -2.0);
  // The second perturbation: a sphere of radius 0.3·1.2 about (0.5·1.2 rotated 15°) + (0, 0.1, 0).
  const double a = 15.0 * std::numbers::pi / 180.0;
  const V center(0.6 * std::cos(a), 0.6 * std::sin(a) + 0.1, 0.0);
  EXPECT_NEAR(ff.perturbations[1].quadric.Value(center), 1.0, 1e-12);
  EXPECT_NEAR(ff.perturbations[1].quadric.Value(center + V(0, 0, 0.36)), 0.0, 1e-12);
  // Automatic box of the base and the one positive perturbation, within the file's box.
  EXPECT_NEAR(ff.bounds.hi.x, 1.3, 1e-9);
  EXPECT_NEAR(ff.bounds.lo.x, -1.0, 1e-9);
  EXPECT_NEAR(ff.bounds.hi.y, 0.8, 1e-9);
}

// Every complete example in the format's reference (a ```yaml block starting with `format: 1`).
TEST(SceneBuild, TheReferenceExamplesLoadAndBuild) {
  std::ifstream in(std::filesystem::path(FM_SOURCE_DIR) / "docs/SCENE_FORMAT.md");
  ASSERT_TRUE(in) << "docs/SCENE_FORMAT.md";
  const std::vector<std::string> blocks = test::CompleteYamlExamples(in);
  EXPECT_GE(blocks.size(), 2u);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    try {
      BuildScene(LoadSceneText(blocks[i], "SCENE_FORMAT.md example " + std::to_string(i)));
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what() << "\n" << blocks[i];
    }
  }
}

}  // namespace
}  // namespace fm
