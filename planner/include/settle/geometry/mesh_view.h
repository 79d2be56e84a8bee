#pragma once
// A mesh as the base algorithms read it: flat arrays in the mesh's own frame, three kd-trees over them, and two
// bounding-volume hierarchies over its vertices and feature edges.
#include "settle/geometry/bvh_view.h"
#include "settle/geometry/cylinder_bounds.h"
#include "settle/geometry/kdtree_view.h"

namespace settle::geo {

/// The normals of the faces around a vertex, bounded by a cone (unit axis, sine of the half-angle). A vertex of a
/// closed surface whose velocity points into its own solid, against every face around it, cannot make a first
/// contact: the point it would touch lay inside the solid just before, so another pair touched earlier (the same
/// argument that drops flat and concave edges, MeshEdge::feature). The velocity is fixed in the mesh's frame along a
/// translation and a rotation alike, so the test holds for the whole motion. sin_half > 1: never dropped (a vertex
/// of an open or non-manifold surface, or one whose faces spread over a half-space). sin_half < -1: always dropped, a
/// vertex inside a flat region (every face around it in one plane): whatever it touches first, the region touches
/// there too, and a flat piece meets a surface first at a corner of where they meet (the distance to a plane is
/// affine along it), which is another pair's contact: a vertex of the other mesh on the region, an edge crossing the
/// region's boundary edge, or a vertex of that boundary (on CAD meshes a third of a part's vertices are such, the
/// Schunk SDH's finger).
struct VertexCone {
  V3<double> axis;
  double sin_half;
};

struct MeshView {
  const V3<double>* vertices = nullptr;
  const VertexCone* vertex_cones = nullptr;  // per vertex, or nullptr: no vertex is dropped
  const Tri<double>* tris = nullptr;       // corners and outward normal, per triangle
  const Box3<double>* tri_boxes = nullptr;  // per triangle, or nullptr: computed from its corners (triangleBox)
  const EdgeSeg<double>* edges = nullptr;  // feature edges only (see MeshEdge::feature)
  uint32_t vertex_count = 0, tri_count = 0, edge_count = 0;
  KdTreeView tri_tree, edge_tree, vertex_tree;
  // The vertex and edge boxes again as hierarchies, for the rotation search a cluster at a time (turn_clusters.h).
  // A device copy of the view must carry these too, or set their node_count to 0 (the search then takes every vertex
  // and edge one by one).
  BvhView vertex_bvh, edge_bvh;
  Box3<double> bounds;  // of the vertices
};

/// The box of triangle j's corners.
SETTLE_HD Box3<double> triangleBox(const MeshView& m, uint32_t j) {
  if (m.tri_boxes) return m.tri_boxes[j];
  const Tri<double>& t = m.tris[j];
  Box3<double> b{t.a, t.a};
  growBox(b, t.b);
  growBox(b, t.c);
  return b;
}

/// Whether vertex i, moving with velocity v (in the mesh's frame), can lead into a contact (VertexCone).
SETTLE_HD bool vertexCanLead(const MeshView& m, uint32_t i, V3<double> v) {
  if (m.vertex_cones == nullptr) return true;
  const VertexCone& k = m.vertex_cones[i];
  return dot(v, k.axis) >= -k.sin_half * norm(v);
}

}  // namespace settle::geo
