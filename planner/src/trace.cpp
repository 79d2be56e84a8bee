// Names of trace steps and outcomes as written in settle.trace/1, and a node moved into another frame.
#include "settle/trace.h"

#include <array>
#include <utility>

#include "settle/error.h"

namespace settle {
namespace {

constexpr std::array<std::pair<TraceStep, std::string_view>, 7> kSteps{{
    {TraceStep::Drop, "drop"},
    {TraceStep::Translate, "translate"},
    {TraceStep::RotateCw, "rotate_cw"},
    {TraceStep::RotateCcw, "rotate_ccw"},
    {TraceStep::BaseTranslate, "base_translate"},
    {TraceStep::BaseRotate, "base_rotate"},
    {TraceStep::FingerClose, "finger_close"},
}};

constexpr std::array<std::pair<TraceOutcome, std::string_view>, 5> kOutcomes{{
    {TraceOutcome::Stable, "stable"},
    {TraceOutcome::Expanded, "expanded"},
    {TraceOutcome::MaxDepth, "max_depth"},
    {TraceOutcome::NoContact, "no_contact"},
    {TraceOutcome::Rejected, "rejected"},
}};

template <typename Table>
std::string expected(const Table& table) {
  std::string list;
  for (const auto& [value, name] : table) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

}  // namespace

std::string_view traceStepName(TraceStep step) {
  for (const auto& [value, name] : kSteps)
    if (value == step) return name;
  return "unknown";
}

std::string_view traceOutcomeName(TraceOutcome outcome) {
  for (const auto& [value, name] : kOutcomes)
    if (value == outcome) return name;
  return "unknown";
}

TraceStep parseTraceStep(std::string_view name) {
  for (const auto& [value, n] : kSteps)
    if (n == name) return value;
  throw Error("unknown trace step '" + std::string(name) + "' (expected one of: " + expected(kSteps) + ")");
}

TraceOutcome parseTraceOutcome(std::string_view name) {
  for (const auto& [value, n] : kOutcomes)
    if (n == name) return value;
  throw Error("unknown trace outcome '" + std::string(name) + "' (expected one of: " + expected(kOutcomes) + ")");
}

std::vector<TraceStep> traceSteps() {
  std::vector<TraceStep> out;
  for (const auto& [value, name] : kSteps) out.push_back(value);
  return out;
}

std::vector<TraceOutcome> traceOutcomes() {
  std::vector<TraceOutcome> out;
  for (const auto& [value, name] : kOutcomes) out.push_back(value);
  return out;
}

std::vector<int> tracePath(const Trace& trace, int node) {
  std::vector<int> path;
  for (int id = node; id >= 0; id = trace.nodes.at(static_cast<size_t>(id)).parent) path.push_back(id);
  return {path.rbegin(), path.rend()};
}

Pose poseBefore(const TraceNode& n) {
  if (!n.motion || n.step == TraceStep::FingerClose) return n.pose;
  const TraceMotion& m = *n.motion;
  Pose back = Pose::Identity();
  if (m.rotation) {
    back.translation() = m.axis_point;
    back.rotate(Eigen::AngleAxisd(-m.angle, m.axis));
    back.translate(-m.axis_point);
  } else {
    back.translation() = -m.distance * m.direction;
  }
  return back * n.pose;
}

TraceNode movedBy(const Pose& world, TraceNode n) {
  const auto point = [&](Vec3& p) { p = world * p; };
  const auto direction = [&](Vec3& d) { d = world.linear() * d; };
  n.pose = world * n.pose;
  if (n.motion) {
    direction(n.motion->direction);
    point(n.motion->axis_point);
    direction(n.motion->axis);
  }
  for (Contact& c : n.contacts) point(c.point), direction(c.normal);
  if (n.stability) {
    Stability& s = *n.stability;
    point(s.com), point(s.com_projection), point(s.plane_point);
    direction(s.plane_normal), direction(s.failure_direction), direction(s.gravity);
    for (Vec3& v : s.hull) point(v);
  }
  return n;
}

}  // namespace settle
