#pragma once
// Meshes the project makes itself: primitives for tests, URDF geometry and the bundled assets. All finalized,
// counter-clockwise seen from outside, in metres.
#include "settle/mesh.h"

namespace settle {

/// An axis-aligned box [lo, hi]: 12 triangles.
Mesh makeBox(const Vec3& lo, const Vec3& hi);
/// A square [-half, half]^2 in the plane z = height, facing +z: an open mesh of 2 * n * n triangles.
Mesh makePlane(double half, double height = 0.0, int n = 1);
/// A closed cylinder about the z axis from z = 0 to z = height, `segments` around.
Mesh makeCylinder(double radius, double height, int segments = 32);
/// A UV sphere about the origin.
Mesh makeSphere(double radius, int rings = 16, int segments = 32);

}  // namespace settle
