#pragma once
// The placement planner (paper, Section 4): initial positions on the area, drop along gravity, contacts, stability,
// a binary tree of translations and rotations until stable, and a quality rating.
#include <functional>
#include <string>
#include <vector>

#include "settle/backend.h"
#include "settle/trace.h"

namespace settle {

enum class CentreOfMass { VertexMean, SurfaceCentroid, VolumeCentroid };

struct PlacementParams {
  Vec3 gravity{0, 0, -1};
  double spacing = 0.09;        // between initial positions, metres
  int depth = 5;                // largest tree depth
  int orientations = 0;         // extra initial orientations beyond the given one
  CentreOfMass com = CentreOfMass::VertexMean;
  double friction = 0.5;        // a support plane steeper than atan(friction) does not hold
  double tipping_angle = 3.0;   // degrees: stable only if it must tilt at least this much to tip over its support
  double support = 0.001;       // contacts for the stability analysis: surfaces this share of the object's size apart
                                // (a scan's or a simplified mesh's flat base touches at a few vertices and hovers
                                // a fraction of a millimetre above the rest: the MustardBottle's, simplified, rocks
                                // from rim point to rim point at 0.0005)
  double edge_radius = 0.001;   // metres: support on a wire or sharp edge of the area tips about a crest this far
                                // inside (a 4 mm wire is round, of radius 2 mm; a sheet's edge rounded or bent)
  bool smooth_support = true;  // a curved part of the object on a wire supports it at a point, not along a facet
                               // (ObjectNormals::smoothSupport)
  bool balance = true;          // ask every stable pose for static equilibrium with friction under the tipping
                                // angle's tilts (a pose on wires, posts or rims that the heuristic rejects gets
                                // it either way: acceptBalanced); the dish rack's top 10 held 69 of 80 in Bullet
                                // with it, 65 without (RESULTS.md, session 22)
  int top = 10;                 // placements kept in the result
};

struct Placement {
  int rank = 0;
  double quality = 0;
  bool stable = false;
  int initial_position = 0;
  int orientation = 0;
  int trace_node = 0;
  Pose pose = Pose::Identity();  // object frame -> area frame
  Contacts contacts;
  Vec3 com = Vec3::Zero();
  std::vector<Vec3> support_hull;
  double margin = 0;        // least tipping angle, radians (tippingMargin)
  double level_margin = 0;  // the same counting only support on faces of the area (levelMargin)
  bool leaning = false;     // held by a second support (a wall) too
};

struct PlacementTiming {
  double total_ms = 0, first_stable_ms = -1, translations_ms = 0, rotations_ms = 0, contacts_ms = 0;
  size_t translations = 0, rotations = 0, contact_queries = 0, nodes = 0;
};

struct PlacementResult {
  std::string backend, device, object, area;
  Vec3 gravity{0, 0, -1};
  int initial_positions = 0;
  int stable_count = 0;  // stable leaves over all trees
  PlacementTiming timing;
  std::vector<Placement> placements;  // best first
};

/// Progress: (trees finished, trees in all).
using Progress = std::function<void(int, int)>;

/// Plans placements of `object` on `area` (both in their own frames; the area frame is the world). `trace` (when given)
/// is filled as the planner goes: when `progress` reports, it holds every node made so far.
/// object_pose: the object's orientation as given (its translation is ignored). Throws settle::Error for bad
/// parameters (zero gravity, depth < 1, spacing <= 0) or an area with no point visible from above.
PlacementResult planPlacements(const Mesh& object, const Mesh& area, const PlacementParams& params,
                               QueryBackend& backend, Trace* trace = nullptr, const Pose& object_pose = Pose::Identity(),
                               const Progress& progress = {});

}  // namespace settle
