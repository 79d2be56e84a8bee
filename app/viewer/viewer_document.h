#pragma once
// What the viewer shows: the object and the area where the scene puts them, a trace of either planner (read from a
// file or planned in the viewer), a result file of either planner, and the gripper grasps are drawn with. Everything is
// read and checked before a window opens, so bad input is one error line, as for every other command.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands/trace_pictures.h"
#include "settle/grasp.h"
#include "settle/gripper.h"
#include "settle/io/scene.h"
#include "settle/mesh.h"
#include "settle/placement.h"
#include "settle/render/scene_builder.h"
#include "settle/trace.h"

namespace settle::viewer {

struct ViewerInputs {
  std::vector<std::string> files;  // a scene (.json), or meshes: the object, then the area it lies on; then traces
                                   // and result files (.json) to open, told apart by their schema
  std::string trace, gripper, hand, pose;
  std::string placements, grasps;  // a result file (settle.placements/1 or settle.grasps/1), one at most
  double scale = 1.0;
  std::string up = "z";
};

/// What the picture shows of a node, switched in the viewer's panel.
struct DisplayOptions {
  bool area = true, gripper = true, contacts = true, support = true, centre_of_mass = true, motion = true;
  bool grid = true, legend = true;
  bool before = false;          // what the node's step moved, faint, where the step began
  bool friction_cones = false;  // at the contacts, of this Coulomb coefficient (the grasp quality's 0.2 to start)
  double cone_mu = 0.2;
  bool operator==(const DisplayOptions&) const = default;
};

class ViewerDocument {
 public:
  /// Reads the inputs (and the trace, when named). Throws settle::Error naming the file and the problem.
  explicit ViewerDocument(const ViewerInputs& inputs);

  /// "MustardBottle.obj in busbin.stl" or the scene file's name.
  const std::string& title() const { return base_.title; }
  const render::SceneContent& base() const { return base_; }
  /// The scene file, when one was given.
  const std::optional<Scene>& scene() const { return scene_; }

  bool hasTrace() const { return trace_.has_value(); }
  const Trace& trace() const { return *trace_; }
  /// Where the trace came from: its file, or "placement planned here".
  const std::string& traceName() const { return trace_name_; }
  /// Shows `trace` from now on. Throws settle::Error (naming `name`) when it cannot be drawn here: a placement trace
  /// without an area, a grasp trace whose joints the gripper lacks.
  void setTrace(Trace trace, std::string name, bool planned = false);
  /// Whether the trace was planned here (and is in no file yet).
  bool tracePlannedHere() const { return trace_ && planned_; }
  /// Writes the trace to `path` and names it so from then on. Throws settle::Error naming the path when it cannot be
  /// written or is one of the viewer's inputs.
  void saveTrace(const std::string& path);
  /// Opens a trace or a result file, told by its "schema" (settle.trace/1, settle.placements/1, settle.grasps/1),
  /// in place of the one shown; returns which it was ("trace", "placements", "grasps"). Throws settle::Error naming
  /// the file when it is none of those or cannot be drawn here.
  std::string open(const std::string& path);

  /// The result file (--placements or --grasps, or "placements planned here"; empty when there is none) and how many
  /// results it holds.
  const std::string& resultsFile() const { return results_file_; }
  int resultCount() const;
  /// The results read from it (one of the two, or neither).
  const std::optional<PlacementResult>& placements() const { return placements_; }
  const std::optional<GraspResult>& grasps() const { return grasps_; }
  /// Shows these results from now on (one of the two), named `name`. Throws settle::Error (naming it) when they cannot
  /// be drawn here: placements without an area, grasps whose joints the gripper lacks (unless planned here, with it).
  void setResults(std::optional<PlacementResult> placements, std::optional<GraspResult> grasps, std::string name,
                  bool planned = false);
  /// Whether the results were planned here (and are in no file yet).
  bool resultsPlannedHere() const { return results_planned_; }
  /// Writes the results to `path` (settle.placements/1 or settle.grasps/1) and names them so from then on. Throws
  /// settle::Error naming the path when it cannot be written or is one of the viewer's inputs.
  void saveResults(const std::string& path);

  /// Puts the object where a placement put it (`pose`, in the world), from now on: where grasps are planned and
  /// drawn, as settle plan grasps it where it stands.
  void placeObject(const Pose& pose, const std::string& where);

  /// The gripper a grasp is drawn and planned with: --gripper, else the trace's (or grasp result's), else the
  /// scene's, else the bundled one.
  const Gripper& gripper();
  const std::string& gripperFile() const { return gripper_file_; }

  /// The picture of trace node `node` (the scene as loaded for -1), with what `show` leaves out taken away.
  render::SceneContent content(int node, const DisplayOptions& show);
  /// The picture of result `k` of the result file (a placement on the area, or the gripper around the object).
  render::SceneContent resultContent(int k, const DisplayOptions& show);

 private:
  std::vector<std::string> inputFiles() const;  // what no output may overwrite

  ViewerInputs inputs_;
  std::vector<std::string> opened_;  // files opened after the first (what no output may overwrite either)
  std::optional<Scene> scene_;
  render::SceneContent base_;
  std::optional<Trace> trace_;
  std::string trace_name_;
  bool planned_ = false;
  std::unique_ptr<Gripper> gripper_;  // a fixed address: the trace's stage points at it
  std::string gripper_file_;
  std::string named_gripper_;  // the gripper the first grasp trace (or the grasp result) named: loaded with it
  std::string named_hand_;     // and its hand file
  std::string results_file_;
  bool results_planned_ = false;
  std::optional<PlacementResult> placements_;
  std::optional<GraspResult> grasps_;
};

}  // namespace settle::viewer
