#pragma once
// Pictures of placement results: the top placements, and every step of the best one's tree.
#include <string>
#include <vector>

#include "settle/mesh.h"
#include "settle/placement.h"
#include "settle/render/scene_builder.h"
#include "settle/trace.h"

namespace settle::app {

/// A placement trace node as a picture in `scene` (which holds the object and the area): the object at the node's
/// pose, its contacts and stability, and the motion that led there. The node is in the picture's frame.
render::SceneContent placementNodeContent(render::SceneContent scene, const TraceNode& n);

/// Placement result `p` as a picture in `scene` (which holds the object and the area, in the frame the placement's
/// pose maps into): the object at its pose, its contacts, support hull and centre of mass, titled with its rank and
/// quality.
render::SceneContent placementResultContent(render::SceneContent scene, const Placement& p);

/// The object where it was placed with a little around it (15% of its size on each side): what a close-up frames, to
/// show what a contact or an edge looks like.
Eigen::AlignedBox3d closeUp(const Mesh& object, const Pose& pose);

/// Writes DIR/placement_K.png for the first `top` placements and DIR/best_step_D.png along the best one's path from
/// its root; returns the files written. Renders everything before writing anything.
std::vector<std::string> writePlacementPictures(const Mesh& object, const Mesh& area, const PlacementResult& result,
                                                const Trace& trace, const std::string& dir, int top, int width = 1280,
                                                int height = 720);

}  // namespace settle::app
