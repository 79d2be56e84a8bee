// settle grasp: plan power grasps of an object with a multi-finger gripper, alone or standing in a scene.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "commands/backend_choice.h"
#include "commands/cli_checks.h"
#include "commands/commands.h"
#include "commands/common.h"
#include "commands/grasp_pictures.h"
#include "commands/placement_pictures.h"
#include "settle/error.h"
#include "settle/grasp.h"
#include "settle/io/atomic_write.h"
#include "settle/io/grasps_io.h"
#include "settle/io/gripper_io.h"
#include "settle/io/mesh_io.h"
#include "settle/io/results_io.h"
#include "settle/io/scene.h"
#include "settle/placement.h"
#include "settle/simplify.h"

namespace settle::app {
namespace {

namespace fs = std::filesystem;

void graspProgress(int done, int all) { progressBar("grasping", "steps", done, all); }

struct GraspOptions {
  std::string scene, object, gripper, hand, area, object_pose;
  std::string out, trace, snapshot, backend = "auto", presets, com = "volume";
  double scale = 1.0;
  std::string up = "z";
  int triangles = 1000, turns = 1, max_turns = GraspParams{}.max_turns, top = 10, max_candidates = 0, base_steps = 4;
  double friction = 0.2, min_weight = GraspParams{}.min_weight;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

void printSummary(const GraspResult& r) {
  std::printf("\n  %-28s %s\n", "object", r.object.c_str());
  std::printf("  %-28s %s\n", "gripper", r.gripper.c_str());
  std::printf("  %-28s %d\n", "approach candidates", r.candidates);
  std::printf("  %-28s %d\n", "base on the object", r.base_reached);
  std::printf("  %-28s %zu hand translations, %zu hand and finger rotations (%zu, %zu link queries)\n", "motions",
              r.timing.hand_translations, r.timing.hand_rotations, r.timing.translations, r.timing.rotations);
  std::printf("  %-28s %d (%d rejected as weak%s)\n", "force-closure grasps", r.force_closure, r.weak,
              r.behind > 0 ? (", " + std::to_string(r.behind) + " touching the surface from behind").c_str() : "");
  if (r.passes > 1)
    std::printf("  %-28s %d per patch (%d passes: fewer than the grasps asked for with fewer turns)\n", "turns",
                r.turns, r.passes);
  std::printf("  %-28s %.1f ms (quality %.1f ms)\n\n", "time", r.timing.total_ms, r.timing.quality_ms);
  if (r.grasps.empty()) return;
  std::printf("  %4s  %9s  %9s  %7s  %8s  %9s  %5s  %s\n", "rank", "epsilon", "volume", "weight", "contacts",
              "candidate", "node", "preset");
  for (const Grasp& g : r.grasps)
    std::printf("  %4d  %9.5f  %9.3g  %7.3f  %8zu  %9d  %5d  %s\n", g.rank, g.quality.epsilon, g.quality.volume,
                g.quality.weight, g.contacts.size(), g.candidate, g.trace_node, g.preset.c_str());
}

GraspResult runGrasp(GraspOptions o) {
  Mesh object;
  std::optional<Mesh> obstacle;
  Pose world = Pose::Identity();  // where the object stands: the pictures show it there
  std::string area_file = o.area;
  if (!o.scene.empty()) {
    if (!o.object.empty() || !o.area.empty()) throw Error("grasp: give --scene or --object [--area], not both");
    const Scene scene = loadScene(o.scene);
    object = loadSceneMesh(scene, scene.object, "object");
    o.object = scene.object.resolved;
    if (scene.area) area_file = scene.area->resolved;
    // the object stands where the scene puts it; plan in its frame, the area an obstacle there
    world = scene.object.pose;
    if (scene.area)
      obstacle = transformed(loadSceneMesh(scene, *scene.area, "area"), world.inverse() * scene.area->pose);
    gripperFromScene(scene, o.gripper, o.hand);
  } else {
    if (o.object.empty()) throw Error("grasp: give --object (or --scene)");
    object = loadMesh(o.object, {o.scale, o.up[0]});
    if (!o.area.empty()) {
      if (!o.object_pose.empty()) world = parsePose(o.object_pose, "--object-pose");
      obstacle = transformed(loadMesh(o.area, {o.scale, o.up[0]}), world.inverse());
    } else if (!o.object_pose.empty()) {
      throw Error("--object-pose: only with --area (where the object stands on it)");
    }
  }
  if (o.gripper.empty()) o.gripper = defaultGripper();
  const Gripper gripper = openGripper(o.gripper, o.hand);
  if (o.triangles > 0) object = simplifyMesh(object, o.triangles);
  if (!object.stats.watertight)
    std::fprintf(stderr, "settle: warning: %s is not watertight (%zu open edges): a scan; planning goes on\n",
                 o.object.c_str(), object.stats.open_edges);

  GraspParams p;
  p.turns = o.turns;
  p.max_turns = o.max_turns;
  p.top = o.top;
  p.max_candidates = o.max_candidates;
  p.base_steps = o.base_steps;
  p.friction = o.friction;
  p.min_weight = o.min_weight;
  p.presets = splitList(o.presets);
  p.com = parseCentreOfMass(o.com);
  requireOutputs(o.out, o.trace, o.snapshot, {o.scene, o.object, area_file, o.gripper, o.hand});
  BackendOptions bo;
  bo.tolerance = defaultTolerance(object, object);
  auto backend = makeBackend(o.backend, bo);
  Trace trace;
  GraspResult r = planGrasps(object, gripper, p, *backend, &trace, {obstacle ? &*obstacle : nullptr}, graspProgress);
  r.object = o.object;
  r.gripper = trace.gripper = o.gripper;
  r.hand = trace.hand = gripper.hand.source;
  r.device = backendDevice(*backend);
  printSummary(r);
  if (r.grasps.empty()) {
    // the trace says why every tree failed: keep it for debugging, but write no result
    if (!o.trace.empty()) writeTrace(trace, o.trace), std::printf("  wrote %s\n", o.trace.c_str());
    throw Error("no force-closure grasp found (" + std::to_string(r.candidates) + " approach candidates tried)");
  }
  if (!o.out.empty()) writeGrasps(r, o.out), std::printf("  wrote %s\n", o.out.c_str());
  if (!o.trace.empty()) writeTrace(trace, o.trace), std::printf("  wrote %s\n", o.trace.c_str());
  if (!o.snapshot.empty()) {
    const auto files =
        writeGraspPictures(object, obstacle ? &*obstacle : nullptr, gripper, r, &trace, o.snapshot, o.top, world);
    std::printf("  wrote %zu pictures to %s\n", files.size(), o.snapshot.c_str());
  }
  return r;
}

struct PlanOptions {
  std::string scene, out_dir = "settle-out", backend = "auto", gripper, hand;
  int orientations = 6;
  int top = 10;                 // placements kept, and tried in turn
  int grasp_top = 10;           // grasps kept
  std::set<std::string> given;  // options given on the command line: a scene's "planner" values do not replace them
};

// The scene with the object where it was placed: `pose` maps the loaded object into the world. The gripper's paths
// become absolute, so the file can live in another folder.
Scene placedScene(Scene scene, const Pose& pose, const std::string& urdf, const std::string& hand) {
  scene.object.pose = pose;
  nlohmann::json gripper = {{"urdf", fs::absolute(urdf).lexically_normal().string()}};
  if (!hand.empty()) gripper["hand"] = fs::absolute(hand).lexically_normal().string();
  scene.gripper_json = gripper.dump();
  return scene;
}

// settle plan: place the object, then grasp it where it stands, the area an obstacle: at the best placement, or the
// next where the area leaves the hand no grasp. Writes what settle place and settle grasp would, and
// placed_scene.json: the scene with the object where it was grasped.
void runPlan(const PlanOptions& o) {
  const Scene scene = loadScene(o.scene);
  requireCreatableFolder(o.out_dir);
  if (!scene.area) throw Error(o.scene + ": area: plan needs an area to place the object on");
  const Mesh full = loadSceneMesh(scene, scene.object, "object");
  const Mesh object = simplifyMesh(full, 1000);
  const Mesh area = transformed(loadSceneMesh(scene, *scene.area, "area"), scene.area->pose);
  GraspOptions go;
  go.gripper = o.gripper, go.hand = o.hand;  // the command line's first, then the scene's
  gripperFromScene(scene, go.gripper, go.hand);
  if (go.gripper.empty()) go.gripper = defaultGripper();
  const Gripper gripper = openGripper(go.gripper, go.hand);
  GraspParams gp;
  gp.top = o.grasp_top;

  PlacementParams pp;
  pp.gravity = scene.gravity;
  pp.orientations = o.orientations;
  pp.top = o.top;
  pp.com = CentreOfMass::VolumeCentroid;
  pp = scene.placement.over(pp, o.given);
  BackendOptions bo;
  bo.tolerance = defaultTolerance(object, area);
  auto backend = makeBackend(o.backend, bo);
  Trace placement_trace;
  PlacementResult placed = planPlacements(object, area, pp, *backend, &placement_trace, scene.object.pose);
  placed.object = scene.object.resolved;
  placed.area = scene.area->resolved;
  placed.device = backendDevice(*backend);
  printPlacementSummary(placed);
  if (placed.placements.empty()) throw Error(o.scene + ": no stable placement found");

  // grasp the object where it stands, at the best placement first; where the area leaves the hand no grasp (a
  // corner, a wall), at the next one
  auto grasp_backend = makeBackend(o.backend, {defaultTolerance(object, object), 0});
  struct Attempt {
    size_t placement = 0;
    Mesh obstacle;  // the area in the object's frame
    Trace trace;
    GraspResult result;
  };
  std::optional<Attempt> first, found;
  for (size_t k = 0; k < placed.placements.size() && !found; ++k) {
    const Placement& at = placed.placements[k];
    Attempt a{k, transformed(area, at.pose.inverse()), {}, {}};
    a.result = planGrasps(object, gripper, gp, *grasp_backend, &a.trace, {&a.obstacle}, graspProgress);
    std::printf("  placement %zu (quality %.3f at %.3f %.3f %.3f): %d force-closure grasps\n", k, at.quality,
                at.pose.translation().x(), at.pose.translation().y(), at.pose.translation().z(),
                a.result.force_closure);
    if (!a.result.grasps.empty())
      found = std::move(a);
    else if (!first)
      first = std::move(a);
  }
  Attempt& attempt = found ? *found : *first;  // none anywhere: the files tell of the best placement's try
  const size_t k = attempt.placement;
  const Mesh& obstacle = attempt.obstacle;
  Trace& grasp_trace = attempt.trace;
  GraspResult& grasped = attempt.result;
  const Placement& stands = placed.placements[k];
  grasped.object = scene.object.resolved;
  grasped.gripper = grasp_trace.gripper = go.gripper;
  grasped.hand = grasp_trace.hand = gripper.hand.source;
  grasped.device = backendDevice(*grasp_backend);
  printSummary(grasped);
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (!fs::is_directory(o.out_dir)) throw Error(o.out_dir + ": cannot create the output folder");
  const fs::path dir(o.out_dir);
  // the placement's files first: they stand whether or not a grasp is found
  writePlacements(placed, (dir / "placements.json").string());
  writeTrace(placement_trace, (dir / "trace.json").string());
  writeScene(placedScene(scene, stands.pose, go.gripper, go.hand), (dir / "placed_scene.json").string());
  writeTrace(grasp_trace, (dir / "grasp_trace.json").string());
  size_t pictures =
      writePlacementPictures(object, area, placed, placement_trace, (dir / "pictures").string(), 3).size();
  if (grasped.grasps.empty())
    throw Error("no force-closure grasp of the object at any of its " + std::to_string(placed.placements.size()) +
                " placements (placed_scene.json and grasp_trace.json tell of the best one)");
  writeGrasps(grasped, (dir / "grasps.json").string());
  // the grasps drawn in the world: the object where it stands, the area around it
  pictures += writeGraspPictures(object, &obstacle, gripper, grasped, &grasp_trace, (dir / "grasp_pictures").string(),
                                 5, stands.pose)
                  .size();
  std::printf(
      "  grasped at placement %zu; wrote placements.json, trace.json, placed_scene.json (the object at that "
      "placement), grasps.json, grasp_trace.json and %zu pictures to %s\n",
      k, pictures, o.out_dir.c_str());
}

}  // namespace

GraspResult runDemoGrasps(const std::string& scene_path, const std::string& out_dir) {
  const Scene scene = loadScene(scene_path);
  GraspOptions o;
  o.object = scene.object.resolved;
  o.scale = scene.object.load.scale;
  o.up = std::string(1, scene.object.load.up);
  gripperFromScene(scene, o.gripper, o.hand);
  o.top = 5;
  o.out = (fs::path(out_dir) / "grasps.json").string();
  o.trace = (fs::path(out_dir) / "grasp_trace.json").string();
  o.snapshot = (fs::path(out_dir) / "grasp_pictures").string();
  return runGrasp(o);
}

void addPlanCommand(CLI::App& root) {
  auto o = std::make_shared<PlanOptions>();
  auto* cmd = root.add_subcommand("plan", "place the object, then grasp it where it stands (the area an obstacle)");
  cmd->add_option("--scene", o->scene, "scene file (settle.scene/1) with an object, an area and optionally a gripper")
      ->required();
  cmd->add_option("--out-dir", o->out_dir, "where results and pictures go");
  cmd->add_option("--orientations", o->orientations, "extra initial orientations of the placement planner");
  cmd->add_option("--top", o->top, "placements to keep, and to grasp the object at in turn until one allows a grasp")
      ->check(positiveNumber());
  cmd->add_option("--grasp-top", o->grasp_top, "grasps to keep")->check(positiveNumber());
  cmd->add_option("--gripper", o->gripper, "gripper URDF (default: the scene's, else the bundled settle_hand)");
  cmd->add_option("--hand", o->hand,
                  "hand file (default: the scene's, else NAME.hand.json beside the URDF, else the bundled one for its "
                  "robot)");
  cmd->add_option("--backend", o->backend, "auto, cpu or cuda");
  cmd->callback([o, cmd] {
    o->given = givenOptions(*cmd);
    runPlan(*o);
  });
}

void addGraspCommand(CLI::App& root) {
  auto o = std::make_shared<GraspOptions>();
  auto* cmd = root.add_subcommand("grasp", "plan power grasps of an object with a multi-finger gripper");
  cmd->add_option("--scene", o->scene, "scene file (settle.scene/1): the object where it stands, the area an obstacle");
  cmd->add_option("--object", o->object, "object mesh");
  cmd->add_option("--gripper", o->gripper, "gripper URDF (default: the bundled settle_hand)");
  cmd->add_option(
      "--hand", o->hand,
      "hand file (settle.hand/1; default: NAME.hand.json beside the URDF, else the bundled one for its robot)");
  cmd->add_option("--area", o->area, "an area the object stands on: an obstacle for the hand");
  cmd->add_option("--object-pose", o->object_pose, "with --area: the object's pose on it, 16 numbers row-major");
  cmd->add_option("--scale", o->scale, "units of the mesh files (0.01 for cm)")->check(positiveNumber());
  cmd->add_option("--up", o->up, "up axis of the mesh files")->check(CLI::IsMember({"x", "y", "z"}));
  cmd->add_option("--triangles", o->triangles, "simplify the object to this many triangles first (0: as it is)")
      ->check(triangleTarget(true));
  cmd->add_option("--presets", o->presets, "positioning presets to try, comma-separated (default: all the hand's)");
  // past a degree apart the turns only multiply the time (and the trace's memory)
  cmd->add_option("--turns", o->turns, "approaches per surface patch, turned about the approach axis (1 to 360)")
      ->check(CLI::Range(1, 360));
  cmd->add_option("--max-turns", o->max_turns,
                  "with fewer than --top grasps, plan again with twice the turns, up to this many (1: one pass)")
      ->check(CLI::Range(1, 360));
  cmd->add_option("--base-steps", o->base_steps, "base rotations after the approach, at most")
      ->check(nonNegativeNumber());
  cmd->add_option("--max-candidates", o->max_candidates, "approach candidates, largest patches first (0: all)")
      ->check(nonNegativeNumber());
  cmd->add_option("--friction", o->friction, "Coulomb friction of the grasp quality")->check(nonNegativeNumber());
  cmd->add_option("--min-weight", o->min_weight,
                  "reject grasps that carry the object's weight only under a squeeze above 1/W weights (0: keep all)")
      ->check(nonNegativeNumber());
  cmd->add_option("--com", o->com, "torque origin: volume (default), surface or vertex centroid");
  cmd->add_option("--top", o->top, "grasps to keep")->check(positiveNumber());
  cmd->add_option("--backend", o->backend, "auto, cpu or cuda");
  cmd->add_option("--out", o->out, "write the result (settle.grasps/1)");
  cmd->add_option("--trace", o->trace, "write the trace (settle.trace/1)");
  cmd->add_option("--snapshot", o->snapshot, "render the top grasps and the best one's steps into this folder");
  cmd->callback([o] { runGrasp(*o); });
}

}  // namespace settle::app
