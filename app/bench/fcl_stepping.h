#pragma once
// FCL as an independent reference for the base algorithms, shared by the property test and `settle bench base`:
//   - discrete collision and distance of two meshes at given poses (fcl::BVHModel<OBBRSS>),
//   - the iterative baseline the paper compares against: step the motion, collide at each step, then bisect,
//   - random poses of an object near contact with an area, seeded, checked free of interpenetration with FCL.
#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include "settle/backend.h"
#include "settle/mesh.h"

namespace settle::bench {

/// A mesh as FCL sees it: a bounding-volume hierarchy of oriented boxes, built once, in the mesh's own frame.
class FclMesh {
 public:
  explicit FclMesh(const Mesh& mesh);
  ~FclMesh();
  FclMesh(const FclMesh&) = delete;
  FclMesh& operator=(const FclMesh&) = delete;

  struct Impl;  // the fcl::BVHModel, kept out of this header
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// True when the two meshes' triangles intersect at the given poses (surfaces only: one inside the other is free).
bool fclCollide(const FclMesh& a, const Pose& pose_a, const FclMesh& b, const Pose& pose_b);
/// The smallest distance between the two surfaces at the given poses (0 or less where they intersect).
double fclDistance(const FclMesh& a, const Pose& pose_a, const FclMesh& b, const Pose& pose_b);

/// The moving pose after a translation by `distance` along the query's direction, or a rotation by `angle`.
Pose translatedPose(const TranslationQuery& q, double distance);
Pose rotatedPose(const RotationQuery& q, double angle);

/// The stepping baseline: collide at every step along the motion (step: a length, or an angle), then bisect the
/// first colliding step down to `precision` (same unit). Returns the last free amount before the first collision;
/// amount = the query's maximum with hit = false when no step collides. Contacts between steps are missed, as the
/// method misses them.
Motion fclStepTranslate(const FclMesh& moving, const FclMesh& fixed, const TranslationQuery& q, double step,
                        double precision);
Motion fclStepRotate(const FclMesh& moving, const FclMesh& fixed, const RotationQuery& q, double step,
                     double precision);

/// GraspIt!'s interpolation back to the contact after a colliding step (its `Robot::interpolateJoints`): from the
/// last free amount `from` toward the colliding `to`, the move halved each time, back where `distance_at` is 0 or
/// less (in contact), forward where it is `stop` or more; ends at the first amount closer than `stop` and free, or
/// at `from` where that is already in contact (GraspIt! then reports the interpolation failed and stays put).
template <class Distance>
double interpolateToContact(double from, double to, double stop, Distance&& distance_at) {
  double t = 0, dt = 1;
  for (int k = 0; k < 60 && t >= 0; ++k) {
    dt *= 0.5;
    const double d = distance_at(from + t * (to - from));
    if (d <= 0)
      t -= dt;
    else if (d < stop)
      break;
    else
      t += dt;
  }
  return from + std::max(t, 0.0) * (to - from);
}

/// A start pose of the moving mesh near contact with the fixed mesh (the fixed mesh at the identity).
struct NearContactPose {
  Pose moving_pose = Pose::Identity();
  Vec3 surface_point = Vec3::Zero();   // the point of the fixed surface the object was put near
  Vec3 surface_normal = Vec3::UnitZ();  // that triangle's outward normal
  Vec3 lowest_point = Vec3::Zero();    // the moving mesh's vertex nearest the surface, in the world
  double gap = 0;                      // how far that vertex was put from the surface's plane
};

/// Puts the moving mesh in a random orientation with its lowest vertex (along the surface normal) a small gap above
/// a random point of the fixed surface (area-weighted); some gaps are within `tolerance`, so motions start in contact.
/// Poses where FCL finds the meshes intersecting are drawn again. Returns `count` poses (fewer only if the pair makes
/// free poses very rare).
std::vector<NearContactPose> sampleNearContact(const Mesh& moving, const Mesh& fixed, const FclMesh& fcl_moving,
                                               const FclMesh& fcl_fixed, size_t count, double tolerance,
                                               std::mt19937_64& rng);

/// A translation from the pose toward the surface (its inward normal, jittered, or straight down), up to about the
/// moving mesh's size.
TranslationQuery randomTranslation(const NearContactPose& start, const Mesh& moving, MeshId moving_id,
                                   MeshId fixed_id, std::mt19937_64& rng);
/// A rotation about a random axis through the lowest vertex, another vertex of the moving mesh or the surface point,
/// with a maximum angle up to pi.
RotationQuery randomRotation(const NearContactPose& start, const Mesh& moving, MeshId moving_id, MeshId fixed_id,
                             std::mt19937_64& rng);

/// A uniformly random rotation.
Mat3 randomOrientation(std::mt19937_64& rng);
/// A uniformly random unit vector.
Vec3 randomUnit(std::mt19937_64& rng);

}  // namespace settle::bench
