#pragma once
// The shake test of a planned grasp in Bullet: does the hand, held still at the planned joint angles, keep the object
// when gravity pulls it in each of the six directions +x, -x, +y, -y, +z, -z (of the object's frame) in turn?
//
// The scene: the object's frame is the world. Every gripper link with geometry is a static body at its planned pose
// (linkPoses() of the grasp's joint values and base pose); the hand does not move, so a link can be any shape:
// a convex link mesh becomes a btConvexHullShape (exact, and one convex test per piece of the object), any other a
// btBvhTriangleMeshShape (a concave palm). The object is dynamic, 1 kg, its inertia from its mesh, its collision
// shape the mesh the grasp was planned on (GImpact, see ShakeParams::shape). No area: the hand has lifted the object
// off it.
//
// For each direction the object starts afresh at its planned pose (the identity), at rest; gravity (9.81 m/s^2)
// pulls along the direction for `seconds`; the centre of mass's displacement is measured. The grasp holds when it
// moved less than kShakeHoldDistance (1 cm) in all six; the worst direction is the one it moved furthest in.
//
// Scale. Bullet's convex distance code has absolute tolerances made for bodies of about a metre (GJK takes squared
// distances below 1.2e-7 m^2 for touching, separating axes shorter than 1 mm for degenerate): at a hand's scale,
// with contacts tenths of a millimetre deep, its normals come out arbitrary and contacts sticky or missing (a cube
// resting on one finger and the palm held in every direction). So the test runs in a world 100 times larger
// (bullet_grasp.cpp says how every quantity scales); the motion is the same, and results are in metres.
//
// Contacts and squeeze. The planner stops each link at first contact, so at the planned pose the links touch the
// object (within the planner's tolerance, about 1e-5 of the object's size). Every shape has a collision margin
// (`margin`): Bullet's surfaces are cores inflated by it, and where two cores touch exactly (a finger flat on a face)
// the contact normal is ill-defined. So each link's core is its mesh shrunk by 2 x margin - squeeze (its faces
// moved inwards; a sharp corner recedes by up to three times that), the object's core is its mesh: at the planned
// pose the cores stand 2 x margin - squeeze apart, and the inflated surfaces overlap by `squeeze` (0.2 mm).
//
// Grip. The overlaps are springs (finger pads; Bullet's contact stiffness and damping), their stiffness set for each
// grasp so that their forces at the planned pose add up to `grip` newtons (100 N: three fingers pressing about 20 N
// each, their reactions at the palm and thumb included; a DLR Hand II fingertip presses 30 N), damped about
// critically. Between links on opposite sides of the object that is a squeeze, as a hand that closes with a torque
// squeezes, and friction (`friction`, rubber-padded fingers) acts on it; a link touching on one side only pushes the
// object away and does not hold it. Without a squeeze a grasp holds only where gravity presses the object into a
// surface, which is not what a hand does; the planner's quality (epsilon: the wrench every unit of total normal force
// resists) assumes the fingers press, and a grasp of epsilon e needs about 9.81 / e newtons to carry 1 kg at the
// planner's friction 0.2, less at 0.5. So the share that holds depends on the grip: `settle validate --grip`.
//
// Penetration and ejection. A link that starts inside the object by more than the planner's tolerance (a grasp
// planned on another mesh, a planner bug) brings the cores into contact or overlap, and Bullet's answer is then
// arbitrary (sticky, or a push out). So the overlaps at the planned pose are measured first; where one exceeds the
// squeeze by more than half the cores' distance (2 x margin - squeeze), the grasp is reported as penetrating: not
// held, not simulated, and not an error either. A run whose object, in the first `eject_window` seconds, moves
// faster than free fall would by more than `eject_speed` is reported as ejected: not held either.
#include <array>
#include <memory>
#include <span>
#include <string>

#include "physics/bullet_shapes.h"
#include "settle/gripper.h"
#include "settle/mesh.h"
#include "settle/types.h"

namespace settle::physics {

struct ShakeParams {
  // Coulomb coefficient between object and links (each body gets its square root, as Bullet multiplies them).
  // 0.5: rubber finger pads on cardboard, plastic or glass are 0.5 to 1; the planner rates grasps with the paper's
  // cautious 0.2.
  double friction = 0.5;
  double restitution = 0.0;
  double margin = 0.00015;  // collision margin of each shape, metres (see "Contacts and squeeze" above)
  double squeeze = 0.0002;  // overlap of object and links at the planned pose, metres; below 2 x margin
  double grip = 100;        // N: the squeeze's total normal force at the planned pose (see "Grip" above)
  double depth = 0.004;     // tetrahedra: how far each sinks into the solid (at most half way to the other side)
  double hz = 240;          // fixed steps a second
  double gravity = 9.81;    // m/s^2
  double seconds = 1.0;     // per direction
  double eject_window = 0.05;  // seconds after release in which a fast object counts as ejected
  double eject_speed = 0.25;   // m/s above free fall
  int solver_iterations = 20;
  // the object's collision shape: tetrahedra that stay inside its surface (tetrahedronApexes()). GImpact's
  // triangles miss link contacts: on the SDH's top ten PowerDrill grasps it saw 2-7 of the 5-9 links the planner
  // reports touching, and 5 of the 10 held against 10 with tetrahedra; Bullet's own tetrahedra stuck out of the
  // GelatinBox and the Scissors by 0.8-2 mm and made three grasps look penetrating
  ObjectShape shape = ObjectShape::Tetrahedra;
};

inline constexpr double kShakeHoldDistance = 0.01;  // 1 cm
/// A run stops once the object is this far away: it has left the hand.
inline constexpr double kShakeGoneDistance = 0.1;

/// The six directions, in the order tested: +x, -x, +y, -y, +z, -z.
inline constexpr int kShakeDirections = 6;
Vec3 shakeDirection(int i);
const char* shakeDirectionName(int i);

/// One direction of the shake test.
struct ShakeRun {
  Vec3 gravity = Vec3::Zero();  // unit
  double moved = 0;             // metres the centre of mass moved (at most about kShakeGoneDistance)
  double turned = 0;            // radians the object turned
  double start_speed = 0;       // m/s: the fastest it went in the ejection window, free fall subtracted
  bool ejected = false;
  bool held = false;            // moved < kShakeHoldDistance and not ejected
};

struct ShakeResult {
  std::array<ShakeRun, kShakeDirections> runs;
  int worst = 0;                // index into runs: an ejected run first, else the one that moved furthest
  double penetration = 0;       // metres: the deepest overlap of object and links at the planned pose, the
                                // squeeze included (so about `squeeze` where they touch)
  int touching_links = 0;       // links touching the object at the planned pose (within a fifth of a margin)
  int contact_points = 0;       // Bullet's contact points with an overlap there
  double stiffness = 0;         // N/m of each contact point: grip / the points' total overlap
  bool penetrating = false;     // a link starts inside the object (see above): no run was made
  bool ejected = false;         // in any direction
  bool held = false;            // in all six (never when penetrating)
  double moved() const { return runs[static_cast<size_t>(worst)].moved; }
  /// The deepest overlap a planned grasp may start with: squeeze + (2 x margin - squeeze) / 2.
  static double penetrationLimit(double margin, double squeeze) { return squeeze + (2 * margin - squeeze) / 2; }
};

/// The gripper's links and the object, built once; each shake() places the links and shakes the object afresh.
/// Not thread-safe; keep all Bullet scenes on one thread (Debian builds Bullet without BT_THREADSAFE).
class GraspShake {
 public:
  /// `object` gives the mass properties, `collision` (the mesh the grasp was planned on: the same, or simplified
  /// in the same frame) the collision shape. Throws settle::Error for bad parameters, an object without triangles
  /// or a gripper without any link geometry.
  GraspShake(const Mesh& object, const Mesh& collision, const Gripper& gripper, const ShakeParams& params = {});
  ~GraspShake();
  GraspShake(const GraspShake&) = delete;
  GraspShake& operator=(const GraspShake&) = delete;

  /// The grasp with the gripper's joints at `values` (by joint index) and its root link at `base` (in the object's
  /// frame).
  ShakeResult shake(const JointValues& values, const Pose& base);
  /// The same from link poses (as linkPoses() gives them, one per link).
  ShakeResult shake(std::span<const Pose> link_poses);

  const ShakeParams& params() const;
  const MassProperties& mass() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A ShakeResult as a record of doubles (for runForked): per run gravity (3), moved, turned, start speed, ejected,
/// held; then worst, penetration, touching links, contact points, stiffness, penetrating, ejected, held.
inline constexpr size_t kShakeRecord = 8 * kShakeDirections + 8;
std::vector<double> toRecord(const ShakeResult& r);
ShakeResult shakeFromRecord(const std::vector<double>& record);

}  // namespace settle::physics
