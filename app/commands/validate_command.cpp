// settle validate: an independent physics check of planned placements and grasps in Bullet. A placement's object is
// released at its planned pose (physics/bullet_check.h) and simulated under the scene's gravity; it held when it
// moved less than 1 cm and turned less than 5 degrees. A grasp's hand is held still at the planned joint angles and
// the object shaken by gravity in six directions in turn (physics/bullet_grasp.h); it held when the object moved
// less than 1 cm in all six. Prints a table and the share that held; exits 0 whenever it ran. With --out V.json the
// placements checked are written again (settle.placements/1) where the engine left them, each with a "validation" key
// (planned pose, moved, turned, held), so settle snapshot --placements V.json draws what gave way.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "commands/cli_checks.h"
#include "commands/commands.h"
#include "commands/common.h"
#include "physics/bullet_check.h"
#include "physics/bullet_grasp.h"
#include "physics/forked_runs.h"
#include "physics/ode_check.h"
#include "settle/asset_gripper.h"
#include "settle/error.h"
#include "settle/io/atomic_write.h"
#include "settle/io/grasps_io.h"
#include "settle/io/gripper_io.h"
#include "settle/io/mesh_io.h"
#include "settle/io/results_io.h"
#include "settle/io/scene.h"
#include "settle/simplify.h"

namespace settle::app {
namespace {

namespace fs = std::filesystem;

struct ValidateOptions {
  std::string scene, result, grasps, out;
  std::string object, gripper, hand, up = "z";
  double scale = 1.0;
  int triangles = 1000;  // grasps: the object is simplified as settle grasp simplifies it
  int top = 10;          // 0: all
  int jobs = 0;          // processes side by side (0: one a core)
  double seconds = 1.0;
  double friction = physics::BulletParams{}.friction;  // placements; grasps: ShakeParams{}.friction unless given
  bool friction_given = false;
  double hz = physics::BulletParams{}.hz;
  int iterations = physics::BulletParams{}.solver_iterations;  // placements
  double margin = physics::ShakeParams{}.margin;               // grasps; placements: BulletParams{}.margin unless given
  bool margin_given = false;
  bool bullet_only_given = false;  // --iterations, --shape or --area-shape, which ODE has no use for
  double squeeze = physics::ShakeParams{}.squeeze;
  double grip = physics::ShakeParams{}.grip;
  std::string shape = "auto";
  std::string area_shape = "pieces";  // placements, Bullet
  bool area_shape_given = false;
  std::string engine = "bullet";  // placements: bullet, ode or both
};

void checkCommon(const ValidateOptions& o) {
  if (o.top < 0) throw Error("--top: must be 0 (all) or more");
  if (!(o.seconds > 0) || o.seconds > 600) throw Error("--seconds: must be positive (and at most 600)");
  if (!(o.friction >= 0)) throw Error("--friction: must not be negative");
}

// How many processes check n items side by side: --jobs, or one a core, and no more than there are items.
int processes(int jobs, size_t n) {
  const size_t k = jobs > 0 ? size_t(jobs) : std::max(1u, std::thread::hardware_concurrency());
  return int(std::min<size_t>(k, std::max<size_t>(n, 1)));
}

// --shape auto: tetrahedra inside a closed surface; an open one (a scan) has no inside for them to keep to (they give
// its sheet 4 mm of thickness on one side, where a finger wrapping its cut edge then "penetrates" it), so its
// triangles.
physics::ObjectShape objectShape(const std::string& option, const Mesh& collision) {
  if (option == "gimpact" || (option == "auto" && !collision.stats.watertight)) return physics::ObjectShape::GImpact;
  return physics::ObjectShape::Tetrahedra;
}
const char* shapeName(physics::ObjectShape s) { return s == physics::ObjectShape::GImpact ? "gimpact" : "tetrahedra"; }

// The checked placements where the engine left them: the pose and centre of mass moved, contacts and support hull
// dropped (they were the planned pose's), stable = held, and what happened under "validation". With both engines,
// where Bullet left them, and ODE's verdict under "validation"."ode".
void writeSettled(const std::string& path, PlacementResult result, const std::vector<physics::HoldResult>& holds,
                  const physics::BulletParams& params, double seconds, const std::string& engine,
                  const std::vector<physics::HoldResult>& ode_holds) {
  result.placements.resize(holds.size());
  std::vector<Pose> planned;
  for (size_t i = 0; i < holds.size(); ++i) {
    Placement& p = result.placements[i];
    planned.push_back(p.pose);
    p.com = holds[i].final_pose * (p.pose.inverse() * p.com);
    p.pose = holds[i].final_pose;
    p.contacts.clear();
    p.support_hull.clear();
    p.stable = holds[i].held;
  }
  nlohmann::json j = toJson(result);
  j["validation"] = {{"engine", engine},
                     {"seconds", seconds},
                     {"hz", params.hz},
                     {"friction", params.friction},
                     {"hold_distance_m", physics::kHoldDistance},
                     {"hold_angle_deg", physics::kHoldAngle * 180 / std::numbers::pi}};
  if (engine != "ode") {
    j["validation"]["solver_iterations"] = params.solver_iterations;
    j["validation"]["margin_m"] = params.margin;
    j["validation"]["area_shape"] = params.area_pieces ? "pieces" : "mesh";
    j["validation"]["object_shape"] = shapeName(params.shape);
  }
  for (size_t i = 0; i < holds.size(); ++i) {
    nlohmann::json pose = nlohmann::json::array();
    for (int r = 0; r < 4; ++r)
      pose.push_back({planned[i](r, 0), planned[i](r, 1), planned[i](r, 2), planned[i](r, 3)});
    j["placements"][i]["validation"] = {{"planned_pose", pose},
                                        {"moved_m", holds[i].moved},
                                        {"turned_deg", holds[i].turned * 180 / std::numbers::pi},
                                        {"held", holds[i].held}};
    if (i < ode_holds.size())
      j["placements"][i]["validation"]["ode"] = {{"moved_m", ode_holds[i].moved},
                                                 {"turned_deg", ode_holds[i].turned * 180 / std::numbers::pi},
                                                 {"held", ode_holds[i].held}};
  }
  writeFileAtomically(j.dump(1) + "\n", path);
}

void runValidatePlacements(const ValidateOptions& o) {
  if (o.scene.empty()) throw Error("validate --result: give the --scene the placements were planned for");
  if (!o.out.empty()) requireWritable(o.out);
  if (!o.object.empty() || !o.gripper.empty() || !o.hand.empty())
    throw Error("--object, --gripper, --hand: only with --grasps (placements take the object from --scene)");
  const Scene scene = loadScene(o.scene);
  if (!scene.area) throw Error(o.scene + ": area: missing (validate needs an area to put the object on)");
  requireNotInput(o.out, {o.scene, o.result, scene.object.resolved, scene.area->resolved});
  const PlacementResult result = readPlacements(o.result);
  const Mesh object = loadSceneMesh(scene, scene.object, "object");
  // placements map the loaded object into the scene's world, where settle place --scene planned them: the area at its
  // scene pose, gravity as the scene says
  const Mesh area = transformed(loadSceneMesh(scene, *scene.area, "area"), scene.area->pose);
  const Vec3 gravity = scene.gravity;
  if (result.gravity.norm() > 0 && result.gravity.normalized().dot(gravity) < std::cos(1e-3))
    std::fprintf(stderr, "settle: warning: %s was planned with gravity %.3g %.3g %.3g, the scene's is %.3g %.3g %.3g\n",
                 o.result.c_str(), result.gravity.x(), result.gravity.y(), result.gravity.z(), gravity.x(), gravity.y(),
                 gravity.z());

  physics::BulletParams params;
  params.friction = o.friction;
  params.hz = o.hz;
  params.solver_iterations = o.iterations;
  if (o.margin_given) params.margin = o.margin;
  params.shape = objectShape(o.shape, object);
  params.area_pieces = o.area_shape == "pieces";
  const bool use_bullet = o.engine != "ode", use_ode = o.engine != "bullet", both = use_bullet && use_ode;
  if (!use_bullet && (o.margin_given || o.bullet_only_given))
    throw Error("--margin, --iterations, --shape, --area-shape: Bullet's settings; not with --engine ode");
  std::unique_ptr<physics::BulletScene> bullet;
  std::unique_ptr<physics::OdeScene> ode_scene;
  physics::OdeParams ode_params;
  ode_params.friction = o.friction;
  ode_params.hz = o.hz;
  if (use_ode) ode_scene = std::make_unique<physics::OdeScene>(object, area, ode_params);
  if (use_bullet) bullet = std::make_unique<physics::BulletScene>(object, area, params);
  const size_t n = o.top == 0 ? result.placements.size() : std::min<size_t>(o.top, result.placements.size());
  const int jobs = processes(o.jobs, n);
  const double hold_cm = 100 * physics::kHoldDistance, hold_deg = physics::kHoldAngle * 180 / std::numbers::pi;
  const char* judges = both ? "Bullet and ODE" : use_bullet ? "Bullet" : "ODE";
  std::printf(
      "validating %zu of %zu placements in %s: released for %g s at %g Hz, friction %g, 1 kg; hold = moved < "
      "%g cm and turned < %g deg; %d process%s\n",
      n, result.placements.size(), judges, o.seconds, o.hz, o.friction, hold_cm, hold_deg, jobs, jobs == 1 ? "" : "es");
  if (use_bullet)
    std::printf("  Bullet: %d solver iterations, margin %g mm, the area as %s, the object shape %s%s\n",
                params.solver_iterations, 1000 * params.margin,
                params.area_pieces ? "tetrahedra where solid" : "a triangle mesh", shapeName(params.shape),
                object.stats.watertight ? "" : " (an open mesh)");
  if (use_ode) std::printf("  ODE: exact LCP steps, released %g mm up\n", 1000 * ode_params.lift);
  if (both)
    std::printf("%5s %9s %7s %9s %11s %6s %9s %11s %6s %5s\n", "rank", "quality", "stable", "moved cm", "turned deg",
                "Bullet", "moved cm", "turned deg", "ODE", "both");
  else
    std::printf("%5s %9s %7s %9s %11s %5s\n", "rank", "quality", "stable", "moved cm", "turned deg", "held");
  size_t held = 0, ode_held = 0, both_held = 0;
  std::vector<physics::HoldResult> holds, ode_holds;
  auto work = [&](size_t i) {
    const Pose& pose = result.placements[i].pose;
    std::vector<double> record;
    if (use_bullet) record = physics::toRecord(bullet->hold(pose, gravity, o.seconds));
    if (use_ode) {
      const std::vector<double> r = physics::toRecord(ode_scene->hold(pose, gravity, o.seconds));
      record.insert(record.end(), r.begin(), r.end());
    }
    return record;
  };
  auto done = [&](size_t i, const std::vector<double>& record) {
    const size_t k = physics::kHoldRecord;
    const physics::HoldResult first = physics::holdFromRecord({record.begin(), record.begin() + long(k)});
    const Placement& p = result.placements[i];
    holds.push_back(first);
    held += first.held;
    std::printf("%5d %9.4f %7s %9.3f %11.3f %*s", p.rank, p.quality, p.stable ? "yes" : "no", 100 * first.moved,
                first.turned * 180 / std::numbers::pi, both ? 6 : 5, first.held ? "yes" : "no");
    if (both) {
      const physics::HoldResult second = physics::holdFromRecord({record.begin() + long(k), record.end()});
      ode_holds.push_back(second);
      ode_held += second.held;
      both_held += first.held && second.held;
      std::printf(" %9.3f %11.3f %6s %5s", 100 * second.moved, second.turned * 180 / std::numbers::pi,
                  second.held ? "yes" : "no", first.held && second.held ? "yes" : "no");
    }
    std::printf("\n");
    std::fflush(stdout);
  };
  const size_t width = physics::kHoldRecord * (both ? 2 : 1);
  physics::runForked(n, jobs, width, work, done);
  auto share = [n](size_t k) { return 100.0 * double(k) / double(n); };
  if (n == 0)
    std::printf("held: no placements to check\n");
  else if (both)
    std::printf("held: Bullet %zu of %zu (%.0f%%), ODE %zu (%.0f%%), both %zu (%.0f%%)\n", held, n, share(held),
                ode_held, share(ode_held), both_held, share(both_held));
  else
    std::printf("held: %zu of %zu (%.0f%%)\n", held, n, share(held));
  if (!o.out.empty()) {
    writeSettled(o.out, result, holds, params, o.seconds, o.engine, ode_holds);
    std::printf("wrote %s (where %s left them)\n", o.out.c_str(), use_bullet ? "Bullet" : "ODE");
  }
}

// Grasps: the hand held still at the planned joints, the object shaken by gravity along +-x, +-y, +-z in turn.
void runValidateGrasps(ValidateOptions o) {
  if (!o.out.empty()) throw Error("validate --out: only with --result (placements)");
  if (o.engine != "bullet")
    throw Error("validate --engine " + o.engine + ": only with --result (grasps are shaken in Bullet)");
  if (o.area_shape_given) throw Error("validate --area-shape: only with --result (grasps are shaken without the area)");
  const GraspResult result = readGrasps(o.grasps);
  Mesh object;
  std::string object_file;
  if (!o.scene.empty()) {
    if (!o.object.empty()) throw Error("validate --grasps: give --scene or --object, not both");
    const Scene scene = loadScene(o.scene);
    object = loadSceneMesh(scene, scene.object, "object");
    object_file = scene.object.resolved;
    gripperFromScene(scene, o.gripper, o.hand);
  } else {
    if (o.object.empty())
      throw Error("validate --grasps: give --object (or --scene): the object " + o.grasps + " was planned for (" +
                  result.object + ")");
    object = loadMesh(o.object, {o.scale, o.up[0]});
    object_file = o.object;
  }
  if (!result.object.empty() && fs::path(result.object).filename() != fs::path(object_file).filename())
    std::fprintf(stderr, "settle: warning: %s was planned for %s, validating with %s\n", o.grasps.c_str(),
                 result.object.c_str(), object_file.c_str());
  // the gripper given, else the one the file was planned with, else settle grasp's default
  const std::string urdf = !o.gripper.empty() ? o.gripper : result.gripper;
  Gripper gripper;
  if (!urdf.empty())
    gripper = chooseGripper(o.gripper, o.hand, result.gripper, result.hand, nullptr);
  else if (!o.hand.empty())
    gripper = openGripper(defaultGripper(), o.hand);
  else {
    gripper = makeSettleHand();  // what assets/grippers/settle_hand/ holds
    gripper.source = defaultGripper();
  }
  const std::string gripper_name = urdf.empty() ? "the bundled " + gripper.name : urdf;
  // the grasps' base poses are in the frame of the mesh they were planned on: the simplified one, as settle grasp
  // simplifies it (mass properties from the full mesh)
  const Mesh collision = o.triangles > 0 ? simplifyMesh(object, size_t(o.triangles)) : object;

  const size_t n = o.top == 0 ? result.grasps.size() : std::min<size_t>(size_t(o.top), result.grasps.size());
  // every grasp's joints and base first: a grasps file for another gripper is one error, before any table
  std::vector<JointValues> values(n);
  for (size_t i = 0; i < n; ++i) values[i] = graspJointValues(o.grasps, result, i, gripper, gripper_name);

  physics::ShakeParams params;
  if (o.friction_given) params.friction = o.friction;
  params.seconds = o.seconds;
  params.hz = o.hz;
  params.margin = o.margin;
  params.squeeze = o.squeeze;
  params.grip = o.grip;
  params.shape = objectShape(o.shape, collision);
  physics::GraspShake shake(object, collision, gripper, params);
  const int jobs = processes(o.jobs, n);
  std::printf(
      "validating %zu of %zu grasps in Bullet: the hand still at the planned joints, the object (1 kg) pulled "
      "by gravity along +x -x +y -y +z -z in turn, %g s each at %g Hz, friction %g, grip %g N; held = "
      "moved < %g cm in all six; object shape %s%s; %d process%s\n",
      n, result.grasps.size(), params.seconds, params.hz, params.friction, params.grip,
      100 * physics::kShakeHoldDistance, shapeName(params.shape), collision.stats.watertight ? "" : " (an open mesh)",
      jobs, jobs == 1 ? "" : "es");
  std::printf("%5s %9s %6s %9s  %s %6s %6s %5s\n", "rank", "epsilon", "worst", "moved cm",
              "    +x     -x     +y     -y     +z     -z", "links", "pen mm", "held");
  size_t held = 0;
  auto done = [&](size_t i, const std::vector<double>& record) {
    const Grasp& g = result.grasps[i];
    const physics::ShakeResult r = physics::shakeFromRecord(record);
    held += r.held;
    if (r.penetrating) {  // not simulated: a link starts inside the object
      std::printf("%5d %9.5f %6s %9s  %41s %6d %6.2f %5s  penetrating\n", g.rank, g.quality.epsilon, "-", "-", "-",
                  r.touching_links, 1000 * r.penetration, "no");
      return;
    }
    std::printf("%5d %9.5f %6s %9.3f ", g.rank, g.quality.epsilon, physics::shakeDirectionName(r.worst),
                100 * r.moved());
    for (const physics::ShakeRun& run : r.runs) std::printf(" %6.2f", 100 * run.moved);
    std::printf(" %6d %6.2f %5s%s\n", r.touching_links, 1000 * r.penetration, r.held ? "yes" : "no",
                r.ejected ? "  ejected" : "");
    std::fflush(stdout);
  };
  physics::runForked(
      n, jobs, physics::kShakeRecord,
      [&](size_t i) { return physics::toRecord(shake.shake(values[i], result.grasps[i].base_pose)); }, done);
  if (n == 0)
    std::printf("held: no grasps to check\n");
  else
    std::printf("held: %zu of %zu (%.0f%%)\n", held, n, 100.0 * double(held) / double(n));
}

void runValidate(const ValidateOptions& o) {
  checkCommon(o);
  if (o.result.empty() == o.grasps.empty())
    throw Error("validate: give exactly one of --result (placements) and --grasps");
  if (o.grasps.empty())
    runValidatePlacements(o);
  else
    runValidateGrasps(o);
}

}  // namespace

void addValidateCommand(CLI::App& root) {
  auto* cmd = root.add_subcommand("validate", "physics check of planned placements or grasps with Bullet");
  auto o = std::make_shared<ValidateOptions>();
  cmd->add_option("--result", o->result, "placements (settle.placements/1) to check");
  cmd->add_option("--grasps", o->grasps, "grasps (settle.grasps/1) to check: the shake test");
  cmd->add_option("--scene", o->scene,
                  "the scene the placements were planned for; with --grasps, the scene whose object (and gripper) "
                  "they were planned for");
  cmd->add_option("--object", o->object, "with --grasps: the object mesh they were planned for");
  cmd->add_option("--scale", o->scale, "with --object: units of the mesh file (0.01 for cm)")->check(positiveNumber());
  cmd->add_option("--up", o->up, "with --object: up axis of the mesh file")->check(CLI::IsMember({"x", "y", "z"}));
  cmd->add_option("--triangles", o->triangles,
                  "with --grasps: simplify the object to this many triangles, as settle grasp did (0: as it is)")
      ->capture_default_str()
      ->check(triangleTarget(true));
  cmd->add_option("--gripper", o->gripper, "with --grasps: gripper URDF (default: the bundled settle_hand)");
  cmd->add_option(
      "--hand", o->hand,
      "with --grasps: hand file (settle.hand/1; default: beside the URDF, else the bundled one for its robot)");
  cmd->add_option("--out", o->out,
                  "with --result: write the checked placements where the engine left them (settle.placements/1, with a "
                  "validation key each), for settle snapshot --placements");
  cmd->add_option("--top", o->top, "check the first K (0: all)")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "placements or grasps checked side by side in this many processes (0: one a core)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "simulated time after release (each direction, for grasps)")
      ->capture_default_str();
  auto* friction = cmd->add_option(
      "--friction", o->friction,
      "friction coefficient of both surfaces (default 0.6 for placements, wood or plastic on wood; 0.5 for grasps, "
      "rubber-padded fingers: the planner rates grasps with a cautious 0.2)");
  cmd->add_option("--hz", o->hz, "simulation steps a second")->check(CLI::Range(60.0, 10000.0))->capture_default_str();
  cmd->add_option("--engine", o->engine,
                  "with --result: the physics engine that judges: bullet, ode (a second, independent judge), or both "
                  "(each placement in each, and the share both hold)")
      ->check(CLI::IsMember({"bullet", "ode", "both"}))
      ->capture_default_str();
  auto* iterations = cmd->add_option("--iterations", o->iterations, "with --result: Bullet's solver iterations a step")
                         ->check(CLI::Range(1, 1000))
                         ->capture_default_str();
  cmd->add_option("--squeeze", o->squeeze,
                  "with --grasps: how far (metres) every link presses into the object at the planned pose, as a "
                  "hand commanded a little past contact does; the overlaps are springs that add up to --grip")
      ->check(CLI::Range(0.0, 0.005))
      ->capture_default_str();
  cmd->add_option("--grip", o->grip,
                  "with --grasps: newtons the hand squeezes with at the planned pose, all contacts together")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  auto* margin = cmd->add_option("--margin", o->margin,
                                 "Bullet's collision margin of each shape, metres (default 0.0001 for placements, "
                                 "released two margins up; 0.00015 for grasps, more than half the squeeze)")
                     ->check(CLI::Range(0.0, 0.005));
  auto* shape =
      cmd->add_option("--shape", o->shape,
                      "the object's collision shape: tetrahedra (one per triangle, inside the surface), gimpact (its "
                      "triangles, which miss contacts) or auto (tetrahedra for a closed mesh, gimpact for an open one; "
                      "the default)")
          ->check(CLI::IsMember({"auto", "tetrahedra", "gimpact"}));
  auto* area_shape =
      cmd->add_option("--area-shape", o->area_shape,
                      "with --result: the area's collision shape in Bullet: pieces (a tetrahedron a triangle, inside "
                      "the surface, where there is solid behind it; the default) or mesh (its triangles)")
          ->check(CLI::IsMember({"pieces", "mesh"}));
  cmd->callback([o, friction, margin, iterations, shape, area_shape] {
    o->friction_given = friction->count() > 0;
    o->margin_given = margin->count() > 0;
    o->area_shape_given = area_shape->count() > 0;
    o->bullet_only_given = iterations->count() > 0 || shape->count() > 0 || o->area_shape_given;
    runValidate(*o);
  });
}

}  // namespace settle::app
