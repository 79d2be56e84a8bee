#include "bench/bench_base.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench_timing.h"
#include "bench/fcl_stepping.h"
#include "commands/backend_choice.h"
#include "settle/backend.h"
#include "settle/error.h"
#include "settle/io/mesh_io.h"
#include "settle/simplify.h"
#ifdef SETTLE_HAVE_CUDA
#include "settle/cuda_backend.h"
#endif

namespace settle::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// A pair the benchmark times: W0 is the paper's setting (both simplified to 1000 triangles), "full" the object as
/// scanned.
struct Workload {
  const char* name;
  size_t moving_triangles;  // 0: as in the file
  size_t fixed_triangles;
  size_t brute_queries;     // brute force takes seconds a query on the full mesh
};
constexpr Workload kWorkloads[] = {{"W0", 1000, 1000, 20}, {"full", 0, 0, 3}};
constexpr const char* kObject = "objects/ycb/MustardBottle.obj";
constexpr const char* kArea = "areas/busbin.stl";
constexpr double kRotationStep = M_PI / 180;  // the baseline's 1-degree steps
constexpr double kTranslationSteps = 100;      // the baseline steps 1/100 of the object's diagonal
constexpr int kCudaRepeatFactor = 4;          // a CUDA batch takes milliseconds: more repeats, a steadier median

void solve(QueryBackend& b, const std::vector<TranslationQuery>& q, std::vector<Motion>& out) { b.translate(q, out); }
void solve(QueryBackend& b, const std::vector<RotationQuery>& q, std::vector<Motion>& out) { b.rotate(q, out); }

/// The baseline's step and bisection precision for a query: translations step 1/100 of the object and stop at the
/// tolerance; rotations step 1 degree and stop at the angle that moves the farthest vertex by the tolerance.
struct Stepping {
  double step, precision;
};
Stepping stepping(const TranslationQuery&, const Mesh& moving, double tol) {
  return {moving.diagonal() / kTranslationSteps, tol};
}
Stepping stepping(const RotationQuery& q, const Mesh& moving, double tol) {
  double r = 0;
  for (const Vec3& v : moving.vertices) {
    const Vec3 d = q.moving_pose * v - q.axis_point;
    r = std::max(r, (d - d.dot(q.axis) * q.axis).norm());
  }
  return {kRotationStep, tol / std::max(r, tol)};
}
Motion fclSolve(const FclMesh& m, const FclMesh& f, const TranslationQuery& q, const Stepping& s) {
  return fclStepTranslate(m, f, q, s.step, s.precision);
}
Motion fclSolve(const FclMesh& m, const FclMesh& f, const RotationQuery& q, const Stepping& s) {
  return fclStepRotate(m, f, q, s.step, s.precision);
}

/// The largest |a - ref| over the first ref.size() queries where both hit, split into how much earlier and how much
/// later a stops than ref, and how often the hit flags differ.
json compare(const std::vector<Motion>& a, const std::vector<Motion>& ref) {
  double earlier = 0, later = 0;
  size_t disagree = 0;
  const size_t n = std::min(a.size(), ref.size());
  for (size_t i = 0; i < n; ++i) {
    if (a[i].hit != ref[i].hit) {
      ++disagree;
    } else if (a[i].hit) {
      earlier = std::max(earlier, ref[i].amount - a[i].amount);
      later = std::max(later, a[i].amount - ref[i].amount);
    }
  }
  return {{"max_error", std::max(earlier, later)},
          {"max_earlier", earlier},
          {"max_later", later},
          {"hit_disagreements", disagree},
          {"queries", n}};
}

template <class Q>
std::vector<Q> head(const std::vector<Q>& q, size_t n) {
  return {q.begin(), q.begin() + static_cast<std::ptrdiff_t>(std::min(n, q.size()))};
}

struct Scene {
  Mesh moving, fixed;
  double tol = 0;
  std::unique_ptr<FclMesh> fcl_moving, fcl_fixed;
  std::unique_ptr<QueryBackend> kd1, kd_all, brute;
  std::unique_ptr<QueryBackend> cuda, cuda_one;  // slices chosen per batch; one thread per query (null: no CUDA)
  int threads = 0;
};

/// One kind of query on one workload: every method on the same queries (brute force on the first few).
template <class Q>
json benchKind(Scene& s, const std::vector<Q>& queries, size_t brute_n, int repeats) {
  const size_t n = queries.size();
  std::vector<Motion> kd(n), kd_all(n), fcl(n);
  const Timing tn = timeMedian(repeats, [&] { solve(*s.kd_all, queries, kd_all); });

  const std::vector<Q> sub = head(queries, brute_n);
  std::vector<Motion> brute(sub.size()), kd_sub(sub.size());
  const Timing tb = timeMedian(repeats, [&] { solve(*s.brute, sub, brute); });
  const Timing tk = timeMedian(repeats, [&] { solve(*s.kd1, sub, kd_sub); });

  std::vector<Stepping> steps;
  for (const Q& q : queries) steps.push_back(stepping(q, s.moving, s.tol));
  const auto [t1, tf] = timeInTurns(
      repeats, [&] { solve(*s.kd1, queries, kd); },
      [&] {
        for (size_t i = 0; i < n; ++i) fcl[i] = fclSolve(*s.fcl_moving, *s.fcl_fixed, queries[i], steps[i]);
      });
  double precision_lo = 1e300, precision_hi = 0;
  for (const Stepping& st : steps) {
    precision_lo = std::min(precision_lo, st.precision);
    precision_hi = std::max(precision_hi, st.precision);
  }

  size_t hits = 0;
  for (const Motion& m : kd) hits += m.hit;
  auto qps = [](size_t count, const Timing& t) { return t.seconds > 0 ? static_cast<double>(count) / t.seconds : 0.0; };
  json j;
  j["queries"] = n;
  j["hits"] = hits;
  j["kd_1_thread"] = {{"qps", qps(n, t1)}, {"runs", t1.runs}};
  j["kd_all_cores"] = {{"threads", s.threads}, {"qps", qps(n, tn)}, {"runs", tn.runs}};
  j["brute_force"] = {{"queries", sub.size()},
                      {"qps", qps(sub.size(), tb)},
                      {"runs", tb.runs},
                      {"kd_1_thread_qps_same_queries", qps(sub.size(), tk)},
                      {"kd_speedup", tk.seconds > 0 ? tb.seconds / tk.seconds : 0.0}};
  j["fcl_stepping"] = {{"queries", n},
                       {"qps", qps(n, tf)},
                       {"runs", tf.runs},
                       {"step", steps.empty() ? 0.0 : steps[0].step},
                       {"bisection_precision", {precision_lo, precision_hi}},
                       {"kd_speedup", t1.seconds > 0 ? tf.seconds / t1.seconds : 0.0}};
  const std::vector<Motion> fcl_sub(fcl.begin(), fcl.begin() + static_cast<std::ptrdiff_t>(sub.size()));
  j["precision"] = {{"kd_vs_brute", compare(kd, brute)},
                    {"kd_all_cores_vs_kd", compare(kd_all, kd)},
                    {"fcl_vs_brute", compare(fcl_sub, brute)},
                    {"fcl_vs_kd", compare(fcl, kd)}};
  if (s.cuda) {
    std::vector<Motion> gpu(n), gpu_one(n);
    solve(*s.cuda, queries, gpu);  // warm-up: module load and first allocations stay out of the timings
    solve(*s.cuda_one, queries, gpu_one);
    const Timing tg = timeMedian(repeats * kCudaRepeatFactor, [&] { solve(*s.cuda, queries, gpu); });
    const Timing tg1 = timeMedian(repeats * kCudaRepeatFactor, [&] { solve(*s.cuda_one, queries, gpu_one); });
    j["cuda"] = {{"qps", qps(n, tg)},
                 {"runs", tg.runs},
                 {"vs_kd_all_cores", tg.seconds > 0 ? tn.seconds / tg.seconds : 0.0},
                 {"one_thread_per_query", {{"qps", qps(n, tg1)}, {"runs", tg1.runs},
                                           {"vs_kd_all_cores", tg1.seconds > 0 ? tn.seconds / tg1.seconds : 0.0}}}};
    j["precision"]["cuda_vs_kd"] = compare(gpu, kd);
    j["precision"]["cuda_one_thread_vs_kd"] = compare(gpu_one, kd);
  }
  return j;
}

Mesh loadData(const fs::path& data, const char* rel, size_t triangles) {
  const fs::path p = data / rel;
  if (!fs::exists(p))
    throw Error("bench base: test data not found: " + p.string() + " (run from the project root or pass --data DIR)");
  Mesh m = loadMesh(p.string());
  return triangles > 0 ? simplifyMesh(m, triangles) : m;
}

}  // namespace

json runBaseBench(const BaseBenchOptions& o) {
  const fs::path data = o.data_dir;
  if (!fs::is_directory(data))
    throw Error("bench base: test data folder not found: " + o.data_dir +
                " (run from the project root or pass --data DIR)");
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  json out;
  out["schema"] = "settle.bench.base/1";
  const bool with_cuda = app::resolveBackend(o.backend) == "cuda";
  out["machine"] = {{"cpu", app::cpuModel()}, {"cores", cores}};
  out["backend"] = with_cuda ? "cuda" : "cpu";
  out["seed"] = o.seed;
  out["repeats"] = o.repeats;
  out["workloads"] = json::array();
  for (const Workload& w : kWorkloads) {
    Scene s;
    s.moving = loadData(data, kObject, w.moving_triangles);
    s.fixed = loadData(data, kArea, w.fixed_triangles);
    s.tol = defaultTolerance(s.moving, s.fixed);
    s.fcl_moving = std::make_unique<FclMesh>(s.moving);
    s.fcl_fixed = std::make_unique<FclMesh>(s.fixed);
    s.threads = o.threads > 0 ? o.threads : cores;
    BackendOptions one{s.tol, 1}, all{s.tol, s.threads};
    s.kd1 = makeCpuBackend(one);
    s.kd_all = makeCpuBackend(all);
    s.brute = makeBruteForceBackend(one);
#ifdef SETTLE_HAVE_CUDA
    if (with_cuda) {
      s.cuda = makeCudaBackend(all);
      s.cuda_one = makeCudaBackend(all, CudaOptions{1});
      out["machine"]["gpu"] = app::backendDevice(*s.cuda);
    }
#endif
    for (QueryBackend* b : {s.kd1.get(), s.kd_all.get(), s.brute.get(), s.cuda.get(), s.cuda_one.get()}) {
      if (!b) continue;
      b->addMesh(s.moving);
      b->addMesh(s.fixed);
    }
    // the same seeded queries near contact as the property test draws
    std::mt19937_64 rng(o.seed);
    const auto starts = sampleNearContact(s.moving, s.fixed, *s.fcl_moving, *s.fcl_fixed, o.queries, s.tol, rng);
    std::vector<TranslationQuery> tq;
    std::vector<RotationQuery> rq;
    for (const NearContactPose& p : starts) {
      tq.push_back(randomTranslation(p, s.moving, 0, 1, rng));
      rq.push_back(randomRotation(p, s.moving, 0, 1, rng));
    }
    const size_t brute_n = o.brute_queries > 0 ? o.brute_queries : w.brute_queries;
    json wj;
    wj["name"] = w.name;
    wj["moving"] = {{"file", kObject}, {"triangles", s.moving.triangles.size()}};
    wj["fixed"] = {{"file", kArea}, {"triangles", s.fixed.triangles.size()}};
    wj["tolerance"] = s.tol;
    wj["translate"] = benchKind(s, tq, brute_n, o.repeats);
    wj["rotate"] = benchKind(s, rq, brute_n, o.repeats);
    out["workloads"].push_back(wj);
  }
  // the targets
  const json& w0 = out["workloads"][0];
  const json& full = out["workloads"][1];
  const json& rot = w0["rotate"];
  const double rot_speedup = rot["fcl_stepping"]["kd_speedup"].get<double>();
  const bool rot_precise = rot["precision"]["kd_vs_brute"]["max_error"].get<double>() <=
                           rot["precision"]["fcl_vs_brute"]["max_error"].get<double>();
  const double brute_t = full["translate"]["brute_force"]["kd_speedup"].get<double>();
  const double brute_r = full["rotate"]["brute_force"]["kd_speedup"].get<double>();
  out["targets"] = {
      {"rotation_vs_fcl_stepping", {{"need", 20}, {"speedup", rot_speedup}, {"precision_equal_or_better", rot_precise},
                                    {"met", rot_speedup >= 20 && rot_precise}}},
      {"kd_vs_brute_full_mesh", {{"need", 10}, {"translate", brute_t}, {"rotate", brute_r},
                                 {"met", brute_t >= 10 && brute_r >= 10}}}};
  return out;
}

void printBaseBench(const json& r) {
  std::printf("settle bench base: seed %llu, medians of up to %d repeats, %s, %d cores%s%s\n",
              static_cast<unsigned long long>(r["seed"].get<uint64_t>()), r["repeats"].get<int>(),
              r["machine"]["cpu"].get<std::string>().c_str(), r["machine"]["cores"].get<int>(),
              r["machine"].contains("gpu") ? ", GPU " : "",
              r["machine"].contains("gpu") ? r["machine"]["gpu"].get<std::string>().c_str() : "");
  for (const json& w : r["workloads"]) {
    std::printf("\n%s: %s (%zu triangles) moving, %s (%zu triangles) fixed, tolerance %.3g m\n",
                w["name"].get<std::string>().c_str(), w["moving"]["file"].get<std::string>().c_str(),
                w["moving"]["triangles"].get<size_t>(), w["fixed"]["file"].get<std::string>().c_str(),
                w["fixed"]["triangles"].get<size_t>(), w["tolerance"].get<double>());
    std::printf("  %-10s %-22s %8s %12s %12s %12s %10s\n", "kind", "method", "queries", "queries/s", "kd speedup",
                "max error", "hit diffs");
    for (const char* kind : {"translate", "rotate"}) {
      const json& k = w[kind];
      const json& p = k["precision"];
      const char* unit = std::string(kind) == "rotate" ? "rad" : "m";
      auto row = [&](const char* method, size_t n, double qps, const char* speedup, const json* err) {
        char e[64] = "", d[32] = "";
        if (err) {
          std::snprintf(e, sizeof e, "%.2e %s", (*err)["max_error"].get<double>(), unit);
          std::snprintf(d, sizeof d, "%zu/%zu", (*err)["hit_disagreements"].get<size_t>(),
                        (*err)["queries"].get<size_t>());
        }
        std::printf("  %-10s %-22s %8zu %12.1f %12s %12s %10s\n", kind, method, n, qps, speedup, e, d);
      };
      char threads[64], sb[32], sf[32];
      std::snprintf(threads, sizeof threads, "kd-tree, %d threads", k["kd_all_cores"]["threads"].get<int>());
      std::snprintf(sb, sizeof sb, "%.1fx", k["brute_force"]["kd_speedup"].get<double>());
      std::snprintf(sf, sizeof sf, "%.1fx", k["fcl_stepping"]["kd_speedup"].get<double>());
      row("kd-tree, 1 thread", k["queries"].get<size_t>(), k["kd_1_thread"]["qps"].get<double>(), "",
          &p["kd_vs_brute"]);
      row(threads, k["queries"].get<size_t>(), k["kd_all_cores"]["qps"].get<double>(), "", &p["kd_all_cores_vs_kd"]);
      row("brute force, 1 thread", k["brute_force"]["queries"].get<size_t>(), k["brute_force"]["qps"].get<double>(), sb,
          nullptr);
      row("FCL stepping, 1 thread", k["queries"].get<size_t>(), k["fcl_stepping"]["qps"].get<double>(), sf,
          &p["fcl_vs_brute"]);
      if (k.contains("cuda")) {
        const json& c = k["cuda"];
        char sc[32], sc1[32];
        std::snprintf(sc, sizeof sc, "%.1fx cores", c["vs_kd_all_cores"].get<double>());
        std::snprintf(sc1, sizeof sc1, "%.1fx cores", c["one_thread_per_query"]["vs_kd_all_cores"].get<double>());
        row("CUDA", k["queries"].get<size_t>(), c["qps"].get<double>(), sc, &p["cuda_vs_kd"]);
        row("CUDA, 1 thread/query", k["queries"].get<size_t>(), c["one_thread_per_query"]["qps"].get<double>(), sc1,
            &p["cuda_one_thread_vs_kd"]);
      }
    }
    if (w["translate"].contains("cuda"))
      std::printf("  (CUDA rows: speed-up over the kd-tree on all cores, error against the kd-tree on 1 thread)\n");
    std::printf("  (%zu translations, %zu rotations hit; max error against brute force on its queries; FCL against "
                "the kd-tree on all: %.2e m, %.2e rad)\n",
                w["translate"]["hits"].get<size_t>(), w["rotate"]["hits"].get<size_t>(),
                w["translate"]["precision"]["fcl_vs_kd"]["max_error"].get<double>(),
                w["rotate"]["precision"]["fcl_vs_kd"]["max_error"].get<double>());
  }
  const json& t = r["targets"];
  std::printf("\ntargets: rotation vs FCL stepping on W0 %.1fx (need 20x, precision %s): %s; kd-tree vs brute force on "
              "the full mesh %.1fx translate, %.1fx rotate (need 10x): %s\n",
              t["rotation_vs_fcl_stepping"]["speedup"].get<double>(),
              t["rotation_vs_fcl_stepping"]["precision_equal_or_better"].get<bool>() ? "equal or better" : "worse",
              t["rotation_vs_fcl_stepping"]["met"].get<bool>() ? "met" : "MISSED",
              t["kd_vs_brute_full_mesh"]["translate"].get<double>(), t["kd_vs_brute_full_mesh"]["rotate"].get<double>(),
              t["kd_vs_brute_full_mesh"]["met"].get<bool>() ? "met" : "MISSED");
}

}  // namespace settle::bench
