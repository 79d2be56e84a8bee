// Bullet as an independent judge of planned poses, and the physics alternative the placement benchmark compares
// against (settle an object by simulation until it rests).
#include "physics/bullet_check.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "physics/bullet_area.h"
#include "physics/coulomb_solver.h"
#include "settle/error.h"
#include "settle/simplify.h"

namespace settle::physics {

// Bullet's world is kWorldScale times the scene (bullet_shapes.h); the scene's metres come and go through here.
struct BulletScene::Impl {
  static constexpr double kScale = kWorldScale;
  BulletParams params;
  Eigen::AlignedBox3d area_bounds;
  double object_size = 0;
  MassProperties mass;              // of the object as given (metres)
  Pose principal = Pose::Identity();  // the body frame in the object's mesh frame (metres)

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  CoulombSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  std::unique_ptr<AreaShape> area_shape;
  std::unique_ptr<ObjectShapes> object_shapes;

  static Mesh collisionMesh(const Mesh& object, size_t triangles) {
    return triangles > 0 && object.triangles.size() > triangles ? simplifyMesh(object, triangles) : object;
  }

  Impl(const Mesh& object, const Mesh& area, const BulletParams& p) : params(p) {
    if (object.triangles.empty()) throw Error(object.name + ": the object has no triangles");
    if (area.triangles.empty()) throw Error(area.name + ": the area has no triangles");
    if (!(p.hz >= 60) || !(p.margin >= 0) || !(p.friction >= 0) || !(p.gravity > 0) || p.solver_iterations < 1)
      throw Error("bullet: hz must be at least 60, margin and friction not negative, gravity and solver iterations "
                  "positive");
    registerGImpact(dispatcher);
    world.getSolverInfo().m_numIterations = p.solver_iterations;
    area_bounds = area.bounds;
    object_size = object.diagonal();

    area_shape = std::make_unique<AreaShape>(scaledMesh(area, kScale), kScale * p.margin, kScale * p.depth,
                                             p.area_pieces);
    // Bullet multiplies the two bodies' frictions
    area_shape->addTo(world, std::sqrt(p.friction), p.restitution);

    // mass from the full mesh; collision from the simplified one
    object_shapes = std::make_unique<ObjectShapes>(scaledMesh(object, kScale),
                                                   scaledMesh(collisionMesh(object, p.triangles), kScale), p.shape,
                                                   kScale * p.margin, kScale * p.depth);
    mass = massProperties(object);
    principal = scaledPose(object_shapes->principal(), 1 / kScale);
  }


  /// A fresh body at the object pose, at rest (no contact caches left from an earlier run).
  std::unique_ptr<btRigidBody> release(const Pose& pose, const Vec3& gravity) {
    if (!(gravity.norm() > 0) || !gravity.allFinite()) throw Error("bullet: gravity must be a non-zero vector");
    const Vec3 g = gravity.normalized() * params.gravity * kScale;
    world.setGravity(btVector3(btScalar(g.x()), btScalar(g.y()), btScalar(g.z())));
    btRigidBody::btRigidBodyConstructionInfo info(1.0, nullptr, object_shapes->shape(), object_shapes->inertia());
    info.m_friction = btScalar(std::sqrt(params.friction));
    info.m_restitution = btScalar(params.restitution);
    // Bullet's surfaces stand off by both margins: start there, not pressed into them
    const double lift = 2 * params.margin;
    info.m_startWorldTransform =
        toBullet(scaledPose(Eigen::Translation3d(-lift * gravity.normalized()) * pose * principal, kScale));
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);  // a slow topple must not fall asleep
    world.addRigidBody(body.get());
    return body;
  }

  void finish(std::unique_ptr<btRigidBody>& body) { world.removeRigidBody(body.get()); }
  Pose objectPose(const btRigidBody& body) const {
    return scaledPose(fromBullet(body.getWorldTransform()), 1 / kScale) * principal.inverse();
  }
  void step() {
    const btScalar h = btScalar(1.0 / params.hz);
    world.stepSimulation(h, 1, h);
  }
};

BulletScene::BulletScene(const Mesh& object, const Mesh& area, const BulletParams& params)
    : impl_(std::make_unique<Impl>(object, area, params)) {}
BulletScene::~BulletScene() = default;

const MassProperties& BulletScene::mass() const { return impl_->mass; }

HoldResult BulletScene::hold(const Pose& pose, const Vec3& gravity, double seconds) {
  if (!(seconds > 0) || !(seconds < 1e4)) throw Error("bullet: seconds must be positive");
  auto body = impl_->release(pose, gravity);
  const int steps = int(std::ceil(seconds * impl_->params.hz));
  for (int i = 0; i < steps; ++i) impl_->step();
  HoldResult r;
  r.final_pose = impl_->objectPose(*body);
  impl_->finish(body);
  const Pose& principal = impl_->principal;
  const Pose start = pose * principal, end = r.final_pose * principal;
  r.moved = (end.translation() - start.translation()).norm();
  r.turned = angleBetween(start.linear(), end.linear());
  r.held = r.moved < kHoldDistance && r.turned < kHoldAngle;
  return r;
}

SettleResult BulletScene::settle(const Pose& pose, const Vec3& gravity, double max_seconds) {
  if (!(max_seconds > 0) || !(max_seconds < 1e4)) throw Error("bullet: max_seconds must be positive");
  const auto t0 = std::chrono::steady_clock::now();
  auto body = impl_->release(pose, gravity);
  const double h = 1.0 / impl_->params.hz;
  const Vec3 down = gravity.normalized();
  // below the area's lowest point by more than the object's size: it fell off and will not rest
  double lowest = -1e300;
  for (int c = 0; c < 8; ++c)
    lowest = std::max(lowest, impl_->area_bounds.corner(Eigen::AlignedBox3d::CornerType(c)).dot(down));
  const double fallen = lowest + impl_->object_size;
  SettleResult r;
  double still = 0;
  const int steps = int(std::ceil(max_seconds * impl_->params.hz));
  for (int i = 0; i < steps; ++i) {
    impl_->step();
    r.simulated_s += h;
    const btVector3 v = body->getLinearVelocity(), w = body->getAngularVelocity();
    still = (v.length() < 0.01 * Impl::kScale && w.length() < 0.1) ? still + h : 0.0;
    if (still >= 0.25) {
      r.rested = true;
      break;
    }
    const btVector3& o = body->getWorldTransform().getOrigin();
    if (Vec3(o.x(), o.y(), o.z()).dot(down) / Impl::kScale > fallen) break;
  }
  r.final_pose = impl_->objectPose(*body);
  impl_->finish(body);
  r.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

HoldResult holdsInBullet(const Mesh& object, const Mesh& area, const Pose& pose, const Vec3& gravity, double seconds,
                         const BulletParams& params) {
  BulletScene scene(object, area, params);
  return scene.hold(pose, gravity, seconds);
}

SettleResult settleInBullet(const Mesh& object, const Mesh& area, const Pose& initial, const Vec3& gravity,
                            double max_seconds, const BulletParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  BulletScene scene(object, area, params);
  SettleResult r = scene.settle(initial, gravity, max_seconds);
  r.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<double> toRecord(const HoldResult& r) {
  std::vector<double> d(r.final_pose.data(), r.final_pose.data() + 16);
  d.insert(d.end(), {r.moved, r.turned, r.held ? 1.0 : 0.0});
  return d;
}

HoldResult holdFromRecord(const std::vector<double>& d) {
  if (d.size() != kHoldRecord) throw Error("bullet: a hold record of " + std::to_string(d.size()) + " values");
  HoldResult r;
  std::copy(d.begin(), d.begin() + 16, r.final_pose.data());
  r.moved = d[16], r.turned = d[17], r.held = d[18] > 0.5;
  return r;
}

}  // namespace settle::physics
