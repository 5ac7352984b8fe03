#pragma once
// Bit-for-bit comparison of built scenes, for tests that promise identical frames.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

#include "core/scene.h"

namespace fm::test {

inline void ExpectSameBits(double a, double b, const std::string& what) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b))
      << what << ": " << a << " vs " << b;
}

inline void ExpectSameBits(Vec3<double> a, Vec3<double> b, const std::string& what) {
  for (int i = 0; i < 3; ++i) ExpectSameBits(a[i], b[i], what + "[" + std::to_string(i) + "]");
}

inline void ExpectSameBits(const Quadric<double>& a, const Quadric<double>& b,
                           const std::string& what) {
  for (int i = 0; i < kQuadricCoeffs; ++i)
    ExpectSameBits(a.c[i], b.c[i], what + ".c[" + std::to_string(i) + "]");
}

inline void ExpectSameBits(const FreeFormData& a, const FreeFormData& b, const std::string& what) {
  EXPECT_EQ(a.name, b.name) << what;
  EXPECT_EQ(a.degree, b.degree) << what;
  EXPECT_EQ(a.material, b.material) << what;
  ExpectSameBits(a.base, b.base, what + ".base");
  ASSERT_EQ(a.perturbations.size(), b.perturbations.size()) << what;
  for (std::size_t i = 0; i < a.perturbations.size(); ++i) {
    const std::string p = what + ".perturbations[" + std::to_string(i) + "]";
    ExpectSameBits(a.perturbations[i].quadric, b.perturbations[i].quadric, p);
    ExpectSameBits(a.perturbations[i].factor, b.perturbations[i].factor, p + ".factor");
  }
  ExpectSameBits(a.bounds.lo, b.bounds.lo, what + ".bounds.lo");
  ExpectSameBits(a.bounds.hi, b.bounds.hi, what + ".bounds.hi");
}

inline void ExpectSameBits(const SceneData& a, const SceneData& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  ExpectSameBits(a.background, b.background, "background");
  ExpectSameBits(a.backgroundAlpha, b.backgroundAlpha, "backgroundAlpha");
  ExpectSameBits(a.camera.position, b.camera.position, "camera.position");
  ExpectSameBits(a.camera.forward, b.camera.forward, "camera.forward");
  ExpectSameBits(a.camera.right, b.camera.right, "camera.right");
  ExpectSameBits(a.camera.up, b.camera.up, "camera.up");
  ExpectSameBits(a.camera.tanHalfFovY, b.camera.tanHalfFovY, "camera.tanHalfFovY");
  ExpectSameBits(a.camera.halfHeight, b.camera.halfHeight, "camera.halfHeight");
  EXPECT_EQ(a.camera.orthographic, b.camera.orthographic);
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    EXPECT_EQ(a.lights[i].kind, b.lights[i].kind);
    ExpectSameBits(a.lights[i].vector, b.lights[i].vector, "light.vector");
    ExpectSameBits(a.lights[i].radiance, b.lights[i].radiance, "light.radiance");
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    const MaterialView<double>& m = a.materials[i];
    const MaterialView<double>& n = b.materials[i];
    ExpectSameBits(m.color, n.color, "material.color");
    ExpectSameBits(m.ambient, n.ambient, "material.ambient");
    ExpectSameBits(m.diffuse, n.diffuse, "material.diffuse");
    ExpectSameBits(m.specular, n.specular, "material.specular");
    ExpectSameBits(m.shininess, n.shininess, "material.shininess");
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i)
    ExpectSameBits(a.objects[i], b.objects[i], "objects[" + std::to_string(i) + "]");
  ASSERT_EQ(a.morphs.size(), b.morphs.size());
  for (std::size_t i = 0; i < a.morphs.size(); ++i) {
    const std::string m = "morphs[" + std::to_string(i) + "]";
    EXPECT_EQ(a.morphs[i].name, b.morphs[i].name);
    ExpectSameBits(a.morphs[i].from, b.morphs[i].from, m + ".from");
    ExpectSameBits(a.morphs[i].to, b.morphs[i].to, m + ".to");
    ExpectSameBits(a.morphs[i].s, b.morphs[i].s, m + ".s");
  }
  ASSERT_EQ(a.trees.size(), b.trees.size());
  for (std::size_t i = 0; i < a.trees.size(); ++i) {
    const std::string t = "trees[" + std::to_string(i) + "]";
    EXPECT_EQ(a.trees[i].name, b.trees[i].name);
    EXPECT_EQ(a.trees[i].material, b.trees[i].material) << t;
    ASSERT_EQ(a.trees[i].nodes.size(), b.trees[i].nodes.size()) << t;
    for (std::size_t n = 0; n < a.trees[i].nodes.size(); ++n) {
      const TreeNode<double>& x = a.trees[i].nodes[n];
      const TreeNode<double>& y = b.trees[i].nodes[n];
      const std::string node = t + ".nodes[" + std::to_string(n) + "]";
      EXPECT_EQ(x.op.op, y.op.op) << node;
      EXPECT_EQ(x.leaf, y.leaf) << node;
      for (int k = 0; k < 3; ++k)
        ExpectSameBits(x.op.p[k], y.op.p[k], node + ".p[" + std::to_string(k) + "]");
    }
    ASSERT_EQ(a.trees[i].leaves.size(), b.trees[i].leaves.size()) << t;
    for (std::size_t l = 0; l < a.trees[i].leaves.size(); ++l)
      ExpectSameBits(a.trees[i].leaves[l], b.trees[i].leaves[l],
                     t + ".leaves[" + std::to_string(l) + "]");
    ExpectSameBits(a.trees[i].bounds.lo, b.trees[i].bounds.lo, t + ".bounds.lo");
    ExpectSameBits(a.trees[i].bounds.hi, b.trees[i].bounds.hi, t + ".bounds.hi");
  }
}

}  // namespace fm::test
