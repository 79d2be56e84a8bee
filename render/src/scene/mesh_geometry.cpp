#include "settle/render/mesh_geometry.h"

#include <cmath>
#include <unordered_map>

namespace settle::render {

MeshGeometry prepareMeshGeometry(const Mesh& mesh, double crease_degrees) {
  const size_t nv = mesh.vertices.size();
  const double cos_crease = std::cos(crease_degrees * M_PI / 180.0);
  // face normals weighted by area (unnormalised cross products), skipping degenerate and out-of-range triangles
  std::vector<Vec3> area_normal(mesh.triangles.size(), Vec3::Zero());
  std::vector<Vec3> unit_normal(mesh.triangles.size(), Vec3::Zero());
  std::vector<bool> valid(mesh.triangles.size(), false);
  std::vector<std::vector<uint32_t>> vertex_faces(nv);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    if (t[0] >= nv || t[1] >= nv || t[2] >= nv) continue;
    const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double len = n.norm();
    if (!(len > 0) || !std::isfinite(len)) continue;
    area_normal[f] = n;
    unit_normal[f] = n / len;
    valid[f] = true;
    for (uint32_t v : t) vertex_faces[v].push_back(uint32_t(f));
  }

  MeshGeometry g;
  g.positions.reserve(mesh.triangles.size() * 9);
  g.normals.reserve(mesh.triangles.size() * 9);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (!valid[f]) continue;
    for (uint32_t v : mesh.triangles[f]) {
      // smooth over neighbours that turn less than the crease angle from this face
      Vec3 n = Vec3::Zero();
      for (uint32_t o : vertex_faces[v])
        if (unit_normal[o].dot(unit_normal[f]) >= cos_crease) n += area_normal[o];
      n = n.norm() > 0 ? Vec3(n.normalized()) : unit_normal[f];
      const Vec3& p = mesh.vertices[v];
      g.positions.insert(g.positions.end(), {float(p.x()), float(p.y()), float(p.z())});
      g.normals.insert(g.normals.end(), {float(n.x()), float(n.y()), float(n.z())});
    }
  }

  // edges: open (one face), non-manifold (more than two) or creased
  struct EdgeFaces {
    int first = -1, second = -1, count = 0;
  };
  std::unordered_map<uint64_t, EdgeFaces> edges;
  edges.reserve(mesh.triangles.size() * 2);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (!valid[f]) continue;
    const auto& t = mesh.triangles[f];
    for (int i = 0; i < 3; ++i) {
      uint64_t a = t[i], b = t[(i + 1) % 3];
      if (a > b) std::swap(a, b);
      EdgeFaces& e = edges[(a << 32) | b];
      (e.count == 0 ? e.first : e.second) = int(f);
      ++e.count;
    }
  }
  for (const auto& [key, e] : edges) {
    const bool draw = e.count != 2 || unit_normal[e.first].dot(unit_normal[e.second]) < cos_crease;
    if (!draw) continue;
    const Vec3& a = mesh.vertices[key >> 32];
    const Vec3& b = mesh.vertices[key & 0xffffffffu];
    g.edges.insert(g.edges.end(), {float(a.x()), float(a.y()), float(a.z()), float(b.x()), float(b.y()), float(b.z())});
  }
  return g;
}

}  // namespace settle::render
