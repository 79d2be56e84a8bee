#pragma once
// The trace of a planner run (schema settle.trace/1): one node per step of every tree, failures included, so a
// person can replay and debug every decision. The binary tree is implied by `parent`.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "settle/contact.h"
#include "settle/types.h"

namespace settle {

enum class TraceStep { Drop, Translate, RotateCw, RotateCcw, BaseTranslate, BaseRotate, FingerClose };
enum class TraceOutcome { Stable, Expanded, MaxDepth, NoContact, Rejected };

std::string_view traceStepName(TraceStep step);
std::string_view traceOutcomeName(TraceOutcome outcome);
TraceStep parseTraceStep(std::string_view name);        // throws settle::Error
TraceOutcome parseTraceOutcome(std::string_view name);  // throws settle::Error
/// Every step and every outcome, in the order of the enums (for tables over a trace).
std::vector<TraceStep> traceSteps();
std::vector<TraceOutcome> traceOutcomes();

/// The motion that led to a node: a translation (direction, distance) or a rotation (axis point, axis, angle).
struct TraceMotion {
  bool rotation = false;
  Vec3 direction = Vec3::Zero();  // translation: unit direction
  double distance = 0;            // translation: how far it went
  Vec3 axis_point = Vec3::Zero(); // rotation
  Vec3 axis = Vec3::Zero();       // rotation: unit, right hand
  double angle = 0;               // rotation: how far it turned
  bool hit = false;               // the motion ended in a contact (false: it ran to its limit)

  static TraceMotion translation(const Vec3& direction, double distance, bool hit) {
    TraceMotion m;
    m.direction = direction, m.distance = distance, m.hit = hit;
    return m;
  }
  static TraceMotion turn(const Vec3& axis_point, const Vec3& axis, double angle, bool hit) {
    TraceMotion m;
    m.rotation = true, m.axis_point = axis_point, m.axis = axis, m.angle = angle, m.hit = hit;
    return m;
  }
};

/// The stability analysis of a pose (placement) in world coordinates.
struct Stability {
  bool stable = false;
  Vec3 com = Vec3::Zero();             // centre of mass
  Vec3 com_projection = Vec3::Zero();  // along the (effective) gravity onto the support plane
  Vec3 plane_point = Vec3::Zero();     // support plane
  Vec3 plane_normal = Vec3::Zero();
  std::vector<Vec3> hull;              // convex hull of the support contacts, in order, on the support plane
  Vec3 failure_direction = Vec3::Zero();  // from the hull's centre toward the projected centre of mass; 0 if stable
  Vec3 gravity = Vec3::Zero();         // the gravity the analysis ended with (the failure direction when re-applied)
  bool leaning = false;                // held by a second support found along the failure direction
  bool sliding = false;                // the support plane is steeper than friction holds
  bool cradled = false;                // no plane holds it, but forces within friction at its contacts do
  std::string reason;                  // why unstable, for people
};

struct TraceNode {
  int id = 0;
  int parent = -1;
  int root = 0;   // initial position (placement) or approach candidate (grasp)
  int depth = 0;
  TraceStep step = TraceStep::Drop;
  Pose pose = Pose::Identity();           // object (placement) or gripper base (grasp) pose after the step
  std::map<std::string, double> joints;   // grasps: joint angles after the step
  std::optional<TraceMotion> motion;
  Contacts contacts;
  std::optional<Stability> stability;
  double quality = 0;
  TraceOutcome outcome = TraceOutcome::Expanded;
  std::string note;  // free text: why rejected, which joint closed, ...
};

struct Trace {
  std::string planner;  // "placement" or "grasp"
  std::string gripper;  // grasp: the gripper's URDF, as the planner was given it (empty when unknown)
  std::string hand;     // grasp: the hand file it was planned with (empty when unknown)
  std::vector<TraceNode> nodes;
};

/// The ids from the root of `node`'s tree down to `node`, root first. Walks by `parent`, so it ends for a trace whose
/// parents come before their children (as the planners write them, and readTrace checks); `node` must be a node's id.
std::vector<int> tracePath(const Trace& trace, int node);

/// The node seen from another frame: `world` maps the trace's frame (the area's for placements, the object's for
/// grasps) into it. Moves the pose, the motion, the contacts and the stability analysis alike.
TraceNode movedBy(const Pose& world, TraceNode node);

/// Where the node's step began: its pose with its motion undone (moved back by the distance, or turned back by the
/// angle about the axis); its pose where it has no motion. Of a finger's step, the hand's base: it does not move.
Pose poseBefore(const TraceNode& node);

}  // namespace settle
