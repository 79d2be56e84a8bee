#pragma once
// The placement stability heuristic (paper, Section 4) and the quality rating.
//
// Planar case: the centre of mass projected along gravity onto the plane of the support contacts lies inside their 2D
// convex hull. Non-planar contacts: the support plane is the plane holding the largest hull of contacts below the
// centre of mass. When that fails, the failure direction (across the hull edge nearest the projected centre of mass;
// the paper's hull centre -> projected centre of mass runs along a thin hull) is taken as a new gravity to pick a
// second support among the contacts on that side (a wall the object leans on); the pose is then
// stable when the centre of mass, projected along the true gravity, lies inside the hull of both supports.
// A support plane tilted beyond the friction angle does not hold (the object would slide).
#include <array>
#include <vector>

#include "settle/contact.h"
#include "settle/mesh.h"
#include "settle/trace.h"

namespace settle {

struct StabilityParams {
  double friction = 0.5;        // Coulomb coefficient: planes steeper than atan(friction) do not hold
  double plane_tolerance = 1e-3;  // contacts within this of a plane lie on it (metres)
  double tipping_angle = 0;       // radians: the object must tilt at least this much before it tips over its support
  double edge_radius = 0;         // metres: support on a sharp feature of the area tips about a crest this far inside
};

/// contacts and com in world coordinates; gravity unit.
Stability analyseStability(const Contacts& contacts, const Vec3& com, const Vec3& gravity,
                           const StabilityParams& params);

/// Support on a sharp feature of the area (level[i] false: a wire, a post's end, a rim; see AreaFaces) is round, in
/// the world and in Bullet (collision margins round every edge): the mesh's facets make a 4 mm wire look like a 4 mm
/// wide table. A stable pose's centre of mass must project at least params.edge_radius further inside every hull
/// edge that ends at such a contact; else the pose becomes unstable, failing across that edge.
void requireRoundedEdges(Stability& s, const Contacts& contacts, const std::vector<bool>& level,
                         const StabilityParams& params);

/// A stable pose must stay stable with `support` (ObjectNormals::smoothSupport of `contacts`, one for one: a curved
/// part of the object on a wire touches it at one point, not along a facet's width): its support contacts' hull,
/// with those points, must hold the centre of mass's projection by the tipping angle's margin; else the pose becomes
/// unstable, failing the way it rolls. Leaning and cradled poses are left as they are (their equilibrium decides).
void requireSmoothSupport(Stability& s, const Contacts& contacts, const Contacts& support,
                          const StabilityParams& params);

/// Static equilibrium with friction (static_equilibrium.h, mu = params.friction): forces inside the contacts'
/// friction cones must balance the weight with gravity tilted by params.tipping_angle in every direction; else the
/// stable pose becomes unstable, failing toward the tilt it cannot take (a contact on a rod's steep flank carries
/// only what its cone allows, and a pose balanced on one rod takes no tilt across it).
void requireBalance(Stability& s, const Contacts& contacts, const StabilityParams& params);

/// Support on wires, posts or rims at different heights (a can cradled between two tines) is no plane: the heuristic
/// calls it steep or narrow. For such an unstable `s`, static equilibrium with friction decides (mu = params.friction,
/// gravity tilted by params.tipping_angle in every direction): balanced, it becomes stable and cradled, its hull that
/// of the contacts that push against gravity, projected along it onto the level plane through the lowest of them.
void acceptBalanced(Stability& s, const Contacts& contacts, const Vec3& gravity, const StabilityParams& params);

/// The rating, each quotient in [0, 1], higher is better; the paper's two and a third for how far it must tip:
///   compactness = sqrt(A) / (sqrt(A) + h)   (h: height of the centre of mass over the support plane, A: hull area)
///   centricity  = d(p) / d(c)               (distance to the hull's boundary of the projected centre of mass p and of
///                                            the hull's centroid c)
///   steadiness  = min(1, tan(m))            (m: steadyMargin, the least tipping angle over the support that rests on
///                                            faces of the area, or where none does, over all of it; 1 from 45
///                                            degrees on)
///   quality     = (compactness + centricity + steadiness) / 3; zero when unstable.
/// The paper's two quotients are relative to the hull itself: a sliver of a hull under the centre of mass (a can on
/// its side, a banana on its back, a box bridging a narrow strip) rates as well as a broad one. Steadiness is absolute.
double placementQuality(const Stability& s, double level_margin);
/// The same with every support contact on a face of the area (level_margin = tippingMargin(s)).
double placementQuality(const Stability& s);

/// The least tipping angle (radians) of a stable pose: over every edge of the support hull, how far the object must
/// turn about that edge (in the vertical plane across it) before its centre of mass passes over it; atan(d / h) on a
/// level plane, d the centre of mass's horizontal distance inside the edge and h its height. Zero or less where the
/// hull spans no area or the centre of mass projects outside it.
double tippingMargin(const Stability& s);

/// The least tipping angle (radians) of a stable pose counting only the support contacts with level[i] set (those
/// resting on a face of the area, not on a sharp edge or corner of it: AreaFaces): the margin of the hull of those.
/// Zero where fewer than three are left or the centre of mass projects outside their hull. For a leaning pose, the
/// level contacts below the centre of mass and those on the wall it leans on, projected along gravity.
double levelMargin(const Stability& s, const Contacts& contacts, const std::vector<bool>& level,
                   const StabilityParams& params);

/// The margin steadiness rates (placementQuality): the level margin where any contact rests on a face of the area, so
/// that on a counter or in a bin a pose on a rim or an edge rates as unsteady; where none does (a wire rack, whose
/// wires are all sharp), the tipping margin, its sharp edges already rounded (requireRoundedEdges): else every pose
/// there rates zero and the ranking cannot tell a can cradled deep between tines from one that a nudge rolls off.
double steadyMargin(const Stability& s, const Contacts& contacts, const std::vector<bool>& level,
                    const StabilityParams& params);

/// Convex hull of points in the plane (Andrew's monotone chain), counter-clockwise, collinear points dropped.
/// Hand-written because the inputs are tiny and often degenerate (one, two or collinear contacts), where qhull errors.
std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> points);
double polygonArea(const std::vector<Eigen::Vector2d>& hull);
/// Signed distance from p to the hull's boundary, positive inside.
double insideDistance(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p);

}  // namespace settle
