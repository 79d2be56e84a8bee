// Shared Bullet pieces: mass properties, pose conversion, static triangle meshes, the object's dynamic shape.
#include "physics/bullet_shapes.h"

#include "physics/bullet_area.h"

#include <btBulletDynamicsCommon.h>

#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <BulletCollision/CollisionShapes/btTetrahedronShape.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <BulletCollision/Gimpact/btGImpactCollisionAlgorithm.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "settle/error.h"

namespace settle::physics {
namespace {

bool adjustInternalEdges(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int part_a, int index_a,
                         const btCollisionObjectWrapper* b, int part_b, int index_b) {
  if (correctAreaContact(cp, a, b)) return true;
  btAdjustInternalEdgeContacts(cp, b, a, part_b, index_b);
  btAdjustInternalEdgeContacts(cp, a, b, part_a, index_a);
  return true;
}

}  // namespace

Mesh scaledMesh(const Mesh& mesh, double s) {
  Mesh out = mesh;
  for (Vec3& v : out.vertices) v *= s;
  if (!out.bounds.isEmpty()) out.bounds = Eigen::AlignedBox3d(out.bounds.min() * s, out.bounds.max() * s);
  return out;
}

Pose scaledPose(const Pose& pose, double s) {
  Pose p = pose;
  p.translation() *= s;
  return p;
}

// Bullet finds a piece's contacts by its cached box, made with the margin of the time: kContactSearch wide, not
// Bullet's default 4 cm, which had every piece of the object tested against every triangle within 4 cm, every step
// (a dish-rack placement took 25 s, 1.2 s now); wider than a step's fall at 1 m/s (4.2 mm at 240 Hz), so that
// contacts are found before the surfaces pass each other and kept while a body jitters by its margin.
void setMarginAndSearchBox(btPolyhedralConvexAabbCachingShape& piece, double margin, double search) {
  piece.setMargin(btScalar(std::max(margin, search)));
  piece.recalcLocalAabb();
  piece.setMargin(btScalar(margin));
}

namespace {

// The nearest crossing of a segment with the mesh's triangles but one, and the triangle it crosses.
struct NearestCrossing : btTriangleRaycastCallback {
  int skip, triangle = -1;
  NearestCrossing(const btVector3& from, const btVector3& to, int skip_triangle)
      : btTriangleRaycastCallback(from, to), skip(skip_triangle) {}
  btScalar reportHit(const btVector3&, btScalar fraction, int, int t) override {
    if (t == skip || fraction >= m_hitFraction) return m_hitFraction;
    triangle = t;
    return fraction;
  }
};

}  // namespace

double crossing(btBvhTriangleMeshShape& bvh, const btVector3& from, const btVector3& to, int skip_triangle,
                int* triangle) {
  NearestCrossing cb(from, to, skip_triangle);
  bvh.performRaycast(&cb, from, to);
  if (triangle) *triangle = cb.triangle;
  return double(cb.m_hitFraction);
}

std::unique_ptr<btCompoundShape> tetrahedraCompound(const MeshArrays& mesh, double depth, double margin, double search,
                                                    std::vector<std::unique_ptr<btBU_Simplex1to4>>& pieces) {
  const std::vector<btVector3> apexes = tetrahedronApexes(mesh, depth);
  auto compound = std::make_unique<btCompoundShape>(true, int(apexes.size()));
  for (size_t t = 0; t < apexes.size(); ++t) {
    const int* idx = &mesh.indices[3 * t];
    pieces.push_back(std::make_unique<btBU_Simplex1to4>(mesh.vertex(idx[0]), mesh.vertex(idx[1]), mesh.vertex(idx[2]),
                                                          apexes[t]));
    setMarginAndSearchBox(*pieces.back(), margin, search);
    compound->addChildShape(btTransform::getIdentity(), pieces.back().get());
  }
  compound->setMargin(btScalar(margin));
  compound->recalculateLocalAabb();
  return compound;
}

std::vector<btVector3> tetrahedronApexes(const MeshArrays& mesh, double depth) {
  btBvhTriangleMeshShape bvh(mesh.array.get(), true, true);
  const int triangles = int(mesh.indices.size() / 3);
  std::vector<btVector3> apexes(static_cast<size_t>(triangles));
  for (int t = 0; t < triangles; ++t) {
    const int* idx = &mesh.indices[size_t(3 * t)];
    const btVector3 a = mesh.vertex(idx[0]), b = mesh.vertex(idx[1]), c = mesh.vertex(idx[2]);
    const btVector3 centroid = (a + b + c) / 3;
    btVector3 normal = (b - a).cross(c - a);
    if (!(normal.length2() > 0)) {
      apexes[size_t(t)] = centroid;  // a flat piece: Bullet's margin still gives it a surface
      continue;
    }
    normal.normalize();
    // half way to the opposite surface where that is nearer than 2 x depth, so that a thin wall keeps some solid
    // on both sides of the apex
    double h = depth * std::min(1.0, crossing(bvh, centroid, centroid - normal * btScalar(2 * depth), t));
    // the edges start just inside the corners, on this triangle, so that they touch no neighbour where they begin
    btVector3 corners[3];
    for (int k = 0; k < 3; ++k) corners[k] = mesh.vertex(idx[k]).lerp(centroid, btScalar(0.05));
    for (int halving = 0; halving < 10; ++halving) {
      const btVector3 apex = centroid - normal * btScalar(h);
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) inside = crossing(bvh, corners[k], apex, t) >= 1;
      if (inside) break;
      h *= 0.5;
    }
    apexes[size_t(t)] = centroid - normal * btScalar(h);
  }
  return apexes;
}

MeshArrays::MeshArrays(const Mesh& mesh, const Pose& to_local) {
  for (const Vec3& v : mesh.vertices) {
    const Vec3 p = to_local * v;
    vertices.insert(vertices.end(), {btScalar(p.x()), btScalar(p.y()), btScalar(p.z())});
  }
  for (const auto& t : mesh.triangles) indices.insert(indices.end(), {int(t[0]), int(t[1]), int(t[2])});
  array = std::make_unique<btTriangleIndexVertexArray>(int(mesh.triangles.size()), indices.data(),
                                                       int(3 * sizeof(int)), int(mesh.vertices.size()),
                                                       vertices.data(), int(3 * sizeof(btScalar)));
}
MeshArrays::~MeshArrays() = default;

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
  const Eigen::Quaterniond q(p.linear());
  p.linear() = q.normalized().toRotationMatrix();
  p.translation() = Vec3(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
  return p;
}

double angleBetween(const Mat3& a, const Mat3& b) { return Eigen::AngleAxisd(a.transpose() * b).angle(); }

Mesh shrunk(const Mesh& mesh, double distance) {
  Mesh out = mesh;
  if (distance == 0) return out;
  std::vector<Mat3> normal_sums(mesh.vertices.size(), Mat3::Zero());
  std::vector<Vec3> sums(mesh.vertices.size(), Vec3::Zero());
  std::vector<int> counts(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles) {
    // outward where the winding is (finalizeMesh orients each component's triangles consistently)
    const Vec3 c = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    if (!(c.norm() > 0) || !c.allFinite()) continue;
    const Vec3 n = c.normalized();
    for (uint32_t v : t) {
      normal_sums[v] += n * n.transpose();
      sums[v] += n;
      ++counts[v];
    }
  }
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (counts[v] == 0) continue;
    // n_i . delta = -distance for every face plane, in the least-squares sense; regularised along edges and on flats
    const Mat3 a = normal_sums[v] + 1e-3 * counts[v] * Mat3::Identity();
    Vec3 delta = a.ldlt().solve(-distance * sums[v]);
    if (!delta.allFinite()) continue;
    if (delta.norm() > 3 * std::abs(distance)) delta *= 3 * std::abs(distance) / delta.norm();
    out.vertices[v] += delta;
  }
  return out;
}

bool isConvex(const Mesh& mesh, double tolerance) {
  if (!mesh.stats.watertight || mesh.triangles.size() < 4) return false;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3 c = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
    if (!(c.norm() > 0)) continue;
    const Vec3 n = c.normalized();
    for (const Vec3& v : mesh.vertices)
      if (n.dot(v - a) > tolerance) return false;
  }
  return true;
}

StaticMeshShape::StaticMeshShape(const Mesh& original, double margin, bool hull_if_convex, double shrink,
                                 double search) {
  if (original.triangles.empty()) throw Error(original.name + ": no triangles");
  const Mesh mesh = shrunk(original, shrink);
  if (hull_if_convex && isConvex(original, 1e-4 * original.diagonal())) {
    hull_ = std::make_unique<btConvexHullShape>();
    for (const Vec3& v : mesh.vertices)
      hull_->addPoint(btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())), false);
    setMarginAndSearchBox(*hull_, margin, search);
    return;
  }
  arrays_ = std::make_unique<MeshArrays>(mesh, Pose::Identity());
  shape_ = std::make_unique<btBvhTriangleMeshShape>(arrays_->array.get(), true, true);
  shape_->setMargin(btScalar(margin));
  edges_ = std::make_unique<btTriangleInfoMap>();
  btGenerateInternalEdgeInfo(shape_.get(), edges_.get());
}
StaticMeshShape::~StaticMeshShape() = default;
btCollisionShape* StaticMeshShape::shape() const {
  return hull_ ? static_cast<btCollisionShape*>(hull_.get()) : shape_.get();
}

void useInternalEdges(btCollisionObject& body) {
  body.setCollisionFlags(body.getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  gContactAddedCallback = adjustInternalEdges;
}

void registerGImpact(btCollisionDispatcher& dispatcher) { btGImpactCollisionAlgorithm::registerAlgorithm(&dispatcher); }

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

ObjectShapes::ObjectShapes(const Mesh& mass_mesh, const Mesh& collision_mesh, ObjectShape kind, double margin,
                           double depth, double search) {
  if (collision_mesh.triangles.empty()) throw Error(collision_mesh.name + ": the object has no triangles");
  mass_ = massProperties(mass_mesh);
  Eigen::SelfAdjointEigenSolver<Mat3> eig(mass_.inertia);
  Mat3 axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1;
  principal_.linear() = axes;
  principal_.translation() = mass_.centroid;
  inertia_diagonal_ = eig.eigenvalues().cwiseMax(1e-12);

  arrays_ = std::make_unique<MeshArrays>(collision_mesh, principal_.inverse());
  if (kind == ObjectShape::GImpact) {
    gimpact_ = std::make_unique<btGImpactMeshShape>(arrays_->array.get());
    gimpact_->setMargin(btScalar(margin));
    gimpact_->updateBound();
    return;
  }
  tetrahedra_ = tetrahedraCompound(*arrays_, depth, margin, search, pieces_);
}

ObjectShapes::~ObjectShapes() = default;

btCollisionShape* ObjectShapes::shape() const {
  return tetrahedra_ ? static_cast<btCollisionShape*>(tetrahedra_.get()) : gimpact_.get();
}

btVector3 ObjectShapes::inertia() const {
  return btVector3(btScalar(inertia_diagonal_.x()), btScalar(inertia_diagonal_.y()), btScalar(inertia_diagonal_.z()));
}

}  // namespace settle::physics
