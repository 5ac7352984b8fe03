#pragma once
// Rotations between keys: the scene's Euler angles (degrees, R = Rz · Ry · Rx, as
// docs/SCENE_FORMAT.md) to unit quaternions, the shortest-arc slerp, and back to the Euler angles
// nearest a reference, so that interpolated angles run on without flips or jumps of 360°.
#include "core/fm_base.h"

namespace fm {

// w + x i + y j + z k, of unit length.
struct Quaternion {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

Quaternion operator*(const Quaternion& a, const Quaternion& b);  // Hamilton product: b first
Quaternion QuaternionFromEuler(Vec3<double> degrees);
Mat3<double> MatrixFromQuaternion(const Quaternion& q);

// The rotation angle, in degrees in [0, 180], that turns a into b the short way.
double AngleBetweenDegrees(const Quaternion& a, const Quaternion& b);

// The rotation a fraction u of the short way from a to b; u outside [0, 1] keeps turning about
// the same axis at the same rate.
Quaternion Slerp(const Quaternion& a, Quaternion b, double u);

// Euler angles (degrees) of q, chosen among the equivalent ones (each angle plus multiples of
// 360°, and the twin solution x + 180°, 180° - y, z + 180°) nearest `near`. In gimbal lock
// (y = ±90°) only x ± z is fixed and x is taken from `near`.
Vec3<double> EulerFromQuaternion(const Quaternion& q, Vec3<double> nearDegrees);

}  // namespace fm
