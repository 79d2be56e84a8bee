#pragma once
// The hand as a moving body made of links: each link's mesh is registered once, and a motion of the hand (or of the
// links one joint moves) becomes one query per link and fixed mesh, all of a wavefront in one batch. Internal to the
// grasp planner.
#include <utility>
#include <vector>

#include "settle/backend.h"
#include "settle/gripper.h"

namespace settle::detail {

/// Part of a motion: a link at a pose, turning about its own line by `scale` times the motion's angle (a mimic
/// follower turns about its own axis); for translations only link and pose count.
struct MovingLink {
  int link = 0;
  Pose pose = Pose::Identity();
  Vec3 axis_point = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  double scale = 1;
};

/// A link of the hand that stays where it is during a motion and that one of the moving links must not run into.
struct StillLink {
  size_t mover = 0;  // index into HandMotion::links
  int link = 0;
  Pose pose = Pose::Identity();
};

struct HandMotion {
  bool rotation = false;
  Vec3 direction = Vec3::Zero();  // translation
  double limit = 0;               // distance, or the angle of the driving joint
  std::vector<MovingLink> links;
  std::vector<StillLink> still;   // checked in the still link's frame, as fixed meshes
};

struct HandMotionResult {
  double amount = 0;  // limit when nothing was hit
  bool hit = false;
  bool by_obstacle = false;  // the first contact is with the obstacle, not the object
  int by_link = -1;          // or with this link of the hand (a StillLink)
  double object_amount = 0;  // the first contact with the object alone (limit when none)
  bool object_hit = false;
};

struct LinkContact {
  Contact contact;  // normal from the fixed mesh toward the link
  int link = 0;
};

class HandBodies {
 public:
  /// Registers every link with geometry, the object, and the obstacle (may be null).
  HandBodies(const Gripper& gripper, const Mesh& object, const Mesh* obstacle, QueryBackend& backend);

  bool hasGeometry(int link) const { return link_ids_[link] >= 0; }
  /// Every link with geometry.
  const std::vector<int>& links() const { return links_; }

  /// One batch for all motions; counts go to the timing counters.
  std::vector<HandMotionResult> run(const std::vector<HandMotion>& motions, size_t& queries, double& ms);
  /// Contacts of the given links (at their poses) with the object (obstacle: with the obstacle instead).
  std::vector<std::vector<LinkContact>> contacts(const std::vector<std::vector<MovingLink>>& sets, bool obstacle,
                                                 size_t& queries, double& ms);

 private:
  /// Whether the moving link, turning all the way about its axis, can come near the still link (bounding spheres).
  bool sweepMayReach(const MovingLink& l, const StillLink& s) const;

  QueryBackend& backend_;
  std::vector<long> link_ids_;  // by link index, -1 without geometry
  std::vector<std::pair<Vec3, double>> spheres_;  // each link's bounding sphere in its frame (centre, radius)
  std::vector<int> links_;
  MeshId object_ = 0;
  long obstacle_ = -1;
};

}  // namespace settle::detail
