#pragma once
// What a picture contains, with no GL: meshes with transforms, points, segments, arrows, filled polygons, labels,
// a ground grid and a legend. render/gl draws it; tests inspect it. All positions are in world coordinates (Z up).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "settle/mesh.h"
#include "settle/render/color.h"
#include "settle/types.h"

namespace settle::render {

/// A mesh drawn shaded. transform maps the mesh's vertices into the world.
struct MeshItem {
  std::string name;  // "object", "area", ...: for tests and the viewer
  std::shared_ptr<const Mesh> mesh;
  Pose transform = Pose::Identity();
  Color color;
  bool outline = true;       // draw creases and open boundaries as dark lines
  bool transparent = false;  // alpha-blended with color.a, drawn after opaque geometry, writes no depth
  bool xray = false;         // other opaque meshes turn see-through where they hide it (the object in its area)
};

/// A point drawn as a small sphere of the given world radius.
struct PointItem {
  Vec3 position;
  double radius = 0.005;
  Color color;
  bool xray = true;
};

/// A segment of `width` pixels.
struct LineItem {
  Vec3 a, b;
  Color color;
  float width = 2.0f;
  bool xray = false;
};

/// An arrow from `origin` to origin + vector: a shaft of `radius` and a cone head.
struct ArrowItem {
  Vec3 origin;
  Vec3 vector;
  double radius = 0.002;
  Color color;
  bool xray = true;
};

/// A planar polygon, filled (fan-triangulated, so convex), with its outline.
struct PolygonItem {
  std::vector<Vec3> points;
  Color color;
  bool xray = true;
};

/// Text anchored at a world point; drawn in screen space at the point's projection.
struct LabelItem {
  Vec3 anchor;
  std::string text;
  Color color;
};

/// Square grid of lines in the plane through `center` with the given normal, `half_count` cells each way.
struct Grid {
  Vec3 center{0, 0, 0};
  Vec3 normal{0, 0, 1};
  double spacing = 0.05;
  int half_count = 10;
  Color color;
};

struct LegendEntry {
  std::string text;
  Color color;
  bool operator==(const LegendEntry&) const = default;
};

struct DrawList {
  std::vector<MeshItem> meshes;
  std::vector<PointItem> points;
  std::vector<LineItem> lines;
  std::vector<ArrowItem> arrows;
  std::vector<PolygonItem> polygons;
  std::vector<LabelItem> labels;
  std::optional<Grid> grid;
  std::vector<LegendEntry> legend;  // top-left box; empty means none
  std::string title;                // top line of the picture; empty means none
  Color background = palette::kBackground;

  /// Bounds of everything except the grid, labels and legend (what the camera frames).
  Eigen::AlignedBox3d bounds() const;
  /// Adds an entry unless one with the same text exists.
  void addLegend(const std::string& text, const Color& color);
  /// The first mesh with this name, or nullptr.
  const MeshItem* findMesh(const std::string& name) const;
};

}  // namespace settle::render
