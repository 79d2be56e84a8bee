#pragma once
// A cleaned triangle mesh with the adjacency the base algorithms need.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "settle/types.h"

namespace settle {

/// A unique undirected edge. face[1] == -1 for an open (boundary) edge; non-manifold edges keep their first two faces.
struct MeshEdge {
  std::array<uint32_t, 2> v;
  std::array<int32_t, 2> face{-1, -1};
  /// true where an edge-edge contact can be first: convex, open, non-manifold or inconsistently oriented edges.
  /// Flat and concave edges cannot touch another surface first without a vertex touching it too.
  bool feature = true;
};

/// What cleaning found; reported, never a reason to reject.
struct MeshStats {
  size_t input_vertices = 0;
  size_t input_triangles = 0;
  size_t welded_vertices = 0;       // duplicates merged
  size_t degenerate_removed = 0;    // zero-area or repeated-vertex triangles dropped
  size_t duplicate_faces_removed = 0;
  size_t unused_removed = 0;        // vertices no triangle uses, dropped (welded duplicates not counted)
  size_t flipped_faces = 0;         // faces turned to make the orientation consistent
  size_t open_edges = 0;
  size_t nonmanifold_edges = 0;
  size_t inconsistent_edges = 0;    // manifold edges whose two faces run it the same way (non-orientable surfaces)
  size_t components = 0;
  bool watertight = false;          // closed, manifold, consistently oriented
};

/// V  #V vertex positions in the mesh's own frame; F  #F triangles (indices into V), counter-clockwise seen from outside.
struct Mesh {
  std::string name;  // file it came from, for messages
  /// Maps mesh-file coordinates to these vertices' coordinates (units and up-axis conversion at load).
  Eigen::Matrix4d from_file = Eigen::Matrix4d::Identity();
  std::vector<Vec3> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
  // Derived by finalizeMesh():
  std::vector<Vec3> face_normals;  // unit, outward where the orientation could be made consistent
  std::vector<MeshEdge> edges;
  Eigen::AlignedBox3d bounds;
  MeshStats stats;

  double diagonal() const { return bounds.isEmpty() ? 0.0 : bounds.diagonal().norm(); }
};

/// Cleans and completes a mesh: welds vertices closer than weld_tolerance (relative to the bounding-box diagonal),
/// drops degenerate and duplicate triangles, orients each connected component consistently (outward where closed),
/// and computes normals, unique edges with their faces, bounds and stats. Throws settle::Error (naming mesh.name) for an
/// empty mesh or non-finite coordinates.
void finalizeMesh(Mesh& mesh, double weld_tolerance = 1e-7);

/// The centroid of the vertices (the paper's centre of mass).
Vec3 vertexCentroid(const Mesh& mesh);

/// A copy with every vertex mapped through pose.
Mesh transformed(const Mesh& mesh, const Pose& pose);

}  // namespace settle
