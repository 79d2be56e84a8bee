// settle snapshot: headless pictures (OSMesa). Every picture is rendered to memory first and written only when all
// succeeded, each through a temporary file, so bad input leaves no PNG behind.
// With --grasps R.json --grasp K the quick look draws grasp K of a grasp result: the gripper at its base pose and
// joint angles around the object, with its contacts. With --scene S.json --placements R.json --placement K it draws
// placement K of a placement result (or of what settle validate --out wrote: where Bullet left the object) as
// settle place --snapshot does: OUT/placement_K.png and a close-up, OUT/placement_K_close.png. With --trace T.json
// --node N it draws node N of a placement or grasp trace (with --path, every node from its root down to N).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands/cli_checks.h"
#include "commands/commands.h"
#include "commands/common.h"
#include "commands/grasp_pictures.h"
#include "commands/placement_pictures.h"
#include "commands/scene_content.h"
#include "commands/trace_pictures.h"
#include "settle/error.h"
#include "settle/io/grasps_io.h"
#include "settle/io/gripper_io.h"
#include "settle/io/mesh_io.h"
#include "settle/io/results_io.h"
#include "settle/io/scene.h"
#include "settle/render/gl/renderer.h"
#include "settle/render/scene_builder.h"

namespace settle::app {
namespace {

namespace fs = std::filesystem;

struct SnapshotOptions {
  std::string scene, out, object, area, pose, up = "z", camera = "iso", context = "osmesa";
  std::string grasps, gripper, hand, placements, trace;
  int grasp = -1, placement = -1, node = -1;
  bool path = false;
  bool before = false;  // with --trace: what each node's step moved, faint, where it began
  double scale = 1.0;
  double friction_cones = 0;  // > 0: the contacts' friction cones of this coefficient
  int width = 1280, height = 720, samples = 4;
};

// The draw list of a picture, with the friction cones --friction-cones asks for.
render::DrawList drawn(const SnapshotOptions& o, render::SceneContent content) {
  if (o.friction_cones > 0) content.friction_cones = render::FrictionCones{o.friction_cones, 8};
  return render::buildDrawList(content);
}

/// One picture: what to draw and where it goes.
struct SnapshotJob {
  std::string path;
  render::DrawList list;
  std::optional<Eigen::AlignedBox3d> frame;  // what the camera frames; the whole picture when empty
};

// Grasp K of a settle.grasps/1 file: the gripper (the result's, unless --gripper names one) posed around the object
// where --pose puts it.
void addGrasp(const SnapshotOptions& o, render::SceneContent& content) {
  const GraspResult r = readGrasps(o.grasps);
  if (o.grasp < 0 || o.grasp >= static_cast<int>(r.grasps.size()))
    throw Error(o.grasps + ": --grasp " + std::to_string(o.grasp) + ": the file has " +
                std::to_string(r.grasps.size()) + " grasps (0 to " + std::to_string(int(r.grasps.size()) - 1) + ")");
  const std::string urdf = o.gripper.empty() ? r.gripper : o.gripper;
  const Gripper gripper = chooseGripper(o.gripper, o.hand, r.gripper, r.hand, nullptr);
  graspJointValues(o.grasps, r, size_t(o.grasp), gripper, urdf);
  content = graspResultContent(content, gripper, r.grasps[size_t(o.grasp)], o.grasp);
}

// Node --node of --trace (with --path, each node from its root down to it) drawn in `content`: a placement trace's
// object on the area (both in the world, as planned), a grasp trace's hand around the object where `object` puts it.
// The pictures are `file`, or OUT/node_ID.png when `file` is empty.
void addTraceJobs(const SnapshotOptions& o, const render::SceneContent& content, const Pose& object, const Scene* scene,
                  const std::string& file, std::vector<SnapshotJob>& jobs) {
  const Trace trace = readTrace(o.trace);
  TraceStage stage{content};
  stage.before = o.before;
  std::optional<Gripper> gripper;
  if (trace.planner == "grasp") {
    gripper = chooseGripper(o.gripper, o.hand, trace.gripper, trace.hand, scene);
    stage.gripper = &*gripper;
    stage.frame = object;
  } else if (!o.pose.empty()) {
    throw Error("snapshot: --pose: a placement trace's nodes give the object's pose");
  }
  for (TracePicture& p : traceNodePictures(trace, o.trace, o.node, o.path, stage)) {
    const std::string out =
        file.empty() ? (fs::path(o.out) / ("node_" + std::to_string(p.node) + ".png")).string() : file;
    jobs.push_back({out, drawn(o, p.content), std::nullopt});
  }
}

// Placement K of a settle.placements/1 file in its scene: the object at its pose, its contacts, support hull and
// centre of mass (all in the scene's world, where settle place --scene planned them: the area at its scene pose).
// Two pictures: the scene and a close-up of the object with 15% of its size around it.
void addPlacementJobs(const SnapshotOptions& o, const Scene& scene, std::vector<SnapshotJob>& jobs) {
  if (!scene.area) throw Error(o.scene + ": area: missing (a placement lies on an area)");
  const PlacementResult r = readPlacements(o.placements);
  if (o.placement < 0 || o.placement >= static_cast<int>(r.placements.size()))
    throw Error(o.placements + ": --placement " + std::to_string(o.placement) + ": the file has " +
                std::to_string(r.placements.size()) + " placements (0 to " +
                std::to_string(int(r.placements.size()) - 1) + ")");
  const render::SceneContent content = placementResultContent(sceneContent(scene), r.placements[o.placement]);
  const render::DrawList list = drawn(o, content);
  const Eigen::AlignedBox3d close = closeUp(*content.object->mesh, content.object->pose);
  const std::string name = "placement_" + std::to_string(o.placement);
  jobs.push_back({(fs::path(o.out) / (name + ".png")).string(), list, std::nullopt});
  jobs.push_back({(fs::path(o.out) / (name + "_close.png")).string(), list, close});
}

std::vector<SnapshotJob> collectJobs(const SnapshotOptions& o) {
  std::vector<SnapshotJob> jobs;
  if (!o.scene.empty()) {
    const Scene scene = loadScene(o.scene);
    // read everything before the folder is made
    if (!o.placements.empty()) addPlacementJobs(o, scene, jobs);
    if (!o.trace.empty()) addTraceJobs(o, sceneContent(scene), scene.object.pose, &scene, "", jobs);
    requireNotInput(o.out, {o.scene, o.placements, o.trace});
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (!fs::is_directory(o.out, ec)) throw Error(o.out + ": cannot create the output folder");
    if (jobs.empty())
      jobs.push_back({(fs::path(o.out) / "scene.png").string(), drawn(o, sceneContent(scene)), std::nullopt});
    return jobs;
  }
  // quick look: meshes straight from the command line
  const Pose pose = o.pose.empty() ? Pose::Identity() : parsePose(o.pose, "--pose");
  render::SceneContent content = meshesContent(o.object, o.area, o.up, o.scale, pose);
  if (!o.grasps.empty()) addGrasp(o, content);
  if (!o.trace.empty()) addTraceJobs(o, content, pose, nullptr, o.path ? "" : o.out, jobs);
  requireNotInput(o.out, {o.object, o.area, o.grasps, o.gripper, o.hand, o.trace});
  const fs::path parent = fs::path(o.out).parent_path();
  std::error_code ec;
  if (o.path) {  // a folder of pictures
    fs::create_directories(o.out, ec);
    if (!fs::is_directory(o.out, ec)) throw Error(o.out + ": cannot create the output folder");
  } else if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw Error(o.out + ": folder " + parent.string() + " does not exist");
  }
  if (o.trace.empty()) jobs.push_back({o.out, drawn(o, content), std::nullopt});
  return jobs;
}

void runSnapshot(const SnapshotOptions& o) {
  if (o.scene.empty() == o.object.empty()) throw Error("snapshot: give either --scene or --object");
  if (o.grasps.empty() != (o.grasp < 0)) throw Error("snapshot: --grasps and --grasp go together");
  if (!o.grasps.empty() && o.object.empty())
    throw Error("snapshot: --grasps draws around --object (the object planned for)");
  if (o.placements.empty() != (o.placement < 0)) throw Error("snapshot: --placements and --placement go together");
  if (!o.placements.empty() && o.scene.empty())
    throw Error("snapshot: --placements draws in --scene (the scene the placements were planned for)");
  if (o.trace.empty() != (o.node < 0)) throw Error("snapshot: --trace and --node go together");
  if (o.path && o.trace.empty()) throw Error("snapshot: --path draws the nodes of --trace down to --node");
  if (o.before && o.trace.empty()) throw Error("snapshot: --before draws where a step of --trace began");
  if (!o.trace.empty() && (!o.grasps.empty() || !o.placements.empty()))
    throw Error("snapshot: --trace draws a node of a trace; --grasps and --placements draw results, one at a time");
  if (!o.scene.empty() && (!o.area.empty() || !o.pose.empty()))
    throw Error("snapshot: --area and --pose go with --object; a scene file names its own");
  const render::CameraView view = render::parseCameraView(o.camera, "--camera");
  std::vector<SnapshotJob> jobs = collectJobs(o);

  const auto context = render::createContext(o.context, {o.width, o.height, false, "settle snapshot"});
  render::Renderer renderer(*context);
  const double aspect = double(o.width) / o.height;
  std::vector<render::Image> images;
  for (const SnapshotJob& job : jobs)
    images.push_back(renderer.render(job.list, render::frameCamera(job.frame.value_or(job.list.bounds()), view, aspect),
                                     {o.width, o.height, o.samples}));
  for (size_t i = 0; i < jobs.size(); ++i) {
    render::writePng(images[i], jobs[i].path);
    std::printf("wrote %s (%dx%d, %s camera)\n", jobs[i].path.c_str(), o.width, o.height, o.camera.c_str());
  }
}

}  // namespace

void addSnapshotCommand(CLI::App& root) {
  auto options = std::make_shared<SnapshotOptions>();
  CLI::App* cmd = root.add_subcommand("snapshot", "Render pictures headless (OSMesa) to PNG files");
  cmd->add_option("--scene", options->scene, "scene file (settle.scene/1); writes OUT/scene.png");
  cmd->add_option("--out", options->out, "output folder (with --scene) or PNG file (with --object)")->required();
  cmd->add_option("--object", options->object, "quick look: an object mesh file");
  cmd->add_option("--area", options->area, "quick look: an area mesh file");
  cmd->add_option("--pose", options->pose, "quick look: the object's pose, 16 comma-separated numbers, row-major");
  cmd->add_option("--scale", options->scale, "quick look: multiply file coordinates by this (0.01 for cm)");
  cmd->add_option("--up", options->up, "quick look: the files' up axis, x, y or z");
  cmd->add_option("--grasps", options->grasps, "quick look: a grasp result (settle.grasps/1) to draw from");
  cmd->add_option("--grasp", options->grasp, "quick look: which grasp of --grasps (rank, from 0)")
      ->check(nonNegativeNumber());
  cmd->add_option("--placements", options->placements,
                  "with --scene: a placement result (settle.placements/1, or settle validate --out's) to draw from; "
                  "writes OUT/placement_K.png and OUT/placement_K_close.png");
  cmd->add_option("--placement", options->placement, "with --placements: which placement (rank, from 0)")
      ->check(nonNegativeNumber());
  cmd->add_option("--trace", options->trace,
                  "a trace (settle.trace/1) to draw a node of: a placement trace on its area (--scene, or --object "
                  "with --area), a grasp trace around its object");
  cmd->add_option("--node", options->node,
                  "with --trace: which node (its id); writes OUT/node_ID.png with --scene, else the --out PNG")
      ->check(nonNegativeNumber());
  cmd->add_flag("--path", options->path,
                "with --trace: every node from the node's root down to it, OUT/node_ID.png each (--out a folder)");
  cmd->add_flag(
      "--before", options->before,
      "with --trace: what each node's step moved (the object, the hand's links), faint, where the step began");
  cmd->add_option("--gripper", options->gripper,
                  "the gripper URDF of --grasps or a grasp --trace (default: the one the file names)");
  cmd->add_option("--hand", options->hand,
                  "the hand file of that gripper (default: beside the URDF, else the bundled one for its robot)");
  cmd->add_option("--width", options->width, "image width in pixels")->check(CLI::Range(1, 8192));
  cmd->add_option("--height", options->height, "image height in pixels")->check(CLI::Range(1, 8192));
  cmd->add_option("--camera", options->camera, "iso, front, side, top or fit");
  cmd->add_option("--context", options->context, "OpenGL context: osmesa (headless) or glfw (needs a display)");
  cmd->add_option("--samples", options->samples, "multisampling (0 for none)")->check(CLI::Range(0, 16));
  cmd->add_option("--friction-cones", options->friction_cones,
                  "draw each contact's friction cone of this coefficient (0.2: the grasp quality's), 8 edges")
      ->check(positiveNumber());
  cmd->callback([options] { runSnapshot(*options); });
}

}  // namespace settle::app
