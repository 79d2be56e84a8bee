// The grasp shake test (bullet_grasp.h): static gripper links at their planned poses, the object dynamic, gravity
// in six directions in turn.
#include "physics/bullet_grasp.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/coulomb_solver.h"
#include "settle/error.h"

namespace settle::physics {

Vec3 shakeDirection(int i) {
  Vec3 d = Vec3::Zero();
  d[i / 2] = i % 2 == 0 ? 1.0 : -1.0;
  return d;
}

const char* shakeDirectionName(int i) {
  static const char* const kNames[kShakeDirections] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return i >= 0 && i < kShakeDirections ? kNames[i] : "?";
}

// The shake test's world is kWorldScale times larger than the grasp's (bullet_shapes.h).
constexpr double kScale = kWorldScale;
// Its pieces look for contacts within their margin only: a held object barely moves, and 5 mm boxes (the placement
// check's) tripled the shake's time for the same verdicts (session 23).
constexpr double kShakeSearch = 0;

struct GraspShake::Impl {
  ShakeParams params;
  Gripper gripper;
  MassProperties mass;  // of the object as given (metres)

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  CoulombSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  ObjectShapes object;  // in the scaled world
  std::vector<int> link_of_body;  // gripper link index of each link body
  std::vector<std::unique_ptr<StaticMeshShape>> link_shapes;
  std::vector<std::unique_ptr<btRigidBody>> link_bodies;

  static const ShakeParams& checked(const ShakeParams& p) {
    if (!(p.hz >= 60) || !(p.hz <= 1e5)) throw Error("bullet shake: hz must be between 60 and 100000");
    if (!(p.margin > 0) || !(p.margin < 0.01)) throw Error("bullet shake: margin must be in (0, 0.01) metres");
    if (!(p.squeeze >= 0) || !(p.squeeze < 2 * p.margin))
      throw Error("bullet shake: squeeze must be at least 0 and below two margins");
    if (!(p.friction >= 0) || !std::isfinite(p.friction)) throw Error("bullet shake: friction must not be negative");
    if (!(p.gravity > 0) || !std::isfinite(p.gravity)) throw Error("bullet shake: gravity must be positive");
    if (!(p.seconds > 0) || !(p.seconds <= 600)) throw Error("bullet shake: seconds must be in (0, 600]");
    if (!(p.grip > 0) || !(p.grip < 1e5)) throw Error("bullet shake: grip must be positive (newtons)");
    if (!(p.depth > 0) || !(p.eject_window >= 0) || !(p.eject_speed > 0) || p.solver_iterations < 1)
      throw Error("bullet shake: depth, eject speed and solver iterations must be positive");
    return p;
  }

  Impl(const Mesh& mass_mesh, const Mesh& collision, const Gripper& g, const ShakeParams& p)
      : params(checked(p)),
        gripper(g),
        mass(massProperties(mass_mesh)),
        object(scaledMesh(mass_mesh, kScale), scaledMesh(collision, kScale), p.shape, kScale * p.margin,
               kScale * p.depth, kShakeSearch) {
    registerGImpact(dispatcher);
    world.getSolverInfo().m_numIterations = p.solver_iterations;
    // static friction in any direction in the contact plane, not only along the sliding velocity
    world.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
    // links keep their surfaces where the margin puts them: cores shrunk so that the object's margin and theirs
    // overlap by the squeeze
    const double shrink = kScale * (2 * p.margin - p.squeeze);
    for (size_t i = 0; i < gripper.links.size(); ++i) {
      const GripperLink& link = gripper.links[i];
      if (link.mesh.triangles.empty()) continue;
      link_shapes.push_back(
          std::make_unique<StaticMeshShape>(scaledMesh(link.mesh, kScale), kScale * p.margin, true, shrink,
                                            kShakeSearch));
      btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, link_shapes.back()->shape());
      info.m_friction = btScalar(std::sqrt(p.friction));  // Bullet multiplies the two bodies' frictions
      info.m_restitution = btScalar(p.restitution);
      link_bodies.push_back(std::make_unique<btRigidBody>(info));
      useInternalEdges(*link_bodies.back());
      link_of_body.push_back(int(i));
      world.addRigidBody(link_bodies.back().get());
    }
    if (link_bodies.empty())
      throw Error((gripper.source.empty() ? gripper.name : gripper.source) + ": no link has collision geometry");
  }

  ~Impl() {
    for (auto& b : link_bodies) world.removeRigidBody(b.get());
  }

  void place(std::span<const Pose> link_poses) {
    if (link_poses.size() != gripper.links.size())
      throw Error("bullet shake: " + std::to_string(link_poses.size()) + " link poses for " +
                  std::to_string(gripper.links.size()) + " links");
    for (size_t b = 0; b < link_bodies.size(); ++b) {
      const Pose& pose = link_poses[size_t(link_of_body[b])];
      if (!pose.matrix().allFinite()) throw Error("bullet shake: a link pose is not finite");
      link_bodies[b]->setWorldTransform(toBullet(scaledPose(pose, kScale)));
      world.updateSingleAabb(link_bodies[b].get());
    }
  }

  /// A fresh object body at its planned pose, at rest, gravity along the unit vector `down`.
  std::unique_ptr<btRigidBody> release(const Vec3& down) {
    const Vec3 g = down * params.gravity * kScale;
    world.setGravity(btVector3(btScalar(g.x()), btScalar(g.y()), btScalar(g.z())));
    btRigidBody::btRigidBodyConstructionInfo info(1.0, nullptr, object.shape(), object.inertia());
    info.m_friction = btScalar(std::sqrt(params.friction));
    info.m_restitution = btScalar(params.restitution);
    info.m_startWorldTransform = toBullet(object.principal());
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(body.get());
    return body;
  }

  /// The deepest overlap with the links and how many links touch, at the planned pose (metres).
  void initialContacts(ShakeResult& r) {
    auto body = release(Vec3::UnitZ());
    world.performDiscreteCollisionDetection();
    std::vector<bool> touching(link_bodies.size(), false);
    double overlap = 0;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const btCollisionObject* other = manifold->getBody0() == body.get()   ? manifold->getBody1()
                                       : manifold->getBody1() == body.get() ? manifold->getBody0()
                                                                             : nullptr;
      if (other == nullptr) continue;
      for (int c = 0; c < manifold->getNumContacts(); ++c) {
        const double d = manifold->getContactPoint(c).getDistance() / kScale;
        r.penetration = std::max(r.penetration, -d);
        if (d < 0) overlap -= d, ++r.contact_points;
        if (d < 0.2 * params.margin)
          for (size_t b = 0; b < link_bodies.size(); ++b)
            if (link_bodies[b].get() == other) touching[b] = true;
      }
    }
    r.touching_links = int(std::count(touching.begin(), touching.end(), true));
    world.removeRigidBody(body.get());
    // the pads: springs whose forces at the planned pose add up to the grip; damped about critically for the
    // object's kilogram on one point
    r.stiffness = params.grip / std::max(overlap, params.squeeze > 0 ? params.squeeze : params.margin);
    for (auto& b : link_bodies)
      b->setContactStiffnessAndDamping(btScalar(r.stiffness), btScalar(2 * std::sqrt(r.stiffness * 1.0)));
  }

  ShakeRun run(const Vec3& down) {
    ShakeRun r;
    r.gravity = down;
    auto body = release(down);
    const double h = 1.0 / params.hz;
    const int steps = int(std::ceil(params.seconds * params.hz));
    const Pose start = object.principal();
    Pose end = start;
    for (int i = 1; i <= steps; ++i) {
      world.stepSimulation(btScalar(h), 1, btScalar(h));
      const btTransform& t = body->getWorldTransform();
      const btVector3 v = body->getLinearVelocity();
      if (!std::isfinite(t.getOrigin().x() + t.getOrigin().y() + t.getOrigin().z()) ||
          !std::isfinite(v.x() + v.y() + v.z())) {
        r.ejected = true;  // Bullet blew up: keep what we had
        r.moved = kShakeGoneDistance;
        break;
      }
      end = fromBullet(t);
      r.moved = (end.translation() - start.translation()).norm() / kScale;
      const double time = i * h;
      if (time <= params.eject_window + 0.5 * h) {
        r.start_speed = std::max(r.start_speed, double(v.length()) / kScale - params.gravity * time);
        if (r.start_speed > params.eject_speed) r.ejected = true;
      }
      if (r.moved > kShakeGoneDistance) break;
    }
    world.removeRigidBody(body.get());
    r.turned = angleBetween(start.linear(), end.linear());
    r.held = !r.ejected && r.moved < kShakeHoldDistance;
    return r;
  }
};

GraspShake::GraspShake(const Mesh& object, const Mesh& collision, const Gripper& gripper, const ShakeParams& params)
    : impl_(std::make_unique<Impl>(object, collision, gripper, params)) {}
GraspShake::~GraspShake() = default;

const ShakeParams& GraspShake::params() const { return impl_->params; }
const MassProperties& GraspShake::mass() const { return impl_->mass; }

ShakeResult GraspShake::shake(const JointValues& values, const Pose& base) {
  if (!base.matrix().allFinite()) throw Error("bullet shake: the base pose is not finite");
  for (double v : values)
    if (!std::isfinite(v)) throw Error("bullet shake: a joint value is not finite");
  const std::vector<Pose> poses = linkPoses(impl_->gripper, values, base);
  return shake(poses);
}

ShakeResult GraspShake::shake(std::span<const Pose> link_poses) {
  impl_->place(link_poses);
  ShakeResult r;
  impl_->initialContacts(r);
  r.penetrating = r.penetration > ShakeResult::penetrationLimit(impl_->params.margin, impl_->params.squeeze);
  if (r.penetrating) return r;
  r.held = true;
  for (int i = 0; i < kShakeDirections; ++i) {
    ShakeRun& run = r.runs[size_t(i)];
    run = impl_->run(shakeDirection(i));
    r.held = r.held && run.held;
    r.ejected = r.ejected || run.ejected;
    const ShakeRun& worst = r.runs[size_t(r.worst)];
    if ((run.ejected && !worst.ejected) || (run.ejected == worst.ejected && run.moved > worst.moved)) r.worst = i;
  }
  return r;
}

std::vector<double> toRecord(const ShakeResult& r) {
  std::vector<double> d;
  for (const ShakeRun& run : r.runs)
    d.insert(d.end(), {run.gravity.x(), run.gravity.y(), run.gravity.z(), run.moved, run.turned, run.start_speed,
                       double(run.ejected), double(run.held)});
  d.insert(d.end(), {double(r.worst), r.penetration, double(r.touching_links), double(r.contact_points), r.stiffness,
                     double(r.penetrating), double(r.ejected), double(r.held)});
  return d;
}

ShakeResult shakeFromRecord(const std::vector<double>& d) {
  if (d.size() != kShakeRecord) throw Error("bullet shake: a record of " + std::to_string(d.size()) + " values");
  ShakeResult r;
  size_t k = 0;
  for (ShakeRun& run : r.runs) {
    run.gravity = Vec3(d[k], d[k + 1], d[k + 2]);
    run.moved = d[k + 3], run.turned = d[k + 4], run.start_speed = d[k + 5];
    run.ejected = d[k + 6] > 0.5, run.held = d[k + 7] > 0.5;
    k += 8;
  }
  r.worst = int(d[k]), r.penetration = d[k + 1], r.touching_links = int(d[k + 2]), r.contact_points = int(d[k + 3]);
  r.stiffness = d[k + 4], r.penetrating = d[k + 5] > 0.5, r.ejected = d[k + 6] > 0.5, r.held = d[k + 7] > 0.5;
  return r;
}

}  // namespace settle::physics
