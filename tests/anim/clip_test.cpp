// Clips: a scene plus a timeline. Static scenes as one-frame clips, key frames that reproduce a
// static scene bit for bit, seconds and fractional frames, rotations, extrapolation, held
// integers, values driven out of their domain between keys, and every clip in clips/.
#include "anim/clip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "anim/rotation.h"
#include "anim/scene_build.h"
#include "anim/scene_loader.h"
#include "anim/timeline.h"
#include "core/affine.h"
#include "doc_examples.h"
#include "scene_data_bits.h"

namespace fm {
namespace {

namespace fs = std::filesystem;
using V = Vec3<double>;

const char* kBase = R"(format: 1
image: {width: 320, height: 180}
camera: {position: [0, 0.5, 5], look_at: [0, 0, 0], fov_y: 35}
lights:
  - {type: directional, direction: [-1, -1, -1], color: [1, 1, 1], intensity: 1}
  - {type: point, position: [2, 3, 4], intensity: 10}
materials:
  red: {color: [0.8, 0.1, 0.1], specular: 0.4}
objects:
  - name: drop
    material: red
    translate: [0.1, 0.2, 0.3]
    rotate: [10, 20, 30]
    scale: 1.2
    freeform:
      base: [-1, -1.5625, -2.777778, 0, 0, 0, 0, 0, 0, 1]
      degree: 3
      perturbations:
        - {name: bump, shape: sphere, center: [0.8, 0, 0], radius: 0.5, factor: 3}
        - {quadric: [-6.25, -6.25, -6.25, 0, 0, 0, -3.75, 4.375, 5.625, -1.59375], factor: -4}
)";

std::vector<std::string> ClipFiles() {
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(FM_SOURCE_DIR) / "clips"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Clip, AStaticSceneIsOneFrameEqualToItsBuiltScene) {
  int staticCount = 0;
  for (const std::string& path : ClipFiles()) {
    const Clip clip = LoadClipFile(path);
    if (clip.Animated()) continue;
    ++staticCount;
    SCOPED_TRACE(path);
    const SceneDesc desc = LoadSceneFile(path);
    if (desc.locations.contains("timeline")) continue;
    EXPECT_EQ(clip.Frames().first, 0);
    EXPECT_EQ(clip.Frames().last, 0);
    EXPECT_EQ(clip.Frames().Count(), 1);
    EXPECT_EQ(clip.Rate().num, 24);
    EXPECT_EQ(clip.Rate().den, 1);
    EXPECT_TRUE(clip.Tracks().empty());
    test::ExpectSameBits(clip.SceneAt(0), BuildScene(desc));
    // Nothing moves: any frame is the scene.
    test::ExpectSameBits(clip.SceneAt(17.5), BuildScene(desc));
  }
  EXPECT_GE(staticCount, 7);
}

// Every track's keys at frame 12 spell the static scene's own values, in every kind of target.
const char* kTimelineAtTwelve = R"(timeline:
  fps: 24
  frames: [0, 24]
  tracks:
    - target: objects.drop.translate
      interpolation: bezier
      keys: [{frame: 0, value: [1, 1, 1]}, {frame: 12, value: [0.1, 0.2, 0.3]}, {frame: 24, value: [0, 0, 0]}]
    - target: objects.drop.rotate
      interpolation: cubic_in_out
      keys: [{frame: 0, value: [0, 0, 0]}, {frame: 12, value: [10, 20, 30]}, {frame: 24, value: [0, 90, 0]}]
    - target: objects.drop.scale
      keys: [{frame: 0, value: 2}, {frame: "0.5s", value: 1.2}]
    - target: objects.drop.freeform.base
      interpolation: elastic_out
      keys: [{frame: 0, value: [-2, -2, -2, 0, 0, 0, 0, 0, 0, 1]}, {frame: 12, value: [-1, -1.5625, -2.777778, 0, 0, 0, 0, 0, 0, 1]}]
    - target: objects.drop.freeform.perturbations.bump.factor
      interpolation: back_in
      keys: [{frame: 3, value: 0}, {frame: 12, value: 3}, {frame: 20, value: 0.5}]
    - target: objects.drop.freeform.perturbations.bump.center
      extrapolate: linear
      keys: [{frame: 0, value: [0, 0, 0]}, {frame: 12, value: [0.8, 0, 0]}]
    - target: objects.drop.freeform.perturbations[1].quadric[6]
      keys: [{frame: 12, value: -3.75}]
    - target: camera.position
      interpolation: sine_in
      keys: [{frame: 0, value: [1, 1, 5]}, {frame: 12, value: [0, 0.5, 5]}]
    - target: camera.fov_y
      keys: [{frame: 12, value: 35}, {frame: 24, value: 50}]
    - target: lights[1].intensity
      interpolation: bounce_out
      keys: [{frame: 0, value: 0}, {frame: 12, value: 10}]
    - target: materials.red.color
      keys: [{frame: 0, value: [0, 0, 1]}, {frame: 12, value: [0.8, 0.1, 0.1]}]
    - target: objects.drop.freeform.degree
      keys: [{frame: 0, value: 4}, {frame: 12, value: 3}]
)";

TEST(Clip, KeysThatEqualTheStaticSceneBuildItBitForBit) {
  const Clip clip = LoadClipText(std::string(kBase) + kTimelineAtTwelve, "clip.yaml");
  EXPECT_TRUE(clip.Animated());
  EXPECT_EQ(clip.Tracks().size(), 12u);
  EXPECT_EQ(clip.Frames().Count(), 25);
  const SceneData expected = BuildScene(LoadSceneText(kBase, "scene.yaml"));
  test::ExpectSameBits(clip.SceneAt(12), expected);
  // And elsewhere it differs.
  EXPECT_NE(clip.SceneAt(6).objects[0].base.c[0], expected.objects[0].base.c[0]);
}

TEST(Clip, TheSceneAsWrittenIsKeptAndTheSceneReaderReadsClips) {
  const std::string text = std::string(kBase) + kTimelineAtTwelve;
  const Clip clip = LoadClipText(text, "clip.yaml");
  EXPECT_EQ(clip.Scene().objects[0].transform.translate, V(0.1, 0.2, 0.3));
  const SceneDesc scene = LoadSceneText(text, "clip.yaml");
  EXPECT_EQ(scene.objects[0].transform.translate, V(0.1, 0.2, 0.3));
  EXPECT_EQ(scene.locations.at("timeline.tracks[0].target").line, 25);
}

TEST(Clip, SecondsBecomeFramesAtTheClipsRate) {
  const Clip clip = LoadClipText(std::string(kBase) + R"(timeline:
  fps: "30000/1001"
  frames: [0, 100]
  tracks:
    - target: camera.fov_y
      keys: [{frame: 0, value: 30}, {frame: "1.5s", value: 40}, {frame: 2.5s, value: 50}]
)",
                                 "clip.yaml");
  EXPECT_EQ(clip.Rate().num, 30000);
  EXPECT_EQ(clip.Rate().den, 1001);
  EXPECT_NEAR(clip.Rate().FramesPerSecond(), 29.97002997, 1e-8);
  const double f15 = 1.5 * 30000.0 / 1001.0;
  EXPECT_EQ(clip.Tracks()[0].keys[1].frame, f15);
  EXPECT_EQ(clip.DescriptionAt(f15).camera.fovYDegrees, 40.0);
  EXPECT_EQ(clip.DescriptionAt(2.5 * 30000.0 / 1001.0).camera.fovYDegrees, 50.0);
  // Fractional frames interpolate: halfway between the first two keys.
  EXPECT_NEAR(clip.DescriptionAt(f15 / 2).camera.fovYDegrees, 35.0, 1e-12);
}

TEST(Clip, RatesAreReducedRatios) {
  const auto rate = [](const std::string& fps) {
    return LoadClipText(std::string(kBase) + "timeline: {fps: " + fps + ", frames: [0, 0]}\n",
                        "clip.yaml")
        .Rate();
  };
  EXPECT_EQ(rate("25").num, 25);
  EXPECT_EQ(rate("25").den, 1);
  EXPECT_EQ(rate("48/2").num, 24);
  EXPECT_EQ(rate("48/2").den, 1);
  EXPECT_EQ(rate("60000/1001").num, 60000);
  EXPECT_EQ(rate("\"24000 / 1001\"").den, 1001);
}

TEST(Clip, RotationsTurnTheShortWayWithoutFlips) {
  const Clip clip = LoadClipText(std::string(kBase) + R"(timeline:
  frames: [0, 120]
  tracks:
    - target: objects.drop.rotate
      keys: [{frame: 0, value: [0, 0, 0]}, {frame: 60, value: [0, 180, 0]}, {frame: 120, value: [0, 180, 170]}, {frame: 140, value: [0, 180, -170]}]
)",
                                 "clip.yaml");
  const V half = clip.DescriptionAt(30).objects[0].transform.rotateDegrees;
  EXPECT_NEAR(half.x, 0.0, 1e-12);
  EXPECT_NEAR(half.y, 90.0, 1e-12);
  EXPECT_NEAR(half.z, 0.0, 1e-12);
  // Every frame's rotation lies on the slerp, and consecutive frames turn by a small, steady angle.
  Quaternion previous = QuaternionFromEuler(V(0.0));
  for (double f = 0.25; f <= 140; f += 0.25) {
    const V e = clip.DescriptionAt(f).objects[0].transform.rotateDegrees;
    const Quaternion q = QuaternionFromEuler(e);
    const double step = AngleBetweenDegrees(previous, q);
    const double expected = f <= 60 ? 0.75 : f <= 120 ? 170.0 / 240.0 : 20.0 / 80.0;
    EXPECT_NEAR(step, expected, 1e-6) << f;
    previous = q;
  }
  // 170° to −170° about z (after y = 180) goes through 180°, not back through 0.
  const V across = clip.DescriptionAt(130).objects[0].transform.rotateDegrees;
  const Mat3<double> r = AffineFromTrs(V(0.0), across, V(1.0)).linear;
  const Mat3<double> want = AffineFromTrs(V(0.0), V(0, 180, 180), V(1.0)).linear;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r[c][k], want[c][k], 1e-12);
}

TEST(Clip, ExtrapolationFollowsTheTimelineDefaultUnlessTheTrackSaysOtherwise) {
  const Clip clip = LoadClipText(std::string(kBase) + R"(timeline:
  frames: [-10, 40]
  extrapolate: linear
  tracks:
    - target: camera.fov_y
      keys: [{frame: 0, value: 30}, {frame: 10, value: 40}]
    - target: background_alpha
      extrapolate: constant
      keys: [{frame: 0, value: 0}, {frame: 10, value: 0.5}]
    - target: objects.drop.rotate
      keys: [{frame: 0, value: [0, 0, 0]}, {frame: 10, value: [0, 0, 20]}]
    - target: objects.drop.freeform.degree
      keys: [{frame: 0, value: 3}, {frame: 10, value: 4}]
)",
                                 "clip.yaml");
  EXPECT_DOUBLE_EQ(clip.DescriptionAt(20).camera.fovYDegrees, 50.0);
  EXPECT_DOUBLE_EQ(clip.DescriptionAt(-5).camera.fovYDegrees, 25.0);
  EXPECT_EQ(clip.DescriptionAt(20).backgroundAlpha, 0.5);
  EXPECT_EQ(clip.DescriptionAt(-5).backgroundAlpha, 0.0);
  // A rotation keeps turning about its last axis at its last rate.
  EXPECT_NEAR(clip.DescriptionAt(25).objects[0].transform.rotateDegrees.z, 50.0, 1e-9);
  EXPECT_NEAR(clip.DescriptionAt(-10).objects[0].transform.rotateDegrees.z, -20.0, 1e-9);
  // Integers are held, whatever the timeline's default.
  EXPECT_EQ(clip.DescriptionAt(9.99).objects[0].freeform.degree, 3);
  EXPECT_EQ(clip.DescriptionAt(10).objects[0].freeform.degree, 4);
  EXPECT_EQ(clip.DescriptionAt(40).objects[0].freeform.degree, 4);
  EXPECT_EQ(clip.DescriptionAt(-10).objects[0].freeform.degree, 3);
}

TEST(Clip, ComponentTracksAndUniformScales) {
  const Clip clip = LoadClipText(std::string(kBase) + R"(timeline:
  frames: [0, 10]
  tracks:
    - target: camera.position[1]
      keys: [{frame: 0, value: 0.5}, {frame: 10, value: 1.5}]
    - target: objects.drop.scale
      keys: [{frame: 0, value: 1}, {frame: 10, value: [1, 2, 3]}]
)",
                                 "clip.yaml");
  const SceneDesc d = clip.DescriptionAt(5);
  EXPECT_EQ(d.camera.position, V(0, 1.0, 5));
  EXPECT_EQ(d.objects[0].transform.scale, V(1, 1.5, 2));
}

TEST(Clip, BezierHandlesFromTheFile) {
  const Clip clip = LoadClipText(std::string(kBase) + R"(timeline:
  frames: [0, 24]
  tracks:
    - target: objects.drop.translate
      interpolation: bezier
      keys:
        - {frame: 0, value: [0, 0, 0], out: [8, [1, 0, -1]]}
        - {frame: 24, value: [1, 1, 1], in: [-8, 0]}
)",
                                 "clip.yaml");
  const TrackKey& k = clip.Tracks()[0].keys[0];
  ASSERT_TRUE(k.out);
  EXPECT_EQ(k.out->values, (std::vector<double>{1, 0, -1}));
  const V mid = clip.DescriptionAt(12).objects[0].transform.translate;
  // Third-length handles keep time linear: the value is the Bézier at u = ½.
  EXPECT_DOUBLE_EQ(mid.x, 0.125 * 0 + 0.375 * 1 + 0.375 * 1 + 0.125 * 1);
  EXPECT_DOUBLE_EQ(mid.y, 0.375 * 0 + 0.375 * 1 + 0.125 * 1);
  EXPECT_DOUBLE_EQ(mid.z, 0.375 * -1 + 0.375 * 1 + 0.125 * 1);
}

TEST(Clip, ARadiusDrivenThroughZeroFailsAtThatFrameOnly) {
  // Keys are checked (radius > 0); linear extrapolation carries the radius to 0 at frame 20 and
  // below it after. A negative radius is the same sphere as its magnitude (the formula squares it).
  const Clip clip = LoadClipText(R"(format: 1
objects:
  - name: drop
    freeform:
      base: {shape: sphere, radius: 1}
timeline:
  frames: [0, 30]
  tracks:
    - target: objects.drop.freeform.base.radius
      extrapolate: linear
      keys: [{frame: 0, value: 1}, {frame: 10, value: 0.5}]
)",
                                 "drop.yaml");
  EXPECT_EQ(clip.DescriptionAt(20).objects[0].freeform.base.radius, 0.0);
  try {
    clip.SceneAt(20);
    FAIL() << "a sphere of radius 0 built";
  } catch (const ValueError& e) {
    EXPECT_EQ(std::string(e.what()),
              "drop.yaml: frame 20: object 'drop': its world coefficients overflow");
  }
  EXPECT_NO_THROW(clip.SceneAt(19.5));
  const SceneData negative = clip.SceneAt(25);
  EXPECT_EQ(clip.DescriptionAt(25).objects[0].freeform.base.radius, -0.25);
  EXPECT_NEAR(negative.objects[0].base.Value(V(0.25, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(negative.objects[0].bounds.hi.x, 0.25, 1e-12);
}

TEST(Clip, TheFormatsExamplesLoadAndEveryFrameBuilds) {
  std::ifstream in(fs::path(FM_SOURCE_DIR) / "docs/CLIP_FORMAT.md");
  ASSERT_TRUE(in) << "docs/CLIP_FORMAT.md";
  const std::vector<std::string> blocks = test::CompleteYamlExamples(in);
  EXPECT_GE(blocks.size(), 3u);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    try {
      const Clip clip = LoadClipText(blocks[i], "CLIP_FORMAT.md example " + std::to_string(i));
      for (int f = clip.Frames().first; f <= clip.Frames().last; ++f) clip.SceneAt(f);
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what() << "\n" << blocks[i];
    }
  }
}

TEST(Clip, EveryExampleClipBuildsAtEveryFrame) {
  int animated = 0;
  for (const std::string& path : ClipFiles()) {
    SCOPED_TRACE(path);
    const Clip clip = LoadClipFile(path);
    animated += clip.Animated();
    for (int f = clip.Frames().first; f <= clip.Frames().last; ++f) {
      const SceneData s = clip.SceneAt(f);
      EXPECT_GT(s.objects.size() + s.morphs.size() + s.trees.size(), 0u) << f;
    }
    // Half frames too: motion blur and retiming sample between frames.
    EXPECT_NO_THROW(clip.SceneAt(clip.Frames().first + 0.5));
  }
  EXPECT_GE(animated, 3);
}

TEST(Clip, EachExampleClipWritesItsFirstFrameAsItsScene) {
  // So that a reader of the scene alone (LoadSceneFile) sees the clip's first frame.
  for (const std::string& path : ClipFiles()) {
    SCOPED_TRACE(path);
    const Clip clip = LoadClipFile(path);
    test::ExpectSameBits(clip.SceneAt(clip.Frames().first), BuildScene(LoadSceneFile(path)));
  }
}

TEST(Clip, MovesKeepTheirTracks) {
  Clip a = LoadClipText(std::string(kBase) + kTimelineAtTwelve, "clip.yaml");
  const double before = a.DescriptionAt(5).camera.position.x;
  Clip b = std::move(a);
  EXPECT_EQ(b.DescriptionAt(5).camera.position.x, before);
  Clip c;
  c = std::move(b);
  EXPECT_EQ(c.Tracks().size(), 12u);
  EXPECT_FALSE(Clip().Animated());
}

TEST(Clip, UnreadableFileGivesOneDiagnostic) {
  try {
    LoadClipFile("tests/data/no_such_clip.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.Diagnostics().size(), 1u);
    EXPECT_EQ(e.Diagnostics()[0].where.line, 0);
    EXPECT_NE(e.Diagnostics()[0].message.find("cannot read the file"), std::string::npos);
  }
}

}  // namespace
}  // namespace fm
