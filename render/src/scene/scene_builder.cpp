#include "settle/render/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace settle::render {
namespace {

// Marker proportions, as fractions of the marker size (the object's diagonal).
constexpr double kContactRadius = 0.035;
constexpr double kNormalLength = 0.16;
constexpr double kNormalRadius = 0.007;
constexpr double kComRadius = 0.026;
constexpr double kDirectionLength = 0.40;
constexpr double kDirectionRadius = 0.009;
constexpr double kAxisHalfLength = 0.65;

Eigen::AlignedBox3d worldBounds(const PlacedMesh& m) {
  Eigen::AlignedBox3d box;
  if (m.mesh)
    for (const Vec3& v : m.mesh->vertices) box.extend(m.pose * v);
  return box;
}

Vec3 unitOr(const Vec3& v, const Vec3& fallback) {
  const double n = v.norm();
  return n > 1e-12 && std::isfinite(n) ? Vec3(v / n) : fallback;
}

/// A unit vector perpendicular to n, as close to +X as possible (so grids and arrows line up with the world axes).
Vec3 perpendicular(const Vec3& n) {
  Vec3 h = Vec3::UnitX() - n * n.x();
  if (h.norm() < 1e-6) h = Vec3::UnitY() - n * n.y();
  return h.normalized();
}

}  // namespace

Color contactColor(ContactKind kind) {
  switch (kind) {
    case ContactKind::VertexFace:
      return palette::kVertexFace;
    case ContactKind::FaceVertex:
      return palette::kFaceVertex;
    case ContactKind::EdgeEdge:
      return palette::kEdgeEdge;
  }
  return palette::kVertexFace;
}

double markerSize(const SceneContent& content) {
  Eigen::AlignedBox3d box;
  if (content.object) box = worldBounds(*content.object);
  if (box.isEmpty() && content.area) box = worldBounds(*content.area);
  const double d = box.isEmpty() ? 0.0 : box.diagonal().norm();
  return d > 0 ? d : 1.0;
}

Vec3 projectAlongGravity(const Vec3& point, const Vec3& gravity, const Vec3& plane_point, const Vec3& plane_normal) {
  const Vec3 g = unitOr(gravity, Vec3(0, 0, -1));
  const double denom = g.dot(plane_normal);
  if (std::abs(denom) < 1e-12) return point;
  const double t = (plane_point - point).dot(plane_normal) / denom;
  return point + t * g;
}

double niceSpacing(double extent) {
  if (!(extent > 0) || !std::isfinite(extent)) return 1.0;
  const double raw = extent / 10.0;
  const double base = std::pow(10.0, std::floor(std::log10(raw)));
  double best = base;  // the candidate nearest raw on a log scale
  for (double m : {2.0, 5.0, 10.0})
    if (std::abs(std::log(m * base / raw)) < std::abs(std::log(best / raw))) best = m * base;
  return best;
}

void addObject(DrawList& list, const PlacedMesh& object) {
  list.meshes.push_back({"object", object.mesh, object.pose, palette::kObject, true, false, true});
  list.addLegend("object", palette::kObject);
}

void addArea(DrawList& list, const PlacedMesh& area) {
  list.meshes.push_back({"area", area.mesh, area.pose, palette::kArea, true, false, false});
  list.addLegend("area", palette::kArea);
}

void addGripper(DrawList& list, const std::vector<PlacedMesh>& links) {
  for (const PlacedMesh& l : links)
    list.meshes.push_back({"gripper", l.mesh, l.pose, palette::kGripper, true, false, false});
  if (!links.empty()) list.addLegend("gripper", palette::kGripper);
}

void addBefore(DrawList& list, const std::vector<PlacedMesh>& meshes) {
  for (const PlacedMesh& m : meshes)
    list.meshes.push_back({"before", m.mesh, m.pose, palette::kBefore, true, true, false});
  if (!meshes.empty()) list.addLegend("before the step", palette::kBefore);
}

void addContacts(DrawList& list, const Contacts& contacts, double size) {
  for (const Contact& c : contacts) {
    const Color color = contactColor(c.kind);
    list.points.push_back({c.point, kContactRadius * size, color, true});
    list.arrows.push_back(
        {c.point, unitOr(c.normal, Vec3::UnitZ()) * kNormalLength * size, kNormalRadius * size, color, true});
  }
  for (ContactKind kind : {ContactKind::VertexFace, ContactKind::FaceVertex, ContactKind::EdgeEdge}) {
    const bool present =
        std::any_of(contacts.begin(), contacts.end(), [&](const Contact& c) { return c.kind == kind; });
    if (present) list.addLegend("contact " + std::string(contactKindName(kind)), contactColor(kind));
  }
}

void addFrictionCones(DrawList& list, const Contacts& contacts, const FrictionCones& cones, double size) {
  if (contacts.empty() || cones.edges < 3) return;
  const double length = kNormalLength * size, radius = cones.mu * length;
  for (const Contact& c : contacts) {
    const Vec3 n = unitOr(c.normal, Vec3::UnitZ());
    const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
    auto rim = [&](int k) {
      const double t = 2 * M_PI * k / cones.edges;
      return Vec3(c.point + length * n + radius * (std::cos(t) * u + std::sin(t) * v));
    };
    for (int k = 0; k < cones.edges; ++k) {
      list.lines.push_back({c.point, rim(k), palette::kFrictionCone, 1.5f, true});
      list.lines.push_back({rim(k), rim(k + 1), palette::kFrictionCone, 1.5f, true});
    }
  }
  char text[48];
  std::snprintf(text, sizeof text, "friction cone, mu %.2g", cones.mu);
  list.addLegend(text, palette::kFrictionCone);
}

void addHighlight(DrawList& list, const Vec3& point, const std::string& label, double size) {
  list.points.push_back({point, 2.0 * kContactRadius * size, palette::kHighlight, true});
  list.labels.push_back({point + Vec3(0, 0, 2.5 * kContactRadius * size), label, palette::kText});
}

void addSupportPolygon(DrawList& list, const std::vector<Vec3>& polygon) {
  if (polygon.empty()) return;
  list.polygons.push_back({polygon, palette::kSupport, true});
  const Color edge{0.80f, 0.60f, 0.00f, 1.0f};
  for (size_t i = 0; i < polygon.size() && polygon.size() > 1; ++i)
    list.lines.push_back({polygon[i], polygon[(i + 1) % polygon.size()], edge, 2.5f, true});
  list.addLegend("support polygon", palette::kSupport.withAlpha(1));
}

void addCentreOfMass(DrawList& list, const Vec3& com, const std::optional<Vec3>& projection, double size) {
  list.points.push_back({com, kComRadius * size, palette::kCom, true});
  list.addLegend("centre of mass", palette::kCom);
  if (!projection) return;
  list.points.push_back({*projection, 0.7 * kComRadius * size, palette::kComProjection, true});
  // dashed drop line, so it does not read as an arrow or an axis
  const Vec3 d = *projection - com;
  const int dashes = 8;
  for (int i = 0; i < dashes; ++i) {
    const double t0 = double(i) / dashes, t1 = (i + 0.55) / dashes;
    list.lines.push_back({com + t0 * d, com + t1 * d, palette::kComProjection, 2.0f, true});
  }
  list.addLegend("com projection", palette::kComProjection);
}

void addFailureDirection(DrawList& list, const DirectionMarker& marker, double size) {
  list.arrows.push_back({marker.origin, unitOr(marker.direction, Vec3::UnitX()) * kDirectionLength * size,
                         kDirectionRadius * size, palette::kFailure, true});
  list.addLegend("failure direction", palette::kFailure);
}

void addTranslationDirection(DrawList& list, const DirectionMarker& marker, double size) {
  list.arrows.push_back({marker.origin, unitOr(marker.direction, Vec3::UnitX()) * kDirectionLength * size,
                         kDirectionRadius * size, palette::kTranslation, true});
  list.addLegend("translation", palette::kTranslation);
}

void addRotationAxis(DrawList& list, const DirectionMarker& axis, double size) {
  const Vec3 a = unitOr(axis.direction, Vec3::UnitZ()) * kAxisHalfLength * size;
  list.lines.push_back({axis.origin - a, axis.origin + a, palette::kRotationAxis, 3.0f, true});
  list.points.push_back({axis.origin, 0.6 * kContactRadius * size, palette::kRotationAxis, true});
  list.addLegend("rotation axis", palette::kRotationAxis);
}

void addGravityArrow(DrawList& list, const Vec3& gravity) {
  const Eigen::AlignedBox3d box = list.bounds();
  if (box.isEmpty()) return;
  const Vec3 g = unitOr(gravity, Vec3(0, 0, -1));
  const double diag = std::max(box.diagonal().norm(), 1e-9);
  const Vec3 h = perpendicular(g);
  const double reach = 0.5 * std::abs(box.diagonal().dot(h.cwiseAbs()));
  const Vec3 tail = box.center() + h * (reach + 0.06 * diag) - g * (0.1 * diag);
  list.arrows.push_back({tail, g * 0.2 * diag, 0.005 * diag, palette::kGravity, false});
  list.labels.push_back({tail - g * 0.04 * diag, "g", palette::kGravity});
  list.addLegend("gravity", palette::kGravity);
}

void addGrid(DrawList& list, const Vec3& gravity) {
  const Eigen::AlignedBox3d box = list.bounds();
  if (box.isEmpty()) return;
  const Vec3 g = unitOr(gravity, Vec3(0, 0, -1));
  double lowest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 8; ++i)
    lowest = std::max(lowest, box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)).dot(g));
  const Vec3 u = perpendicular(g), v = g.cross(u);
  const Vec3 c = box.center();
  double extent = 0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 d = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - c;
    extent = std::max({extent, 2 * std::abs(d.dot(u)), 2 * std::abs(d.dot(v))});
  }
  Grid grid;
  grid.spacing = niceSpacing(extent);
  // snap to whole cells so that grid lines sit on round coordinates
  const double cu = std::round(c.dot(u) / grid.spacing) * grid.spacing;
  const double cv = std::round(c.dot(v) / grid.spacing) * grid.spacing;
  grid.center = cu * u + cv * v + lowest * g;
  grid.normal = -g;
  grid.half_count = std::max(2, int(std::ceil(0.65 * extent / grid.spacing)) + 1);
  grid.color = palette::kGrid;
  list.grid = grid;
}

std::vector<LineItem> gridLines(const Grid& grid) {
  std::vector<LineItem> lines;
  const Vec3 n = unitOr(grid.normal, Vec3::UnitZ());
  const Vec3 u = perpendicular(-n), v = (-n).cross(u);
  const double half = grid.half_count * grid.spacing;
  for (int i = -grid.half_count; i <= grid.half_count; ++i) {
    const double t = i * grid.spacing;
    const float width = i == 0 ? 1.8f : 1.0f;
    lines.push_back({grid.center + t * u - half * v, grid.center + t * u + half * v, grid.color, width, false});
    lines.push_back({grid.center + t * v - half * u, grid.center + t * v + half * u, grid.color, width, false});
  }
  return lines;
}

DrawList buildDrawList(const SceneContent& content) {
  DrawList list;
  list.title = content.title;
  const double size = markerSize(content);
  if (content.object) addObject(list, *content.object);
  if (content.area) addArea(list, *content.area);
  addGripper(list, content.gripper);
  addBefore(list, content.before);
  addContacts(list, content.contacts, size);
  if (content.friction_cones) addFrictionCones(list, content.contacts, *content.friction_cones, size);
  addSupportPolygon(list, content.support_polygon);
  if (content.com) addCentreOfMass(list, *content.com, content.com_projection, size);
  if (content.failure_direction) addFailureDirection(list, *content.failure_direction, size);
  if (content.translation_direction) addTranslationDirection(list, *content.translation_direction, size);
  if (content.rotation_axis) addRotationAxis(list, *content.rotation_axis, size);
  if (content.show_grid) addGrid(list, content.gravity);
  if (content.show_gravity) addGravityArrow(list, content.gravity);
  if (!content.show_legend) list.legend.clear();
  return list;
}

}  // namespace settle::render
