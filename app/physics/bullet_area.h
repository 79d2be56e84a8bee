#pragma once
// The placement area's collision shape in the Bullet judge.
//
// Where there is solid behind the area's surface, the area is a compound of tetrahedra, one a triangle of the
// surface sunk into the solid (its long triangles split to 2 cm first), as the object is: as a triangle mesh, a thin
// wire lets a piece lying across it push through sideways (a can on a facet across two 4 mm rods held 5 of 24 times
// as a mesh, 24 of 24 as tetrahedra: tests/bench/RESULTS.md, sessions 21 and 22). The contacts' normals are kept to
// the surface, for the pieces and for a mesh alike: Bullet's normal for an object piece against a triangle or a piece
// often comes from an inner face of one of them (pointing sideways or even down), which caught an object sliding over
// the seams and pushed a 1000-piece cube back uphill; so each contact gets the normal nearest Bullet's that the
// area's surface allows at its point: the triangle's face normal or, within a millimetre of a convex edge of the
// area, one between it and the neighbour face's. Triangles with no solid behind them (an open sheet, a face turned
// inwards: a ray into the area meets no far wall facing away) have no known outside and nothing to sink a piece
// into: they stay a triangle mesh with Bullet's internal-edge map (StaticMeshShape), a second static body.
#include <memory>
#include <vector>

#include <LinearMath/btVector3.h>

#include "physics/bullet_shapes.h"
#include "settle/mesh.h"

class btBU_Simplex1to4;
class btCollisionObject;
class btDynamicsWorld;
class btRigidBody;
class btCollisionObjectWrapper;
class btCompoundShape;
class btManifoldPoint;

namespace settle::physics {

class AreaShape {
 public:
  /// The area, margin and depth in Bullet's world units (scaledMesh(), bullet_shapes.h). `pieces`: false keeps the
  /// whole area a triangle mesh. `depth`: how far a piece sinks (at most half way to the other side,
  /// tetrahedronApexes()).
  AreaShape(const Mesh& area, double margin, double depth, bool pieces = true);
  /// Removes the bodies from the world they were added to (which must outlive this).
  ~AreaShape();
  AreaShape(const AreaShape&) = delete;
  AreaShape& operator=(const AreaShape&) = delete;

  /// Adds the area's static bodies (the pieces, the triangle mesh, or both), each correcting its contacts' normals.
  void addTo(btDynamicsWorld& world, double friction, double restitution);
  size_t pieceCount() const { return pieces_.size(); }
  size_t meshTriangles() const { return mesh_triangle_.size(); }

  /// For a contact at `point` (the area's frame) with triangle `triangle` of the area: the normal nearest `normal`
  /// (unit, out of the area, the area's frame) that the surface allows there. False, `normal` unchanged, for a
  /// triangle with no solid behind it (which side is out is not known).
  bool surfaceNormal(int triangle, const btVector3& point, btVector3& normal) const;

 private:
  // A convex edge of the area on a piece's surface triangle: normals may turn from the face's towards `towards`
  // (unit, perpendicular to the face's normal and the edge) by up to `angle`, near the edge.
  struct Bend {
    btVector3 a, b;  // the edge's ends
    btVector3 towards;
    btScalar angle;
  };
  struct Surface {
    bool known = false;  // solid behind: the normal is outward
    btVector3 normal;
    int first_bend = 0, bends = 0;  // into bends_
  };

  double near_edge_ = 0;  // a millimetre and the margins: within it of a convex edge, the edge's normals
  std::unique_ptr<StaticMeshShape> mesh_;
  std::unique_ptr<MeshArrays> arrays_;
  std::vector<Surface> surfaces_;    // one a triangle of the area
  std::vector<int> piece_triangle_;  // each piece's triangle of the area
  std::vector<int> mesh_triangle_;   // each triangle's of the mesh body
  std::vector<Bend> bends_;
  std::vector<std::unique_ptr<btBU_Simplex1to4>> pieces_;  // the compound points to them
  std::unique_ptr<btCompoundShape> compound_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  btDynamicsWorld* world_ = nullptr;

  friend bool correctAreaContact(btManifoldPoint&, const btCollisionObjectWrapper*, const btCollisionObjectWrapper*);
};

/// For Bullet's contact callback: corrects `cp`'s normal where one of the two bodies is an AreaShape's pieces.
/// Returns false where neither is.
bool correctAreaContact(btManifoldPoint& cp, const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b);

}  // namespace settle::physics
