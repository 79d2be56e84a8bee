#include "settle/contact_normals.h"

#include "settle/area_faces.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>

namespace settle {

ObjectNormals::ObjectNormals(const Mesh& object, double crease)
    : vertices_(object.vertices),
      triangles_(object.triangles),
      ring_(object.vertices.size()),
      normals_(object.vertices.size(), Vec3::Zero()),
      smooth_(object.vertices.size(), true) {
  for (const MeshEdge& e : object.edges) {
    if (e.feature) feature_edges_.push_back(e);
    ring_[e.v[0]].push_back(e.v[1]);
    ring_[e.v[1]].push_back(e.v[0]);
  }
  for (size_t f = 0; f < object.triangles.size(); ++f) {
    const auto& t = object.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = object.vertices[t[k]];
      const Vec3 a = object.vertices[t[(k + 1) % 3]] - p, b = object.vertices[t[(k + 2) % 3]] - p;
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));  // the face's corner at this vertex
      normals_[t[k]] += angle * object.face_normals[f];
    }
  }
  for (Vec3& n : normals_)
    if (n.norm() > 1e-12) n.normalize();
  const double cos_crease = std::cos(crease);
  for (size_t f = 0; f < object.triangles.size(); ++f)
    for (uint32_t v : object.triangles[f])
      if (object.face_normals[f].dot(normals_[v]) < cos_crease) smooth_[v] = false;
  for (size_t v = 0; v < normals_.size(); ++v)
    if (normals_[v].norm() < 0.5) smooth_[v] = false;  // no face, or faces that cancel
}

void ObjectNormals::useObjectSide(Contacts& contacts, const std::vector<bool>& level, const Pose& pose,
                                  const AreaFaces* area) const {
  for (size_t i = 0; i < contacts.size() && i < level.size(); ++i) {
    Contact& c = contacts[i];
    if (level[i] || c.kind != ContactKind::VertexFace || c.moving_feature < 0) continue;
    const size_t v = static_cast<size_t>(c.moving_feature);
    if (v >= normals_.size() || !smooth_[v]) continue;
    c.normal = -(pose.linear() * normals_[v]);
    if (area) c.normal = area->nearestNormal(c.point, c.normal);
  }
}

Vec3 ObjectNormals::smoothNormalAt(const Contact& c, const Vec3& local_point, std::vector<uint32_t>& near) const {
  near.clear();
  const auto f = static_cast<size_t>(c.moving_feature);
  if (c.moving_feature < 0) return Vec3::Zero();
  if (c.kind == ContactKind::VertexFace) {
    if (f >= normals_.size() || !smooth_[f]) return Vec3::Zero();
    near = ring_[f];
    near.push_back(static_cast<uint32_t>(f));
    return normals_[f];
  }
  if (c.kind == ContactKind::FaceVertex) {  // an area vertex on a face of the object: between its corners' normals
    if (f >= triangles_.size()) return Vec3::Zero();
    const auto& t = triangles_[f];
    if (!smooth_[t[0]] || !smooth_[t[1]] || !smooth_[t[2]]) return Vec3::Zero();
    const Vec3 a = vertices_[t[0]], e1 = vertices_[t[1]] - a, e2 = vertices_[t[2]] - a, d = local_point - a;
    const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), det = d11 * d22 - d12 * d12;
    if (!(det > 0)) return Vec3::Zero();
    const double v = std::clamp((d22 * d.dot(e1) - d12 * d.dot(e2)) / det, 0.0, 1.0);
    const double w = std::clamp((d11 * d.dot(e2) - d12 * d.dot(e1)) / det, 0.0, 1.0 - v);
    near.assign(t.begin(), t.end());
    return ((1 - v - w) * normals_[t[0]] + v * normals_[t[1]] + w * normals_[t[2]]).normalized();
  }
  if (f >= feature_edges_.size()) return Vec3::Zero();  // an edge of the object across one of the area's
  const MeshEdge& e = feature_edges_[f];
  if (!smooth_[e.v[0]] || !smooth_[e.v[1]]) return Vec3::Zero();
  const Vec3 p = vertices_[e.v[0]], q = vertices_[e.v[1]];
  const double s = std::clamp((local_point - p).dot(q - p) / std::max((q - p).squaredNorm(), 1e-300), 0.0, 1.0);
  for (int32_t face : e.face)
    if (face >= 0) near.insert(near.end(), triangles_[face].begin(), triangles_[face].end());
  return ((1 - s) * normals_[e.v[0]] + s * normals_[e.v[1]]).normalized();
}

Contacts ObjectNormals::smoothSupport(const Contacts& contacts, const std::vector<bool>& level, const Pose& pose,
                                      double curved) const {
  Contacts out = contacts;
  const size_t n = contacts.size();
  if (level.size() != n) return out;
  const Pose to_object = pose.inverse();
  std::vector<Vec3> normal(n, Vec3::Zero());  // world frame; zero: not a contact of a smooth part on a sharp feature
  std::vector<std::vector<uint32_t>> near(n);
  for (size_t i = 0; i < n; ++i) {
    if (level[i]) continue;
    const Vec3 m = smoothNormalAt(contacts[i], to_object * contacts[i].point, near[i]);
    if (m.squaredNorm() > 0.25) normal[i] = pose.linear() * m;
    std::sort(near[i].begin(), near[i].end());
  }
  // neighbours on the object: contacts whose features share a vertex (a vertex contact: its ring too)
  std::vector<size_t> root(n);
  std::iota(root.begin(), root.end(), size_t(0));
  auto find = [&](size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  std::vector<uint32_t> shared;
  for (size_t i = 0; i < n; ++i) {
    if (normal[i].squaredNorm() == 0) continue;
    for (size_t j = i + 1; j < n; ++j) {
      if (normal[j].squaredNorm() == 0) continue;
      shared.clear();
      std::set_intersection(near[i].begin(), near[i].end(), near[j].begin(), near[j].end(), std::back_inserter(shared));
      if (!shared.empty()) root[find(i)] = find(j);
    }
  }
  std::vector<size_t> members;
  for (size_t r = 0; r < n; ++r) {
    if (find(r) != r || normal[r].squaredNorm() == 0) continue;
    members.clear();
    for (size_t i = 0; i < n; ++i)
      if (find(i) == r) members.push_back(i);
    if (members.size() < 2) continue;
    Vec3 mean = Vec3::Zero(), centre = Vec3::Zero();
    for (size_t i : members) mean += normal[i], centre += contacts[i].point;
    mean.normalize();
    centre /= double(members.size());
    // the direction the normals turn in: the main axis of their spread about the mean
    Mat3 spread = Mat3::Zero();
    for (size_t i : members) {
      const Vec3 d = normal[i] - mean * mean.dot(normal[i]);
      spread += d * d.transpose();
    }
    const Vec3 turn = Eigen::SelfAdjointEigenSolver<Mat3>(spread).eigenvectors().col(2);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i : members) lo = std::min(lo, turn.dot(normal[i])), hi = std::max(hi, turn.dot(normal[i]));
    if (hi - lo <= 2 * std::sin(curved / 2)) continue;  // flat there: the width is the object's
    for (size_t i : members) out[i].point -= turn * turn.dot(contacts[i].point - centre);
  }
  return out;
}

}  // namespace settle
