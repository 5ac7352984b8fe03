#pragma once
// The per-pixel kernel every renderer launches: camera ray, nearest hit over all objects (the
// seed's depth buffer, per pixel), normal from the analytic gradient, Blinn–Phong colour.
#include "camera.h"
#include "intersect.h"
#include "scene_view.h"
#include "shading.h"

namespace fm {

template <class T> struct PixelResult {
  Vec3<T> color;  // linear RGB
  T alpha;
  T depth;         // ray parameter of the first hit with a unit direction; +inf for none
  Vec3<T> normal;  // world-space unit outward normal; 0 for none
  // Index of the object hit in the scene's order (free forms, morphs, trees), whatever pruning
  // left in the view; -1 for none.
  int object;
};

// The hit alone: the pixel's ray, and everything of the result but the colour of a hit (left 0),
// with the material to shade it by. ShadePixel gives that colour; RenderPixel is the two.
template <class T>
FM_CPU_GPU inline PixelResult<T> TracePixel(const SceneView<T>& scene, const TraceSettings& ts,
                                            int i, int j, Ray<T>& ray,
                                            MaterialView<T>& material) {
  ray = CameraRay(scene.camera, i, j);
  // Free forms first, then morphs, then trees; only a strictly nearer hit replaces the current
  // one, so ties go to the earlier object.
  T nearest = Infinity<T>();
  int hitObject = -1;
  auto traceAll = [&](const auto* objects, int count, int firstIndex) {
    for (int k = 0; k < count; ++k) {
      T t;
      if (Intersect(objects[k], ts, ray.origin, ray.direction, T(0), nearest, t) &&
          (hitObject < 0 || t < nearest)) {
        nearest = t;
        hitObject = firstIndex + k;
      }
    }
  };
  const int firstTree = scene.objectCount + scene.morphCount;
  traceAll(scene.objects, scene.objectCount, 0);
  traceAll(scene.morphs, scene.morphCount, scene.objectCount);
  traceAll(scene.trees, scene.treeCount, firstTree);
  PixelResult<T> out;
  if (hitObject < 0) {
    out.color = scene.background;
    out.alpha = scene.backgroundAlpha;
    out.depth = Infinity<T>();
    out.normal = Vec3<T>(T(0));
    out.object = -1;
    return out;
  }
  const Vec3<T> p = ray.origin + nearest * ray.direction;
  Vec3<T> n;
  int id;
  if (hitObject < scene.objectCount) {
    const FreeFormView<T>& ff = scene.objects[hitObject];
    n = OutwardNormal(ff, p);
    material = scene.materials[ff.material];
    id = ff.id;
  } else if (hitObject < firstTree) {
    const MorphView<T>& m = scene.morphs[hitObject - scene.objectCount];
    n = OutwardNormal(m, p);
    material = MorphMaterial(m, scene.materials);
    id = m.id;
  } else {
    const TreeView<T>& tree = scene.trees[hitObject - firstTree];
    n = OutwardNormal(tree, p);
    material = scene.materials[tree.material];
    id = tree.id;
  }
  out.color = Vec3<T>(T(0));
  out.alpha = T(1);
  out.depth = nearest;
  out.normal = n;
  out.object = id >= 0 ? id : hitObject;
  return out;
}

// The Blinn–Phong colour of a hit TracePixel found.
template <class T>
FM_CPU_GPU inline Vec3<T> ShadePixel(const SceneView<T>& scene, const Ray<T>& ray,
                                     const PixelResult<T>& hit, const MaterialView<T>& material) {
  const Vec3<T> p = ray.origin + hit.depth * ray.direction;
  return ShadeBlinnPhong(material, scene.lights, scene.lightCount, p, hit.normal, -ray.direction);
}

template <class T>
FM_CPU_GPU inline PixelResult<T> RenderPixel(const SceneView<T>& scene, const TraceSettings& ts,
                                             int i, int j) {
  Ray<T> ray;
  MaterialView<T> material;
  PixelResult<T> px = TracePixel(scene, ts, i, j, ray, material);
  if (px.object >= 0) px.color = ShadePixel(scene, ray, px, material);
  return px;
}

}  // namespace fm
