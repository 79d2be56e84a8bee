#include "bench/bench_grasp.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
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
// GraspIt!'s interpolation back to the contact stops within half its contact threshold (Contact::THRESHOLD, 0.1 mm)
constexpr double kInterpolationStop = 0.5 * 0.1e-3;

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

// Where a step's exact contact lies, in degrees of its joint: no contact, at the start (a link already touching as
// its joint turns on), then up to each bound.
struct ContactBand {
  const char* name;
  double below_degrees;
  size_t steps = 0;
  double exact_ms = 0, stepping_ms = 0;
};

std::vector<ContactBand> contactBands() {
  return {{"none", 0},          {"at the start", 0.01}, {"< 1 degree", 1},     {"< 5 degrees", 5},
          {"< 15 degrees", 15}, {"< 45 degrees", 45},   {">= 45 degrees", 360}};
}

size_t bandOf(const std::vector<ContactBand>& bands, bool hit, double angle) {
  if (!hit) return 0;
  const double degrees = angle * 180 / std::numbers::pi;
  for (size_t k = 1; k + 1 < bands.size(); ++k)
    if (degrees < bands[k].below_degrees) return k;
  return bands.size() - 1;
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
  std::vector<double> scale_of;  // a query's angle per unit of its step's joint angle
  for (const CloseStep& s : steps) {
    const double limit = jointRange(sdh, s.joint).second - s.q[s.joint];
    if (!(limit > 0)) continue;
    for (const TurningLink& t : turningLinks(sdh, s)) {
      step_of.push_back(&s - steps.data());
      scale_of.push_back(std::abs(t.scale));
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

  // stepping: 1 degree at a time, every turning link collided with the object at every step, one thread; then, as
  // GraspIt!'s auto-grasp goes on (`Robot::interpolateJoints`), the first colliding step bisected by the distance of
  // the links that collide there until they are apart by less than half its contact threshold
  std::vector<std::unique_ptr<FclMesh>> fcl_links(sdh.links.size());
  for (size_t l = 0; l < sdh.links.size(); ++l)
    if (!sdh.links[l].mesh.triangles.empty()) fcl_links[l] = std::make_unique<FclMesh>(sdh.links[l].mesh);
  const FclMesh fcl_object(object);
  struct SteppedJoint {
    std::vector<TurningLink> links;
    double limit = 0;  // joint angle
  };
  std::vector<SteppedJoint> stepped(steps.size());
  for (size_t i = 0; i < steps.size(); ++i) {
    SteppedJoint& sj = stepped[i];
    sj.limit = jointRange(sdh, steps[i].joint).second - steps[i].q[steps[i].joint];
    sj.links = turningLinks(sdh, steps[i]);
  }
  size_t checks = 0, interpolation_checks = 0, distances = 0;
  std::vector<double> contact_angle(steps.size());
  auto stepOne = [&](size_t i, bool interpolate, size_t& counter) {
    const SteppedJoint& sj = stepped[i];
    if (interpolate) contact_angle[i] = sj.limit;
    if (!(sj.limit > 0)) return;
    for (double a = kStep; a <= sj.limit + 1e-12; a += kStep) {
      std::vector<const TurningLink*> hit;
      for (const TurningLink& t : sj.links) {
        ++counter;
        if (fclCollide(*fcl_links[t.link], turned(t, a), fcl_object, Pose::Identity())) {
          hit.push_back(&t);
          if (!interpolate) break;
        }
      }
      if (hit.empty()) continue;
      if (!interpolate) return;
      contact_angle[i] = interpolateToContact(a - kStep, a, kInterpolationStop, [&](double angle) {
        double d = std::numeric_limits<double>::infinity();
        for (const TurningLink* l : hit) {
          ++distances;
          d = std::min(d, fclDistance(*fcl_links[l->link], turned(*l, angle), fcl_object, Pose::Identity()));
          if (d <= 0) break;
        }
        return d;
      });
      return;
    }
  };
  auto step = [&](bool interpolate) {
    size_t& counter = interpolate ? interpolation_checks : checks;
    counter = 0;
    if (interpolate) distances = 0;
    for (size_t i = 0; i < steps.size(); ++i) stepOne(i, interpolate, counter);
  };
  auto stepping = [&] { step(false); };
  auto interpolating = [&] { step(true); };
  // in turns, so that a slow spell of a shared machine falls on all three
  const auto [exact_t, stepping_t, interpolating_t] = timeInTurns(o.repeats, exact, stepping, interpolating);
  const double exact_ms = 1000 * exact_t.seconds, stepping_ms = 1000 * stepping_t.seconds,
               interpolating_ms = 1000 * interpolating_t.seconds;

  // the two methods' contacts side by side: every exact contact should be a touch by FCL's distance, and a contact
  // a degree or more apart is one that FCL's overlap test passed by (exact earlier) or one the exact search missed
  std::vector<double> exact_angle(steps.size());
  std::vector<bool> exact_hit(steps.size(), false);
  for (size_t i = 0; i < steps.size(); ++i) exact_angle[i] = stepped[i].limit;
  for (size_t q = 0; q < queries.size(); ++q)
    if (motions[q].hit && scale_of[q] > 0) {
      exact_angle[step_of[q]] = std::min(exact_angle[step_of[q]], motions[q].amount / scale_of[q]);
      exact_hit[step_of[q]] = true;
    }
  size_t exact_contacts = 0, touching = 0, fcl_passed = 0, exact_missed = 0;
  for (size_t i = 0; i < steps.size(); ++i) {
    if (!(stepped[i].limit > 0)) continue;
    if (exact_angle[i] < contact_angle[i] - kStep) ++fcl_passed;
    if (contact_angle[i] < exact_angle[i] - kStep) ++exact_missed;
    if (!exact_hit[i]) continue;
    ++exact_contacts;
    double gap = std::numeric_limits<double>::infinity();
    for (const TurningLink& t : stepped[i].links)
      gap = std::min(gap, fclDistance(*fcl_links[t.link], turned(t, exact_angle[i]), fcl_object, Pose::Identity()));
    if (gap <= bo.tolerance) ++touching;
  }

  // Each step again, timed alone by both methods (one run): where a step's contact lies tells where the ratio is won
  // and lost, the steps paying a check a degree up to the contact, the exact search about the same wherever it lies.
  // A step's exact queries follow one another in `queries`, one group.
  std::vector<ContactBand> bands = contactBands();
  std::vector<Motion> alone(queries.size());
  const std::vector<size_t> one_group(queries.size(), 0);
  size_t timing_checks = 0;  // counted in the runs above already
  for (size_t q = 0, i = 0; i < steps.size(); ++i) {
    const size_t first = q;
    while (q < queries.size() && step_of[q] == i) ++q;
    if (q == first) continue;  // no angle left to close
    ContactBand& b = bands[bandOf(bands, exact_hit[i], exact_angle[i])];
    ++b.steps;
    b.exact_ms += 1000 * secondsOf([&] {
      rotateTogether(*exact_backend, std::span(queries).subspan(first, q - first),
                     std::span(one_group).first(q - first), 1, std::span(alone).subspan(first, q - first));
    });
    b.stepping_ms += 1000 * secondsOf([&] { stepOne(i, false, timing_checks); });
  }
  json by_contact = json::array();
  for (const ContactBand& b : bands)
    by_contact.push_back(
        {{"contact", b.name}, {"steps", b.steps}, {"exact_ms", b.exact_ms}, {"stepping_ms", b.stepping_ms}});

  const double total_s = r.timing.total_ms / 1000;
  return {{"schema", "settle.bench.grasp/1"},
          {"workload", "Schunk SDH on MustardBottle@1000, all approach candidates, " + std::to_string(o.turns) +
                           " turn(s)"},
          {"backend", r.backend},
          {"tolerance", bo.tolerance},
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
            {"speedup", exact_ms > 0 ? stepping_ms / exact_ms : 0},
            {"interpolating_checks", interpolation_checks},
            {"interpolating_distances", distances},
            {"interpolating_ms", interpolating_ms},
            {"interpolating_speedup", exact_ms > 0 ? interpolating_ms / exact_ms : 0},
            {"exact_contacts", exact_contacts},
            {"exact_contacts_touching", touching},
            {"steps_fcl_passed_a_touch", fcl_passed},
            {"steps_exact_missed_a_contact", exact_missed},
            {"runs", exact_t.runs},
            {"by_contact", by_contact}}},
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
  std::printf("  with GraspIt!'s interpolation back to the contact (distance bisection of the first colliding step to "
              "within 0.05 mm): %.1f ms (%zu checks, %zu distances): %.1fx\n",
              c["interpolating_ms"].get<double>(), c["interpolating_checks"].get<size_t>(),
              c["interpolating_distances"].get<size_t>(), c["interpolating_speedup"].get<double>());
  std::printf("  precision: %zu of %zu exact contacts are touches by FCL's distance (within %.2g m); a degree or more "
              "apart: %zu steps where FCL's overlap test passed a touch, %zu where the exact search missed a contact\n",
              c["exact_contacts_touching"].get<size_t>(), c["exact_contacts"].get<size_t>(),
              r["tolerance"].get<double>(), c["steps_fcl_passed_a_touch"].get<size_t>(),
              c["steps_exact_missed_a_contact"].get<size_t>());
  std::printf("  by where a step's contact lies (each step timed alone, one run):\n");
  std::printf("    %-14s %6s %10s %12s %7s\n", "contact", "steps", "exact ms", "stepping ms", "ratio");
  for (const json& b : c["by_contact"]) {
    const double e = b["exact_ms"].get<double>(), st = b["stepping_ms"].get<double>();
    std::printf("    %-14s %6zu %10.1f %12.1f %6.1fx\n", b["contact"].get<std::string>().c_str(),
                b["steps"].get<size_t>(), e, st, e > 0 ? st / e : 0.0);
  }
  const double total_s = p["total_ms"].get<double>() / 1000;
  auto verdict = [](double x) { return x >= 20 ? "met" : "missed"; };
  std::printf("  targets: total <= 2 s (%s, %.2f s), >= 20x faster than stepping (%s: %.1fx 1-degree steps alone, "
              "%s: %.1fx with contact interpolation)\n",
              total_s <= 2 ? "met" : "missed", total_s, verdict(c["speedup"].get<double>()),
              c["speedup"].get<double>(), verdict(c["interpolating_speedup"].get<double>()),
              c["interpolating_speedup"].get<double>());
}

}  // namespace settle::bench
