#pragma once
// Meshes for the bundled default scene (assets/), made by the project's own code so that the demo needs no
// downloaded data. Each is a closed, watertight, outward-oriented solid in metres, Z up, finalized, and small
// (a few thousand triangles at most).
#include "settle/mesh.h"

namespace settle {

/// A mug: an open cup about the z axis standing on z = 0 (outer radius `radius`, height `height`, wall and floor
/// `wall` thick), with, when `handle`, a round handle on the +x side: a tube swept along a C-shaped path in the
/// y = 0 plane, a second closed component whose ends are sunk into the cup wall (so no gap, and no opening into the
/// cavity). `segments` around the cup. Throws settle::Error for sizes that do not make a cup (wall >= radius or
/// wall >= height, non-positive sizes).
Mesh makeMug(double radius = 0.04, double height = 0.10, double wall = 0.005, bool handle = true, int segments = 48);

/// A bin: an open-top box [-width/2, width/2] x [-depth/2, depth/2] x [0, height] with floor and walls `wall` thick.
/// Throws settle::Error for non-positive sizes or walls that leave no inside.
Mesh makeBin(double width = 0.40, double depth = 0.30, double height = 0.15, double wall = 0.01);

/// A shelf: a box [-width/2, width/2] x [-depth/2, depth/2] x [0, height] open at +y with `shelves` boards inside
/// (sides, top, bottom, back and boards `wall` thick), an area whose undersides must not count as placements.
Mesh makeShelf(double width = 0.50, double depth = 0.30, double height = 0.60, double wall = 0.015, int shelves = 2);

}  // namespace settle
