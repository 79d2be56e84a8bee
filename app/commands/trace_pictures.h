#pragma once
// Pictures of trace nodes: any step of any tree of a placement or grasp trace, as settle snapshot --trace draws it.
#include <optional>
#include <string>
#include <vector>

#include "settle/gripper.h"
#include "settle/render/scene_builder.h"
#include "settle/trace.h"

namespace settle::app {

/// What a trace is drawn in. `scene` holds the object and the area where the picture shows them (a placement
/// trace's object is moved to each node's pose); `frame` maps the trace's coordinates into the picture's (the
/// object's pose for a grasp trace; a placement trace lies in the world already); `gripper` draws a grasp trace's
/// hand.
struct TraceStage {
  render::SceneContent scene;
  Pose frame = Pose::Identity();
  const Gripper* gripper = nullptr;
  bool before = false;  // each picture shows too what its step moved, where the step began (SceneContent::before)
};

struct TracePicture {
  int node = 0;
  render::SceneContent content;
};

/// Node `node` of `trace` (read from `file`, named in messages) and, with `path`, every node from its root down to
/// it, root first. Throws settle::Error for a node the trace lacks, a placement trace with no area to lie on, a grasp
/// trace with no gripper or whose joints the gripper lacks.
std::vector<TracePicture> traceNodePictures(const Trace& trace, const std::string& file, int node, bool path,
                                            const TraceStage& stage);

/// A node's motion in a few words: "turned 12.5 deg", "moved 3.2 cm (limit)" (the limit ended it, not a contact), "-".
std::string traceMotionText(const std::optional<TraceMotion>& motion);

/// The title of a node's picture: "node 57, approach 3, depth 4: finger_close -> expanded (NOTE)".
std::string traceNodeTitle(const Trace& trace, const TraceNode& n);

}  // namespace settle::app
