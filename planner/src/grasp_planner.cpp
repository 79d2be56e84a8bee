// The grasp planner as a wavefront: every tree (approach candidate x preset) takes the same step at the same time, so
// each step is one batch of link queries for the backend: the approach translation, the base rotations, then one
// batch per closing joint. Trees that fail drop out with a reason in the trace.
#include "settle/grasp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <tbb/parallel_for.h>

#include "back_contacts.h"
#include "hand_motion.h"
#include "mesh_intersection.h"
#include "self_collision.h"
#include "settle/error.h"
#include "settle/grasp_approach.h"
#include "settle/initial_poses.h"

namespace settle {
namespace {

using detail::HandMotion;
using detail::HandMotionResult;
using detail::LinkContact;
using detail::MovingLink;

struct Tree {
  int candidate = 0;
  ApproachCandidate start;
  std::string preset;
  JointValues q;
  Pose base = Pose::Identity();
  std::vector<Pose> poses;  // link poses
  std::vector<LinkContact> contacts;
  int node = -1;            // the last trace node
  int depth = 0;
  bool alive = true;
  bool base_blocked = false;  // a base turn was stopped by the obstacle
  bool base_rests = false;    // three or more contacts not on a line: the base steps are over
  double slide = 0;           // how far the start moved toward the object to clear the obstacle
  double opening = 1;         // share of the hand's opening the fingers start at
};

class Planner {
 public:
  Planner(const Mesh& object, const Gripper& gripper, const GraspParams& params, QueryBackend& backend, Trace* trace,
          const GraspObstacle& obstacle)
      : object_(object),
        gripper_(gripper),
        params_(params),
        trace_(trace),
        bodies_(gripper, object, obstacle.mesh, backend),
        obstacle_(obstacle.mesh),
        cross_tol_(10 * backend.tolerance()),
        object_normals_(object) {
    for (const GripperLink& l : gripper.links) link_normals_.emplace_back(l.mesh);
    com_ = centreOfMass(object, params.com);
    for (const Vec3& v : object.vertices) radius_ = std::max(radius_, (v - com_).norm());
    merge_ = std::max(0.01 * object.diagonal(), 10 * backend.tolerance());
  }

  GraspResult run(const GraspProgress& progress);

 private:
  std::vector<MovingLink> handLinks(const Tree& t) const {
    std::vector<MovingLink> out;
    for (int l : bodies_.links()) out.push_back({l, t.poses[l]});
    return out;
  }
  void setPose(Tree& t) { t.poses = linkPoses(gripper_, t.q, t.base); }
  bool handCrosses(const Tree& t, const Mesh& other) const {
    for (int l : bodies_.links())
      if (detail::meshesCross(gripper_.links[l].mesh, t.poses[l], other, Pose::Identity(), cross_tol_)) return true;
    return false;
  }
  int record(Tree& t, TraceStep step, const TraceMotion& motion, TraceOutcome outcome, std::string note);
  void reject(Tree& t, const std::string& why);
  void contactsOf(std::vector<Tree*>& trees);
  void approach(std::vector<Tree>& trees);
  void approachFrom(const std::vector<Tree*>& trees, std::vector<Tree*>* retry, std::vector<Tree*>& touched);
  bool slideStart(Tree& t, double from, double reach);
  void positionBase(std::vector<Tree>& trees);
  void closeJoint(std::vector<Tree>& trees, int joint);
  void traceClosingContacts(const std::vector<HandMotion>& motions, const std::vector<Tree*>& moving,
                            const std::vector<HandMotionResult>& r);
  Grasp rate(const Tree& t) const;
  double closingSense(int joint) const {
    for (const Finger& f : gripper_.hand.fingers)
      for (size_t k = 0; k < f.closing_joints.size(); ++k)
        if (f.closing_joints[k] == joint) return k < f.closing_sign.size() && f.closing_sign[k] < 0 ? -1.0 : 1.0;
    return 1.0;
  }

  const Mesh& object_;
  const Gripper& gripper_;
  const GraspParams& params_;
  Trace* trace_;
  detail::HandBodies bodies_;
  const Mesh* obstacle_;
  double cross_tol_;  // deeper than this, a link crosses a surface
  Vec3 com_ = Vec3::Zero();
  double radius_ = 0;
  double merge_ = 0;  // contact points closer than this are one point for the base's case analysis
  detail::LinkPairs self_pairs_;  // link pairs that must not cross each other (self_collision.h)
  ObjectNormals object_normals_;
  std::vector<ObjectNormals> link_normals_;  // by link index
  GraspTiming timing_;
};

int Planner::record(Tree& t, TraceStep step, const TraceMotion& motion, TraceOutcome outcome, std::string note) {
  ++timing_.nodes;
  if (!trace_) return -1;
  TraceNode n;
  n.id = static_cast<int>(trace_->nodes.size());
  n.parent = t.node;
  n.root = t.candidate;
  n.depth = t.depth++;
  n.step = step;
  n.pose = t.base;
  n.joints = namedValues(gripper_, t.q);
  n.motion = motion;
  for (const LinkContact& c : t.contacts) n.contacts.push_back(c.contact);
  n.outcome = outcome;
  n.note = std::move(note);
  trace_->nodes.push_back(std::move(n));
  t.node = static_cast<int>(trace_->nodes.size()) - 1;
  return t.node;
}

void Planner::reject(Tree& t, const std::string& why) {
  t.alive = false;
  if (trace_ && t.node >= 0) {
    trace_->nodes[t.node].outcome = TraceOutcome::Rejected;
    trace_->nodes[t.node].note += (trace_->nodes[t.node].note.empty() ? "" : "; ") + why;
  }
}

void Planner::contactsOf(std::vector<Tree*>& trees) {
  std::vector<std::vector<MovingLink>> sets;
  for (Tree* t : trees) sets.push_back(handLinks(*t));
  auto found = bodies_.contacts(sets, false, timing_.contact_queries, timing_.contacts_ms);
  for (size_t i = 0; i < trees.size(); ++i) trees[i]->contacts = std::move(found[i]);
}

// The open hand along the approach until it first touches: the object, else the tree is done. A start that the
// obstacle is in the way of (the hand reaching through a bin's wall, or outside it with the object inside) slides
// along the approach toward the object, to the first of a few starts on its free way to the object that are clear
// of the obstacle (the hand between the wall and the object), and approaches again from there.
void Planner::approach(std::vector<Tree>& trees) {
  std::vector<Tree*> all;
  for (Tree& t : trees) all.push_back(&t);
  std::vector<Tree*> touched, slid;
  approachFrom(all, obstacle_ ? &slid : nullptr, touched);
  if (!slid.empty()) approachFrom(slid, nullptr, touched);
  contactsOf(touched);
  if (trace_)
    for (Tree* t : touched)
      for (const LinkContact& c : t->contacts) trace_->nodes[t->node].contacts.push_back(c.contact);
}

// One approach of each tree; trees the obstacle is in the way of go to `retry` with a new start where one slides
// clear (retry null: they are rejected).
void Planner::approachFrom(const std::vector<Tree*>& trees, std::vector<Tree*>* retry, std::vector<Tree*>& touched) {
  std::vector<HandMotion> motions;
  for (Tree* t : trees) motions.push_back({false, t->start.approach, t->start.standoff + 2 * radius_, handLinks(*t), {}});
  // a start inside the obstacle (the hand beside an object on a table, reaching through it) is no start
  std::vector<char> inside(trees.size(), 0);
  if (obstacle_)
    tbb::parallel_for(size_t(0), trees.size(), [&](size_t i) { inside[i] = handCrosses(*trees[i], *obstacle_); });
  const auto r = bodies_.run(motions, timing_.translations, timing_.translations_ms);
  timing_.hand_translations += motions.size();
  std::vector<char> moved(trees.size(), 0);
  if (retry) {
    tbb::parallel_for(size_t(0), trees.size(), [&](size_t i) {
      // past where the obstacle stopped it (the hand on the near side of a wall would only be stopped again)
      if (inside[i] && r[i].object_hit)
        moved[i] = slideStart(*trees[i], 0, r[i].object_amount);
      else if (r[i].hit && r[i].by_obstacle && r[i].object_hit)
        moved[i] = slideStart(*trees[i], r[i].amount, r[i].object_amount);
    });
  }
  for (size_t i = 0; i < trees.size(); ++i) {
    Tree& t = *trees[i];
    if (moved[i]) {
      retry->push_back(&t);
      continue;
    }
    std::string note = t.preset.empty() ? "" : "preset " + t.preset;
    if (t.slide > 0 || t.opening < 1) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "started %.1f cm nearer, fingers opened %.0f%% (the area was in the way)",
                    100 * t.slide, 100 * t.opening);
      note += (note.empty() ? "" : "; ") + std::string(buf);
    }
    t.base = Eigen::Translation3d(r[i].amount * t.start.approach) * t.base;
    setPose(t);
    record(t, TraceStep::BaseTranslate, TraceMotion::translation(t.start.approach, r[i].amount, r[i].hit),
           TraceOutcome::Expanded, note);
    if (inside[i])
      reject(t, "the open hand starts inside the area");
    else if (!r[i].hit)
      reject(t, "the approach misses the object");
    else if (r[i].by_obstacle)
      reject(t, "the area blocks the approach");
    else
      touched.push_back(&t);
  }
}

// Moves the tree's start along the approach, to the first of a few positions between `from` and the free way
// `reach` to the object where the open hand is clear of the obstacle. On the way the hand cannot touch the object
// (the approach found none before `reach`), so any of them is a start. Where none is clear, the fingers open less (a
// hand opened wide does not fit between a bin's wall and the object), checked clear of the object as well.
bool Planner::slideStart(Tree& t, double from, double reach) {
  constexpr int kSlides = 8;
  constexpr double kOpenings[] = {1.0, 0.6, 0.3};
  const Pose start = t.base;
  const JointValues open = t.q;
  for (double opening : kOpenings) {
    t.q = open;
    for (const Finger& f : gripper_.hand.fingers)
      for (int j : f.closing_joints) setJoint(gripper_, t.q, j, opening * open[j]);
    applyMimic(gripper_, t.q);
    for (int k = opening < 1 ? 0 : 1; k < kSlides; ++k) {
      const double d = from + (reach - from) * k / kSlides;
      t.base = Eigen::Translation3d(d * t.start.approach) * start;
      setPose(t);
      if (!handCrosses(t, *obstacle_) && (opening == 1 || !handCrosses(t, object_))) {
        t.slide = d;
        t.opening = opening;
        t.start.standoff -= d;
        return true;
      }
    }
  }
  t.q = open;
  t.base = start;
  setPose(t);
  return false;
}

// The base's case analysis (paper): three or more contacts not on a line rest it; all on a line, turn about that
// line; one point, turn about approach x (p - palm) through it; each time in the sense that brings the palm closer.
void Planner::positionBase(std::vector<Tree>& trees) {
  const Pose palm = gripper_.hand.palm;
  for (int step = 0;; ++step) {
    std::vector<HandMotion> motions;
    std::vector<Tree*> turning;
    for (Tree& t : trees) {
      if (!t.alive || t.base_rests) continue;
      std::vector<Vec3> points;
      for (const LinkContact& c : t.contacts) {
        bool near = false;
        for (const Vec3& p : points) near = near || (p - c.contact.point).norm() < merge_;
        if (!near) points.push_back(c.contact.point);
      }
      if (points.empty()) {
        reject(t, "no contact left");
        continue;
      }
      if (t.base_blocked) continue;  // the area holds it where it is
      Vec3 a = points[0], b = points[0];
      for (const Vec3& p : points)
        for (const Vec3& q : points)
          if ((p - q).norm() > (a - b).norm()) a = p, b = q;
      double off_line = 0;
      if ((a - b).norm() >= merge_)
        for (const Vec3& p : points) off_line = std::max(off_line, (p - a).cross((b - a).normalized()).norm());
      if ((a - b).norm() >= merge_ && off_line >= merge_) {
        if (trace_) trace_->nodes[t.node].note += std::string(trace_->nodes[t.node].note.empty() ? "" : "; ") +
                                                  "base rests on " + std::to_string(points.size()) + " points";
        t.base_rests = true;
        continue;
      }
      if (step >= params_.base_steps) {
        reject(t, "the base found no rest in " + std::to_string(params_.base_steps) + " turns");
        continue;
      }
      const Pose palm_world = t.base * palm;
      const Vec3 origin = palm_world.translation(), approach = palm_world.linear().col(2);
      Vec3 point = a, axis;
      if ((a - b).norm() >= merge_)
        axis = (b - a).normalized();
      else
        axis = approach.cross(a - origin);
      if (axis.norm() < 1e-12) {
        reject(t, "the contact lies on the approach axis: no turn brings the palm closer");
        continue;
      }
      axis.normalize();
      // the palm origin moves along axis x (origin - point): toward the object's centre
      if (axis.cross(origin - point).dot(com_ - origin) < 0) axis = -axis;
      std::vector<MovingLink> links = handLinks(t);
      for (MovingLink& l : links) l.axis_point = point, l.axis = axis;
      motions.push_back({true, Vec3::Zero(), std::numbers::pi / 2, std::move(links), {}});
      turning.push_back(&t);
    }
    if (turning.empty()) break;
    const auto r = bodies_.run(motions, timing_.rotations, timing_.rotations_ms);
    timing_.hand_rotations += motions.size();
    std::vector<Tree*> touched;
    for (size_t i = 0; i < turning.size(); ++i) {
      Tree& t = *turning[i];
      const MovingLink& m = motions[i].links.front();
      const Eigen::AngleAxisd turn(r[i].amount, m.axis);
      t.base = Eigen::Translation3d(m.axis_point) * turn * Eigen::Translation3d(-m.axis_point) * t.base;
      setPose(t);
      t.contacts.clear();
      record(t, TraceStep::BaseRotate, TraceMotion::turn(m.axis_point, m.axis, r[i].amount, r[i].hit),
             TraceOutcome::Expanded, "");
      if (!r[i].hit) {
        reject(t, "the base turns freely");
      } else if (r[i].by_obstacle) {
        // resting against the area and the object at once: as far as the base can go
        t.base_blocked = true;
        if (trace_) trace_->nodes[t.node].note = "the area stops the base";
        touched.push_back(&t);
      } else {
        touched.push_back(&t);
      }
    }
    contactsOf(touched);
    if (trace_)
      for (Tree* t : touched)
        for (const LinkContact& c : t->contacts) trace_->nodes[t->node].contacts.push_back(c.contact);
  }
}

// One closing joint of every live tree, toward its upper limit until a link it moves touches (or the limit).
void Planner::closeJoint(std::vector<Tree>& trees, int joint) {
  const auto [lo, hi] = jointRange(gripper_, joint);
  const double sense = closingSense(joint);  // +1: closes toward the upper limit
  std::vector<HandMotion> motions;
  std::vector<Tree*> moving;
  for (Tree& t : trees) {
    if (!t.alive) continue;
    const double limit = sense > 0 ? hi - t.q[joint] : t.q[joint] - lo;
    if (!(limit > 0)) continue;
    HandMotion m{true, Vec3::Zero(), limit, {}, {}};
    // the joint's own subtree, and each mimic follower's about its own axis
    // (every joint coupled to the master turns by its multiplier relative to this joint's)
    const int master = gripper_.joints[joint].master;
    const double own = gripper_.joints[joint].multiplier;
    std::vector<std::pair<int, double>> drivers{{master, sense / own}};
    for (int f : gripper_.joints[master].followers)
      drivers.emplace_back(f, sense * gripper_.joints[f].multiplier / own);
    std::vector<bool> moved(gripper_.links.size(), false);
    for (const auto& [j, scale] : drivers) {
      const JointAxis ax = jointAxis(gripper_, j, t.poses);
      for (int l : movedLinks(gripper_, j))
        if (bodies_.hasGeometry(l)) m.links.push_back({l, t.poses[l], ax.point, ax.direction, scale}), moved[l] = true;
    }
    // the rest of the hand stays: a closing finger stops at another finger or the palm as at the object
    for (size_t i = 0; i < m.links.size(); ++i)
      for (const auto& [a, b] : self_pairs_) {
        const int l = m.links[i].link, other = a == l ? b : b == l ? a : -1;
        if (other >= 0 && !moved[other]) m.still.push_back({i, other, t.poses[other]});
      }
    motions.push_back(std::move(m));
    moving.push_back(&t);
  }
  if (moving.empty()) return;
  const auto r = bodies_.run(motions, timing_.rotations, timing_.rotations_ms);
  timing_.hand_rotations += motions.size();
  const std::string& name = gripper_.joints[joint].name;
  for (size_t i = 0; i < moving.size(); ++i) {
    Tree& t = *moving[i];
    setJoint(gripper_, t.q, joint, t.q[joint] + sense * r[i].amount);
    JointAxis ax = jointAxis(gripper_, joint, t.poses);
    ax.direction *= sense;
    setPose(t);
    t.contacts.clear();
    record(t, TraceStep::FingerClose, TraceMotion::turn(ax.point, ax.direction, r[i].amount, r[i].hit),
           TraceOutcome::Expanded,
           name + (!r[i].hit            ? " at its limit"
                   : r[i].by_link >= 0  ? " stopped by " + gripper_.links[r[i].by_link].name
                   : r[i].by_obstacle   ? " stopped by the area"
                                        : " touches"));
  }
  if (trace_) traceClosingContacts(motions, moving, r);
}

// Where the links a step moved touch the object (and the area, where it stopped them), for the trace alone: the
// planner needs the hand's contacts only once its fingers are closed. Counted apart, so that a traced run reports the
// planner's own work.
void Planner::traceClosingContacts(const std::vector<HandMotion>& motions, const std::vector<Tree*>& moving,
                                   const std::vector<HandMotionResult>& r) {
  std::vector<std::vector<MovingLink>> on_object(moving.size()), on_area(moving.size());
  for (size_t i = 0; i < moving.size(); ++i) {
    if (!r[i].hit || r[i].by_link >= 0) continue;
    for (const MovingLink& l : motions[i].links) {
      const MovingLink now{l.link, moving[i]->poses[l.link]};
      (r[i].by_obstacle ? on_area : on_object)[i].push_back(now);
    }
  }
  size_t queries = 0;
  double ms = 0;
  const auto object = bodies_.contacts(on_object, false, queries, ms);
  const auto area = bodies_.contacts(on_area, true, queries, ms);
  for (size_t i = 0; i < moving.size(); ++i)
    for (const auto* found : {&object[i], &area[i]})
      for (const LinkContact& c : *found) trace_->nodes[moving[i]->node].contacts.push_back(c.contact);
}

// Farthest-point sampling: the k contacts of a link that span its contact patch.
std::vector<LinkContact> spread(std::vector<LinkContact> cs, int k) {
  if (static_cast<int>(cs.size()) <= k) return cs;
  std::vector<LinkContact> out{cs[0]};
  while (static_cast<int>(out.size()) < k) {
    size_t best = 0;
    double best_d = -1;
    for (size_t i = 0; i < cs.size(); ++i) {
      double d = 1e300;
      for (const LinkContact& o : out) d = std::min(d, (cs[i].contact.point - o.contact.point).norm());
      if (d > best_d) best_d = d, best = i;
    }
    out.push_back(cs[best]);
  }
  return out;
}

Grasp Planner::rate(const Tree& t) const {
  Grasp g;
  g.candidate = t.candidate;
  g.approach_patch = t.start.patch;
  g.preset = t.preset;
  g.trace_node = t.node;
  g.base_pose = t.base;
  g.joints = namedValues(gripper_, t.q);
  std::vector<GraspContact> gc;
  for (int l : bodies_.links()) {
    std::vector<LinkContact> mine;
    for (const LinkContact& c : t.contacts)
      if (c.link == l) mine.push_back(c);
    for (const LinkContact& c : spread(std::move(mine), params_.contacts_per_link)) {
      gc.push_back({c.contact.point, -c.contact.normal});
      g.contacts.push_back({c.contact.point, c.contact.normal, gripper_.links[l].name});
    }
  }
  GraspQualityParams qp;
  qp.friction = params_.friction;
  qp.cone_edges = params_.cone_edges;
  if (!gc.empty()) g.quality = graspQuality(gc, com_, radius_, qp);
  return g;
}

GraspResult Planner::run(const GraspProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> presets = params_.presets;
  if (presets.empty())
    for (const HandPreset& p : gripper_.hand.presets) presets.push_back(p.name);
  if (presets.empty()) presets.push_back("");
  self_pairs_ = detail::selfCollisionPairs(gripper_, presets, cross_tol_);
  const std::vector<SurfacePatch> patches = surfacePatches(object_, params_.patch_angle);
  const double hand_radius = openHandRadius(gripper_, presets);
  const Vec3 centre = object_.bounds.center();
  const double sphere = 0.5 * object_.diagonal();
  std::vector<ApproachCandidate> starts =
      approachCandidates(gripper_, patches, mainAxis(object_), centre, sphere, hand_radius, params_.turns);
  if (params_.max_candidates > 0 && static_cast<int>(starts.size()) > params_.max_candidates)
    starts.resize(params_.max_candidates);

  std::vector<Tree> trees;
  for (const std::string& preset : presets) {
    const JointValues open = openValues(gripper_, preset);
    for (size_t i = 0; i < starts.size(); ++i) {
      Tree t;
      t.candidate = static_cast<int>(trees.size());
      t.start = starts[i];
      t.preset = preset;
      t.q = open;
      t.base = starts[i].base;
      setPose(t);
      trees.push_back(std::move(t));
    }
  }
  std::vector<int> closing;
  for (const Finger& f : gripper_.hand.fingers)
    for (int j : f.closing_joints) closing.push_back(j);
  const int steps = 2 + static_cast<int>(closing.size());
  int done = 0;
  auto tick = [&] {
    if (progress) progress(++done, steps);
  };

  approach(trees);
  tick();
  positionBase(trees);
  tick();
  GraspResult result;
  result.candidates = static_cast<int>(trees.size());
  for (const Tree& t : trees) result.base_reached += t.alive;
  for (int j : closing) {
    closeJoint(trees, j);
    tick();
  }
  std::vector<Tree*> live;
  for (Tree& t : trees)
    if (t.alive) live.push_back(&t);
  contactsOf(live);

  const auto tq = std::chrono::steady_clock::now();
  std::vector<Grasp> rated(live.size());
  tbb::parallel_for(size_t(0), live.size(), [&](size_t i) { rated[i] = rate(*live[i]); });
  timing_.quality_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tq).count();

  for (size_t i = 0; i < live.size(); ++i) {
    Tree& t = *live[i];
    const Grasp& g = rated[i];
    if (trace_ && t.node >= 0) {
      TraceNode& n = trace_->nodes[t.node];
      n.contacts.clear();
      for (const LinkContact& c : t.contacts) n.contacts.push_back(c.contact);
      n.quality = g.quality.score;
      n.outcome = g.quality.force_closure ? TraceOutcome::Stable : TraceOutcome::Rejected;
      if (!g.quality.force_closure) n.note += "; not force closure";
    }
    if (!g.quality.force_closure) continue;
    if (handCrosses(t, object_) || (obstacle_ && handCrosses(t, *obstacle_))) {
      // cannot happen when every motion stopped at its first contact; kept as the independent guard
      reject(t, "a link crosses a surface");
      continue;
    }
    // fingers stop at each other while closing (still links): this is the guard, as the surface check above
    if (const auto [a, b] = detail::crossingLinks(gripper_, t.poses, self_pairs_, cross_tol_); a >= 0) {
      reject(t, "links " + gripper_.links[a].name + " and " + gripper_.links[b].name + " cross each other");
      continue;
    }
    ++result.force_closure;
    // an open scan's link through a hole: on the real object, where its unseen side is
    if (const int l = detail::linkBehindSurface(t.contacts, gripper_, link_normals_, t.poses, object_, object_normals_);
        l >= 0) {
      ++result.behind;
      reject(t, gripper_.links[l].name + " touches the object's surface from behind (through a hole of the mesh)");
    } else if (g.quality.weight < params_.min_weight) {  // force closure, but only under a squeeze of many weights
      ++result.weak;
      reject(t, "weight " + std::to_string(g.quality.weight) + " below " + std::to_string(params_.min_weight));
    } else {
      result.grasps.push_back(g);
    }
  }
  std::stable_sort(result.grasps.begin(), result.grasps.end(),
                   [](const Grasp& a, const Grasp& b) { return a.quality.score > b.quality.score; });
  // neighbouring patches often end in the same grasp: keep the best of each
  std::vector<Grasp> distinct;
  for (const Grasp& g : result.grasps) {
    bool same = false;
    for (const Grasp& d : distinct)
      same = same || (d.preset == g.preset && (d.base_pose.translation() - g.base_pose.translation()).norm() < merge_ &&
                      Eigen::AngleAxisd(d.base_pose.linear().transpose() * g.base_pose.linear()).angle() < 0.05);
    if (!same) distinct.push_back(g);
    if (static_cast<int>(distinct.size()) >= params_.top) break;
  }
  result.grasps = std::move(distinct);
  for (size_t i = 0; i < result.grasps.size(); ++i) result.grasps[i].rank = static_cast<int>(i);
  timing_.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  result.timing = timing_;
  return result;
}

}  // namespace

GraspResult planGrasps(const Mesh& object, const Gripper& gripper, const GraspParams& params, QueryBackend& backend,
                       Trace* trace, const GraspObstacle& obstacle, const GraspProgress& progress) {
  if (gripper.hand.empty())
    throw Error((gripper.source.empty() ? gripper.name : gripper.source) + ": the gripper has no hand description "
                "(fingers, palm): give a hand file");
  if (params.base_steps < 0 || params.turns < 1 || params.max_turns < 1 || params.top < 1 ||
      params.contacts_per_link < 1 || !(params.patch_angle > 0) || !(params.friction >= 0) ||
      !(params.min_weight >= 0) || !std::isfinite(params.min_weight))
    throw Error("grasp: base steps >= 0, turns >= 1, max turns >= 1, top >= 1, contacts per link >= 1, "
                "patch angle > 0, friction >= 0 and a finite min weight >= 0 are required");
  bool geometry = false;
  for (const GripperLink& l : gripper.links) geometry = geometry || !l.mesh.triangles.empty();
  if (!geometry) throw Error(gripper.name + ": no link has geometry");
  if (trace) trace->planner = "grasp";
  GraspParams pass = params;
  GraspResult r;
  GraspTiming all;
  for (int passes = 1;; ++passes) {
    if (trace) trace->nodes.clear();  // each pass plans every approach of the one before again
    Planner planner(object, gripper, pass, backend, trace, obstacle);
    r = planner.run(progress);
    all += r.timing;
    r.turns = pass.turns;
    r.passes = passes;
    if (static_cast<int>(r.grasps.size()) >= params.top || 2 * pass.turns > params.max_turns) break;
    pass.turns *= 2;
  }
  r.timing = all;
  r.backend = backend.name();
  r.object = object.name;
  r.gripper = gripper.name;
  return r;
}

}  // namespace settle
