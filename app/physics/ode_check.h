#pragma once
// A second, independent physics judge of planned placements: ODE (Debian's libode-dev). Bullet's verdicts on thin
// wires are chaotic (a faceted can resting across two 4 mm rods rolls off its own rest pose there; tests/bench/
// RESULTS.md, session 20), so a verdict the two engines share is physics, one they split on is an engine's. The area
// and the object are ODE trimeshes (its trimesh-trimesh collider), the object 1 kg with mass and inertia from its
// closed mesh, contacts with Coulomb friction (friction pyramid, `dContactApprox1`), stepped by ODE's exact LCP solver
// (`dWorldStep`). Released at rest a little above the planned pose and simulated for `seconds`; held by the same rule
// as Bullet's (physics/bullet_check.h: moved < 1 cm, turned < 5 degrees). Not thread-safe; one scene a process.
#include <memory>

#include "physics/bullet_check.h"
#include "settle/mesh.h"
#include "settle/types.h"

namespace settle::physics {

struct OdeParams {
  double friction = 0.6;   // Coulomb coefficient of every contact (wood or plastic on wood, as Bullet's judge)
  double hz = 240;         // fixed steps a second
  double lift = 0.0002;    // released this far above the planned pose, metres (as Bullet's judge: two margins)
  double gravity = 9.81;
  size_t triangles = 1000; // the object is simplified to this many triangles first (0: as it is), as Bullet's judge
};

/// An ODE world with the area and the object's trimeshes built once; each hold() releases the object afresh.
class OdeScene {
 public:
  OdeScene(const Mesh& object, const Mesh& area, const OdeParams& params = {});
  ~OdeScene();
  OdeScene(const OdeScene&) = delete;
  OdeScene& operator=(const OdeScene&) = delete;

  /// Releases the object at rest at `pose` (object frame -> area frame) under gravity along `gravity` (any length)
  /// for `seconds`; how far its centre of mass moved and how far it turned.
  HoldResult hold(const Pose& pose, const Vec3& gravity, double seconds = 1.0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace settle::physics
