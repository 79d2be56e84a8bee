#pragma once
// Quadric edge-collapse simplification (meshoptimizer), as the paper simplifies every model to 1000 triangles.
#include <cstddef>

#include "settle/mesh.h"

namespace settle {

/// A finalized copy with at most target_triangles triangles (a few fewer where collapses leave degenerate faces); the
/// input when it already has fewer. A watertight input comes out watertight with the same number of components where
/// that fits the budget: meshoptimizer 0.18 can pinch thin parts, so a pinch is retried with its vertices locked.
Mesh simplifyMesh(const Mesh& mesh, size_t target_triangles);

}  // namespace settle
