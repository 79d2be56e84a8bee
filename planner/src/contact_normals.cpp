#include "settle/contact_normals.h"

#include <algorithm>
#include <cmath>

namespace settle {

ObjectNormals::ObjectNormals(const Mesh& object, double crease)
    : normals_(object.vertices.size(), Vec3::Zero()), smooth_(object.vertices.size(), true) {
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

void ObjectNormals::useObjectSide(Contacts& contacts, const std::vector<bool>& level, const Pose& pose) const {
  for (size_t i = 0; i < contacts.size() && i < level.size(); ++i) {
    Contact& c = contacts[i];
    if (level[i] || c.kind != ContactKind::VertexFace || c.moving_feature < 0) continue;
    const size_t v = static_cast<size_t>(c.moving_feature);
    if (v >= normals_.size() || !smooth_[v]) continue;
    c.normal = -(pose.linear() * normals_[v]);
  }
}

}  // namespace settle
