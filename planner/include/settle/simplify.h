#pragma once
// Quadric edge-collapse simplification (meshoptimizer), as the paper simplifies every model to 1000 triangles.
#include <cstddef>

#include "settle/mesh.h"

namespace settle {

/// A finalized copy with at most about target_triangles triangles; the input when it already has fewer.
Mesh simplifyMesh(const Mesh& mesh, size_t target_triangles);

}  // namespace settle
