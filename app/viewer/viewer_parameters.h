#pragma once
// The planners' parameters in the viewer's panel, to change before a run: what settle place's and settle grasp's
// options set on the command line, each kept within the range the planner accepts.
#include "settle/grasp.h"
#include "settle/gripper.h"
#include "settle/placement.h"

namespace settle::viewer {

/// Widgets for the placement planner's parameters; "Defaults" puts back `defaults`.
void placementParameters(PlacementParams& p, const PlacementParams& defaults);
/// Widgets for the grasp planner's parameters, the presets those of `hand`; "Defaults" puts back GraspParams{}.
void graspParameters(GraspParams& p, const Hand& hand);
/// The object's simplification before planning (0: as it is).
void triangleCount(int& triangles);

}  // namespace settle::viewer
