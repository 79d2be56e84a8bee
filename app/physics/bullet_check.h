#pragma once
// An independent physics check of planned poses with Bullet: the area is static, where there is solid behind its
// surface a compound of tetrahedra whose contacts keep the surface's normals (AreaShape, bullet_area.h), elsewhere a
// triangle mesh; the object a dynamic rigid body of 1 kg whose inertia comes from its mesh. The object's collision
// shape is not its convex hull (a cup would rest on its rim as if solid): by default it is a decomposition of the
// surface into tetrahedra that stay inside it (one per triangle, its apex sunk up to `depth` into the solid,
// tetrahedronApexes()), which keeps the cavities; GImpact's triangle-against-triangle shape is the other choice.
// Bullet's solver is made to keep Coulomb's bound on every contact (CoulombSolver, coulomb_solver.h). Poses map the
// object's mesh frame into the area's (world) frame; metres, seconds, Z up by convention only (gravity is given).
#include <memory>
#include <string>
#include <vector>

#include "physics/bullet_shapes.h"
#include "settle/mesh.h"
#include "settle/types.h"

namespace settle::physics {

struct BulletParams {
  double friction = 0.6;      // Coulomb coefficient between object and area (each body gets its square root, as
                              // Bullet multiplies them); wood or plastic on wood
  double restitution = 0.0;   // no bouncing: resting poses are what is checked
  double margin = 0.0001;     // collision margin of each shape, metres; released 2 margins up (where Bullet's
                              // surfaces touch), so "moved" includes that 0.2 mm. Small, because the margins
                              // round every shape: at 0.5 mm a side a rack's 4 mm wire touched as a 6 mm one and
                              // poses on wires settled 3-15 degrees away from where the meshes rest
  double depth = 0.004;       // tetrahedra: how far each sinks into the solid (at most half way to the other side)
  double hz = 240;            // fixed steps a second
  int solver_iterations = 10; // sequential-impulse iterations a step (Bullet's default)
  double gravity = 9.81;      // m/s^2 along the given direction
  ObjectShape shape = ObjectShape::Tetrahedra;
  // the area as tetrahedra where there is solid behind it (AreaShape, bullet_area.h), not all a triangle mesh
  bool area_pieces = true;
  // the object's collision shape is simplified to this many triangles first (0: as it is): the cost of a step grows
  // with the tetrahedra, and 1000 is what the planner plans with by default (the paper's simplification)
  size_t triangles = 1000;
};

/// What happened to an object released at a pose.
struct HoldResult {
  Pose final_pose = Pose::Identity();
  double moved = 0;   // metres the centre of mass moved
  double turned = 0;  // radians the object turned
  bool held = false;  // moved < kHoldDistance and turned < kHoldAngle
};
inline constexpr double kHoldDistance = 0.01;            // 1 cm
inline constexpr double kHoldAngle = 5.0 * 3.14159265358979323846 / 180.0;  // 5 degrees

struct SettleResult {
  Pose final_pose = Pose::Identity();
  double simulated_s = 0;  // simulated time until it rested (or max_seconds)
  double wall_ms = 0;      // wall-clock time of the simulation, shape building included
  bool rested = false;     // linear speed < 1 cm/s and angular < 0.1 rad/s for 0.25 s
};

/// A Bullet world with the area and the object's shapes built once; each call releases the object afresh.
/// Not thread-safe. Debian builds Bullet without BT_THREADSAFE, so keep all scenes on one thread to be safe.
class BulletScene {
 public:
  BulletScene(const Mesh& object, const Mesh& area, const BulletParams& params = {});
  ~BulletScene();
  BulletScene(const BulletScene&) = delete;
  BulletScene& operator=(const BulletScene&) = delete;

  /// Releases the object at rest at `pose` under gravity along `gravity` (any length; scaled to params.gravity)
  /// for `seconds`, and measures how far it moved and turned.
  HoldResult hold(const Pose& pose, const Vec3& gravity, double seconds = 1.0);
  /// Releases the object at `pose` and runs until it rests, falls below the area, or max_seconds pass.
  SettleResult settle(const Pose& pose, const Vec3& gravity, double max_seconds = 5.0);

  const MassProperties& mass() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot hold check (builds a BulletScene).
HoldResult holdsInBullet(const Mesh& object, const Mesh& area, const Pose& pose, const Vec3& gravity,
                         double seconds = 1.0, const BulletParams& params = {});
/// Drops the object from `initial` until it rests (builds a BulletScene; wall_ms includes building it).
SettleResult settleInBullet(const Mesh& object, const Mesh& area, const Pose& initial, const Vec3& gravity,
                            double max_seconds = 5.0, const BulletParams& params = {});

/// A HoldResult as a record of doubles (for runForked): the final pose's 16 entries, moved, turned, held.
inline constexpr size_t kHoldRecord = 19;
std::vector<double> toRecord(const HoldResult& r);
HoldResult holdFromRecord(const std::vector<double>& record);

}  // namespace settle::physics
