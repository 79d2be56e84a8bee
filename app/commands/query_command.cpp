// settle query translate|rotate|contacts: one base-algorithm query, answered in JSON on standard output.
#include <cmath>
#include <iostream>
#include <memory>

#include "commands/backend_choice.h"
#include "commands/cli_checks.h"
#include "commands/commands.h"
#include "commands/common.h"
#include "settle/backend.h"
#include "settle/error.h"
#include "settle/io/mesh_io.h"

namespace settle::app {
namespace {

struct QueryOptions {
  std::string moving, fixed;
  std::string moving_pose, fixed_pose;
  std::string direction = "0,0,-1";
  double max_distance = INFINITY;
  std::string axis_point = "0,0,0", axis = "0,0,1";
  double max_angle = M_PI;
  double tolerance = 0;  // 0: 1e-5 of the larger bounding-box diagonal
  double moving_scale = 1, fixed_scale = 1;
  std::string moving_up = "z", fixed_up = "z";
  std::string backend = "auto";
};

void addCommon(CLI::App* cmd, QueryOptions& o) {
  cmd->add_option("--moving", o.moving, "mesh that moves")->required();
  cmd->add_option("--fixed", o.fixed, "mesh that stays")->required();
  cmd->add_option("--moving-pose", o.moving_pose, "16 numbers, row-major: moving mesh frame to world");
  cmd->add_option("--fixed-pose", o.fixed_pose, "16 numbers, row-major: fixed mesh frame to world");
  cmd->add_option("--tolerance", o.tolerance, "contact tolerance in metres (default: 1e-5 of the larger diagonal)")
      ->check(nonNegativeNumber());
  cmd->add_option("--moving-scale", o.moving_scale, "units of the moving mesh file (0.01 for cm)")
      ->check(positiveNumber());
  cmd->add_option("--fixed-scale", o.fixed_scale, "units of the fixed mesh file")->check(positiveNumber());
  cmd->add_option("--moving-up", o.moving_up, "up axis of the moving mesh file")->check(CLI::IsMember({"x", "y", "z"}));
  cmd->add_option("--fixed-up", o.fixed_up, "up axis of the fixed mesh file")->check(CLI::IsMember({"x", "y", "z"}));
  cmd->add_option("--backend", o.backend, "auto (the CPU: faster than the CUDA backend so far), cpu or cuda");
}

Vec3 unitVector(const std::string& text, const std::string& option) {
  const Vec3 v = parseVec3(text, option);
  if (v.norm() < 1e-12) throw Error(option + ": must not be zero");
  return v.normalized();
}

// Loads both meshes, sets up the backend, and answers the query kind.
void run(const std::string& kind, const QueryOptions& o) {
  const Mesh moving = loadMesh(o.moving, {o.moving_scale, o.moving_up[0]});
  const Mesh fixed = loadMesh(o.fixed, {o.fixed_scale, o.fixed_up[0]});
  BackendOptions bo;
  bo.tolerance = o.tolerance > 0 ? o.tolerance : defaultTolerance(moving, fixed);
  bo.threads = 1;
  auto backend = makeBackend(o.backend, bo);
  const MeshId m = backend->addMesh(moving), f = backend->addMesh(fixed);
  const Pose mp = o.moving_pose.empty() ? Pose::Identity() : parsePose(o.moving_pose, "--moving-pose");
  const Pose fp = o.fixed_pose.empty() ? Pose::Identity() : parsePose(o.fixed_pose, "--fixed-pose");
  nlohmann::json out;
  Pose after = mp;
  if (kind == "translate") {
    if (std::isnan(o.max_distance) || o.max_distance < 0) throw Error("--max-distance must be >= 0");
    TranslationQuery q{m, f, mp, fp, unitVector(o.direction, "--direction"), o.max_distance};
    Motion r;
    backend->translate({&q, 1}, {&r, 1});
    out["distance"] = std::isfinite(r.amount) ? nlohmann::json(r.amount) : nlohmann::json(nullptr);
    out["hit"] = r.hit;
    after = Eigen::Translation3d(q.direction * (r.hit ? r.amount : 0.0)) * mp;
  } else if (kind == "rotate") {
    if (!(o.max_angle >= 0 && o.max_angle <= 2 * M_PI)) throw Error("--max-angle must be in [0, 2 pi]");
    RotationQuery q{m, f, mp, fp, parseVec3(o.axis_point, "--axis-point"), unitVector(o.axis, "--axis"), o.max_angle};
    Motion r;
    backend->rotate({&q, 1}, {&r, 1});
    out["angle"] = r.amount;
    out["hit"] = r.hit;
    const double turn = r.hit ? r.amount : 0.0;
    after = Eigen::Translation3d(q.axis_point) * Eigen::AngleAxisd(turn, q.axis) *
            Eigen::Translation3d(-q.axis_point) * mp;
  }
  out["tolerance"] = bo.tolerance;
  out["backend"] = backend->name();
  Contacts contacts;
  if (kind == "contacts" || out["hit"].get<bool>()) {
    ContactQuery cq{m, f, after, fp};
    backend->contacts({&cq, 1}, {&contacts, 1});
  }
  out["contacts"] = toJson(contacts);
  nlohmann::json pose = nlohmann::json::array();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) pose.push_back(after.matrix()(i, j));
  out["moving_pose_after"] = pose;
  std::cout << out.dump(2) << "\n";
}

}  // namespace

void addQueryCommand(CLI::App& root) {
  auto* query = root.add_subcommand("query", "one base-algorithm query between two meshes, answered in JSON");
  query->require_subcommand(1);
  auto o = std::make_shared<QueryOptions>();

  auto* translate = query->add_subcommand("translate", "distance along a direction to first contact");
  addCommon(translate, *o);
  translate->add_option("--direction", o->direction, "x,y,z direction of motion (world)");
  translate->add_option("--max-distance", o->max_distance, "longest move considered (metres)");
  translate->callback([o] { run("translate", *o); });

  auto* rotate = query->add_subcommand("rotate", "angle about an axis to first contact (right hand about --axis)");
  addCommon(rotate, *o);
  rotate->add_option("--axis-point", o->axis_point, "x,y,z point on the axis (world)");
  rotate->add_option("--axis", o->axis, "x,y,z axis direction (world)");
  rotate->add_option("--max-angle", o->max_angle, "largest turn considered (radians, at most 2 pi)");
  rotate->callback([o] { run("rotate", *o); });

  auto* contacts = query->add_subcommand("contacts", "contact points at the given poses");
  addCommon(contacts, *o);
  contacts->callback([o] { run("contacts", *o); });
}

}  // namespace settle::app
