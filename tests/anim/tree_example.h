#pragma once
// The tree object the tree tests share: a blend of an object leaf, a transform node and a morph of
// a subtraction, inside an object with its own transform and a named material; and the loaders
// the tree tests read it and their bad scenes with.
#include <string>
#include <vector>

#include "anim/scene_loader.h"
#include "core/error.h"

namespace fm::test {

// Leaves: the hidden ball at (1, 0, 1); a sphere of radius 0.5 scaled 2 and moved to (1, 2, 0);
// then a morph between a unit sphere at (1, 0, 0) and that sphere minus a small one.
inline const char* kTree = R"(format: 1
materials:
  gold: {color: [0.9, 0.7, 0.2]}
objects:
  - name: ball
    visible: false
    translate: [0, 0, 1]
    freeform:
      base: {shape: sphere, radius: 1}
  - name: t
    material: gold
    translate: [1, 0, 0]
    tree:
      blend: smooth_union
      k: 0.5
      of:
        - object: ball
        - transform: {translate: [0, 2, 0], scale: 2}
          of:
            freeform:
              base: {shape: sphere, radius: 0.5}
              perturbations:
                - {name: bump, shape: sphere, center: [0.5, 0, 0], radius: 0.25, factor: 2}
        - morph:
            from: {freeform: {base: {shape: sphere, radius: 1}}}
            to:
              subtraction:
                - freeform: {base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1], degree: 4}
                - freeform: {base: {shape: sphere, center: [0, 0, 1], radius: 0.5}}
            s: 0.25
)";

inline SceneDesc Loaded(const char* text = kTree) { return LoadSceneText(text, "tree.yaml"); }

// The diagnostics of a scene the loader refuses, formatted; none when it loads.
inline std::vector<std::string> Problems(const std::string& text) {
  try {
    LoadSceneText(text, "bad.yaml");
  } catch (const ConfigError& e) {
    std::vector<std::string> lines;
    for (const Diagnostic& d : e.Diagnostics()) lines.push_back(d.Format());
    return lines;
  }
  return {};
}

}  // namespace fm::test
