#pragma once
// Contacts on a sharp feature of the area, seen from the object's side: their normals, and where they support it.
//
// A vertex of the object on a face of the area takes that face's normal, right for a face of the area. On a wire or
// a rim the face is one facet of a rounded thing: the facets of a 4 mm octagonal wire tilt up to 22.5 degrees from
// the true normal, and contacts merged across two facets average theirs, while the object's own surface (a can's
// side, a banana) is tessellated far more finely. Where the object is smooth at the vertex, the common normal of the
// two surfaces is the object's; at a corner or rim of the object (a box's corner on a wire) the area's facet stays.
#include <array>
#include <cstdint>
#include <vector>

#include "settle/contact.h"
#include "settle/mesh.h"

namespace settle {

class AreaFaces;

class ObjectNormals {
 public:
  /// Vertex normals (angle-weighted means of the faces around each vertex) of `object`; a vertex is smooth when every
  /// face around it lies within `crease` of its normal.
  explicit ObjectNormals(const Mesh& object, double crease = 30.0 * 3.14159265358979323846 / 180.0);

  /// For every vertex-face contact with level[i] false (not on a face of the area: AreaFaces) whose object vertex is
  /// smooth, sets the normal (world frame, from the area toward the object) to the object's, the object at `pose`;
  /// with `area`, the nearest the area's surface allows there (AreaFaces::nearestNormal: on a wire's crest, one
  /// across the wire, not along it).
  void useObjectSide(Contacts& contacts, const std::vector<bool>& level, const Pose& pose,
                     const AreaFaces* area = nullptr) const;

  /// The contacts as support for the stability analysis: where a curved part of the object (a can's side) lies on a
  /// wire, a post's end or a rim, its facets touch along a facet's width where the smooth object touches at one point
  /// and rolls (a 1000-triangle can's facets are 1.5 cm wide: a margin of 9 degrees that the can does not have).
  /// Contacts with level[i] false on smooth object features next to each other (sharing a vertex or its ring) whose
  /// smooth normals differ by more than `curved` are moved onto one line across the direction their normals turn in
  /// (their spread along the flat direction, a can's axis, is kept). Other contacts are returned as they are.
  Contacts smoothSupport(const Contacts& contacts, const std::vector<bool>& level, const Pose& pose,
                         double curved = 3.0 * 3.14159265358979323846 / 180.0) const;

  const Vec3& normal(size_t vertex) const { return normals_[vertex]; }
  bool smooth(size_t vertex) const { return smooth_[vertex]; }

 private:
  /// The object's smooth normal at a contact (object frame, outward), or zero where a feature of it is not smooth;
  /// `near` gets the object vertices around the contact's feature (a vertex's ring, the corners of a face or of an
  /// edge's two faces).
  Vec3 smoothNormalAt(const Contact& c, const Vec3& local_point, std::vector<uint32_t>& near) const;

  std::vector<Vec3> vertices_;
  std::vector<std::array<uint32_t, 3>> triangles_;
  std::vector<MeshEdge> feature_edges_;  // edge-edge contacts' moving_feature indexes these (as MeshView's edges)
  std::vector<std::vector<uint32_t>> ring_;  // each vertex's neighbours
  std::vector<Vec3> normals_;
  std::vector<bool> smooth_;
};

}  // namespace settle
