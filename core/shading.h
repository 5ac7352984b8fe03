#pragma once
// Blinn–Phong with directional and point lights, in linear RGB.
#include "fm_base.h"

namespace fm {

template <class T> struct MaterialView {
  Vec3<T> color;
  T ambient, diffuse, specular, shininess;
};

enum class LightKind : int { Directional, Point };

template <class T> struct LightView {
  LightKind kind;
  Vec3<T> vector;    // directional: the direction the light travels; point: its position
  Vec3<T> radiance;  // colour × intensity
};

// n: unit outward normal; toEye: unit vector from the point to the eye. Point lights fall off
// with the inverse square of the distance. A normal facing away from the eye (a ray that starts
// inside the solid) is flipped so the inside is lit as a surface too.
template <class T>
FM_CPU_GPU inline Vec3<T> ShadeBlinnPhong(const MaterialView<T>& m, const LightView<T>* lights,
                                          int lightCount, Vec3<T> p, Vec3<T> n, Vec3<T> toEye) {
  if (glm::dot(n, toEye) < T(0)) n = -n;
  Vec3<T> diffuse(T(0)), specular(T(0));
  for (int i = 0; i < lightCount; ++i) {
    const LightView<T>& light = lights[i];
    Vec3<T> toLight;
    Vec3<T> radiance = light.radiance;
    if (light.kind == LightKind::Directional) {
      toLight = -glm::normalize(light.vector);
    } else {
      const Vec3<T> offset = light.vector - p;
      const T dist2 = glm::dot(offset, offset);
      toLight = offset / Sqrt(dist2);
      radiance = radiance / dist2;
    }
    const T lambert = glm::dot(n, toLight);
    if (!(lambert > T(0))) continue;
    diffuse += lambert * radiance;
    const Vec3<T> halfway = glm::normalize(toLight + toEye);
    const T nh = Max(glm::dot(n, halfway), T(0));
    specular += Pow(nh, m.shininess) * radiance;
  }
  return m.color * (Vec3<T>(m.ambient) + m.diffuse * diffuse) + m.specular * specular;
}

}  // namespace fm
