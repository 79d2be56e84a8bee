#pragma once
// Where on an area a contact lies: on one of its faces, or on a sharp edge or corner of it (a rim, a wire); and which
// contact normals its surface allows there.
#include <array>
#include <vector>

#include "settle/kdtree.h"
#include "settle/mesh.h"

namespace settle {

/// Tells the points of an area (world frame) that lie on one of its faces from those on a sharp edge or corner of it
/// (a rim, the edge of a counter or shelf an object would hang over, a wire): a point is on a face when the area's
/// triangles within `radius` of it all face within `crease` of one another and no open (boundary) edge of the area
/// comes within `radius`. Every contact of every node asks (kd-trees over the triangles and the open edges). Keeps a
/// reference to `area`, which must outlive it.
class AreaFaces {
 public:
  AreaFaces(const Mesh& area, double radius, double crease = 20.0 * 3.14159265358979323846 / 180.0);
  bool onFace(const Vec3& p) const;

  /// Of the normals the area's surface allows at p, the one nearest `wanted` (unit, out of the area): a face's
  /// normal, or within `radius` of a convex edge between two faces near p, one turned from either face's toward the
  /// other's (a wire's crest or a rim, rounded). The common normal of a smooth object and a sharp part of the area
  /// must be one of these: a can's side on an inclined wire's crest cannot push along the wire. `wanted` itself when
  /// no face faces it within `radius`.
  Vec3 nearestNormal(const Vec3& p, const Vec3& wanted) const;

 private:
  const Mesh& area_;
  KdTree triangles_, open_edges_;  // boxes grown by radius
  std::vector<std::array<Vec3, 2>> open_edge_ends_;
  double radius_, cos_crease_;
};

}  // namespace settle
