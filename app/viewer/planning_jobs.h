#pragma once
// The runs the viewer plans in the background (PlannerSession), on what the document shows and with the defaults
// of settle place --scene (with what the scene's "planner" object sets) and settle grasp --scene: the object
// simplified to 1000 triangles, the area where the scene puts it (a grasp's obstacle), the CUDA backend where there
// is a device.
#include "viewer/planner_session.h"
#include "viewer/viewer_document.h"

namespace settle::viewer {

/// Placements of the object on the area, in the world (the trace's frame, as settle place --scene writes it).
/// Throws settle::Error when the document has no area.
PlannerSession::Job placementJob(const ViewerDocument& doc);
/// Grasps of the object where it stands, the area an obstacle, with the document's gripper; the trace is in the
/// object's frame and names the gripper. Loads the gripper now (throws settle::Error when it cannot).
PlannerSession::Job graspJob(ViewerDocument& doc);

}  // namespace settle::viewer
