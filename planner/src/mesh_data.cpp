#include "settle/mesh_data.h"

#include <algorithm>
#include <cmath>

#include "backend_internal.h"

namespace settle {
namespace {

using detail::boxOf;
using detail::toV3;

/// 1 - cos of the largest angle between the faces around a vertex inside a flat region: their normals' rounding
/// (a CAD mesh's coplanar faces, from float coordinates, differ by about 1e-7 rad). A vertex that far from flat lies
/// within 1e-6 x the region's size of its plane, far inside any contact tolerance.
constexpr double kFlatVertex = 1e-12;

/// The cone of face normals around each vertex of a watertight mesh (geo::VertexCone); none for any other mesh, whose
/// surface need not bound a solid.
std::vector<geo::VertexCone> buildVertexCones(const Mesh& mesh) {
  if (!mesh.stats.watertight) return {};
  std::vector<Vec3> sum(mesh.vertices.size(), Vec3::Zero());
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (uint32_t v : mesh.triangles[f]) sum[v] += mesh.face_normals[f];
  std::vector<double> least_cos(mesh.vertices.size(), 1.0);
  for (Vec3& s : sum)
    if (s.norm() > 1e-9) s.normalize(); else s.setZero();
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (uint32_t v : mesh.triangles[f]) least_cos[v] = std::min(least_cos[v], sum[v].dot(mesh.face_normals[f]));
  std::vector<geo::VertexCone> cones(mesh.vertices.size());
  for (size_t v = 0; v < cones.size(); ++v) {
    const double c = least_cos[v];
    // a margin of 1e-6 over the rounding of the normals: a velocity grazing a face is never dropped; a vertex inside a
    // flat region never leads (VertexCone)
    const double sin_half = c >= 1.0 - kFlatVertex ? -1.5
                            : c > 1e-3             ? std::sqrt(std::max(0.0, 1.0 - c * c)) + 1e-6
                                                   : 2.0;
    cones[v] = {toV3(sum[v]), sin_half};
  }
  return cones;
}

}  // namespace

MeshData::MeshData(const Mesh& mesh, double tolerance) {
  vertices_.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) vertices_.push_back(toV3(v));
  vertex_cones_ = buildVertexCones(mesh);
  tris_.reserve(mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    tris_.push_back({vertices_[t[0]], vertices_[t[1]], vertices_[t[2]], toV3(mesh.face_normals[f])});
  }
  for (size_t e = 0; e < mesh.edges.size(); ++e) {
    const MeshEdge& edge = mesh.edges[e];
    if (!edge.feature) continue;
    Vec3 n = Vec3::Zero();
    for (int32_t f : edge.face)
      if (f >= 0) n += mesh.face_normals[f];
    if (n.norm() > 0) n.normalize();
    const Vec3 n1 = edge.face[0] >= 0 ? mesh.face_normals[edge.face[0]] : Vec3::Zero();
    const Vec3 n2 = edge.face[1] >= 0 ? mesh.face_normals[edge.face[1]] : Vec3(-n1);
    edges_.push_back({vertices_[edge.v[0]], vertices_[edge.v[1]], toV3(n), toV3(n1), toV3(n2)});
    feature_edges_.push_back(static_cast<uint32_t>(e));
  }
  tri_boxes_.reserve(tris_.size());
  for (const auto& t : tris_) tri_boxes_.push_back(boxOf({t.a, t.b, t.c}));
  tri_tree_ = KdTree::build(tri_boxes_, tolerance);
  std::vector<geo::Box3<double>> boxes;
  for (const auto& e : edges_) boxes.push_back(boxOf({e.p, e.q}));
  edge_tree_ = KdTree::build(boxes, tolerance);
  std::vector<geo::V3<double>> ends;
  for (const auto& e : edges_) ends.insert(ends.end(), {e.p, e.q});
  edge_bvh_ = Bvh::build(boxes, tolerance, ends);
  boxes.clear();
  for (const auto& v : vertices_) boxes.push_back({v, v});
  vertex_tree_ = KdTree::build(boxes, tolerance);
  vertex_bvh_ = Bvh::build(boxes, tolerance);

  view_.vertices = vertices_.data();
  view_.vertex_cones = vertex_cones_.empty() ? nullptr : vertex_cones_.data();
  view_.tris = tris_.data();
  view_.tri_boxes = tri_boxes_.data();
  view_.edges = edges_.data();
  view_.vertex_count = static_cast<uint32_t>(vertices_.size());
  view_.tri_count = static_cast<uint32_t>(tris_.size());
  view_.edge_count = static_cast<uint32_t>(edges_.size());
  view_.tri_tree = tri_tree_.view();
  view_.edge_tree = edge_tree_.view();
  view_.vertex_tree = vertex_tree_.view();
  view_.vertex_bvh = vertex_bvh_.view();
  view_.edge_bvh = edge_bvh_.view();
  view_.bounds = vertices_.empty() ? geo::Box3<double>{} : geo::Box3<double>{vertices_[0], vertices_[0]};
  for (const auto& v : vertices_) geo::growBox(view_.bounds, v);
}

}  // namespace settle
