#pragma once
// The placement stability heuristic (paper, Section 4) and the quality rating.
//
// Planar case: the centre of mass projected along gravity onto the plane of the support contacts lies inside their 2D
// convex hull. Non-planar contacts: the support plane is the plane holding the largest hull of contacts below the
// centre of mass. When that fails, the failure direction (hull centre -> projected centre of mass) is taken as a new
// gravity to pick a second support among the contacts on that side (a wall the object leans on); the pose is then
// stable when the centre of mass, projected along the true gravity, lies inside the hull of both supports.
// A support plane tilted beyond the friction angle does not hold (the object would slide).
#include <vector>

#include "settle/contact.h"
#include "settle/trace.h"

namespace settle {

struct StabilityParams {
  double friction = 0.5;        // Coulomb coefficient: planes steeper than atan(friction) do not hold
  double plane_tolerance = 1e-3;  // contacts within this of a plane lie on it (metres)
  double tipping_angle = 0;       // radians: the object must tilt at least this much before it tips over its support
};

/// contacts and com in world coordinates; gravity unit.
Stability analyseStability(const Contacts& contacts, const Vec3& com, const Vec3& gravity,
                           const StabilityParams& params);

/// The paper's rating, both quotients in [0, 1], higher is better:
///   compactness = sqrt(A) / (sqrt(A) + h)   (h: height of the centre of mass over the support plane, A: hull area)
///   centricity  = d(p) / d(c)               (distance to the hull's boundary of the projected centre of mass p and of
///                                            the hull's centroid c)
///   quality     = (compactness + centricity) / 2; zero when unstable.
double placementQuality(const Stability& s);

/// Convex hull of points in the plane (Andrew's monotone chain), counter-clockwise, collinear points dropped.
/// Hand-written because the inputs are tiny and often degenerate (one, two or collinear contacts), where qhull errors.
std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> points);
double polygonArea(const std::vector<Eigen::Vector2d>& hull);
/// Signed distance from p to the hull's boundary, positive inside.
double insideDistance(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p);

}  // namespace settle
