#pragma once
// Grasp quality: the Ferrari-Canny epsilon (L1 grasp wrench space) and the volume of that wrench space.
//
// Each contact is a Coulomb point contact with friction coefficient mu. Its friction cone is linearised by k edges
//   f_j = n + mu (cos(2 pi j / k) t1 + sin(2 pi j / k) t2),  j = 0 .. k-1,
// each with unit normal component (|f_j| = sqrt(1 + mu^2)); n is the contact's unit inward normal and (t1, t2) a
// right-handed tangent basis (t1 = normalise(n x e), e the coordinate axis least aligned with n, the first one on ties;
// t2 = n x t1).
// A primitive wrench is w_j = (f_j, (p - c) x f_j / radius): force first, then torque about the centre c scaled by the
// object's radius so that both halves have the unit of a force and the measure does not depend on the object's size.
// The L1 grasp wrench space is the convex hull of all primitive wrenches of all contacts (sum of normal forces <= 1;
// no Minkowski sum, which would be the L-infinity space). Hulls are computed in 6D by qhull.
//
// epsilon: the distance from the origin to the nearest hull facet when the origin lies strictly inside the hull (the
// grasp is force closure), else 0. It is the largest wrench, in every direction, that the grasp resists with a total
// normal force of 1.
// volume: the 6D volume of the hull, 0 when the grasp is not force closure.
// weight: the depth of the hull's slice of pure forces (torque 0): the largest force through the centre, in its worst
// direction, that the grasp resists with a total normal force of 1; 0 when not force closure, else at least epsilon.
// With the centre at the centre of mass it is the object's own weight, held in any orientation (gravity exerts no
// torque about the centre of mass): a grasp of weight w carries m g with a total squeeze of about m g / w.
// Degenerate inputs (fewer than 7 wrenches, a wrench set of lower dimension, such as all contacts on one face of a box
// or two antipodal contacts) are not force closure: every measure is 0. qhull's messages never reach stderr.
// Calls are independent (each runs its own reentrant qhull) and may run concurrently. The cost grows quickly with
// the number of wrenches (a 6D hull): with 8 cone edges, roughly 10 ms for 4 contacts and 0.5 s for 20 contacts.
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "settle/types.h"

namespace settle {

/// A force then a torque, in the units described above.
using Wrench = Eigen::Matrix<double, 6, 1>;

/// One contact of the grasp, in the object's frame (any frame shared by all contacts and the centre).
/// normal points into the object: it is the direction in which the finger pushes. It need not be unit (it is
/// normalised) but must not be zero.
struct GraspContact {
  Vec3 point;
  Vec3 normal;
};

struct GraspQualityParams {
  /// Coulomb coefficient mu; 0.2 is the paper's. 0 gives frictionless contacts (one wrench per contact).
  double friction = 0.2;
  /// Edges of each linearised friction cone (at least 3 when friction > 0).
  int cone_edges = 8;
  /// Weight of the volume term in score (see GraspQuality::score); 0 ranks by epsilon alone.
  double volume_weight = 0.1;
};

struct GraspQuality {
  double epsilon = 0;
  double volume = 0;
  /// The largest weight (pure force through the centre) resisted in every direction, per unit total normal force.
  double weight = 0;
  bool force_closure = false;
  /// score = epsilon + volume_weight * volume^(1/6), and 0 when the grasp is not force closure.
  /// volume^(1/6) has the unit of epsilon and is at least 1.31 * epsilon (the hull holds the 6-ball of radius
  /// epsilon, of volume pi^3 / 6 * epsilon^6), so with a small weight epsilon leads and the volume breaks near ties.
  double score = 0;
};

/// Quality of a grasp. centre is the torque origin (for example the object's centre of mass); radius the torque scale
/// (for example the largest distance of the object's vertices from centre), in the units of the points.
/// Throws settle::Error on non-finite input, a zero normal, radius <= 0, friction < 0, or cone_edges < 3 with friction.
/// More friction never lowers epsilon or volume; scaling points, centre and radius together changes nothing.
GraspQuality graspQuality(std::span<const GraspContact> contacts, const Vec3& centre, double radius,
                          const GraspQualityParams& params = {});

/// The primitive wrenches of the contacts, cone edges of each contact in order (k per contact, or 1 if frictionless).
/// Validates its input as graspQuality does.
std::vector<Wrench> primitiveWrenches(std::span<const GraspContact> contacts, const Vec3& centre, double radius,
                                      const GraspQualityParams& params = {});

/// epsilon, volume, force closure and score of the convex hull of any set of wrenches (params: volume_weight only).
/// Throws settle::Error on non-finite wrenches or volume_weight. Sets that separatingDirection() finds one for are
/// answered without qhull (most grasps that are not force closure: a few microseconds instead of milliseconds).
GraspQuality wrenchSpaceQuality(std::span<const Wrench> wrenches, const GraspQualityParams& params = {});

/// A direction u with u . w > 0 for every wrench w, where one is found: a hyperplane through the origin with all the
/// wrenches on one side, the certificate that the origin lies outside their hull (not force closure). Gilbert's
/// minimum-norm-point iteration from the wrenches' mean, at most `iterations` steps; it is slow where the origin is
/// near the hull (on random grasps of 2 to 5 contacts, 100 steps certify 87% of those that are not force closure,
/// 1000 steps 92%). nullopt where it finds none: the origin inside the hull, on it, or the steps ran out.
std::optional<Wrench> separatingDirection(std::span<const Wrench> wrenches, int iterations = 1000);

}  // namespace settle
