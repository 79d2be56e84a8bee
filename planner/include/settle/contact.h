#pragma once
// Contact points between a moving and a fixed mesh.
#include <string_view>
#include <vector>

#include "settle/types.h"

namespace settle {

enum class ContactKind {
  VertexFace,  // a vertex of the moving mesh on a face of the fixed mesh
  FaceVertex,  // a vertex of the fixed mesh on a face of the moving mesh
  EdgeEdge,    // an edge of each crossing
};

std::string_view contactKindName(ContactKind kind);
/// Parses vertex_face, face_vertex or edge_edge; throws settle::Error otherwise.
ContactKind parseContactKind(std::string_view name);

/// point and normal in world coordinates; normal is unit and points from the fixed mesh toward the moving mesh.
/// moving_feature / fixed_feature: vertex, triangle or edge index in the respective mesh, by kind.
struct Contact {
  Vec3 point;
  Vec3 normal;
  ContactKind kind;
  int moving_feature = -1;
  int fixed_feature = -1;
};

using Contacts = std::vector<Contact>;

}  // namespace settle
