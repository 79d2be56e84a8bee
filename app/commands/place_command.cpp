// settle place: plan placements of an object on an area; settle demo: the same on the bundled default scene.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "commands/backend_choice.h"
#include "commands/cli_checks.h"
#include "commands/commands.h"
#include "commands/common.h"
#include "commands/demo_report.h"
#include "commands/placement_pictures.h"
#include "settle/error.h"
#include "settle/io/atomic_write.h"
#include "settle/io/mesh_io.h"
#include "settle/io/results_io.h"
#include "settle/io/scene.h"
#include "settle/simplify.h"
#include "viewer/viewer_app.h"
#include "viewer/viewer_document.h"

namespace settle::app {
namespace {

namespace fs = std::filesystem;

void placeProgress(int done, int all) { progressBar("planning", "trees", done, all); }

struct PlaceOptions {
  std::string scene, object, area, object_pose, gravity;
  std::string out, trace, snapshot;
  std::string backend = "auto", com = "vertex";
  double spacing = 0.09, friction = 0.5, tipping = 3.0, support = 0.001;
  bool balance = PlacementParams{}.balance;
  int depth = 5, orientations = 0, top = 10;
  int triangles = 1000, area_triangles = 0;
  double scale = 1.0;
  std::string up = "z";
  std::set<std::string> given;  // options given on the command line, by the scene's "planner" names: they win
};

std::unique_ptr<QueryBackend> makeBackend(const std::string& name, const Mesh& a, const Mesh& b) {
  BackendOptions o;
  o.tolerance = defaultTolerance(a, b);
  return app::makeBackend(name, o);
}

// The end of the longest path over all trees (the first such): where a run without a stable placement got furthest.
int deepestNode(const Trace& trace) {
  int best = 0;
  for (const TraceNode& n : trace.nodes)
    if (n.depth > trace.nodes[best].depth) best = n.id;
  return best;
}

// No stable placement: the trace (and pictures of its longest path) to debug by, no result file, and an error.
[[noreturn]] void failWithTrace(const PlaceOptions& o, const Mesh& object, const Mesh& area, const PlacementResult& r,
                                const Trace& trace) {
  if (!o.trace.empty()) writeTrace(trace, o.trace), std::printf("  wrote %s\n", o.trace.c_str());
  if (!o.snapshot.empty() && !trace.nodes.empty()) {
    PlacementResult longest = r;  // the pictures of the best tree, here the longest path: top 0, one placement
    longest.placements.assign(1, Placement{});
    longest.placements[0].trace_node = deepestNode(trace);
    const auto files = writePlacementPictures(object, area, longest, trace, o.snapshot, 0);
    std::printf("  wrote %zu pictures of the longest path to %s\n", files.size(), o.snapshot.c_str());
  }
  throw Error("no stable placement found (" + std::to_string(r.timing.nodes) + " nodes tried); " +
              (o.trace.empty() ? std::string("--trace T.json writes every step") : "the trace is in " + o.trace) +
              (o.out.empty() ? "" : "; " + o.out + " not written"));
}

// Loads, plans, and writes what was asked for. Bad input writes nothing; a run that finds no stable placement writes
// only the trace, to debug it by, and fails.
PlacementResult runPlace(PlaceOptions o) {
  Mesh object, area;
  Pose object_pose = Pose::Identity();
  PlacementParams p;
  ScenePlacement scene_placement;  // what a scene's "planner" object sets
  if (!o.scene.empty()) {
    if (!o.object.empty() || !o.area.empty()) throw Error("place: give --scene or --object/--area, not both");
    const Scene scene = loadScene(o.scene);
    if (!scene.area) throw Error(o.scene + ": area: a placement scene needs an area");
    object = loadSceneMesh(scene, scene.object, "object");
    area = transformed(loadSceneMesh(scene, *scene.area, "area"), scene.area->pose);
    object_pose = scene.object.pose;
    p.gravity = scene.gravity;
    scene_placement = scene.placement;
    o.object = scene.object.resolved;
    o.area = scene.area->resolved;
  } else {
    if (o.object.empty() || o.area.empty()) throw Error("place: give --object and --area (or --scene)");
    object = loadMesh(o.object, {o.scale, o.up[0]});
    area = loadMesh(o.area, {o.scale, o.up[0]});
  }
  if (!o.object_pose.empty()) object_pose = parsePose(o.object_pose, "--object-pose");
  if (!o.gravity.empty()) p.gravity = parseVec3(o.gravity, "--gravity");
  if (o.triangles > 0) object = simplifyMesh(object, o.triangles);
  if (o.area_triangles > 0) area = simplifyMesh(area, o.area_triangles);
  if (!object.stats.watertight)
    std::fprintf(stderr, "settle: warning: %s is not watertight (%zu open edges): a scan; planning goes on\n",
                 o.object.c_str(), object.stats.open_edges);
  p.spacing = o.spacing;
  p.depth = o.depth;
  p.orientations = o.orientations;
  p.top = o.top;
  p.friction = o.friction;
  p.tipping_angle = o.tipping;
  p.support = o.support;
  p.balance = o.balance;
  p.com = parseCentreOfMass(o.com);
  p = scene_placement.over(p, o.given);
  requireOutputs(o.out, o.trace, o.snapshot, {o.scene, o.object, o.area});
  auto backend = makeBackend(o.backend, object, area);
  Trace trace;
  PlacementResult r = planPlacements(object, area, p, *backend, &trace, object_pose, placeProgress);
  r.object = o.object;
  r.area = o.area;
  r.device = backendDevice(*backend);
  printPlacementSummary(r);
  if (r.placements.empty()) failWithTrace(o, object, area, r, trace);
  if (!o.out.empty()) writePlacements(r, o.out), std::printf("  wrote %s\n", o.out.c_str());
  if (!o.trace.empty()) writeTrace(trace, o.trace), std::printf("  wrote %s\n", o.trace.c_str());
  if (!o.snapshot.empty()) {
    const auto files = writePlacementPictures(object, area, r, trace, o.snapshot, o.top);
    std::printf("  wrote %zu pictures to %s\n", files.size(), o.snapshot.c_str());
  }
  return r;
}

struct DemoOptions {
  std::string scene, out_dir = "settle-out";
  bool view = false;
};

void addPlaceOptions(CLI::App* cmd, PlaceOptions& o) {
  cmd->add_option("--gravity", o.gravity, "x,y,z direction of gravity (default from the scene, else 0,0,-1)");
  cmd->add_option("--spacing", o.spacing, "distance between initial positions (m)")->check(positiveNumber());
  cmd->add_option("--depth", o.depth, "largest tree depth");
  cmd->add_option("--orientations", o.orientations, "extra initial orientations (faces down, turns about gravity)");
  cmd->add_option("--object-pose", o.object_pose, "the object's given orientation, 16 numbers row-major");
  cmd->add_option("--triangles", o.triangles, "simplify the object to this many triangles first (0: as it is)")
      ->check(triangleTarget(true));
  cmd->add_option("--area-triangles", o.area_triangles, "simplify the area first (0: as it is)")
      ->check(triangleTarget(true));
  cmd->add_option("--top", o.top, "placements to keep")->check(positiveNumber());
  cmd->add_option("--com", o.com, "centre of mass: vertex (mean of vertices, the paper's), surface or volume");
  cmd->add_option("--friction", o.friction, "support planes steeper than atan(friction) do not hold");
  cmd->add_flag("--balance,!--no-balance", o.balance,
                "every stable pose must also be in static equilibrium with friction (--friction) under the tipping "
                "angle's tilts (the default; --no-balance: only poses on wires, posts or rims that the plane "
                "heuristic rejects)");
  cmd->add_option("--support", o.support, "surfaces this share of the object's size apart count as supporting");
  cmd->add_option("--tipping-angle", o.tipping,
                  "degrees it must tilt before it tips over its support to count as stable");
  cmd->add_option("--backend", o.backend, "auto (the CPU: faster than the CUDA backend so far), cpu or cuda");
  cmd->add_option("--out", o.out, "write the result (settle.placements/1)");
  cmd->add_option("--trace", o.trace, "write the trace (settle.trace/1)");
  cmd->add_option("--snapshot", o.snapshot, "render the top placements and the best one's tree into this folder");
}

}  // namespace

void printPlacementSummary(const PlacementResult& r) {
  std::printf("\n  %-28s %s\n", "object", r.object.c_str());
  std::printf("  %-28s %s\n", "area", r.area.c_str());
  std::printf("  %-28s %d\n", "initial positions", r.initial_positions);
  std::printf("  %-28s %zu (%zu translations, %zu rotations, %zu contact computations)\n", "tree nodes", r.timing.nodes,
              r.timing.translations, r.timing.rotations, r.timing.contact_queries);
  std::printf("  %-28s %d\n", "stable poses found", r.stable_count);
  std::printf("  %-28s %zu\n", "placements kept (distinct)", r.placements.size());
  std::printf("  %-28s %.3f\n", "best quality", r.placements.empty() ? 0.0 : r.placements[0].quality);
  if (r.timing.first_stable_ms < 0)
    std::printf("  %-28s %.1f ms (none stable)\n\n", "time", r.timing.total_ms);
  else
    std::printf("  %-28s %.1f ms (first stable after %.1f ms)\n\n", "time", r.timing.total_ms,
                r.timing.first_stable_ms);
  if (r.placements.empty()) return;
  // tip: the least tipping angle over the whole support; level: over the support on faces of the area (degrees)
  std::printf("  %4s  %7s  %8s  %5s  %5s  %5s  %8s  %s\n", "rank", "quality", "contacts", "tip", "level", "tree",
              "node", "position (m)");
  for (const Placement& p : r.placements)
    std::printf("  %4d  %7.3f  %8zu  %5.1f  %5.1f  %5d  %8d  %.3f %.3f %.3f%s\n", p.rank, p.quality, p.contacts.size(),
                p.margin * 180 / M_PI, p.level_margin * 180 / M_PI, p.initial_position, p.trace_node,
                p.pose.translation().x(), p.pose.translation().y(), p.pose.translation().z(),
                p.leaning ? "  leaning" : "");
}

void addPlaceCommand(CLI::App& root) {
  auto o = std::make_shared<PlaceOptions>();
  auto* cmd = root.add_subcommand("place", "plan stable placements of an object on a placement area");
  cmd->add_option("--scene", o->scene, "scene file (settle.scene/1)");
  cmd->add_option("--object", o->object, "object mesh");
  cmd->add_option("--area", o->area, "placement area mesh");
  cmd->add_option("--scale", o->scale, "units of both mesh files (0.01 for cm)")->check(positiveNumber());
  cmd->add_option("--up", o->up, "up axis of both mesh files")->check(CLI::IsMember({"x", "y", "z"}));
  addPlaceOptions(cmd, *o);
  cmd->callback([o, cmd] {
    o->given = givenOptions(*cmd);
    runPlace(*o);
  });

  auto d = std::make_shared<DemoOptions>();
  auto* demo = root.add_subcommand(
      "demo", "plan placements and grasps on the bundled default scene; results and pictures go to ./settle-out/");
  demo->add_option("--out-dir", d->out_dir, "where results and pictures go");
  demo->add_option("--scene", d->scene, "scene to plan (default: the bundled one)");
  demo->add_flag("--view", d->view, "then open the placement trace in the viewer (settle view; needs a display)");
  demo->callback([d] {
    if (d->view) viewer::requireDisplay();  // before the planning, not after it
    PlaceOptions o;
    o.scene = d->scene.empty() ? std::string(SETTLE_ASSETS_DIR) + "/scenes/default.json" : d->scene;
    // the bundled scene's "planner" object sets what it needs (spacing, orientations, centre of mass)
    std::error_code ec;
    fs::create_directories(d->out_dir, ec);
    if (!fs::is_directory(d->out_dir)) throw Error(d->out_dir + ": cannot create the output folder");
    o.out = (fs::path(d->out_dir) / "placements.json").string();
    o.trace = (fs::path(d->out_dir) / "trace.json").string();
    o.snapshot = (fs::path(d->out_dir) / "pictures").string();
    o.top = 5;
    const PlacementResult placed = runPlace(o);
    std::printf("\n  grasps of the object with the bundled hand:\n");
    const GraspResult grasped = runDemoGrasps(o.scene, d->out_dir);
    const std::string report = (fs::path(d->out_dir) / "report.md").string();
    writeFileAtomically(demoReport(loadScene(o.scene), placed, grasped, d->out_dir), report);
    std::printf("\n  wrote %s: what was planned, the tables and the pictures, on one page\n", report.c_str());
    // where to look next: every step of both planners is in the traces
    const std::string out = d->out_dir;
    const std::string object = loadScene(o.scene).object.resolved;  // the grasps were planned with it alone
    std::printf(
        "\n  to look at any step, in a window: settle view %s --trace %s/trace.json\n"
        "                                  settle view %s --trace %s/grasp_trace.json\n"
        "  as text: settle trace info %s/trace.json [--node N]; a picture:\n"
        "  settle snapshot --scene %s --trace %s/trace.json --node N --out DIR\n",
        o.scene.c_str(), out.c_str(), object.c_str(), out.c_str(), out.c_str(), o.scene.c_str(), out.c_str());
    if (d->view) {
      viewer::ViewerInputs inputs;
      inputs.files = {o.scene};
      inputs.trace = o.trace;
      viewer::ViewerDocument doc(inputs);
      viewer::ViewerOptions view;
      view.node = readPlacements(o.out).placements.front().trace_node;  // the best placement (plan found one)
      viewer::runViewer(doc, view);
    }
  });
}

}  // namespace settle::app
