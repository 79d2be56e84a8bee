#include "bench/bench_grasp.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <thread>
#include <vector>

#include "bench/bench_timing.h"
#include "bench/fcl_stepping.h"
#include "commands/backend_choice.h"
#include "settle/error.h"
#include "settle/grasp.h"
#include "settle/io/gripper_io.h"
#include "settle/io/mesh_io.h"
#include "settle/grouped_queries.h"
#include "settle/simplify.h"

namespace settle::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kObject = "objects/ycb/MustardBottle.obj";
constexpr const char* kGripper = "grippers/schunk_description/urdf/sdh.urdf";
constexpr double kStep = std::numbers::pi / 180;  // the stepping baseline's 1 degree

// One finger-closing step of the trace: the joint, and the hand state it started from.
struct CloseStep {
  int joint;
  Pose base;
  JointValues q;
};

// The links a closing joint turns, each about its own axis by its share of the joint's angle.
struct TurningLink {
  int link;
  Pose pose;
  Vec3 point, axis;
  double scale;
};

std::vector<TurningLink> turningLinks(const Gripper& g, const CloseStep& s) {
  const std::vector<Pose> poses = linkPoses(g, s.q, s.base);
  const int master = g.joints[s.joint].master;
  const double own = g.joints[s.joint].multiplier;
  std::vector<std::pair<int, double>> drivers{{master, 1.0 / own}};
  for (int f : g.joints[master].followers) drivers.emplace_back(f, g.joints[f].multiplier / own);
  std::vector<TurningLink> out;
  for (const auto& [j, scale] : drivers) {
    const JointAxis ax = jointAxis(g, j, poses);
    for (int l : movedLinks(g, j))
      if (!g.links[l].mesh.triangles.empty()) out.push_back({l, poses[l], ax.point, ax.direction, scale});
  }
  return out;
}

Pose turned(const TurningLink& t, double angle) {
  return Eigen::Translation3d(t.point) * Eigen::AngleAxisd(angle * t.scale, t.axis) * Eigen::Translation3d(-t.point) *
         t.pose;
}

}  // namespace

json runGraspBench(const GraspBenchOptions& o) {
  const fs::path data = o.data_dir;
  if (!fs::exists(data / kObject) || !fs::exists(data / kGripper))
    throw Error("bench grasp: test data not found under " + o.data_dir + " (give --data ../shared/data)");
  const std::string hand =
      o.hand.empty() ? std::string(SETTLE_ASSETS_DIR) + "/grippers/hands/schunk_sdh.hand.json" : o.hand;
  const Gripper sdh = loadGripper(data / kGripper, hand, [](const std::string&) {});
  const Mesh object = simplifyMesh(loadMesh((data / kObject).string()), 1000);

  BackendOptions bo;
  bo.tolerance = defaultTolerance(object, object);
  bo.threads = o.threads;
  auto backend = app::makeBackend(o.backend, bo);
  GraspParams p;
  p.turns = o.turns;
  p.max_turns = o.turns;  // one pass: the workload stays fixed
  Trace trace;
  const GraspResult r = planGrasps(object, sdh, p, *backend, &trace);

  // the finger-closing steps of every tree, from the trace: the joint is the first word of the note
  std::vector<CloseStep> steps;
  for (const TraceNode& n : trace.nodes) {
    if (n.step != TraceStep::FingerClose || n.parent < 0) continue;
    const TraceNode& from = trace.nodes[n.parent];
    const int j = findJoint(sdh, n.note.substr(0, n.note.find(' ')));
    if (j < 0) continue;
    steps.push_back({j, from.pose, jointValues(sdh, from.joints, zeroValues(sdh))});
  }

  // exact: one rotation query per turning link, all steps in one batch, the links of a step turning together (as the
  // planner asks), on one thread like the stepping below
  BackendOptions one = bo;
  one.threads = 1;
  auto exact_backend = app::makeBackend(o.backend, one);
  std::vector<MeshId> link_ids(sdh.links.size(), 0);
  for (size_t l = 0; l < sdh.links.size(); ++l)
    if (!sdh.links[l].mesh.triangles.empty()) link_ids[l] = exact_backend->addMesh(sdh.links[l].mesh);
  const MeshId object_id = exact_backend->addMesh(object);
  std::vector<RotationQuery> queries;
  std::vector<size_t> step_of;
  for (const CloseStep& s : steps) {
    const double limit = jointRange(sdh, s.joint).second - s.q[s.joint];
    if (!(limit > 0)) continue;
    for (const TurningLink& t : turningLinks(sdh, s)) {
      step_of.push_back(&s - steps.data());
      RotationQuery q;
      q.moving = link_ids[t.link];
      q.fixed = object_id;
      q.moving_pose = t.pose;
      q.axis_point = t.point;
      q.axis = t.scale >= 0 ? t.axis : Vec3(-t.axis);
      q.max_angle = std::abs(t.scale) * limit;
      queries.push_back(q);
    }
  }
  std::vector<Motion> motions(queries.size());
  size_t asked = 0;
  auto exact = [&] { asked = rotateTogether(*exact_backend, queries, step_of, steps.size(), motions); };

  // stepping: 1 degree at a time, every turning link collided with the object at every step, one thread
  std::vector<std::unique_ptr<FclMesh>> fcl_links(sdh.links.size());
  for (size_t l = 0; l < sdh.links.size(); ++l)
    if (!sdh.links[l].mesh.triangles.empty()) fcl_links[l] = std::make_unique<FclMesh>(sdh.links[l].mesh);
  const FclMesh fcl_object(object);
  size_t checks = 0;
  auto stepping = [&] {
    checks = 0;
    for (const CloseStep& s : steps) {
      const double limit = jointRange(sdh, s.joint).second - s.q[s.joint];
      if (!(limit > 0)) continue;
      const std::vector<TurningLink> links = turningLinks(sdh, s);
      for (double a = kStep; a <= limit + 1e-12; a += kStep) {
        bool hit = false;
        for (const TurningLink& t : links) {
          ++checks;
          if (fclCollide(*fcl_links[t.link], turned(t, a), fcl_object, Pose::Identity())) {
            hit = true;
            break;
          }
        }
        if (hit) break;
      }
    }
  };
  // in turns, so that a slow spell of a shared machine falls on both
  const auto [exact_t, stepping_t] = timeAlternating(o.repeats, exact, stepping);
  const double exact_ms = 1000 * exact_t.seconds, stepping_ms = 1000 * stepping_t.seconds;

  const double total_s = r.timing.total_ms / 1000;
  return {{"schema", "settle.bench.grasp/1"},
          {"workload", "Schunk SDH on MustardBottle@1000, all approach candidates, " + std::to_string(o.turns) +
                           " turn(s)"},
          {"backend", r.backend},
          {"device", app::backendDevice(*backend)},
          {"cores", std::thread::hardware_concurrency()},
          {"planner",
           {{"total_ms", r.timing.total_ms},
            {"candidates", r.candidates},
            {"candidates_per_s", total_s > 0 ? r.candidates / total_s : 0},
            {"base_reached", r.base_reached},
            {"force_closure", r.force_closure},
            {"translations_ms", r.timing.translations_ms},
            {"rotations_ms", r.timing.rotations_ms},
            {"contacts_ms", r.timing.contacts_ms},
            {"quality_ms", r.timing.quality_ms},
            {"hand_translations", r.timing.hand_translations},
            {"hand_rotations", r.timing.hand_rotations},
            {"rotation_queries", r.timing.rotations},
            {"translation_queries", r.timing.translations},
            {"contact_queries", r.timing.contact_queries}}},
          {"closing",
           {{"steps", steps.size()},
            {"exact_queries", asked},
            {"exact_ms", exact_ms},
            {"stepping_checks", checks},
            {"stepping_ms", stepping_ms},
            {"runs", exact_t.runs},
            {"speedup", exact_ms > 0 ? stepping_ms / exact_ms : 0}}},
          {"targets", {{"total_s", 2.0}, {"speedup", 20.0}}}};
}

void printGraspBench(const json& r) {
  const json& p = r["planner"];
  const json& c = r["closing"];
  std::printf("settle bench grasp: %s, backend %s (%s), %d cores\n", r["workload"].get<std::string>().c_str(),
              r["backend"].get<std::string>().c_str(), r["device"].get<std::string>().c_str(), r["cores"].get<int>());
  std::printf("  planner: %.0f ms for %d candidates (%.0f a second): %d bases on the object, %d force closure\n",
              p["total_ms"].get<double>(), p["candidates"].get<int>(), p["candidates_per_s"].get<double>(),
              p["base_reached"].get<int>(), p["force_closure"].get<int>());
  std::printf("           translations %.0f ms, rotations %.0f ms, contacts %.0f ms, quality %.0f ms; %zu hand "
              "translations, %zu hand and finger rotations (%zu rotation queries)\n",
              p["translations_ms"].get<double>(), p["rotations_ms"].get<double>(), p["contacts_ms"].get<double>(),
              p["quality_ms"].get<double>(), p["hand_translations"].get<size_t>(), p["hand_rotations"].get<size_t>(),
              p["rotation_queries"].get<size_t>());
  std::printf("  finger closing, %zu joint steps: exact %.1f ms (%zu queries), 1-degree stepping with FCL %.1f ms "
              "(%zu collision checks): %.1fx (medians of %d runs in turns)\n",
              c["steps"].get<size_t>(), c["exact_ms"].get<double>(), c["exact_queries"].get<size_t>(),
              c["stepping_ms"].get<double>(), c["stepping_checks"].get<size_t>(), c["speedup"].get<double>(),
              c["runs"].get<int>());
  const double total_s = p["total_ms"].get<double>() / 1000, speedup = c["speedup"].get<double>();
  std::printf("  targets: total <= 2 s (%s, %.2f s), >= 20x faster than stepping (%s)\n",
              total_s <= 2 ? "met" : "missed", total_s, speedup >= 20 ? "met" : "missed");
}

}  // namespace settle::bench
