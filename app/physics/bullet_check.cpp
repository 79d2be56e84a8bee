// Bullet as an independent judge of planned poses, and the physics alternative the placement benchmark compares
// against (settle an object by simulation until it rests).
#include "physics/bullet_check.h"

#include <btBulletDynamicsCommon.h>

#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <BulletCollision/Gimpact/btCompoundFromGimpact.h>
#include <BulletCollision/Gimpact/btGImpactCollisionAlgorithm.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "settle/error.h"
#include "settle/simplify.h"

namespace settle::physics {
namespace {

/// Vertices and indices in Bullet's layout, kept alive as long as the shapes that point into them.
struct MeshArrays {
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> array;

  MeshArrays(const Mesh& mesh, const Pose& to_local) {
    for (const Vec3& v : mesh.vertices) {
      const Vec3 p = to_local * v;
      vertices.insert(vertices.end(), {btScalar(p.x()), btScalar(p.y()), btScalar(p.z())});
    }
    for (const auto& t : mesh.triangles) indices.insert(indices.end(), {int(t[0]), int(t[1]), int(t[2])});
    array = std::make_unique<btTriangleIndexVertexArray>(int(mesh.triangles.size()), indices.data(),
                                                         int(3 * sizeof(int)), int(mesh.vertices.size()),
                                                         vertices.data(), int(3 * sizeof(btScalar)));
  }
};

btTransform toBullet(const Pose& p) {
  const Mat3& r = p.linear();
  const btMatrix3x3 basis(btScalar(r(0, 0)), btScalar(r(0, 1)), btScalar(r(0, 2)), btScalar(r(1, 0)),
                          btScalar(r(1, 1)), btScalar(r(1, 2)), btScalar(r(2, 0)), btScalar(r(2, 1)),
                          btScalar(r(2, 2)));
  const Vec3& t = p.translation();
  return btTransform(basis, btVector3(btScalar(t.x()), btScalar(t.y()), btScalar(t.z())));
}

Pose fromBullet(const btTransform& t) {
  Pose p = Pose::Identity();
  const btMatrix3x3& b = t.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = b[r][c];
  // re-orthonormalise: Bullet integrates in float
  const Eigen::Quaterniond q(p.linear());
  p.linear() = q.normalized().toRotationMatrix();
  p.translation() = Vec3(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
  return p;
}

double angleBetween(const Mat3& a, const Mat3& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// Bullet collides a shape with each triangle of a mesh on its own, so a contact next to the shared edge of two
// coplanar triangles can get the edge's normal and push sideways: a can standing across a shelf's diagonal walks
// off it. Bullet's own remedy: snap such normals to the triangle's face, by the internal-edge map of the area.
bool adjustInternalEdges(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int part_a, int index_a,
                         const btCollisionObjectWrapper* b, int part_b, int index_b) {
  btAdjustInternalEdgeContacts(cp, b, a, part_b, index_b);
  btAdjustInternalEdgeContacts(cp, a, b, part_a, index_a);
  return true;
}

}  // namespace

MassProperties massProperties(const Mesh& mesh) {
  // Eberly, "Polyhedral mass properties (revisited)": volume integrals by the divergence theorem
  double in[10] = {0};
  auto sub = [](double w0, double w1, double w2, double& f1, double& f2, double& f3, double& g0, double& g1,
                double& g2) {
    const double t0 = w0 + w1, t1 = w0 * w0, t2 = t1 + w1 * t0;
    f1 = t0 + w2;
    f2 = t2 + w2 * f1;
    f3 = w0 * t1 + w1 * t2 + w2 * f2;
    g0 = f2 + w0 * (f1 + w0);
    g1 = f2 + w1 * (f1 + w1);
    g2 = f2 + w2 * (f1 + w2);
  };
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vec3 d = (b - a).cross(c - a);
    double f1x, f2x, f3x, g0x, g1x, g2x, f1y, f2y, f3y, g0y, g1y, g2y, f1z, f2z, f3z, g0z, g1z, g2z;
    sub(a.x(), b.x(), c.x(), f1x, f2x, f3x, g0x, g1x, g2x);
    sub(a.y(), b.y(), c.y(), f1y, f2y, f3y, g0y, g1y, g2y);
    sub(a.z(), b.z(), c.z(), f1z, f2z, f3z, g0z, g1z, g2z);
    in[0] += d.x() * f1x;
    in[1] += d.x() * f2x;
    in[2] += d.y() * f2y;
    in[3] += d.z() * f2z;
    in[4] += d.x() * f3x;
    in[5] += d.y() * f3y;
    in[6] += d.z() * f3z;
    in[7] += d.x() * (a.y() * g0x + b.y() * g1x + c.y() * g2x);
    in[8] += d.y() * (a.z() * g0y + b.z() * g1y + c.z() * g2y);
    in[9] += d.z() * (a.x() * g0z + b.x() * g1z + c.x() * g2z);
  }
  const double scale[10] = {1.0 / 6, 1.0 / 24, 1.0 / 24, 1.0 / 24, 1.0 / 60, 1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= scale[i];
  MassProperties mp;
  const double v = in[0];
  const double diag = mesh.bounds.isEmpty() ? 0.0 : mesh.bounds.diagonal().norm();
  if (v > 1e-9 * diag * diag * diag && std::isfinite(v)) {
    const Vec3 c(in[1] / v, in[2] / v, in[3] / v);
    Mat3 i;
    i(0, 0) = in[5] + in[6] - v * (c.y() * c.y() + c.z() * c.z());
    i(1, 1) = in[4] + in[6] - v * (c.z() * c.z() + c.x() * c.x());
    i(2, 2) = in[4] + in[5] - v * (c.x() * c.x() + c.y() * c.y());
    i(0, 1) = i(1, 0) = -(in[7] - v * c.x() * c.y());
    i(1, 2) = i(2, 1) = -(in[8] - v * c.y() * c.z());
    i(0, 2) = i(2, 0) = -(in[9] - v * c.z() * c.x());
    i /= v;  // unit mass
    if (Eigen::SelfAdjointEigenSolver<Mat3>(i).eigenvalues().minCoeff() > 0) {
      mp.volume = v;
      mp.centroid = c;
      mp.inertia = i;
      mp.from_volume = true;
      return mp;
    }
  }
  // not a closed solid (an open scan): the vertex centroid and a box's inertia
  const Vec3 s = mesh.bounds.isEmpty() ? Vec3(Vec3::Constant(1e-3)) : Vec3(Vec3(mesh.bounds.sizes()).cwiseMax(1e-6));
  mp.volume = std::max(v, 0.0);
  mp.centroid = vertexCentroid(mesh);
  mp.inertia = Vec3(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(), s.x() * s.x() + s.y() * s.y())
                   .asDiagonal();
  mp.inertia /= 12.0;
  return mp;
}

struct BulletScene::Impl {
  BulletParams params;
  MassProperties mass;
  Pose principal = Pose::Identity();  // body frame (centre of mass, principal axes) in the object frame
  Vec3 inertia_diagonal = Vec3::Ones();
  Eigen::AlignedBox3d area_bounds;
  double object_size = 0;

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  std::unique_ptr<MeshArrays> area_arrays, object_arrays;
  std::unique_ptr<btBvhTriangleMeshShape> area_shape;
  std::unique_ptr<btGImpactMeshShape> gimpact;
  std::unique_ptr<btCompoundShape> tetrahedra;
  btTriangleInfoMap area_edges;  // before area_body: the shape points to it
  std::unique_ptr<btRigidBody> area_body;

  btCollisionShape* objectShape() const {
    return tetrahedra ? static_cast<btCollisionShape*>(tetrahedra.get()) : gimpact.get();
  }

  Impl(const Mesh& object, const Mesh& area, const BulletParams& p) : params(p) {
    if (object.triangles.empty()) throw Error(object.name + ": the object has no triangles");
    if (area.triangles.empty()) throw Error(area.name + ": the area has no triangles");
    if (!(p.hz >= 60) || !(p.margin >= 0) || !(p.friction >= 0) || !(p.gravity > 0))
      throw Error("bullet: hz must be at least 60, margin and friction not negative, gravity positive");
    btGImpactCollisionAlgorithm::registerAlgorithm(&dispatcher);
    area_bounds = area.bounds;
    object_size = object.diagonal();

    area_arrays = std::make_unique<MeshArrays>(area, Pose::Identity());
    area_shape = std::make_unique<btBvhTriangleMeshShape>(area_arrays->array.get(), true, true);
    area_shape->setMargin(btScalar(p.margin));
    btGenerateInternalEdgeInfo(area_shape.get(), &area_edges);
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, area_shape.get());
    info.m_friction = btScalar(std::sqrt(p.friction));  // Bullet multiplies the two bodies' frictions
    info.m_restitution = btScalar(p.restitution);
    area_body = std::make_unique<btRigidBody>(info);
    area_body->setCollisionFlags(area_body->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
    gContactAddedCallback = adjustInternalEdges;
    world.addRigidBody(area_body.get());

    mass = massProperties(object);
    Eigen::SelfAdjointEigenSolver<Mat3> eig(mass.inertia);
    Mat3 axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) *= -1;
    principal.linear() = axes;
    principal.translation() = mass.centroid;
    inertia_diagonal = eig.eigenvalues().cwiseMax(1e-12);

    // mass from the full mesh; collision from the simplified one
    const Mesh collision = p.triangles > 0 && object.triangles.size() > p.triangles ? simplifyMesh(object, p.triangles)
                                                                                     : object;
    object_arrays = std::make_unique<MeshArrays>(collision, principal.inverse());
    gimpact = std::make_unique<btGImpactMeshShape>(object_arrays->array.get());
    gimpact->setMargin(btScalar(p.margin));
    gimpact->updateBound();
    if (p.shape == ObjectShape::Tetrahedra) {
      tetrahedra.reset(btCreateCompoundFromGimpactShape(gimpact.get(), btScalar(p.depth)));
      for (int i = 0; i < tetrahedra->getNumChildShapes(); ++i)
        tetrahedra->getChildShape(i)->setMargin(btScalar(p.margin));
      tetrahedra->setMargin(btScalar(p.margin));
      tetrahedra->recalculateLocalAabb();
    }
  }

  ~Impl() { world.removeRigidBody(area_body.get()); }

  /// A fresh body at the object pose, at rest (no contact caches left from an earlier run).
  std::unique_ptr<btRigidBody> release(const Pose& pose, const Vec3& gravity) {
    if (!(gravity.norm() > 0) || !gravity.allFinite()) throw Error("bullet: gravity must be a non-zero vector");
    const Vec3 g = gravity.normalized() * params.gravity;
    world.setGravity(btVector3(btScalar(g.x()), btScalar(g.y()), btScalar(g.z())));
    const btVector3 inertia(btScalar(inertia_diagonal.x()), btScalar(inertia_diagonal.y()),
                            btScalar(inertia_diagonal.z()));
    btRigidBody::btRigidBodyConstructionInfo info(1.0, nullptr, objectShape(), inertia);
    info.m_friction = btScalar(std::sqrt(params.friction));
    info.m_restitution = btScalar(params.restitution);
    // Bullet's surfaces stand off by both margins: start there, not pressed into them
    const double lift = 2 * params.margin;
    info.m_startWorldTransform = toBullet(Eigen::Translation3d(-lift * gravity.normalized()) * pose * principal);
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);  // a slow topple must not fall asleep
    world.addRigidBody(body.get());
    return body;
  }

  void finish(std::unique_ptr<btRigidBody>& body) { world.removeRigidBody(body.get()); }
  Pose objectPose(const btRigidBody& body) const { return fromBullet(body.getWorldTransform()) * principal.inverse(); }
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
  const Pose start = pose * impl_->principal, end = r.final_pose * impl_->principal;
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
    still = (v.length() < 0.01 && w.length() < 0.1) ? still + h : 0.0;
    if (still >= 0.25) {
      r.rested = true;
      break;
    }
    const btVector3& o = body->getWorldTransform().getOrigin();
    if (Vec3(o.x(), o.y(), o.z()).dot(down) > fallen) break;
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

}  // namespace settle::physics
