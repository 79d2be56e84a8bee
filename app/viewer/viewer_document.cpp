#include "viewer/viewer_document.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "commands/common.h"
#include "commands/grasp_pictures.h"
#include "commands/placement_pictures.h"
#include "commands/scene_content.h"
#include "settle/error.h"
#include "settle/io/grasps_io.h"
#include "settle/io/gripper_io.h"
#include "settle/io/mesh_io.h"
#include "settle/io/results_io.h"

namespace settle::viewer {
namespace {

namespace fs = std::filesystem;

bool isScene(const std::string& file) { return fs::path(file).extension() == ".json"; }

// The "schema" of a JSON file: looked for in its first 64 KiB (the project's writers put it first), else in the
// whole parsed file.
std::string schemaOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file");
  std::string head(65536, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(size_t(in.gcount()));
  std::smatch m;
  if (std::regex_search(head, m, std::regex(R"re("schema"\s*:\s*"([^"]*)")re"))) return m[1];
  in.clear();
  in.seekg(0);
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.is_object() && j.contains("schema") && j["schema"].is_string()) return j["schema"].get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not JSON (" + std::string(e.what()) + ")");
  }
  throw Error(path + ": schema: missing (expected settle.trace/1, settle.placements/1 or settle.grasps/1)");
}

// `c` with what `show` leaves out taken away.
render::SceneContent shown(render::SceneContent c, const DisplayOptions& show) {
  if (!show.area) c.area.reset();
  if (!show.gripper) c.gripper.clear();
  if (!show.contacts) c.contacts.clear();
  if (show.friction_cones) c.friction_cones = render::FrictionCones{show.cone_mu, 8};
  if (!show.support) c.support_polygon.clear();
  if (!show.centre_of_mass) c.com.reset(), c.com_projection.reset();
  if (!show.motion) c.failure_direction.reset(), c.translation_direction.reset(), c.rotation_axis.reset();
  c.show_grid = show.grid;
  c.show_legend = show.legend;
  return c;
}

}  // namespace

ViewerDocument::ViewerDocument(const ViewerInputs& inputs) : inputs_(inputs) {
  // the scene or the meshes come first; the JSON files after them are opened
  std::vector<std::string> files = inputs.files;
  while (files.size() > 1 && isScene(files.back())) opened_.insert(opened_.begin(), files.back()), files.pop_back();
  if (files.empty()) throw Error("view: give a scene (S.json) or an object mesh (and the area it lies on)");
  if (isScene(files.front())) {
    if (files.size() > 1) throw Error("view: a scene names its own meshes; give it alone");
    if (!inputs.pose.empty()) throw Error("view: --pose goes with meshes; a scene file names its own poses");
    scene_ = loadScene(files.front());
    base_ = app::sceneContent(*scene_);
  } else {
    if (files.size() > 2) throw Error("view: give the object's mesh and at most one area mesh");
    const Pose pose = inputs.pose.empty() ? Pose::Identity() : app::parsePose(inputs.pose, "--pose");
    base_ = app::meshesContent(files[0], files.size() == 2 ? files[1] : "", inputs.up, inputs.scale, pose);
  }
  if (!inputs.trace.empty()) setTrace(readTrace(inputs.trace), inputs.trace);
  if (!inputs.placements.empty() && !inputs.grasps.empty())
    throw Error("view: --placements and --grasps: one result file at a time");
  if (!inputs.placements.empty()) setResults(readPlacements(inputs.placements), std::nullopt, inputs.placements);
  if (!inputs.grasps.empty()) setResults(std::nullopt, readGrasps(inputs.grasps), inputs.grasps);
  std::vector<std::string> kinds;
  if (!inputs.trace.empty()) kinds.push_back("trace");
  if (!inputs.placements.empty() || !inputs.grasps.empty()) kinds.push_back("results");
  for (const std::string& file : opened_) {
    const std::string kind = open(file) == "trace" ? "trace" : "results";
    if (std::count(kinds.begin(), kinds.end(), kind))
      throw Error("view: " + file + ": a second " + (kind == "trace" ? "trace" : "result file") + "; give one");
    kinds.push_back(kind);
  }
}

std::string ViewerDocument::open(const std::string& path) {
  const std::string schema = schemaOf(path);
  if (std::find(opened_.begin(), opened_.end(), path) == opened_.end()) opened_.push_back(path);
  if (schema == kTraceSchema) {
    setTrace(readTrace(path), path);
    return "trace";
  }
  if (schema == kPlacementsSchema) {
    setResults(readPlacements(path), std::nullopt, path);
    return "placements";
  }
  if (schema == kGraspsSchema) {
    setResults(std::nullopt, readGrasps(path), path);
    return "grasps";
  }
  throw Error(path + ": schema: expected settle.trace/1, settle.placements/1 or settle.grasps/1, got '" + schema + "'");
}

void ViewerDocument::setResults(std::optional<PlacementResult> placements, std::optional<GraspResult> grasps,
                                std::string name, bool planned) {
  if (placements) {
    if (!base_.area) throw Error(name + ": placements are drawn on their area: give one");
    if (!inputs_.pose.empty()) throw Error("view: --pose: a placement result gives the object's pose");
  }
  if (grasps) {
    if (!gripper_) named_gripper_ = grasps->gripper, named_hand_ = grasps->hand;
    const Gripper& g = gripper();
    if (!planned)  // ones planned here were planned with this very gripper
      for (size_t k = 0; k < grasps->grasps.size(); ++k) app::graspJointValues(name, *grasps, k, g, gripper_file_);
  }
  placements_ = std::move(placements);
  grasps_ = std::move(grasps);
  results_file_ = std::move(name);
  results_planned_ = planned;
}

void ViewerDocument::saveResults(const std::string& path) {
  if (!placements_ && !grasps_) throw Error("view: no results to save");
  if (path.empty()) throw Error("view: name the file to save the results in");
  app::requireOutputs(path, "", "", inputFiles());
  placements_ ? writePlacements(*placements_, path) : writeGrasps(*grasps_, path);
  results_file_ = path;
  results_planned_ = false;
}

std::vector<std::string> ViewerDocument::inputFiles() const {
  std::vector<std::string> inputs = inputs_.files;
  inputs.insert(inputs.end(), opened_.begin(), opened_.end());  // and those the panel opened
  inputs.insert(inputs.end(),
                {inputs_.trace, inputs_.gripper, inputs_.hand, gripper_file_, inputs_.placements, inputs_.grasps});
  return inputs;
}

void ViewerDocument::placeObject(const Pose& pose, const std::string& where) {
  if (!pose.matrix().allFinite()) throw Error(where + ": the pose is not finite");
  base_.object->pose = pose;
}

int ViewerDocument::resultCount() const {
  return placements_ ? int(placements_->placements.size()) : grasps_ ? int(grasps_->grasps.size()) : 0;
}

render::SceneContent ViewerDocument::resultContent(int k, const DisplayOptions& show) {
  if (k < 0 || k >= resultCount()) throw Error(results_file_ + ": no result " + std::to_string(k));
  if (placements_) return shown(app::placementResultContent(base_, placements_->placements[size_t(k)]), show);
  return shown(app::graspResultContent(base_, gripper(), grasps_->grasps[size_t(k)], k), show);
}

const Gripper& ViewerDocument::gripper() {
  if (!gripper_)
    gripper_ = std::make_unique<Gripper>(app::chooseGripper(inputs_.gripper, inputs_.hand, named_gripper_, named_hand_,
                                                            scene_ ? &*scene_ : nullptr, &gripper_file_));
  return *gripper_;
}

void ViewerDocument::setTrace(Trace trace, std::string name, bool planned) {
  if (trace.planner != "placement" && trace.planner != "grasp")
    throw Error(name + ": planner: expected placement or grasp, got '" + trace.planner + "'");
  if (trace.planner == "placement") {
    if (!base_.area) throw Error(name + ": a placement trace is drawn on its area: give one");
    if (!inputs_.pose.empty()) throw Error("view: --pose: a placement trace's nodes give the object's pose");
  } else {
    if (!gripper_) named_gripper_ = trace.gripper, named_hand_ = trace.hand, gripper();
    if (!planned)  // one planned here was planned with this very gripper
      for (const TraceNode& n : trace.nodes)
        app::requireJoints(name + ": nodes[" + std::to_string(n.id) + "].joints", n.joints, *gripper_, gripper_->source,
                           trace.gripper);
  }
  trace_ = std::move(trace);
  trace_name_ = std::move(name);
  planned_ = planned;
}

void ViewerDocument::saveTrace(const std::string& path) {
  if (!trace_) throw Error("view: no trace to save");
  if (path.empty()) throw Error("view: name the file to save the trace in");
  app::requireOutputs(path, "", "", inputFiles());
  writeTrace(*trace_, path);
  trace_name_ = path;
  planned_ = false;
}

render::SceneContent ViewerDocument::content(int node, const DisplayOptions& show) {
  render::SceneContent c = base_;
  if (node >= 0 && trace_) {
    app::TraceStage stage{base_};
    stage.before = show.before;
    if (trace_->planner == "grasp") {
      stage.gripper = &gripper();
      stage.frame = base_.object->pose;  // a grasp trace lies in the object's frame
    }
    c = app::traceNodePictures(*trace_, trace_name_, node, false, stage).front().content;
  }
  return shown(std::move(c), show);
}

}  // namespace settle::viewer
