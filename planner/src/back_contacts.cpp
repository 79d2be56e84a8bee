#include "back_contacts.h"

namespace settle::detail {

bool touchesFromBehind(const Contact& c, const Mesh& link, const ObjectNormals& link_normals, const Pose& link_pose,
                       const Mesh& object, const ObjectNormals& object_normals) {
  constexpr double kAlong = 0.5;  // cos 60 degrees: head on is -1, a graze about 0
  if (c.moving_feature < 0 || c.fixed_feature < 0) return false;
  const auto m = static_cast<size_t>(c.moving_feature), f = static_cast<size_t>(c.fixed_feature);
  Vec3 link_side = Vec3::Zero(), object_side = Vec3::Zero();
  if (c.kind == ContactKind::VertexFace && m < link.vertices.size() && f < object.face_normals.size()) {
    link_side = link_normals.normal(m), object_side = object.face_normals[f];
  } else if (c.kind == ContactKind::FaceVertex && m < link.face_normals.size() && f < object.vertices.size()) {
    link_side = link.face_normals[m], object_side = object_normals.normal(f);
  } else {
    return false;
  }
  return (link_pose.linear() * link_side).dot(object_side) > kAlong;
}

int linkBehindSurface(const std::vector<LinkContact>& contacts, const Gripper& gripper,
                      const std::vector<ObjectNormals>& link_normals, const std::vector<Pose>& poses,
                      const Mesh& object, const ObjectNormals& object_normals) {
  for (const LinkContact& c : contacts)
    if (touchesFromBehind(c.contact, gripper.links[c.link].mesh, link_normals[c.link], poses[c.link], object,
                          object_normals))
      return c.link;
  return -1;
}

}  // namespace settle::detail
