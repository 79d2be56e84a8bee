#pragma once
// Turns what the planners know (meshes, poses, contacts, stability) into a draw list. No GL here.
// Markers (contact spheres, arrows) are sized from the object's bounding-box diagonal, so they read the same
// for a 5 cm object in a 60 cm bin and for a 1 m object on a table.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "settle/contact.h"
#include "settle/mesh.h"
#include "settle/render/draw_list.h"

namespace settle::render {

/// A mesh and the pose that maps its vertices into the world.
struct PlacedMesh {
  std::shared_ptr<const Mesh> mesh;
  Pose pose = Pose::Identity();
  std::string label = "";  // what it is where that is not its place in the content (a gripper link's name)
};

/// A ray drawn as an arrow: origin and direction (any length; drawn at marker length).
struct DirectionMarker {
  Vec3 origin;
  Vec3 direction;
};

/// Everything one picture can show; leave out what is unknown. Later issues fill it from placements and trace nodes.
/// Friction cones at the contacts, linearised as the grasp quality linearises them: `edges` force directions at the
/// angle atan(mu) about each contact normal.
struct FrictionCones {
  double mu = 0.2;
  int edges = 8;
};

struct SceneContent {
  std::string title;
  std::optional<PlacedMesh> object;
  std::optional<PlacedMesh> area;
  std::vector<PlacedMesh> gripper;     // the gripper's links at their poses (grasps)
  std::vector<PlacedMesh> before;      // what a trace node's step moved, where the step began: drawn faint
  Contacts contacts;                   // world coordinates, normals from the area toward the object
  std::optional<FrictionCones> friction_cones;  // drawn at the contacts when set
  std::vector<Vec3> support_polygon;   // convex, in order, world coordinates
  std::optional<Vec3> com;             // centre of mass, world
  std::optional<Vec3> com_projection;  // com projected along gravity onto the support plane
  std::optional<DirectionMarker> failure_direction;
  std::optional<DirectionMarker> translation_direction;
  std::optional<DirectionMarker> rotation_axis;  // origin: a point on the axis
  Vec3 gravity{0, 0, -1};
  bool show_gravity = true;
  bool show_grid = true;
  bool show_legend = true;
};

/// The marker size for a scene: the object's bounding-box diagonal in the world, else that of all meshes, else 1.
double markerSize(const SceneContent& content);

/// The whole picture: meshes, then annotations, then grid, gravity arrow and legend (entries only for what is shown).
DrawList buildDrawList(const SceneContent& content);

// The pieces buildDrawList is made of, for callers that compose their own pictures. `size` is markerSize().
void addObject(DrawList& list, const PlacedMesh& object);
void addArea(DrawList& list, const PlacedMesh& area);
void addGripper(DrawList& list, const std::vector<PlacedMesh>& links);
/// What a step moved, where it began: faint grey, see-through, legend "before the step".
void addBefore(DrawList& list, const std::vector<PlacedMesh>& meshes);
void addContacts(DrawList& list, const Contacts& contacts, double size);
/// Each contact's friction cone as lines: its edges from the contact point along the directions at atan(mu) about the
/// normal, as long as the normal's arrow, and the ring through their ends; the cone opens along the normal (the
/// forces the fixed body can press on the moving one with, from the area on the object, from the object on a link).
void addFrictionCones(DrawList& list, const Contacts& contacts, const FrictionCones& cones, double size);
void addSupportPolygon(DrawList& list, const std::vector<Vec3>& polygon);
void addCentreOfMass(DrawList& list, const Vec3& com, const std::optional<Vec3>& projection, double size);
void addFailureDirection(DrawList& list, const DirectionMarker& marker, double size);
void addTranslationDirection(DrawList& list, const DirectionMarker& marker, double size);
void addRotationAxis(DrawList& list, const DirectionMarker& axis, double size);
/// A point singled out (the contact the viewer's panel selected): a sphere twice a contact's size in the highlight
/// colour, seen through what hides it, and `label` beside it.
void addHighlight(DrawList& list, const Vec3& point, const std::string& label, double size);
/// An arrow along gravity beside the scene's current bounds, labelled "g".
void addGravityArrow(DrawList& list, const Vec3& gravity);
/// A grid perpendicular to gravity through the lowest point of the current bounds, spaced at a round number.
void addGrid(DrawList& list, const Vec3& gravity);

/// The grid as line segments (what the renderer draws).
std::vector<LineItem> gridLines(const Grid& grid);

/// Colour of a contact kind: vertex_face red, face_vertex orange, edge_edge magenta.
Color contactColor(ContactKind kind);
/// Projects `point` along `gravity` onto the plane through plane_point with plane_normal; the point itself when the
/// plane is parallel to gravity.
Vec3 projectAlongGravity(const Vec3& point, const Vec3& gravity, const Vec3& plane_point, const Vec3& plane_normal);
/// A round grid spacing (1, 2 or 5 times a power of ten) near extent / 10.
double niceSpacing(double extent);

}  // namespace settle::render
