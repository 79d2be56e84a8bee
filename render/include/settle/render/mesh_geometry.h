#pragma once
// A mesh as the GPU wants it: unindexed triangles with per-corner normals (smooth across shallow edges, sharp across
// creases), and the crease and open-boundary edges as line segments. Plain arrays; no GL.
#include <vector>

#include "settle/mesh.h"

namespace settle::render {

struct MeshGeometry {
  std::vector<float> positions;  // 9 floats per triangle: xyz of its 3 corners
  std::vector<float> normals;    // same layout, unit
  std::vector<float> edges;      // 6 floats per segment: xyz of both ends
  size_t triangleCount() const { return positions.size() / 9; }
  size_t edgeCount() const { return edges.size() / 6; }
};

/// crease_degrees: edges whose faces turn more than this are sharp (split normals, drawn as lines). Open and
/// non-manifold edges are always drawn. Degenerate triangles are skipped.
MeshGeometry prepareMeshGeometry(const Mesh& mesh, double crease_degrees = 35.0);

}  // namespace settle::render
