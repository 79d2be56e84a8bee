#pragma once
// A mesh prepared for the base algorithms: flat plain-data arrays and their kd-trees, viewed as a geo::MeshView.
// Built once per mesh and tolerance; what the CPU backend keeps and the CUDA backend uploads.
#include <vector>

#include "settle/geometry/mesh_view.h"
#include "settle/kdtree.h"
#include "settle/mesh.h"

namespace settle {

class MeshData {
 public:
  /// tolerance: the contact tolerance the trees are inflated by (queries must not use a larger one).
  MeshData(const Mesh& mesh, double tolerance);
  MeshData(const MeshData&) = delete;
  MeshData& operator=(const MeshData&) = delete;

  const geo::MeshView& view() const { return view_; }
  /// Feature edge i of the view is mesh edge featureEdges()[i].
  const std::vector<uint32_t>& featureEdges() const { return feature_edges_; }
  const std::vector<geo::V3<double>>& vertices() const { return vertices_; }
  const std::vector<geo::Tri<double>>& tris() const { return tris_; }
  const std::vector<geo::Box3<double>>& triBoxes() const { return tri_boxes_; }
  /// Empty unless the mesh is watertight (geo::VertexCone says why).
  const std::vector<geo::VertexCone>& vertexCones() const { return vertex_cones_; }
  const std::vector<geo::EdgeSeg<double>>& edges() const { return edges_; }
  const KdTree& triTree() const { return tri_tree_; }
  const KdTree& edgeTree() const { return edge_tree_; }
  const KdTree& vertexTree() const { return vertex_tree_; }
  const Bvh& vertexBvh() const { return vertex_bvh_; }
  const Bvh& edgeBvh() const { return edge_bvh_; }

 private:
  std::vector<geo::V3<double>> vertices_;
  std::vector<geo::Tri<double>> tris_;
  std::vector<geo::Box3<double>> tri_boxes_;
  std::vector<geo::VertexCone> vertex_cones_;
  std::vector<geo::EdgeSeg<double>> edges_;
  std::vector<uint32_t> feature_edges_;
  KdTree tri_tree_, edge_tree_, vertex_tree_;
  Bvh vertex_bvh_, edge_bvh_;
  geo::MeshView view_;
};

}  // namespace settle
