#include "settle/render/draw_list.h"

#include <algorithm>

namespace settle::render {

Eigen::AlignedBox3d DrawList::bounds() const {
  Eigen::AlignedBox3d box;
  for (const MeshItem& m : meshes) {
    if (!m.mesh) continue;
    for (const Vec3& v : m.mesh->vertices) box.extend(m.transform * v);
  }
  for (const PointItem& p : points) {
    box.extend(p.position + Vec3::Constant(p.radius));
    box.extend(p.position - Vec3::Constant(p.radius));
  }
  for (const LineItem& l : lines) {
    box.extend(l.a);
    box.extend(l.b);
  }
  for (const ArrowItem& a : arrows) {
    box.extend(a.origin);
    box.extend(a.origin + a.vector);
  }
  for (const PolygonItem& p : polygons)
    for (const Vec3& v : p.points) box.extend(v);
  return box;
}

void DrawList::addLegend(const std::string& text, const Color& color) {
  auto same = [&](const LegendEntry& e) { return e.text == text; };
  if (std::none_of(legend.begin(), legend.end(), same)) legend.push_back({text, color});
}

const MeshItem* DrawList::findMesh(const std::string& name) const {
  for (const MeshItem& m : meshes)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace settle::render
