#pragma once
// Pieces of a Bullet scene shared by the placement check (bullet_check.h) and the grasp shake test
// (bullet_grasp.h): mass properties of a closed mesh, pose conversion, a static triangle-mesh body (an area, a
// gripper link) and the dynamic object's collision shape (tetrahedra or GImpact) with its body frame.
//
// The object's body frame is its centre of mass with its principal axes of inertia (`principal`, in the object's
// mesh frame); its collision shape is built in that frame. Lengths are Bullet's world units (kWorldScale a metre:
// meshes come in through scaledMesh()), kilograms, seconds.
#include <memory>
#include <vector>

#include <LinearMath/btTransform.h>

#include "settle/mesh.h"
#include "settle/types.h"

class btBU_Simplex1to4;
class btBvhTriangleMeshShape;
class btCollisionDispatcher;
class btCollisionObject;
class btCollisionShape;
class btCompoundShape;
class btConvexHullShape;
class btGImpactMeshShape;
class btPolyhedralConvexAabbCachingShape;
class btTriangleIndexVertexArray;
struct btTriangleInfoMap;

namespace settle::physics {

/// Bullet's convex distance code has absolute tolerances tuned for bodies of about a metre (among them: its simplex
/// solver takes support points whose squared distance is below 1e-4 for one, GJK treats squared distances below
/// 1.2e-7 as touching, EPA stops at 1 mm): at the scale of a 4 mm wire and a few-millimetre tetrahedron its distances come out
/// millimetres wrong (two pieces of a can's rim and a rack's wire that share a point: 3.2 mm apart in metres, touching
/// at 100 times the size; tests/bench/RESULTS.md, session 23). So both Bullet worlds here, the placement check and
/// the shake test, are kWorldScale times larger than the scene: lengths (meshes, poses, margins, the constants of
/// this folder) times kWorldScale, gravity times kWorldScale, mass 1 kg, so inertias grow by kWorldScale^2 and forces
/// by kWorldScale; contact stiffness (force per length), damping (force per speed) and friction keep their values,
/// times stay seconds: the motion is the same, kWorldScale times larger. Results go back in metres.
inline constexpr double kWorldScale = 100;
/// How far around a convex piece Bullet looks for its contacts by default (setMarginAndSearchBox()): 5 mm.
inline constexpr double kContactSearch = 0.005 * kWorldScale;
/// The mesh with every vertex (and its bounds) times s.
Mesh scaledMesh(const Mesh& mesh, double s);
/// The pose with its translation times s.
Pose scaledPose(const Pose& pose, double s);

enum class ObjectShape { Tetrahedra, GImpact };

/// Mass properties of a closed mesh, for a unit mass (kg): centroid and inertia about it, in the mesh frame.
/// Falls back to the vertex centroid and the bounding box's inertia for meshes without a positive volume.
struct MassProperties {
  double volume = 0;
  Vec3 centroid = Vec3::Zero();
  Mat3 inertia = Mat3::Identity();
  bool from_volume = false;  // false: the bounding-box fallback was used
};
MassProperties massProperties(const Mesh& mesh);

btTransform toBullet(const Pose& pose);
/// Re-orthonormalised (Bullet integrates in float).
Pose fromBullet(const btTransform& transform);
/// The angle of the rotation between two orientations, radians.
double angleBetween(const Mat3& a, const Mat3& b);

/// The mesh with every vertex moved inwards so that its faces move about `distance` inwards (each vertex by the
/// least-squares offset of its faces' planes, at most 3 x distance); triangles, names and frames unchanged, derived
/// data not recomputed. For shapes whose Bullet margin should sit on the true surface.
Mesh shrunk(const Mesh& mesh, double distance);

/// Vertices and indices in Bullet's layout (moved by `to_local`), kept alive as long as the shapes that point into
/// them.
struct MeshArrays {
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> array;

  MeshArrays(const Mesh& mesh, const Pose& to_local);
  ~MeshArrays();
  btVector3 vertex(int i) const {
    return btVector3(vertices[size_t(3 * i)], vertices[size_t(3 * i + 1)], vertices[size_t(3 * i + 2)]);
  }
};

/// How far along the segment from `from` to `to` (0 to 1; 1: nowhere) it first crosses a triangle of `bvh` other
/// than `skip_triangle`, and which (`triangle`, -1 for none).
double crossing(btBvhTriangleMeshShape& bvh, const btVector3& from, const btVector3& to, int skip_triangle,
                int* triangle = nullptr);

/// The apex of each triangle's tetrahedron in a decomposition of a closed surface into tetrahedra, below the
/// triangle's centroid: `depth` deep, or half way to the opposite surface where that is nearer, then halved until
/// the edges from (just inside) the triangle's corners to the apex cross no other triangle. Bullet's own decomposition
/// (btCreateCompoundFromGimpactShape) sinks each apex to the opposite surface, and its tetrahedra then stick out of
/// the surface by up to 2 mm beside creases and thin parts of a scanned mesh (which the shake test reads as a link
/// penetrating the object).
std::vector<btVector3> tetrahedronApexes(const MeshArrays& mesh, double depth);

/// Sets a convex piece's collision margin, and the box Bullet looks for its contacts in to `search` around it (at
/// least the margin).
void setMarginAndSearchBox(btPolyhedralConvexAabbCachingShape& piece, double margin, double search);

/// A compound of the mesh's tetrahedra (one a triangle, its apex from tetrahedronApexes()); `pieces` gets them (the
/// compound points to them). Each looks for contacts `search` around it (setMarginAndSearchBox()).
std::unique_ptr<btCompoundShape> tetrahedraCompound(const MeshArrays& mesh, double depth, double margin, double search,
                                                    std::vector<std::unique_ptr<btBU_Simplex1to4>>& pieces);

/// Whether a closed mesh is convex: every vertex on the inner side of every face's plane, within `tolerance`.
bool isConvex(const Mesh& mesh, double tolerance);

/// A triangle mesh for static bodies (btBvhTriangleMeshShape, concave allowed) with Bullet's internal-edge map:
/// Bullet collides a shape with each triangle on its own, so a contact next to the shared edge of two coplanar
/// triangles can get the edge's normal and push sideways (a can standing across a shelf's diagonal walks off it);
/// bodies made with it snap such normals to the face (useInternalEdges()). With `hull_if_convex`, a closed convex
/// mesh (isConvex() within 1e-4 of its size) becomes a btConvexHullShape of its vertices instead: the same solid,
/// one convex test against each of the other body's pieces instead of one for each nearby triangle, and none of
/// the sticky contacts that a thin triangle makes with a piece lying across it. `shrink` moves the faces inwards
/// first (shrunk()), so that the margin puts the surface back where it was.
class StaticMeshShape {
 public:
  /// `search`: as setMarginAndSearchBox(), for the hull.
  StaticMeshShape(const Mesh& mesh, double margin, bool hull_if_convex = false, double shrink = 0,
                  double search = kContactSearch);
  ~StaticMeshShape();
  StaticMeshShape(const StaticMeshShape&) = delete;
  StaticMeshShape& operator=(const StaticMeshShape&) = delete;
  btCollisionShape* shape() const;
  bool hull() const { return hull_ != nullptr; }

 private:
  std::unique_ptr<MeshArrays> arrays_;
  std::unique_ptr<btBvhTriangleMeshShape> shape_;
  std::unique_ptr<btConvexHullShape> hull_;
  std::unique_ptr<btTriangleInfoMap> edges_;  // the shape points to it
};

/// Turns on the contact callback for `body`: Bullet's internal-edge correction for the triangles of a StaticMeshShape,
/// AreaShape's surface normals for an AreaShape's bodies (bullet_area.h).
void useInternalEdges(btCollisionObject& body);
/// GImpact shapes need their collision algorithm registered with the dispatcher.
void registerGImpact(btCollisionDispatcher& dispatcher);

/// The dynamic object's shape. Mass properties come from `mass_mesh` (the full mesh); the collision shape from
/// `collision_mesh` (the same or a simplified one, in the same frame). The collision shape is not the convex hull (a
/// cup would rest on its rim as if solid): by default a decomposition of the surface into tetrahedra that stay
/// inside it (one per triangle, tetrahedronApexes()), which keeps the cavities; GImpact's triangle-against-triangle
/// shape is the other choice.
class ObjectShapes {
 public:
  /// `search`: how far around each tetrahedron Bullet looks for contacts (setMarginAndSearchBox()).
  ObjectShapes(const Mesh& mass_mesh, const Mesh& collision_mesh, ObjectShape kind, double margin, double depth,
               double search = kContactSearch);
  ~ObjectShapes();
  ObjectShapes(const ObjectShapes&) = delete;
  ObjectShapes& operator=(const ObjectShapes&) = delete;

  btCollisionShape* shape() const;
  const MassProperties& mass() const { return mass_; }
  /// The body frame (centre of mass, principal axes) in the object's mesh frame.
  const Pose& principal() const { return principal_; }
  /// Principal moments of inertia of 1 kg, kg m^2.
  btVector3 inertia() const;

 private:
  MassProperties mass_;
  Pose principal_ = Pose::Identity();
  Vec3 inertia_diagonal_ = Vec3::Ones();
  std::unique_ptr<MeshArrays> arrays_;
  std::unique_ptr<btGImpactMeshShape> gimpact_;
  std::vector<std::unique_ptr<btBU_Simplex1to4>> pieces_;  // the compound points to them
  std::unique_ptr<btCompoundShape> tetrahedra_;
};

}  // namespace settle::physics
