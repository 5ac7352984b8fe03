// Track targets: every kind of path resolves to the right numbers of the description, with the
// right kind and rule, and paths that do not exist say where they stop and what was meant.
#include "anim/target.h"

#include <gtest/gtest.h>

#include "anim/scene_loader.h"

namespace fm {
namespace {

const char* kScene = R"(format: 1
image: {width: 320, height: 200}
camera: {position: [0, 0, 5]}
lights:
  - {type: directional, direction: [-1, -1, -1]}
  - {type: point, position: [2, 3, 4], intensity: 10}
materials:
  red: {color: [0.8, 0.1, 0.1]}
objects:
  - name: drop
    material: red
    bounds: {min: [-3, -3, -3], max: [3, 3, 3]}
    freeform:
      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]
      perturbations:
        - {name: bump, shape: sphere, center: [1, 0, 0], radius: 0.5, factor: 2}
        - {quadric: [-4, -4, -4, 0, 0, 0, 0, 0, 0, 1], factor: -1, rotate: [0, 0, 10]}
  - name: egg
    material: {diffuse: 0.7}
    freeform:
      base: {shape: ellipsoid, radii: [1, 2, 1], scale: 0.5}
      degree: 4
      perturbations:
        - {shape: hyperboloid, radius: 0.2, height: 1, factor: -0.5}
  - name: mix
    morph: {from: drop, to: egg, s: 0.25}
)";

SceneDesc Scene() { return LoadSceneText(kScene, "scene.yaml"); }

TargetSlot Resolve(SceneDesc& scene, const std::string& path) {
  TargetResult r = ResolveTarget(scene, path);
  EXPECT_TRUE(r.slot) << path << ": " << r.message;
  return r.slot ? *r.slot : TargetSlot{};
}

std::string Problem(const std::string& path) {
  SceneDesc scene = Scene();
  const TargetResult r = ResolveTarget(scene, path);
  EXPECT_FALSE(r.slot) << path;
  return r.message;
}

TEST(Target, SceneValues) {
  SceneDesc s = Scene();
  TargetSlot t = Resolve(s, "background");
  EXPECT_EQ(t.kind, ValueKind::Vector);
  EXPECT_EQ(t.numbers[1], &s.background.y);
  EXPECT_EQ(t.rule.message, "background components must be >= 0");
  t = Resolve(s, "background_alpha");
  EXPECT_EQ(t.numbers[0], &s.backgroundAlpha);
  EXPECT_FALSE(t.rule.ok(1.5));
  t = Resolve(s, "image.width");
  EXPECT_EQ(t.kind, ValueKind::Integer);
  EXPECT_EQ(t.integer, &s.image.width);
  EXPECT_EQ(t.rule.hi, kMaxImageSide);
}

TEST(Target, CameraValues) {
  SceneDesc s = Scene();
  EXPECT_EQ(Resolve(s, "camera.position").numbers[2], &s.camera.position.z);
  EXPECT_EQ(Resolve(s, "camera.look_at").numbers[0], &s.camera.lookAt.x);
  const TargetSlot up = Resolve(s, "camera.up");
  EXPECT_EQ(up.rule.nonZeroName, "up");
  const TargetSlot fov = Resolve(s, "camera.fov_y");
  EXPECT_EQ(fov.kind, ValueKind::Number);
  EXPECT_EQ(fov.numbers[0], &s.camera.fovYDegrees);
  EXPECT_FALSE(fov.rule.ok(180.0));
  // One component of a vector is a number.
  const TargetSlot z = Resolve(s, "camera.position[2]");
  EXPECT_EQ(z.kind, ValueKind::Number);
  EXPECT_EQ(z.numbers, std::vector<double*>{&s.camera.position.z});
  EXPECT_EQ(z.canonical, "camera.position[2]");
  s.camera.projection = Projection::Orthographic;
  EXPECT_EQ(Resolve(s, "camera.height").numbers[0], &s.camera.height);
}

TEST(Target, LightsByIndex) {
  SceneDesc s = Scene();
  EXPECT_EQ(Resolve(s, "lights[0].direction").numbers[0], &s.lights[0].direction.x);
  EXPECT_EQ(Resolve(s, "lights[1].position").numbers[1], &s.lights[1].position.y);
  EXPECT_EQ(Resolve(s, "lights[1].color").numbers[2], &s.lights[1].color.z);
  EXPECT_EQ(Resolve(s, "lights[1].intensity").numbers[0], &s.lights[1].intensity);
}

TEST(Target, NamedAndInlineMaterials) {
  SceneDesc s = Scene();
  const TargetSlot c = Resolve(s, "materials.red.color");
  EXPECT_EQ(c.numbers[0], &s.materials[0].material.color.x);
  EXPECT_EQ(c.canonical, "materials.red.color");
  for (const char* v : {"ambient", "diffuse", "specular", "shininess"})
    EXPECT_EQ(Resolve(s, std::string("materials.red.") + v).rule.message,
              std::string(v) + " must be >= 0");
  EXPECT_EQ(Resolve(s, "objects.egg.material.diffuse").numbers[0], &s.objects[1].material.diffuse);
}

TEST(Target, ObjectsByNameOrIndex) {
  SceneDesc s = Scene();
  const TargetSlot byName = Resolve(s, "objects.egg.translate");
  const TargetSlot byIndex = Resolve(s, "objects[1].translate");
  EXPECT_EQ(byName.numbers, byIndex.numbers);
  EXPECT_EQ(byName.canonical, "objects[1].translate");
  EXPECT_EQ(byName.object, &s.objects[1]);
  const TargetSlot r = Resolve(s, "objects.egg.rotate");
  EXPECT_EQ(r.kind, ValueKind::Rotation);
  EXPECT_EQ(r.numbers[1], &s.objects[1].transform.rotateDegrees.y);
  const TargetSlot sc = Resolve(s, "objects.egg.scale");
  EXPECT_TRUE(sc.rule.uniform);
  EXPECT_FALSE(sc.rule.ok(0.0));
  // One Euler angle alone interpolates as a number.
  EXPECT_EQ(Resolve(s, "objects.egg.rotate[1]").kind, ValueKind::Number);
  EXPECT_EQ(Resolve(s, "objects.drop.bounds.max").numbers[0], &s.objects[0].bounds->hi.x);
}

TEST(Target, BaseCoefficientsAsABareListOrAsQuadric) {
  SceneDesc s = Scene();
  const TargetSlot whole = Resolve(s, "objects.drop.freeform.base");
  EXPECT_EQ(whole.kind, ValueKind::Coefficients);
  ASSERT_EQ(whole.numbers.size(), 10u);
  EXPECT_EQ(whole.numbers[9], &s.objects[0].freeform.base.coefficients[9]);
  const TargetSlot bare = Resolve(s, "objects.drop.freeform.base[3]");
  const TargetSlot named = Resolve(s, "objects.drop.freeform.base.quadric[3]");
  EXPECT_EQ(bare.numbers, named.numbers);
  EXPECT_EQ(bare.canonical, "objects[0].freeform.base.quadric[3]");
  EXPECT_EQ(named.canonical, bare.canonical);
  EXPECT_EQ(bare.numbers[0], &s.objects[0].freeform.base.coefficients[3]);
}

TEST(Target, NamedShapeParameters) {
  SceneDesc s = Scene();
  ShapeDesc& ellipsoid = s.objects[1].freeform.base;
  EXPECT_EQ(Resolve(s, "objects.egg.freeform.base.radii").numbers[1], &ellipsoid.radii.y);
  EXPECT_EQ(Resolve(s, "objects.egg.freeform.base.radii").rule.message, "radii must be > 0");
  EXPECT_EQ(Resolve(s, "objects.egg.freeform.base.center").numbers[0], &ellipsoid.center.x);
  EXPECT_EQ(Resolve(s, "objects.egg.freeform.base.scale").numbers[0], &ellipsoid.transform.scale.x);
  const TargetSlot degree = Resolve(s, "objects.egg.freeform.degree");
  EXPECT_EQ(degree.kind, ValueKind::Integer);
  EXPECT_EQ(degree.integer, &s.objects[1].freeform.degree);
  PerturbationDesc& h = s.objects[1].freeform.perturbations[0];
  EXPECT_EQ(Resolve(s, "objects.egg.freeform.perturbations[0].radius").numbers[0], &h.shape.radius);
  EXPECT_EQ(Resolve(s, "objects.egg.freeform.perturbations[0].height").numbers[0], &h.shape.height);
  EXPECT_EQ(Resolve(s, "objects.egg.freeform.perturbations[0].axis").rule.nonZeroName, "axis");
  EXPECT_EQ(Resolve(s, "objects.egg.freeform.perturbations[0].sheets").integer, &h.shape.sheets);
}

TEST(Target, PerturbationsByNameOrIndex) {
  SceneDesc s = Scene();
  PerturbationDesc& bump = s.objects[0].freeform.perturbations[0];
  const TargetSlot f = Resolve(s, "objects.drop.freeform.perturbations.bump.factor");
  EXPECT_EQ(f.numbers[0], &bump.factor);
  EXPECT_EQ(f.canonical, "objects[0].freeform.perturbations[0].factor");
  EXPECT_EQ(Resolve(s, "objects[0].freeform.perturbations[0].factor").numbers, f.numbers);
  EXPECT_EQ(Resolve(s, "objects.drop.freeform.perturbations.bump.center").numbers[0],
            &bump.shape.center.x);
  PerturbationDesc& second = s.objects[0].freeform.perturbations[1];
  EXPECT_EQ(Resolve(s, "objects.drop.freeform.perturbations[1].quadric[6]").numbers[0],
            &second.shape.coefficients[6]);
  EXPECT_EQ(Resolve(s, "objects.drop.freeform.perturbations[1].rotate").numbers[2],
            &second.shape.transform.rotateDegrees.z);
}

TEST(Target, WholeFreeFormStatesAndMorphs) {
  SceneDesc s = Scene();
  const TargetSlot state = Resolve(s, "objects.drop.freeform");
  EXPECT_EQ(state.kind, ValueKind::FreeForm);
  EXPECT_EQ(state.freeform, &s.objects[0].freeform);
  EXPECT_EQ(state.object, &s.objects[0]);
  const TargetSlot m = Resolve(s, "objects.mix.morph.s");
  EXPECT_EQ(m.numbers[0], &s.objects[2].morph->s);
  EXPECT_TRUE(m.clampToUnit);
  EXPECT_EQ(m.canonical, "objects[2].morph.s");
}

TEST(Target, MissingSegmentsAreNamedWithTheNearestValidOne) {
  EXPECT_EQ(Problem("objects.drop.freeform.perturbatons[0].factor"),
            "objects.drop.freeform has no 'perturbatons' (did you mean 'perturbations'?)");
  EXPECT_EQ(Problem("objects.dorp.translate"),
            "there is no object named 'dorp' (did you mean 'drop'?)");
  EXPECT_EQ(Problem("objects[7].translate"), "objects[7] does not exist: the scene has 3 objects");
  EXPECT_EQ(Problem("camra.position"), "the scene has no 'camra' (did you mean 'camera'?)");
  EXPECT_EQ(
      Problem("objects.drop.freeform.perturbations.bmup.factor"),
      "there is no perturbation named 'bmup' in objects.drop.freeform (did you mean 'bump'?)");
  EXPECT_EQ(Problem("objects.egg.freeform.perturbations.x.factor"),
            "there is no perturbation named 'x': the perturbations of objects.egg.freeform have no "
            "names; address them by index, objects.egg.freeform.perturbations[0]");
  EXPECT_EQ(Problem("objects.drop.freeform.perturbations[2].factor"),
            "objects.drop.freeform.perturbations[2] does not exist: objects.drop.freeform has 2 "
            "perturbations");
  EXPECT_EQ(
      Problem("objects.egg.freeform.base.radius"),
      "objects.egg.freeform.base is an ellipsoid: it has no 'radius' (did you mean 'radii'?)");
  EXPECT_EQ(Problem("objects.egg.freeform.base.quadric[0]"),
            "objects.egg.freeform.base is an ellipsoid, given by its parameters, not by "
            "coefficients");
  EXPECT_EQ(Problem("camera.position[3]"),
            "camera.position[3] does not exist: camera.position has 3 components, [0] to [2]");
  EXPECT_EQ(Problem("camera.fov_y.x"), "camera.fov_y is a number; it has no 'x'");
  EXPECT_EQ(Problem("camera.height"),
            "camera.height is for an orthographic camera; this one is perspective");
  EXPECT_EQ(Problem("lights[0].position"),
            "lights[0].position is for a point light; this one is directional");
  EXPECT_EQ(Problem("lights[2].color"), "lights[2] does not exist: the scene has 2 lights");
  EXPECT_EQ(Problem("lights.sun.color"),
            "lights is a list: address its entries by index, lights[0]");
  EXPECT_EQ(Problem("materials.rde.color"),
            "there is no material named 'rde' (did you mean 'red'?)");
  EXPECT_EQ(Problem("objects.drop.material.color"),
            "objects.drop uses the named material 'red': target materials.red instead");
  EXPECT_EQ(Problem("objects.egg.bounds.min"),
            "objects.egg has no bounds in the file to animate (its box follows from its quadrics "
            "at every frame)");
  EXPECT_EQ(Problem("objects.mix.translate"),
            "objects.mix is a morph: of its values only morph.s is animated");
  EXPECT_EQ(Problem("objects.drop.morph.s"), "objects.drop is a free form, not a morph");
  EXPECT_EQ(Problem("camera"),
            "camera is not a number: target one of its values, position, look_at, up or fov_y");
  EXPECT_EQ(Problem("camera.type"), "camera.type cannot be animated: a track animates numbers");
  EXPECT_EQ(Problem("objects.mix.morph.from"),
            "objects.mix.morph.from cannot be animated: a track animates numbers");
  EXPECT_EQ(Problem(""), "the target is empty");
  EXPECT_EQ(Problem("objects..drop"), "'objects..drop' has an empty name at character 9");
  EXPECT_EQ(Problem("objects[x].rotate"),
            "'objects[x].rotate' has a bad index at character 8: write [0], [1], ...");
}

TEST(Target, OverlapIsByWholeSegments) {
  EXPECT_TRUE(TargetsOverlap("objects[0].translate", "objects[0].translate"));
  EXPECT_TRUE(TargetsOverlap("objects[0].translate", "objects[0].translate[1]"));
  EXPECT_TRUE(TargetsOverlap("objects[0].freeform", "objects[0].freeform.perturbations[0].factor"));
  EXPECT_TRUE(TargetsOverlap("objects[0].freeform.degree", "objects[0].freeform"));
  EXPECT_FALSE(TargetsOverlap("objects[1].translate", "objects[10].translate"));
  EXPECT_FALSE(TargetsOverlap("objects[0].translate[1]", "objects[0].translate[2]"));
  EXPECT_FALSE(TargetsOverlap("materials.red.color", "materials.redder.color"));
}

}  // namespace
}  // namespace fm
