#pragma once
// Contact normals on a sharp feature of the area, taken from the object's side.
//
// A vertex of the object on a face of the area takes that face's normal, right for a face of the area. On a wire or
// a rim the face is one facet of a rounded thing: the facets of a 4 mm octagonal wire tilt up to 22.5 degrees from
// the true normal, and contacts merged across two facets average theirs, while the object's own surface (a can's
// side, a banana) is tessellated far more finely. Where the object is smooth at the vertex, the common normal of the
// two surfaces is the object's; at a corner or rim of the object (a box's corner on a wire) the area's facet stays.
#include <vector>

#include "settle/contact.h"
#include "settle/mesh.h"

namespace settle {

class ObjectNormals {
 public:
  /// Vertex normals (angle-weighted means of the faces around each vertex) of `object`; a vertex is smooth when every
  /// face around it lies within `crease` of its normal.
  explicit ObjectNormals(const Mesh& object, double crease = 30.0 * 3.14159265358979323846 / 180.0);

  /// For every vertex-face contact with level[i] false (not on a face of the area: AreaFaces) whose object vertex is
  /// smooth, sets the normal (world frame, from the area toward the object) to the object's, the object at `pose`.
  void useObjectSide(Contacts& contacts, const std::vector<bool>& level, const Pose& pose) const;

  const Vec3& normal(size_t vertex) const { return normals_[vertex]; }
  bool smooth(size_t vertex) const { return smooth_[vertex]; }

 private:
  std::vector<Vec3> normals_;
  std::vector<bool> smooth_;
};

}  // namespace settle
