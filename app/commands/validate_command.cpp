// settle validate: an independent physics check of planned placements. Each placement's object is released at its
// planned pose in Bullet (physics/bullet_check.h) and simulated under the scene's gravity; it held when it moved less
// than 1 cm and turned less than 5 degrees. Prints a table and the share that held; exits 0 whenever it ran.
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include <CLI/CLI.hpp>

#include "commands/commands.h"
#include "physics/bullet_check.h"
#include "settle/error.h"
#include "settle/io/results_io.h"
#include "settle/io/scene.h"

namespace settle::app {
namespace {

struct ValidateOptions {
  std::string scene, result;
  int top = 10;          // 0: all
  double seconds = 1.0;
  double friction = physics::BulletParams{}.friction;
  double hz = physics::BulletParams{}.hz;
  std::string shape = "tetrahedra";
};

void runValidate(const ValidateOptions& o) {
  if (o.top < 0) throw Error("--top: must be 0 (all) or more");
  if (!(o.seconds > 0) || o.seconds > 600) throw Error("--seconds: must be positive (and at most 600)");
  if (!(o.friction >= 0)) throw Error("--friction: must not be negative");
  const Scene scene = loadScene(o.scene);
  if (!scene.area) throw Error(o.scene + ": area: missing (validate needs an area to put the object on)");
  const PlacementResult result = readPlacements(o.result);
  const Mesh object = loadSceneMesh(scene, scene.object, "object");
  const Mesh area = loadSceneMesh(scene, *scene.area, "area");
  // placements map the loaded object into the loaded area's frame; the scene's gravity is in the world
  const Vec3 gravity = scene.area->pose.linear().transpose() * scene.gravity;
  if (result.gravity.norm() > 0 && result.gravity.normalized().dot(gravity) < std::cos(1e-3))
    std::fprintf(stderr, "settle: warning: %s was planned with gravity %.3g %.3g %.3g, the scene's is %.3g %.3g %.3g\n",
                 o.result.c_str(), result.gravity.x(), result.gravity.y(), result.gravity.z(), gravity.x(),
                 gravity.y(), gravity.z());

  physics::BulletParams params;
  params.friction = o.friction;
  params.hz = o.hz;
  params.shape = o.shape == "gimpact" ? physics::ObjectShape::GImpact : physics::ObjectShape::Tetrahedra;
  physics::BulletScene bullet(object, area, params);
  const size_t n = o.top == 0 ? result.placements.size() : std::min<size_t>(o.top, result.placements.size());
  std::printf("validating %zu of %zu placements in Bullet: %g s at %g Hz, friction %g, 1 kg, hold = moved < %g cm "
              "and turned < %g deg\n",
              n, result.placements.size(), o.seconds, params.hz, params.friction, 100 * physics::kHoldDistance,
              physics::kHoldAngle * 180 / std::numbers::pi);
  std::printf("%5s %9s %7s %9s %11s %5s\n", "rank", "quality", "stable", "moved cm", "turned deg", "held");
  size_t held = 0;
  for (size_t i = 0; i < n; ++i) {
    const Placement& p = result.placements[i];
    const physics::HoldResult r = bullet.hold(p.pose, gravity, o.seconds);
    held += r.held;
    std::printf("%5d %9.4f %7s %9.3f %11.3f %5s\n", p.rank, p.quality, p.stable ? "yes" : "no", 100 * r.moved,
                r.turned * 180 / std::numbers::pi, r.held ? "yes" : "no");
    std::fflush(stdout);
  }
  if (n == 0)
    std::printf("held: no placements to check\n");
  else
    std::printf("held: %zu of %zu (%.0f%%)\n", held, n, 100.0 * double(held) / double(n));
}

}  // namespace

void addValidateCommand(CLI::App& root) {
  auto* cmd = root.add_subcommand("validate", "physics check of planned placements with Bullet");
  auto o = std::make_shared<ValidateOptions>();
  cmd->add_option("--scene", o->scene, "the scene the placements were planned for")->required();
  cmd->add_option("--result", o->result, "placements (settle.placements/1)")->required();
  cmd->add_option("--top", o->top, "check the first K placements (0: all)")->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "simulated time after release")->capture_default_str();
  cmd->add_option("--friction", o->friction, "friction coefficient of both surfaces")->capture_default_str();
  cmd->add_option("--hz", o->hz, "simulation steps a second")->check(CLI::Range(30.0, 10000.0))->capture_default_str();
  cmd->add_option("--shape", o->shape, "the object's collision shape: tetrahedra (one per triangle) or gimpact")
      ->check(CLI::IsMember({"tetrahedra", "gimpact"}))
      ->capture_default_str();
  cmd->callback([o] { runValidate(*o); });
}

}  // namespace settle::app
