// The placement planner as a wavefront over all trees: at each depth, every node that needs a translation forms one
// batch, every rotation another, then every resulting pose one batch of contact computations; the stability analysis
// decides each node's children. So the same planner runs on any QueryBackend.
#include <algorithm>
#include <chrono>
#include <cmath>

#include <tbb/parallel_for.h>

#include "settle/area_faces.h"
#include "settle/contact_normals.h"
#include "settle/error.h"
#include "settle/initial_poses.h"
#include "settle/placement.h"
#include "settle/placement_ranking.h"
#include "settle/stability.h"

namespace settle {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// A step waiting for its motion at the current depth.
struct Step {
  int parent = -1, root = 0, orientation = 0, depth = 0;
  TraceStep kind = TraceStep::Drop;
  Pose from = Pose::Identity();
  Vec3 direction = Vec3::Zero();  // translations
  double max_distance = 0;
  Vec3 axis_point = Vec3::Zero(), axis = Vec3::Zero();  // rotations
  double max_angle = 0;
  bool rotation() const { return kind == TraceStep::RotateCw || kind == TraceStep::RotateCcw; }
};

// Moves shorter than this share of the object's size count as no move at all.
constexpr double kSignificant = 0.02;

void checkParams(const PlacementParams& p) {
  if (!p.gravity.allFinite() || p.gravity.norm() < 1e-12) throw Error("gravity must be a non-zero finite vector");
  if (p.depth < 1) throw Error("depth must be at least 1");
  if (!(p.spacing > 0) || !std::isfinite(p.spacing)) throw Error("spacing must be positive");
  if (p.orientations < 0) throw Error("orientations must be >= 0");
  if (p.top < 1) throw Error("top must be at least 1");
  if (!(p.friction >= 0)) throw Error("friction must be >= 0");
  if (!(p.tipping_angle >= 0 && p.tipping_angle < 60)) throw Error("tipping angle must be in [0, 60) degrees");
  if (!(p.support >= 0 && p.support < 0.1)) throw Error("support tolerance must be in [0, 0.1)");
  if (!(p.edge_radius >= 0) || !std::isfinite(p.edge_radius)) throw Error("edge radius must be >= 0");
}

}  // namespace

PlacementResult planPlacements(const Mesh& object, const Mesh& area, const PlacementParams& params,
                               QueryBackend& backend, Trace* trace, const Pose& object_pose, const Progress& progress) {
  checkParams(params);
  const auto start = Clock::now();
  const Vec3 g = params.gravity.normalized();
  const double object_size = object.diagonal();
  const double reach = area.diagonal() + 2 * object_size;
  const MeshId obj_id = backend.addMesh(object), area_id = backend.addMesh(area);
  const Vec3 com_local = centreOfMass(object, params.com);
  StabilityParams sp;
  sp.friction = params.friction;
  sp.plane_tolerance = std::max(10 * backend.tolerance(), 2e-3 * object_size);
  sp.tipping_angle = params.tipping_angle * M_PI / 180.0;
  sp.edge_radius = params.edge_radius;
  const double support_tolerance = std::max(backend.tolerance(), params.support * object_size);
  // Support on a sharp edge of the area (a rim, a counter's edge, a wire) does not count toward steadiness: within
  // half a percent of the object's size of such an edge, a support point is on it.
  const AreaFaces area_faces(area, std::max(10 * backend.tolerance(), 0.005 * object_size));
  const ObjectNormals object_normals(object);
  auto levelOf = [&](const Contacts& cs) {
    std::vector<bool> level(cs.size());
    for (size_t i = 0; i < cs.size(); ++i) level[i] = area_faces.onFace(cs[i].point);
    return level;
  };

  const std::vector<Vec3> points = visibleAreaPoints(area, g, params.spacing);
  if (points.empty()) throw Error("the area has no point visible from above (against gravity)");
  const std::vector<Mat3> orientations = initialOrientations(object_pose.linear(), g, params.orientations);

  PlacementResult result;
  result.backend = backend.name();
  result.gravity = g;
  result.initial_positions = static_cast<int>(points.size());
  double area_top = INFINITY;
  for (const Vec3& p : area.vertices) area_top = std::min(area_top, p.dot(g));
  const double margin = 0.01 * object_size + 10 * backend.tolerance();

  // Roots: every visible point with every orientation, the object above everything, centre of mass over the point.
  std::vector<Step> steps;
  for (size_t o = 0; o < orientations.size(); ++o) {
    const Mat3& r = orientations[o];
    double lowest = -INFINITY;
    for (const Vec3& v : object.vertices) lowest = std::max(lowest, (r * v).dot(g));
    const Vec3 rc = r * com_local;
    for (size_t i = 0; i < points.size(); ++i) {
      const Vec3& q = points[i];
      Vec3 t = (q - q.dot(g) * g) - (rc - rc.dot(g) * g);
      t += (area_top - margin - lowest) * g;
      Step s;
      s.root = static_cast<int>(o * points.size() + i);
      s.orientation = static_cast<int>(o);
      s.kind = TraceStep::Drop;
      s.from = Pose::Identity();
      s.from.linear() = r;
      s.from.translation() = t;
      s.direction = g;
      s.max_distance = reach;
      steps.push_back(s);
    }
  }
  const int roots = static_cast<int>(steps.size());

  // the nodes live in the trace as they are made, so that a progress callback can look at the trees growing
  std::vector<TraceNode> own;
  std::vector<TraceNode>& nodes = trace ? trace->nodes : own;
  nodes.clear();
  if (trace) trace->planner = "placement";
  std::vector<int> open(roots, 1);  // pending steps per tree
  int finished = 0;
  while (!steps.empty()) {
    // Motions, batched by kind.
    std::vector<TranslationQuery> tq;
    std::vector<RotationQuery> rq;
    std::vector<size_t> ti, ri;
    for (size_t i = 0; i < steps.size(); ++i) {
      const Step& s = steps[i];
      if (s.rotation()) {
        rq.push_back({obj_id, area_id, s.from, Pose::Identity(), s.axis_point, s.axis, s.max_angle});
        ri.push_back(i);
      } else {
        tq.push_back({obj_id, area_id, s.from, Pose::Identity(), s.direction, s.max_distance});
        ti.push_back(i);
      }
    }
    std::vector<Motion> tm(tq.size()), rm(rq.size());
    auto t0 = Clock::now();
    if (!tq.empty()) backend.translate(tq, tm);
    result.timing.translations_ms += msSince(t0);
    t0 = Clock::now();
    if (!rq.empty()) backend.rotate(rq, rm);
    result.timing.rotations_ms += msSince(t0);
    result.timing.translations += tq.size();
    result.timing.rotations += rq.size();

    // One trace node per step, with its pose after the motion.
    const size_t first = nodes.size();
    nodes.resize(first + steps.size());
    std::vector<Motion> motion(steps.size());
    for (size_t k = 0; k < ti.size(); ++k) motion[ti[k]] = tm[k];
    for (size_t k = 0; k < ri.size(); ++k) motion[ri[k]] = rm[k];
    std::vector<ContactQuery> cq;
    std::vector<size_t> ci;
    for (size_t i = 0; i < steps.size(); ++i) {
      const Step& s = steps[i];
      TraceNode& n = nodes[first + i];
      n.id = static_cast<int>(first + i);
      n.parent = s.parent;
      n.root = s.root;
      n.depth = s.depth;
      n.step = s.kind;
      const TraceMotion m = s.rotation() ? TraceMotion::turn(s.axis_point, s.axis, motion[i].amount, motion[i].hit)
                                         : TraceMotion::translation(s.direction, motion[i].amount, motion[i].hit);
      if (m.rotation)
        n.pose = Eigen::Translation3d(s.axis_point) * Eigen::AngleAxisd(m.angle, s.axis) *
                 Eigen::Translation3d(-s.axis_point) * s.from;
      else
        n.pose = Eigen::Translation3d(s.direction * m.distance) * s.from;
      n.motion = m;
      if (s.kind == TraceStep::Drop && !m.hit) {
        n.outcome = TraceOutcome::NoContact;
        n.note = "fell without touching the area";
      } else if (m.rotation && !m.hit) {
        n.outcome = TraceOutcome::NoContact;
        n.note = "turned its whole range without touching";
      } else if (m.rotation && m.angle == 0.0) {
        n.outcome = TraceOutcome::Rejected;
        n.note = "blocked at once: this sense drives it into the area";
      } else {
        cq.push_back({obj_id, area_id, n.pose, Pose::Identity(), support_tolerance});
        ci.push_back(i);
      }
    }
    std::vector<Contacts> contacts(cq.size());
    t0 = Clock::now();
    if (!cq.empty()) backend.contacts(cq, contacts);
    result.timing.contacts_ms += msSince(t0);
    result.timing.contact_queries += cq.size();

    // Stability of every node that touched, in parallel; then the children.
    tbb::parallel_for(size_t(0), ci.size(), [&](size_t k) {
      TraceNode& n = nodes[first + ci[k]];
      n.contacts = std::move(contacts[k]);
      // Support on a wire, a post or a rim (not on a face of the area): the object's normals where it is smooth, and
      // static equilibrium for what the plane heuristic rejects (a cradle between tines).
      const std::vector<bool> level = levelOf(n.contacts);
      const bool sharp = std::find(level.begin(), level.end(), false) != level.end();
      if (sharp) object_normals.useObjectSide(n.contacts, level, n.pose, &area_faces);
      n.stability = analyseStability(n.contacts, n.pose * com_local, g, sp);
      if (sharp) acceptBalanced(*n.stability, n.contacts, g, sp);
      if (!n.stability->stable) return;
      requireRoundedEdges(*n.stability, n.contacts, level, sp);
      // where the object's curved side lies on a wire it touches at a point, not along a facet's width
      if (sharp && params.smooth_support && n.stability->stable)
        requireSmoothSupport(*n.stability, n.contacts, object_normals.smoothSupport(n.contacts, level, n.pose), sp);
      if (params.balance && !n.stability->cradled) requireBalance(*n.stability, n.contacts, sp);
      n.quality = n.stability->stable ? placementQuality(*n.stability, steadyMargin(*n.stability, n.contacts, level, sp))
                                      : 0.0;
    });
    std::vector<Step> next;
    for (size_t i = 0; i < steps.size(); ++i) {
      const Step& s = steps[i];
      TraceNode& n = nodes[first + i];
      open[s.root]--;
      if (!n.stability) continue;
      const Stability& st = *n.stability;
      if (st.stable) {
        n.outcome = TraceOutcome::Stable;
        if (result.timing.first_stable_ms < 0) result.timing.first_stable_ms = msSince(start);
        continue;
      }
      if (s.depth + 1 >= params.depth) {
        n.outcome = TraceOutcome::MaxDepth;
        n.note = st.reason;
        continue;
      }
      n.outcome = TraceOutcome::Expanded;
      n.note = st.reason;
      Step child;
      child.parent = n.id;
      child.root = s.root;
      child.orientation = s.orientation;
      child.depth = s.depth + 1;
      child.from = n.pose;
      const bool supported = st.plane_normal.norm() > 0.5 && !st.hull.empty();
      // A translation that barely moved: the paper's "no significant translation possible".
      const bool stuck = !n.motion->rotation && n.motion->distance < kSignificant * object_size;
      if (!supported || st.failure_direction.dot(g) > 1 - 1e-9) {
        if (stuck && s.kind == TraceStep::Drop && s.parent >= 0) {
          n.outcome = TraceOutcome::Rejected;
          n.note = "stuck: it cannot fall further and nothing below holds it";
          continue;
        }
        child.kind = TraceStep::Drop;  // nothing holds it from below: fall again
        child.direction = g;
        child.max_distance = reach;
        next.push_back(child);
      } else if (st.sliding &&
                 !(stuck && s.kind == TraceStep::Translate)) {
        child.kind = TraceStep::Translate;  // slide down the plane until something stops it
        child.direction = st.failure_direction;
        child.max_distance = object_size;
        next.push_back(child);
      } else {
        // Tip over the support's edge: about an axis normal to the failure direction, through the contact furthest
        // along it, in both senses.
        const Vec3 f = st.failure_direction;
        Vec3 pivot = st.hull.front();
        for (const Vec3& h : st.hull)
          if (h.dot(f) > pivot.dot(f)) pivot = h;
        Vec3 axis = st.plane_normal.cross(f);
        if (axis.norm() < 1e-9) axis = (-g).cross(f);
        axis.normalize();
        child.axis_point = pivot;
        child.max_angle = M_PI;
        child.axis = axis;
        child.kind = TraceStep::RotateCcw;  // toward the failure direction
        next.push_back(child);
        child.axis = -axis;
        child.kind = TraceStep::RotateCw;
        next.push_back(child);
      }
    }
    for (const Step& s : next) open[s.root]++;
    for (size_t i = 0; i < steps.size(); ++i)
      if (open[steps[i].root] == 0) open[steps[i].root] = -1, ++finished;
    if (progress) progress(finished, roots);
    steps = std::move(next);
  }

  // Rank the stable leaves, one per resting pose; the margins only for those kept.
  std::vector<Placement> candidates;
  for (const TraceNode& n : nodes) {
    if (n.outcome != TraceOutcome::Stable) continue;
    Placement p;
    p.quality = n.quality;
    p.trace_node = n.id;
    p.pose = n.pose;
    p.com = n.stability->com;
    candidates.push_back(p);
  }
  result.stable_count = static_cast<int>(candidates.size());
  result.placements = rankDistinct(std::move(candidates), params.top, samePoseFor(object_size));
  for (Placement& p : result.placements) {
    const TraceNode& n = nodes[p.trace_node];
    p.stable = true;
    p.initial_position = n.root % static_cast<int>(points.size());
    p.orientation = n.root / static_cast<int>(points.size());
    p.contacts = n.contacts;
    p.support_hull = n.stability->hull;
    p.margin = tippingMargin(*n.stability);
    p.level_margin = levelMargin(*n.stability, n.contacts, levelOf(n.contacts), sp);
    p.leaning = n.stability->leaning;
  }
  result.timing.nodes = nodes.size();
  result.timing.total_ms = msSince(start);
  return result;
}

}  // namespace settle
