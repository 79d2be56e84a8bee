// The area as tetrahedra whose contacts keep the surface's normals (bullet_area.h).
#include "physics/bullet_area.h"

#include <btBulletDynamicsCommon.h>

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionShapes/btTetrahedronShape.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "settle/error.h"

namespace settle::physics {
namespace {

// 2 cm: longer triangles are split, so that a piece is not a sliver as long as the area (a rack's wire is 40 cm of
// triangles 1.6 mm wide). 1 cm held as many of the rack's placements, within the verdicts' noise, at twice the time
constexpr double kPieceEdge = 0.02 * kWorldScale;
constexpr double kFlatBend = 0.5 * std::numbers::pi / 180;  // edges bent less than this are flat: their contacts take the face's normal
// btCollisionObject user indices of an AreaShape's bodies (the user pointer is the AreaShape)
constexpr int kPiecesTag = 0x5e7710;
constexpr int kMeshTag = 0x5e7711;

/// The triangles f of `mesh` with keep[f], each halved across its longest edge until no edge is longer than
/// `max_edge`; `origin` gets each one's triangle in `mesh`. Neighbours are split independently: the pieces need no
/// shared corners.
Mesh splitLong(const Mesh& mesh, const std::vector<bool>& keep, double max_edge, std::vector<int>& origin) {
  Mesh out;
  out.name = mesh.name;
  out.vertices = mesh.vertices;
  std::vector<std::pair<std::array<uint32_t, 3>, int>> todo;
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    if (keep[t]) todo.emplace_back(mesh.triangles[t], int(t));
  while (!todo.empty()) {
    auto [tri, from] = todo.back();
    todo.pop_back();
    int longest = 0;
    double length = 0;
    for (int k = 0; k < 3; ++k) {
      const double l = (out.vertices[tri[size_t(k)]] - out.vertices[tri[size_t((k + 1) % 3)]]).norm();
      if (l > length) length = l, longest = k;
    }
    if (length <= max_edge) {
      out.triangles.push_back(tri);
      origin.push_back(from);
      continue;
    }
    const uint32_t a = tri[size_t(longest)], b = tri[size_t((longest + 1) % 3)], c = tri[size_t((longest + 2) % 3)];
    const uint32_t m = uint32_t(out.vertices.size());
    out.vertices.push_back(0.5 * (out.vertices[a] + out.vertices[b]));
    todo.push_back({{a, m, c}, from});
    todo.push_back({{m, b, c}, from});
  }
  return out;
}

btVector3 toBt(const Vec3& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

btScalar distanceToSegment(const btVector3& p, const btVector3& a, const btVector3& b) {
  const btVector3 ab = b - a;
  const btScalar len2 = ab.length2();
  const btScalar s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, btScalar(0), btScalar(1)) : btScalar(0);
  return (p - (a + ab * s)).length();
}

/// Whether each triangle has solid behind it: a ray from its centroid into the area first crosses a triangle that
/// faces the other way (the far wall of the solid), within `reach`.
std::vector<bool> solidBehind(const Mesh& area, double reach) {
  const MeshArrays arrays(area, Pose::Identity());
  btBvhTriangleMeshShape bvh(arrays.array.get(), true, true);
  std::vector<bool> solid(area.triangles.size(), false);
  for (size_t f = 0; f < area.triangles.size(); ++f) {
    const auto& t = area.triangles[f];
    const Vec3 n = area.face_normals[f];
    if (!(n.squaredNorm() > 0.5)) continue;
    const Vec3 c = (area.vertices[t[0]] + area.vertices[t[1]] + area.vertices[t[2]]) / 3;
    const btVector3 from = toBt(c), to = toBt(c - reach * n);
    int far_wall = -1;
    crossing(bvh, from, to, int(f), &far_wall);
    solid[f] = far_wall >= 0 && area.face_normals[size_t(far_wall)].dot(n) < 0;
  }
  return solid;
}

/// The triangles f of `mesh` with mask[f] == wanted, with the vertices they use; `origin` gets each one's triangle in
/// `mesh`.
Mesh subset(const Mesh& mesh, const std::vector<bool>& mask, bool wanted, std::vector<int>& origin) {
  Mesh out;
  out.name = mesh.name;
  std::vector<uint32_t> index(mesh.vertices.size(), UINT32_MAX);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (mask[f] != wanted) continue;
    std::array<uint32_t, 3> tri;
    for (int k = 0; k < 3; ++k) {
      uint32_t& i = index[mesh.triangles[f][size_t(k)]];
      if (i == UINT32_MAX) {
        i = uint32_t(out.vertices.size());
        out.vertices.push_back(mesh.vertices[mesh.triangles[f][size_t(k)]]);
      }
      tri[size_t(k)] = i;
    }
    out.triangles.push_back(tri);
    origin.push_back(int(f));
  }
  return out;
}

const AreaShape* areaOf(const btCollisionObjectWrapper* w) {
  const btCollisionObject* body = w->getCollisionObject();
  const int tag = body->getUserIndex();
  return tag == kPiecesTag || tag == kMeshTag ? static_cast<const AreaShape*>(body->getUserPointer()) : nullptr;
}

}  // namespace

AreaShape::AreaShape(const Mesh& area, double margin, double depth, bool pieces) {
  if (area.triangles.empty()) throw Error(area.name + ": the area has no triangles");
  near_edge_ = 0.001 * kWorldScale + 2 * margin;
  const bool oriented = area.face_normals.size() == area.triangles.size();
  const std::vector<bool> solid = oriented ? solidBehind(area, std::max(area.diagonal(), 1e-3))
                                           : std::vector<bool>(area.triangles.size(), false);
  const std::vector<bool> as_piece = pieces ? solid : std::vector<bool>(area.triangles.size(), false);
  const Mesh rest = subset(area, as_piece, false, mesh_triangle_);
  if (!rest.triangles.empty()) mesh_ = std::make_unique<StaticMeshShape>(rest, margin);

  // each triangle's convex edges: the neighbour's face normal, turned into the face's plane
  std::unordered_map<uint64_t, const MeshEdge*> edge_of;
  auto key = [](uint32_t u, uint32_t v) { return (uint64_t(std::min(u, v)) << 32) | std::max(u, v); };
  for (const MeshEdge& e : area.edges) edge_of[key(e.v[0], e.v[1])] = &e;
  surfaces_.resize(area.triangles.size());
  for (size_t f = 0; f < area.triangles.size(); ++f) {
    Surface& s = surfaces_[f];
    s.known = solid[f];
    if (!s.known) continue;
    const auto& tri = area.triangles[f];
    const Vec3 n = area.face_normals[f];
    s.normal = toBt(n);
    s.first_bend = int(bends_.size());
    for (int k = 0; k < 3; ++k) {
      const uint32_t u = tri[size_t(k)], v = tri[size_t((k + 1) % 3)];
      const auto it = edge_of.find(key(u, v));
      if (it == edge_of.end()) continue;
      const MeshEdge& e = *it->second;
      const int g = e.face[0] == int(f) ? e.face[1] : e.face[0];
      if (g < 0) continue;
      const auto& other = area.triangles[size_t(g)];
      uint32_t opposite = other[0];
      for (uint32_t w : other)
        if (w != u && w != v) opposite = w;
      if (n.dot(area.vertices[opposite] - area.vertices[u]) >= 0) continue;  // flat or concave
      const Vec3 m = area.face_normals[size_t(g)];
      const Vec3 in_plane = m - m.dot(n) * n;
      if (!(in_plane.norm() > 1e-9)) continue;
      const Vec3 towards = in_plane.normalized();
      const double angle = std::atan2(m.dot(towards), m.dot(n));
      if (!(angle > kFlatBend)) continue;
      bends_.push_back({toBt(area.vertices[u]), toBt(area.vertices[v]), toBt(towards), btScalar(angle)});
      ++s.bends;
    }
  }

  if (rest.triangles.size() == area.triangles.size()) return;
  const Mesh split = splitLong(area, as_piece, kPieceEdge, piece_triangle_);
  arrays_ = std::make_unique<MeshArrays>(split, Pose::Identity());
  // static: the object's pieces look 5 mm around them, the area's need not too
  compound_ = tetrahedraCompound(*arrays_, depth, margin, margin, pieces_);
}

AreaShape::~AreaShape() {
  if (world_)
    for (auto& body : bodies_) world_->removeRigidBody(body.get());
}

void AreaShape::addTo(btDynamicsWorld& world, double friction, double restitution) {
  for (btCollisionShape* shape : {static_cast<btCollisionShape*>(compound_.get()), mesh_ ? mesh_->shape() : nullptr}) {
    if (!shape) continue;
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape);
    info.m_friction = btScalar(friction);
    info.m_restitution = btScalar(restitution);
    bodies_.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody& body = *bodies_.back();
    useInternalEdges(body);  // turns the contact callback on for this body
    body.setUserIndex(shape == compound_.get() ? kPiecesTag : kMeshTag);
    body.setUserPointer(this);
    world.addRigidBody(&body);
  }
  world_ = &world;
}

bool AreaShape::surfaceNormal(int triangle, const btVector3& point, btVector3& normal) const {
  const Surface& s = surfaces_[size_t(triangle)];
  if (!s.known) return false;
  btVector3 best = s.normal;
  btScalar best_dot = normal.dot(s.normal);
  for (int i = s.first_bend; i < s.first_bend + s.bends; ++i) {
    const Bend& bend = bends_[size_t(i)];
    if (distanceToSegment(point, bend.a, bend.b) > btScalar(near_edge_)) continue;
    // the normal turned about the edge, kept between the face's and the neighbour's
    const btScalar angle = std::clamp(std::atan2(normal.dot(bend.towards), normal.dot(s.normal)), btScalar(0),
                                      bend.angle);
    const btVector3 candidate = s.normal * std::cos(angle) + bend.towards * std::sin(angle);
    if (candidate.dot(normal) > best_dot) best = candidate, best_dot = candidate.dot(normal);
  }
  normal = best;
  return true;
}

bool correctAreaContact(btManifoldPoint& cp, const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b) {
  const AreaShape* area_a = areaOf(a);
  const AreaShape* area_b = areaOf(b);
  const AreaShape* area = area_b ? area_b : area_a;
  if (!area) return false;
  const btCollisionObjectWrapper* w = area_b ? b : a;
  const bool pieces = w->getCollisionObject()->getUserIndex() == kPiecesTag;
  const std::vector<int>& origin = pieces ? area->piece_triangle_ : area->mesh_triangle_;
  if (w->m_index < 0 || size_t(w->m_index) >= origin.size()) return pieces;
  const btTransform& frame = w->getCollisionObject()->getWorldTransform();
  // the normal out of the area; Bullet's points from B to A
  const btVector3 out = area_b ? cp.m_normalWorldOnB : -cp.m_normalWorldOnB;
  const btVector3& on_area = area_b ? cp.m_positionWorldOnB : cp.m_positionWorldOnA;
  btVector3 local = frame.getBasis().transpose() * out;
  // a triangle with no solid behind it: Bullet's internal-edge map, as any mesh
  if (!area->surfaceNormal(origin[size_t(w->m_index)], frame.invXform(on_area), local)) return pieces;
  const btVector3 corrected = frame.getBasis() * local;
  // the area's point moves so that the separation along the new normal stays what Bullet found
  if (area_b) {
    cp.m_normalWorldOnB = corrected;
    cp.m_positionWorldOnB = cp.m_positionWorldOnA - corrected * cp.m_distance1;
    cp.m_localPointB = frame.invXform(cp.m_positionWorldOnB);
  } else {
    cp.m_normalWorldOnB = -corrected;
    cp.m_positionWorldOnA = cp.m_positionWorldOnB - corrected * cp.m_distance1;
    cp.m_localPointA = frame.invXform(cp.m_positionWorldOnA);
  }
  return true;
}

}  // namespace settle::physics
