#pragma once
// Named shapes as sugar over the 10 coefficients, each positive inside, zero on its surface
// (MATH.md §2). Sphere and ellipsoid are 1 at the centre, the normalisation perturbations use.
#include "quadric.h"

namespace fm {

Quadric<double> SphereQuadric(Vec3<double> center, double radius);
Quadric<double> EllipsoidQuadric(Vec3<double> center, Vec3<double> radii);
// Half-space {n̂·p <= offset}: the normal points out of the solid.
Quadric<double> PlaneQuadric(Vec3<double> normal, double offset);
// Infinite circular cylinder around the line through `center` along `axis`; 1 on the axis.
Quadric<double> CylinderQuadric(Vec3<double> center, Vec3<double> axis, double radius);
// Double cone with apex `apex`, axis `axis` and half-angle `halfAngleDegrees`:
// ((p-a)·â)² − cos²θ |p-a|², positive inside both nappes.
Quadric<double> ConeQuadric(Vec3<double> apex, Vec3<double> axis, double halfAngleDegrees);
// Paraboloid opening along `axis` from `vertex`, radius `radius` at unit height:
// h − |p⊥|²/r², h = (p − vertex)·â.
Quadric<double> ParaboloidQuadric(Vec3<double> vertex, Vec3<double> axis, double radius);
// Hyperboloid around `axis` through `center`, waist radius `radius`, axial scale `height`.
// One sheet: 1 + h²/c² − |p⊥|²/r² (solid inside the waist); two sheets: h²/c² − |p⊥|²/r² − 1.
Quadric<double> HyperboloidQuadric(Vec3<double> center, Vec3<double> axis, double radius,
                                   double height, int sheets);

}  // namespace fm
