#pragma once
// A whole scene as flat views of plain structs: what a kernel reads, on the host or a device.
#include "camera.h"
#include "free_form.h"
#include "morph.h"
#include "shading.h"
#include "tree.h"

namespace fm {

template <class T> struct SceneView {
  const FreeFormView<T>* objects;
  int objectCount;
  const MorphView<T>* morphs;
  int morphCount;
  const TreeView<T>* trees;
  int treeCount;
  const MaterialView<T>* materials;
  const LightView<T>* lights;
  int lightCount;
  CameraView<T> camera;
  Vec3<T> background;
  T backgroundAlpha;
};

}  // namespace fm
