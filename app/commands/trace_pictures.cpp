#include "commands/trace_pictures.h"

#include <cstdio>
#include <numbers>
#include <optional>

#include "commands/common.h"
#include "commands/grasp_pictures.h"
#include "commands/placement_pictures.h"
#include "settle/error.h"

namespace settle::app {

std::string traceMotionText(const std::optional<TraceMotion>& m) {
  if (!m) return "-";
  char text[64];
  if (m->rotation)
    std::snprintf(text, sizeof text, "turned %.3g deg%s", m->angle * 180 / std::numbers::pi, m->hit ? "" : " (limit)");
  else
    std::snprintf(text, sizeof text, "moved %.3g cm%s", m->distance * 100, m->hit ? "" : " (limit)");
  return text;
}

std::string traceNodeTitle(const Trace& trace, const TraceNode& n) {
  const char* root = trace.planner == "grasp" ? "approach " : "initial position ";
  return "node " + std::to_string(n.id) + ", " + root + std::to_string(n.root) + ", depth " + std::to_string(n.depth) +
         ": " + std::string(traceStepName(n.step)) + " -> " + std::string(traceOutcomeName(n.outcome)) +
         (n.note.empty() ? "" : " (" + n.note + ")");
}

namespace {

// What node n's step moved, where the step began (n and its content `c` in the picture's frame): the object where a
// placement step started; the links a grasp step moved, where its parent node had them (the hand where the approach
// started, for a root).
std::vector<render::PlacedMesh> before(const Trace& trace, const std::string& file, const TraceNode& n,
                                       const TraceStage& stage, const render::SceneContent& c, const GraspScene* hand) {
  if (!hand) {
    if (!n.motion || !c.object) return {};
    render::PlacedMesh start = *c.object;
    start.pose = poseBefore(n);
    return {start};
  }
  if (n.parent < 0) return hand->at(poseBefore(n), n.joints, {}, std::nullopt, "").gripper;
  const TraceNode p = movedBy(stage.frame, trace.nodes[size_t(n.parent)]);
  requireJoints(file + ": nodes[" + std::to_string(p.id) + "].joints", p.joints, *stage.gripper, stage.gripper->source,
                trace.gripper);
  std::vector<render::PlacedMesh> moved;
  const std::vector<render::PlacedMesh> was = hand->at(p.pose, p.joints, {}, std::nullopt, "").gripper;
  for (size_t l = 0; l < was.size() && l < c.gripper.size(); ++l)
    if (!was[l].pose.isApprox(c.gripper[l].pose, 1e-12)) moved.push_back(was[l]);
  return moved;
}

}  // namespace

std::vector<TracePicture> traceNodePictures(const Trace& trace, const std::string& file, int node, bool path,
                                            const TraceStage& stage) {
  const int count = static_cast<int>(trace.nodes.size());
  if (node < 0 || node >= count)
    throw Error(file + ": --node " + std::to_string(node) + ": the trace has " + std::to_string(count) + " nodes" +
                (count ? " (0 to " + std::to_string(count - 1) + ")" : ""));
  const bool grasp = trace.planner == "grasp";
  if (!grasp && trace.planner != "placement")
    throw Error(file + ": planner: expected placement or grasp, got '" + trace.planner + "'");
  if (!grasp && !stage.scene.area) throw Error(file + ": a placement trace is drawn on its area: give one");
  if (grasp && !stage.gripper) throw Error(file + ": a grasp trace is drawn with its gripper: give one");

  const std::vector<int> ids = path ? tracePath(trace, node) : std::vector<int>{node};
  std::optional<GraspScene> hand;
  if (grasp) hand.emplace(stage.scene, *stage.gripper);
  std::vector<TracePicture> pictures;
  for (int id : ids) {
    const TraceNode n = movedBy(stage.frame, trace.nodes[id]);
    render::SceneContent c;
    if (grasp) {
      requireJoints(file + ": nodes[" + std::to_string(id) + "].joints", n.joints, *stage.gripper,
                    stage.gripper->source, trace.gripper);
      c = hand->at(n.pose, n.joints, n.contacts, n.motion, "");
    } else {
      c = placementNodeContent(stage.scene, n);
    }
    if (stage.before) c.before = before(trace, file, n, stage, c, hand ? &*hand : nullptr);
    c.title = (stage.scene.title.empty() ? "" : stage.scene.title + "  ") + traceNodeTitle(trace, n);
    pictures.push_back({id, std::move(c)});
  }
  return pictures;
}

}  // namespace settle::app
