// The scene loader: the bad-scene corpus (tests/data/bad_scenes, each *.yaml beside the exact
// diagnostics it must give in *.expected), and the values a good scene loads to.
//
// After a deliberate change of wording, rewrite the .expected files with
//   FM_UPDATE_EXPECTED=1 scene_loader_test --gtest_filter='Corpus/*'
// run from the repository root, and review the difference before keeping it.
#include "anim/scene_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "anim/scene_build.h"
#include "diagnostic_corpus.h"

namespace fm {
namespace {

namespace fs = std::filesystem;

const char* kCorpus = "tests/data/bad_scenes";

// Messages name files by the path given to the loader, relative to the repository root.
void EnterSourceDir() { fs::current_path(FM_SOURCE_DIR); }

std::vector<std::string> DiagnosticLines(const std::string& path) {
  try {
    LoadSceneFile(path);
  } catch (const ConfigError& e) {
    return test::FormatAll(e.Diagnostics());
  }
  return {};
}

// ---- The corpus

class Corpus : public ::testing::TestWithParam<std::string> {};

TEST_P(Corpus, GivesExactlyTheExpectedDiagnostics) {
  EnterSourceDir();
  const std::string yaml = std::string(kCorpus) + "/" + GetParam() + ".yaml";
  const std::string expectedPath = std::string(kCorpus) + "/" + GetParam() + ".expected";
  test::ExpectExactDiagnostics(yaml, expectedPath, DiagnosticLines(yaml));
}

TEST_P(Corpus, ReportsInFileOrder) {
  EnterSourceDir();
  const std::string yaml = std::string(kCorpus) + "/" + GetParam() + ".yaml";
  try {
    LoadSceneFile(yaml);
    FAIL() << yaml << " loaded without error";
  } catch (const ConfigError& e) {
    const std::vector<Diagnostic>& d = e.Diagnostics();
    for (std::size_t i = 1; i < d.size(); ++i) {
      EXPECT_LE(std::pair(d[i - 1].where.line, d[i - 1].where.column),
                std::pair(d[i].where.line, d[i].where.column));
    }
    for (const Diagnostic& one : d) {
      EXPECT_EQ(one.where.file, yaml);
      EXPECT_GE(one.where.line, 1);
      EXPECT_GE(one.where.column, 1);
      EXPECT_FALSE(one.message.empty());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BadScenes, Corpus, ::testing::ValuesIn(test::CorpusFiles(kCorpus)),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(SceneLoader, CorpusCoversEveryKindOfProblem) {
  test::ExpectCorpusCovers(kCorpus, {"unknown_key",
                                     "duplicate_key",
                                     "wrong_type_string",
                                     "wrong_type_map_for_list",
                                     "quoted_number",
                                     "missing_required",
                                     "non_finite",
                                     "number_spelling",
                                     "camera_up_parallel",
                                     "image_zero_size",
                                     "image_over_pixel_limit",
                                     "bad_radius",
                                     "degree_range",
                                     "coefficient_count",
                                     "unknown_type",
                                     "unbounded_object",
                                     "too_many_perturbations",
                                     "several_errors",
                                     "format_missing",
                                     "format_wrong",
                                     "material_undefined",
                                     "syntax_error",
                                     "tree_kind",
                                     "tree_keys",
                                     "tree_operands",
                                     "tree_blend_parameters",
                                     "tree_object_leaves",
                                     "tree_too_deep",
                                     "tree_too_many_leaves",
                                     "tree_bounds",
                                     "tree_leaves",
                                     "texture_keys",
                                     "texture_image",
                                     "texture_object_kinds"});
}

TEST(SceneLoader, SeveralErrorsAreAllReported) {
  EnterSourceDir();
  EXPECT_EQ(DiagnosticLines("tests/data/bad_scenes/several_errors.yaml").size(), 14u);
}

TEST(SceneLoader, UnknownKeySuggestsTheNearestKey) {
  try {
    LoadSceneText("format: 1\nobjects:\n  - freeform:\n      base: {shape: sphere, raduis: 1}\n",
                  "s.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.Diagnostics().size(), 1u);  // no second message about the missing radius
    const Diagnostic& d = e.Diagnostics()[0];
    EXPECT_EQ(d.where.line, 4);
    EXPECT_EQ(d.where.column, 29);
    EXPECT_EQ(d.key, "objects[0].freeform.base.raduis");
    EXPECT_EQ(d.message, "unknown key 'raduis' (did you mean 'radius'?)");
    EXPECT_EQ(std::string(e.what()), d.Format());
  }
}

// ---- Files that cannot be read

TEST(SceneLoader, MissingFileGivesOneDiagnosticWithTheSystemReason) {
  EnterSourceDir();
  try {
    LoadSceneFile("tests/data/bad_scenes/no_such_scene.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.Diagnostics().size(), 1u);
    const Diagnostic& d = e.Diagnostics()[0];
    EXPECT_EQ(d.where.line, 0);
    EXPECT_EQ(d.Format(),
              "tests/data/bad_scenes/no_such_scene.yaml: cannot read the file: No "
              "such file or directory");
  }
}

TEST(SceneLoader, DirectoryGivesOneDiagnosticWithTheSystemReason) {
  EnterSourceDir();
  try {
    LoadSceneFile("tests/data/bad_scenes");
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.Diagnostics().size(), 1u);
    EXPECT_EQ(e.Diagnostics()[0].Format(),
              "tests/data/bad_scenes: cannot read the file: Is a directory");
  }
}

TEST(SceneLoader, SyntaxErrorCarriesTheParserMark) {
  try {
    LoadSceneText("format: 1\nobjects: [\n", "broken.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.Diagnostics().size(), 1u);
    const Diagnostic& d = e.Diagnostics()[0];
    EXPECT_EQ(d.where.file, "broken.yaml");
    EXPECT_GE(d.where.line, 2);
    EXPECT_EQ(d.message.rfind("YAML syntax error: ", 0), 0u) << d.message;
  }
}

// ---- Good scenes

const char* kMinimal = R"(format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
)";

TEST(SceneLoader, OmittedFieldsTakeTheirDocumentedDefaults) {
  const SceneDesc d = LoadSceneText(kMinimal, "minimal.yaml");
  EXPECT_EQ(d.file, "minimal.yaml");
  EXPECT_EQ(d.format, 1);
  EXPECT_EQ(d.image.width, 640);
  EXPECT_EQ(d.image.height, 480);
  EXPECT_EQ(d.background, Vec3<double>(0.0));
  EXPECT_EQ(d.backgroundAlpha, 0.0);
  EXPECT_EQ(d.camera.projection, Projection::Perspective);
  EXPECT_EQ(d.camera.position, Vec3<double>(0, 0, 4));
  EXPECT_EQ(d.camera.lookAt, Vec3<double>(0.0));
  EXPECT_EQ(d.camera.up, Vec3<double>(0, 1, 0));
  EXPECT_EQ(d.camera.fovYDegrees, 40.0);
  EXPECT_EQ(d.camera.height, 2.0);
  ASSERT_EQ(d.lights.size(), 1u);
  EXPECT_EQ(d.lights[0].kind, LightKind::Directional);
  EXPECT_EQ(d.lights[0].direction, Vec3<double>(-1.0));
  EXPECT_EQ(d.lights[0].color, Vec3<double>(1.0));
  EXPECT_EQ(d.lights[0].intensity, 1.0);
  EXPECT_TRUE(d.materials.empty());
  ASSERT_EQ(d.objects.size(), 1u);
  const ObjectDesc& o = d.objects[0];
  EXPECT_EQ(o.name, "object0");
  EXPECT_EQ(o.materialName, "");
  EXPECT_EQ(o.material.color, Vec3<double>(0.8));
  EXPECT_EQ(o.material.ambient, 0.1);
  EXPECT_EQ(o.material.diffuse, 0.8);
  EXPECT_EQ(o.material.specular, 0.4);
  EXPECT_EQ(o.material.shininess, 32.0);
  EXPECT_EQ(o.transform.translate, Vec3<double>(0.0));
  EXPECT_EQ(o.transform.rotateDegrees, Vec3<double>(0.0));
  EXPECT_EQ(o.transform.scale, Vec3<double>(1.0));
  EXPECT_FALSE(o.bounds.has_value());
  EXPECT_EQ(o.freeform.degree, 3);
  EXPECT_TRUE(o.freeform.perturbations.empty());
  EXPECT_EQ(o.freeform.base.kind, ShapeKind::Sphere);
  EXPECT_EQ(o.freeform.base.center, Vec3<double>(0.0));
  EXPECT_EQ(o.freeform.base.radius, 1.0);
}

TEST(SceneLoader, NamedShapesKeepTheirParameters) {
  const SceneDesc d = LoadSceneText(R"(format: 1
objects:
  - bounds: {min: [-3, -3, -3], max: [3, 3, 3]}
    freeform:
      base: {shape: ellipsoid, center: [1, 2, 3], radii: [1, 2, 3], rotate: [10, 20, 30]}
      perturbations:
        - {shape: plane, normal: [0, 1, 0], offset: 0.5, factor: -1}
        - {shape: cylinder, center: [0, 1, 0], axis: [1, 0, 0], radius: 0.25, factor: -1}
        - {shape: cone, apex: [0, 0, 1], axis: [0, 0, -1], angle: 30, factor: -1}
        - {shape: paraboloid, vertex: [0, 0, -1], axis: [0, 1, 1], radius: 2, factor: -1}
        - {shape: hyperboloid, axis: [0, 1, 0], radius: 0.5, height: 2, sheets: 2, factor: -1}
        - {quadric: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10], factor: -0.5, scale: [1, 2, 3]}
)",
                                    "shapes.yaml");
  const FreeFormDesc& ff = d.objects[0].freeform;
  EXPECT_EQ(ff.base.kind, ShapeKind::Ellipsoid);
  EXPECT_EQ(ff.base.center, Vec3<double>(1, 2, 3));
  EXPECT_EQ(ff.base.radii, Vec3<double>(1, 2, 3));
  EXPECT_EQ(ff.base.transform.rotateDegrees, Vec3<double>(10, 20, 30));
  ASSERT_EQ(ff.perturbations.size(), 6u);
  const ShapeDesc& plane = ff.perturbations[0].shape;
  EXPECT_EQ(plane.kind, ShapeKind::Plane);
  EXPECT_EQ(plane.normal, Vec3<double>(0, 1, 0));
  EXPECT_EQ(plane.offset, 0.5);
  const ShapeDesc& cylinder = ff.perturbations[1].shape;
  EXPECT_EQ(cylinder.kind, ShapeKind::Cylinder);
  EXPECT_EQ(cylinder.center, Vec3<double>(0, 1, 0));
  EXPECT_EQ(cylinder.axis, Vec3<double>(1, 0, 0));
  EXPECT_EQ(cylinder.radius, 0.25);
  const ShapeDesc& cone = ff.perturbations[2].shape;
  EXPECT_EQ(cone.kind, ShapeKind::Cone);
  EXPECT_EQ(cone.apex, Vec3<double>(0, 0, 1));
  EXPECT_EQ(cone.axis, Vec3<double>(0, 0, -1));
  EXPECT_EQ(cone.angleDegrees, 30.0);
  const ShapeDesc& paraboloid = ff.perturbations[3].shape;
  EXPECT_EQ(paraboloid.kind, ShapeKind::Paraboloid);
  EXPECT_EQ(paraboloid.vertex, Vec3<double>(0, 0, -1));
  EXPECT_EQ(paraboloid.radius, 2.0);
  const ShapeDesc& hyperboloid = ff.perturbations[4].shape;
  EXPECT_EQ(hyperboloid.kind, ShapeKind::Hyperboloid);
  EXPECT_EQ(hyperboloid.center, Vec3<double>(0.0));
  EXPECT_EQ(hyperboloid.height, 2.0);
  EXPECT_EQ(hyperboloid.sheets, 2);
  const PerturbationDesc& q = ff.perturbations[5];
  EXPECT_EQ(q.shape.kind, ShapeKind::Quadric);
  for (int i = 0; i < kQuadricCoeffs; ++i) EXPECT_EQ(q.shape.coefficients[i], i + 1.0);
  EXPECT_EQ(q.factor, -0.5);
  EXPECT_EQ(q.shape.transform.scale, Vec3<double>(1, 2, 3));
}

TEST(SceneLoader, StrictNumbersStillReadEveryDecimalSpelling) {
  const SceneDesc d = LoadSceneText(R"(format: 1
objects:
  - translate: [-0, 0.5, -12.25]
    rotate: [1e2, -2.5E-2, 1E+2]
    scale: 4.0e-1
    freeform:
      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]
      degree: 4.0
)",
                                    "numbers.yaml");
  const ObjectDesc& o = d.objects[0];
  EXPECT_EQ(o.transform.translate, Vec3<double>(0.0, 0.5, -12.25));
  EXPECT_TRUE(std::signbit(o.transform.translate.x));
  EXPECT_EQ(o.transform.rotateDegrees, Vec3<double>(100.0, -0.025, 100.0));
  EXPECT_EQ(o.transform.scale, Vec3<double>(0.4));
  EXPECT_EQ(o.freeform.degree, 4);
  EXPECT_EQ(o.freeform.base.kind, ShapeKind::Quadric);
  EXPECT_EQ(o.freeform.base.coefficients[9], 1.0);
}

TEST(SceneLoader, LimitsThemselvesAreAccepted) {
  std::string text = "format: 1\nimage: {width: 32768, height: 4096}\nobjects:\n";
  for (int degree : {1, 8}) {
    text += "  - freeform:\n      base: {shape: sphere, radius: 1}\n      degree: " +
            std::to_string(degree) + "\n      perturbations:\n";
    for (int i = 0; i < kMaxPerturbations; ++i)
      text += "        - {shape: sphere, radius: 0.1, factor: -1}\n";
  }
  const SceneDesc d = LoadSceneText(text, "limits.yaml");
  EXPECT_EQ((long long)d.image.width * d.image.height, kMaxImagePixels);
  ASSERT_EQ(d.objects.size(), 2u);
  EXPECT_EQ(d.objects[0].freeform.degree, 1);
  EXPECT_EQ(d.objects[1].freeform.degree, 8);
  EXPECT_EQ(d.objects[1].freeform.perturbations.size(), std::size_t(kMaxPerturbations));
}

TEST(SceneLoader, MaterialsByNameInlineAndDefault) {
  const SceneDesc d = LoadSceneText(R"(format: 1
materials:
  red: {color: [0.8, 0.1, 0.1], shininess: 8}
  blue: {color: [0.1, 0.1, 0.8]}
objects:
  - material: blue
    freeform: {base: {shape: sphere, radius: 1}}
  - material: {color: [0, 1, 0], specular: 0}
    freeform: {base: {shape: sphere, radius: 1}}
  - freeform: {base: {shape: sphere, radius: 1}}
)",
                                    "materials.yaml");
  ASSERT_EQ(d.materials.size(), 2u);
  EXPECT_EQ(d.materials[0].name, "red");
  EXPECT_EQ(d.materials[0].material.shininess, 8.0);
  EXPECT_EQ(d.materials[0].material.ambient, 0.1);  // omitted fields keep their defaults
  EXPECT_EQ(d.materials[1].name, "blue");
  EXPECT_EQ(d.objects[0].materialName, "blue");
  EXPECT_EQ(d.objects[1].materialName, "");
  EXPECT_EQ(d.objects[1].material.color, Vec3<double>(0, 1, 0));
  EXPECT_EQ(d.objects[1].material.specular, 0.0);
  EXPECT_EQ(d.objects[1].material.diffuse, 0.8);
  EXPECT_EQ(d.objects[2].material.color, Vec3<double>(0.8));
}

TEST(SceneLoader, LightsListReplacesTheDefaultLight) {
  const SceneDesc none = LoadSceneText(std::string(kMinimal) + "lights: []\n", "l.yaml");
  EXPECT_TRUE(none.lights.empty());
  const SceneDesc two = LoadSceneText(std::string(kMinimal) + R"(lights:
  - {type: point, position: [2, 3, 4], intensity: 20}
  - {type: directional, color: [1, 0.5, 0.25]}
)",
                                      "l.yaml");
  ASSERT_EQ(two.lights.size(), 2u);
  EXPECT_EQ(two.lights[0].kind, LightKind::Point);
  EXPECT_EQ(two.lights[0].position, Vec3<double>(2, 3, 4));
  EXPECT_EQ(two.lights[0].intensity, 20.0);
  EXPECT_EQ(two.lights[1].kind, LightKind::Directional);
  EXPECT_EQ(two.lights[1].direction, Vec3<double>(-1.0));
  EXPECT_EQ(two.lights[1].color, Vec3<double>(1, 0.5, 0.25));
}

TEST(SceneLoader, RemembersWhereEveryValueCameFrom) {
  const SceneDesc d = LoadSceneText(R"(format: 1
camera:
  position: [0, 1, 5]
objects:
  - name: drop
    freeform:
      base: {shape: sphere, radius: 1}
      perturbations:
        - {shape: sphere, radius: 0.5, factor: 1}
        - {quadric: [-4, -4, -4, 0, 0, 0, 6.4, 0, 0, -1.56],
           factor: 3.0}
)",
                                    "where.yaml");
  auto at = [&](const std::string& path) {
    const auto it = d.locations.find(path);
    EXPECT_NE(it, d.locations.end()) << path;
    return it == d.locations.end() ? std::pair(-1, -1)
                                   : std::pair(it->second.line, it->second.column);
  };
  EXPECT_EQ(at("format"), std::pair(1, 9));
  EXPECT_EQ(at("camera"), std::pair(3, 3));
  EXPECT_EQ(at("camera.position"), std::pair(3, 13));
  EXPECT_EQ(at("camera.position[2]"), std::pair(3, 20));
  EXPECT_EQ(at("objects[0]"), std::pair(5, 5));
  EXPECT_EQ(at("objects[0].name"), std::pair(5, 11));
  EXPECT_EQ(at("objects[0].freeform.base.radius"), std::pair(7, 37));
  EXPECT_EQ(at("objects[0].freeform.perturbations[1].factor"), std::pair(11, 20));
  EXPECT_EQ(at("objects[0].freeform.perturbations[1].quadric[6]"), std::pair(10, 43));
  EXPECT_EQ(d.objects[0].where.line, 5);
  EXPECT_EQ(d.objects[0].freeform.perturbations[1].where.line, 10);
  EXPECT_EQ(d.objects[0].freeform.perturbations[1].where.file, "where.yaml");
  // A defaulted value points at its nearest written ancestor.
  const SourceLocation fov = d.LocationOf("camera.fov_y");
  EXPECT_EQ(std::pair(fov.line, fov.column), std::pair(3, 3));
  const SourceLocation degree = d.LocationOf("objects[0].freeform.degree");
  EXPECT_EQ(degree.line, 7);
  const SourceLocation image = d.LocationOf("image.width");
  EXPECT_EQ(image.file, "where.yaml");
  EXPECT_EQ(image.line, 0);
}

TEST(SceneLoader, AliasesRepeatWholeValues) {
  const SceneDesc d = LoadSceneText(R"(format: 1
materials:
  red: &red {color: [0.8, 0.1, 0.1]}
objects:
  - material: *red
    freeform:
      base: &ball {shape: sphere, radius: 2}
  - freeform:
      base: *ball
)",
                                    "alias.yaml");
  ASSERT_EQ(d.objects.size(), 2u);
  EXPECT_EQ(d.objects[0].material.color, Vec3<double>(0.8, 0.1, 0.1));
  EXPECT_EQ(d.objects[1].freeform.base.kind, ShapeKind::Sphere);
  EXPECT_EQ(d.objects[1].freeform.base.radius, 2.0);
}

TEST(SceneLoader, LoadedScenesAlwaysBuild) {
  // Objects the loader accepts only because of their bounds, or near the edge of what it checks.
  const SceneDesc d = LoadSceneText(R"(format: 1
camera: {type: orthographic, position: [3, 3, 3], up: [0, 0, 1], height: 4}
objects:
  - bounds: {min: [-1, -1, -1], max: [1, 1, 1]}
    freeform: {base: {shape: cylinder, radius: 1}}
  - bounds: {min: [-1, -1, -1], max: [1, 1, 1]}
    freeform: {base: {shape: plane, normal: [0, 0, 1]}}
  - freeform:
      base: {shape: sphere, radius: 1}
      perturbations:
        - {shape: cone, axis: [1, 0, 0], angle: 10, factor: -1}
  - translate: [1e6, -1e6, 1e6]
    scale: 1e-3
    freeform: {base: {shape: ellipsoid, radii: [1, 2, 3]}}
)",
                                    "edges.yaml");
  const SceneData s = BuildScene(d);
  ASSERT_EQ(s.objects.size(), 4u);
  for (const FreeFormData& ff : s.objects) EXPECT_FALSE(ff.bounds.Empty()) << ff.name;
}

}  // namespace
}  // namespace fm
