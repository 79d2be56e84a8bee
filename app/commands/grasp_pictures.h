#pragma once
// Pictures of grasp results: the top grasps, and every step of the best one's tree (approach, base turns, fingers).
#include <optional>
#include <string>
#include <vector>

#include "settle/grasp.h"
#include "settle/gripper.h"
#include "settle/mesh.h"
#include "settle/trace.h"

namespace settle::app {

/// Writes DIR/grasp_K.png for the first `top` grasps and, when `trace` is given, DIR/best_step_D.png along the best
/// one's path from its root; the object at its own frame, the obstacle (if any) in it. Returns the files written.
/// Renders everything before writing anything.
std::vector<std::string> writeGraspPictures(const Mesh& object, const Mesh* obstacle, const Gripper& gripper,
                                            const GraspResult& result, const Trace* trace, const std::string& dir,
                                            int top, int width = 1280, int height = 720);

}  // namespace settle::app
