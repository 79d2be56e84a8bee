#pragma once
// The runs the viewer plans in the background (PlannerSession), on what the document shows: the object simplified
// (to 1000 triangles unless the panel says otherwise), the area where the scene puts it (a grasp's obstacle), the
// CUDA backend where there is a device, and the parameters the panel holds. Those start as settle place --scene's
// (with what the scene's "planner" object sets) and settle grasp --scene's.
#include "settle/grasp.h"
#include "settle/placement.h"
#include "viewer/planner_session.h"
#include "viewer/viewer_document.h"

namespace settle::viewer {

/// What settle place --scene plans the document's scene with: its defaults, the scene's gravity and what its
/// "planner" object sets.
PlacementParams defaultPlacementParams(const ViewerDocument& doc);

/// Placements of the object on the area, in the world (the trace's frame, as settle place --scene writes it), the
/// object simplified to `triangles` (0: as it is). Throws settle::Error when the document has no area.
PlannerSession::Job placementJob(const ViewerDocument& doc, const PlacementParams& params, int triangles);
/// Grasps of the object where it stands, the area an obstacle, with the document's gripper; the trace is in the
/// object's frame and names the gripper. Loads the gripper now (throws settle::Error when it cannot).
PlannerSession::Job graspJob(ViewerDocument& doc, const GraspParams& params, int triangles);

}  // namespace settle::viewer
