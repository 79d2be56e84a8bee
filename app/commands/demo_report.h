#pragma once
// The demo's report: one Markdown page (report.md in the output folder) that says what was planned and shows it, the
// placements and grasps as tables beside their pictures, and the commands that look further. What a person opens
// after `settle demo`, or a pipeline keeps as its artefact.
#include <string>

#include "settle/grasp.h"
#include "settle/io/scene.h"
#include "settle/placement.h"

namespace settle::app {

/// The report of a demo run of `scene` whose files lie in `out_dir` (placements.json, trace.json, pictures/,
/// grasps.json, grasp_trace.json, grasp_pictures/), as Markdown; pictures are linked relative to `out_dir`, those that
/// are there.
std::string demoReport(const Scene& scene, const PlacementResult& placed, const GraspResult& grasped,
                       const std::string& out_dir);

}  // namespace settle::app
