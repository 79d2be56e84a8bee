#pragma once
// Contacts on the back of the object's surface. A sensor's mesh of an object is open where the sensor did not see it,
// and a link can reach through such a hole and touch the seen surface from behind: from inside the object, where the
// real object has its unseen side (a palm resting where the back half of a can would be). On a closed surface no link
// gets there without crossing the surface first.
#include <vector>

#include "hand_motion.h"
#include "settle/contact.h"
#include "settle/contact_normals.h"
#include "settle/gripper.h"
#include "settle/mesh.h"

namespace settle::detail {

/// Whether contact `c` between a link (the moving mesh, at `link_pose`, with its vertex normals) and the object (the
/// fixed mesh, in the frame the contact is in) has the link behind the object's surface: the link's outward normal
/// there points along the object's (within 60 degrees) where a touch from outside meets it head on. A vertex-face
/// contact compares the link vertex's normal with the object face's, a face-vertex one the link face's with the
/// object vertex's; edge-edge contacts are not judged.
bool touchesFromBehind(const Contact& c, const Mesh& link, const ObjectNormals& link_normals, const Pose& link_pose,
                       const Mesh& object, const ObjectNormals& object_normals);

/// The first link of a hand's contacts with the object that touches it from behind, or -1; `link_normals` and
/// `poses` by link index.
int linkBehindSurface(const std::vector<LinkContact>& contacts, const Gripper& gripper,
                      const std::vector<ObjectNormals>& link_normals, const std::vector<Pose>& poses,
                      const Mesh& object, const ObjectNormals& object_normals);

}  // namespace settle::detail
