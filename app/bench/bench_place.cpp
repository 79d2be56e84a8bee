#include "bench/bench_place.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include "commands/backend_choice.h"
#include "physics/bullet_check.h"
#include "physics/forked_runs.h"
#include "settle/error.h"
#include "settle/initial_poses.h"
#include "settle/io/mesh_io.h"
#include "settle/placement.h"
#include "settle/simplify.h"

namespace settle::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr const char* kObject = "objects/ycb/MustardBottle.obj";
constexpr const char* kArea = "areas/busbin.stl";

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The spacing that gives about `wanted` visible points: the count goes as 1 / spacing^2; three corrections suffice.
double spacingFor(const Mesh& area, const Vec3& g, int wanted) {
  double spacing = 0.09;
  for (int i = 0; i < 4; ++i) {
    const double n = double(visibleAreaPoints(area, g, spacing).size());
    if (n <= 0) break;
    spacing *= std::sqrt(n / wanted);
  }
  return spacing;
}

}  // namespace

json runPlaceBench(const PlaceBenchOptions& o) {
  const fs::path data = o.data_dir;
  if (!fs::exists(data / kObject) || !fs::exists(data / kArea))
    throw Error("bench place: test data not found under " + o.data_dir + " (give --data ../shared/data)");
  if (o.positions < 1 || o.depth < 1 || o.repeats < 1 || o.bullet_positions < 0)
    throw Error("bench place: positions, depth and repeats must be at least 1, bullet positions at least 0");
  const Mesh object = simplifyMesh(loadMesh((data / kObject).string()), 1000);
  const Mesh area = simplifyMesh(loadMesh((data / kArea).string()), 1000);
  const Vec3 g(0, 0, -1);

  PlacementParams p;
  p.depth = o.depth;
  p.spacing = spacingFor(area, g, o.positions);
  BackendOptions bo;
  bo.tolerance = defaultTolerance(object, area);
  bo.threads = o.threads;

  std::vector<double> totals;
  PlacementResult r;
  Trace trace;
  for (int k = 0; k < o.repeats; ++k) {
    auto backend = app::makeBackend(o.backend, bo);
    trace = Trace{};
    r = planPlacements(object, area, p, *backend, &trace);
    r.device = app::backendDevice(*backend);
    totals.push_back(r.timing.total_ms);
  }
  std::sort(totals.begin(), totals.end());
  const double total = totals[totals.size() / 2];

  // Bullet from the same initial positions: each tree's drop pose, lifted 5 mm so that it falls into its rest
  std::vector<const TraceNode*> roots;
  for (const TraceNode& n : trace.nodes)
    if (n.parent < 0) roots.push_back(&n);
  const int sample = std::min<int>(o.bullet_positions, static_cast<int>(roots.size()));
  double bullet_ms = 0, build_ms = 0;
  const int processes = std::max(1, std::min(int(std::thread::hardware_concurrency()), sample));
  int rested = 0, held_by_planner = 0;
  const double settling_margin = 0.0005;
  if (sample > 0) {
    const auto tb = Clock::now();
    // Bullet as a user settling objects would run it: the area a triangle mesh (the judge's tetrahedra are truer on
    // wires and 5x slower here), margins of 0.5 mm, where it comes to rest in most drops (the judge's 0.1 mm places
    // surfaces truer but jitters, and runs to the time limit twice as often)
    physics::BulletParams settling;
    settling.margin = settling_margin;
    settling.area_pieces = false;
    physics::BulletScene scene(object, area, settling);
    build_ms = msSince(tb);
    // on all cores, as the planner runs: one process a core (Bullet is not thread-safe); the wall time of them all
    const auto ts = Clock::now();
    physics::runForked(
        size_t(sample), processes, 1,
        [&](size_t i) {
          const TraceNode& root = *roots[i * roots.size() / size_t(sample)];
          const Pose start = Eigen::Translation3d(-0.005 * g) * root.pose;
          return std::vector<double>{scene.settle(start, g, o.bullet_seconds).rested ? 1.0 : 0.0};
        },
        [&](size_t, const std::vector<double>& record) { rested += record[0] > 0.5; });
    bullet_ms = msSince(ts);
  }
  // a tree ended stable when any node of it did
  std::vector<char> stable_root(roots.size(), 0);
  for (const TraceNode& n : trace.nodes)
    if (n.outcome == TraceOutcome::Stable && n.root >= 0 && size_t(n.root) < stable_root.size()) stable_root[n.root] = 1;
  for (char c : stable_root) held_by_planner += c;

  const double per_position = sample > 0 ? bullet_ms / sample : 0;
  const double bullet_all = per_position * double(roots.size()) + build_ms;
  const double seconds = total / 1000;
  return {{"schema", "settle.bench.place/1"},
          {"workload", "W0: MustardBottle@1000 in busbin@1000, depth " + std::to_string(o.depth)},
          {"backend", r.backend},
          {"device", r.device},
          {"cores", std::thread::hardware_concurrency()},
          {"spacing", p.spacing},
          {"initial_positions", r.initial_positions},
          {"trees", roots.size()},
          {"planner",
           {{"repeats", o.repeats},
            {"total_ms", total},
            {"first_stable_ms", r.timing.first_stable_ms},
            {"translations_ms", r.timing.translations_ms},
            {"rotations_ms", r.timing.rotations_ms},
            {"contacts_ms", r.timing.contacts_ms},
            {"nodes", r.timing.nodes},
            {"nodes_per_s", seconds > 0 ? double(r.timing.nodes) / seconds : 0},
            {"translations", r.timing.translations},
            {"rotations", r.timing.rotations},
            {"contact_queries", r.timing.contact_queries},
            {"trees_stable", held_by_planner},
            {"stable_leaves", r.stable_count}}},
          {"bullet",
           {{"positions_settled", sample},
            {"margin_m", settling_margin},
            {"processes", processes},
            {"scene_build_ms", build_ms},
            {"ms_per_position", per_position},  // wall time over the processes, per position
            {"rested", rested},
            {"rested_share", sample > 0 ? double(rested) / sample : 0},
            {"estimated_all_ms", bullet_all}}},
          {"speedup_vs_bullet", total > 0 ? bullet_all / total : 0},
          {"targets", {{"total_s", 2.0}, {"speedup", 100.0}}}};
}

void printPlaceBench(const json& r) {
  const json& p = r["planner"];
  const json& b = r["bullet"];
  std::printf("settle bench place: %s, backend %s (%s), %d cores\n", r["workload"].get<std::string>().c_str(),
              r["backend"].get<std::string>().c_str(), r["device"].get<std::string>().c_str(), r["cores"].get<int>());
  std::printf("  initial positions %d (spacing %.4f m), trees %d\n", r["initial_positions"].get<int>(),
              r["spacing"].get<double>(), r["trees"].get<int>());
  std::printf("  planner: %.0f ms in all (median of %d), first stable after %.0f ms, %.0f nodes/s\n",
              p["total_ms"].get<double>(), p["repeats"].get<int>(), p["first_stable_ms"].get<double>(),
              p["nodes_per_s"].get<double>());
  std::printf("           %zu nodes: %zu translations (%.0f ms), %zu rotations (%.0f ms), %zu contact computations "
              "(%.0f ms); %d trees ended stable\n",
              p["nodes"].get<size_t>(), p["translations"].get<size_t>(), p["translations_ms"].get<double>(),
              p["rotations"].get<size_t>(), p["rotations_ms"].get<double>(), p["contact_queries"].get<size_t>(),
              p["contacts_ms"].get<double>(), p["trees_stable"].get<int>());
  std::printf("  Bullet:  %d positions settled (area a triangle mesh, margins %.1f mm) in %d processes, %.1f ms each of wall time (scene built "
              "in %.0f ms), %d rested (%.0f%%); all positions: about %.0f ms\n",
              b["positions_settled"].get<int>(), 1000 * b["margin_m"].get<double>(), b["processes"].get<int>(),
              b["ms_per_position"].get<double>(),
              b["scene_build_ms"].get<double>(),
              b["rested"].get<int>(), 100 * b["rested_share"].get<double>(), b["estimated_all_ms"].get<double>());
  const double total_s = p["total_ms"].get<double>() / 1000, speedup = r["speedup_vs_bullet"].get<double>();
  std::printf("  speed-up over Bullet %.1fx (target 100x: %s); total %.2f s (target 2 s: %s)\n", speedup,
              speedup >= 100 ? "met" : "missed", total_s, total_s <= 2 ? "met" : "missed");
}

}  // namespace settle::bench
