// The CUDA backend answers as the CPU backend does: translations, rotations and contacts on random poses near contact
// of the YCB objects (simplified to 1000 triangles) with the areas, each area's queries in one batch over all objects
// (the planners' batches mix meshes too). Needs a CUDA device (ctest label gpu); skips without one.
// The data folder: $SETTLE_DATA_DIR if set (the device machine has no ../shared), else ../shared/data.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bench/fcl_stepping.h"
#include "settle/backend.h"
#include "settle/cuda_backend.h"
#include "settle/error.h"
#include "settle/grouped_queries.h"
#include "settle/io/mesh_io.h"
#include "settle/simplify.h"

namespace settle {
namespace {

namespace fs = std::filesystem;

constexpr size_t kObjectTriangles = 1000;

struct AreaSpec {
  const char* file;
  char up;
  size_t triangles;  // simplify to this many; 0 keeps the file's
  size_t starts;     // start poses per object
};
constexpr AreaSpec kAreas[] = {
    {"countertop.stl", 'z', 0, 24},
    {"busbin.stl", 'z', 1000, 12},
    {"cabinetbase.stl", 'z', 0, 12},
    {"dishwasher_rack_yup.stl", 'y', 1000, 12},
};

fs::path dataDir() {
  if (const char* env = std::getenv("SETTLE_DATA_DIR"); env && *env) return env;
  return SETTLE_DATA_DIR;
}

#define REQUIRE_CUDA()                                                                                      \
  do {                                                                                                      \
    if (!cudaAvailable()) GTEST_SKIP() << "no CUDA device found (cudaAvailable() is false): gpu test skipped"; \
  } while (0)

#define REQUIRE_DATA()                                                                                  \
  do {                                                                                                  \
    if (!fs::is_directory(dataDir() / "objects/ycb"))                                                   \
      GTEST_SKIP() << "test data not found in " << dataDir() << " (set SETTLE_DATA_DIR)";               \
  } while (0)

/// One area with every object: the meshes, their tolerance, and the queries of all objects' start poses.
struct AreaCase {
  std::string name;
  std::vector<Mesh> meshes;  // [0] the area, then the objects
  double tol = 0;
  std::vector<TranslationQuery> translations;
  std::vector<RotationQuery> rotations;
  std::vector<ContactQuery> start_contacts;  // starts within tolerance
};

/// A random rigid pose for the whole scene, so world poses other than the identity are exercised.
Pose randomScenePose(std::mt19937_64& rng) {
  Pose g = Pose::Identity();
  g.linear() = bench::randomOrientation(rng);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  g.translation() = Vec3(u(rng), u(rng), u(rng));
  return g;
}

const std::vector<AreaCase>& cases() {
  static const std::vector<AreaCase> all = [] {
    const fs::path data = dataDir();
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(data / "objects/ycb"))
      if (e.path().extension() == ".obj") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<Mesh> objects;
    for (const fs::path& f : files) objects.push_back(simplifyMesh(loadMesh(f.string()), kObjectTriangles));
    std::vector<AreaCase> out;
    uint64_t seed = 20260601;
    for (const AreaSpec& a : kAreas) {
      MeshLoadOptions load;
      load.up = a.up;
      Mesh area = loadMesh((data / "areas" / a.file).string(), load);
      if (a.triangles > 0) area = simplifyMesh(area, a.triangles);
      AreaCase c;
      c.name = a.file;
      for (const Mesh& o : objects) c.tol = std::max(c.tol, defaultTolerance(o, area));
      c.meshes.push_back(area);
      const bench::FclMesh fcl_area(area);
      for (size_t k = 0; k < objects.size(); ++k) {
        const MeshId moving = static_cast<MeshId>(k + 1), fixed = 0;
        c.meshes.push_back(objects[k]);
        const bench::FclMesh fcl_object(objects[k]);
        std::mt19937_64 rng(seed++);
        const Pose g = randomScenePose(rng);
        for (const auto& s : bench::sampleNearContact(objects[k], area, fcl_object, fcl_area, a.starts, c.tol, rng)) {
          TranslationQuery t = bench::randomTranslation(s, objects[k], moving, fixed, rng);
          t.moving_pose = g * t.moving_pose;
          t.fixed_pose = g;
          t.direction = g.linear() * t.direction;
          c.translations.push_back(t);
          RotationQuery r = bench::randomRotation(s, objects[k], moving, fixed, rng);
          r.moving_pose = g * r.moving_pose;
          r.fixed_pose = g;
          r.axis = g.linear() * r.axis;
          r.axis_point = g * r.axis_point;
          c.rotations.push_back(r);
          if (s.gap <= c.tol) c.start_contacts.push_back({moving, fixed, g * s.moving_pose, g});
        }
      }
      out.push_back(std::move(c));
    }
    return out;
  }();
  return all;
}

std::unique_ptr<QueryBackend> withMeshes(std::unique_ptr<QueryBackend> b, const AreaCase& c) {
  for (const Mesh& m : c.meshes) b->addMesh(m);
  return b;
}

bool sameAmount(double a, double b) {
  return a == b || std::abs(a - b) <= 1e-9 * std::max({std::abs(a), std::abs(b), 1e-12});
}

bool sameVec(const Vec3& a, const Vec3& b, double scale) { return (a - b).norm() <= 1e-9 * std::max(scale, 1e-12); }

/// Same contacts in the same order (both backends finish them alike): kinds and features exact, points and normals
/// to 1e-9 (relative to the tolerance for points).
bool sameContacts(const Contacts& a, const Contacts& b, double tol, std::string& why) {
  if (a.size() != b.size()) {
    why = std::to_string(a.size()) + " contacts against " + std::to_string(b.size());
    return false;
  }
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].kind != b[i].kind || a[i].moving_feature != b[i].moving_feature ||
        a[i].fixed_feature != b[i].fixed_feature) {
      why = "contact " + std::to_string(i) + " is another feature pair";
      return false;
    }
    if (!sameVec(a[i].point, b[i].point, tol) || !sameVec(a[i].normal, b[i].normal, 1.0)) {
      why = "contact " + std::to_string(i) + " has another point or normal";
      return false;
    }
  }
  return true;
}

/// Mismatches of one check, the first few described.
struct Mismatches {
  size_t count = 0;
  std::vector<std::string> examples;
  void add(const std::string& what) {
    if (count++ < 5) examples.push_back(what);
  }
  void expectNone(const char* check) const {
    EXPECT_EQ(count, 0u) << check;
    for (const auto& e : examples) ADD_FAILURE() << check << ": " << e;
  }
};

std::string answer(const Motion& m) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g %s", m.amount, m.hit ? "hit" : "miss");
  return buf;
}

template <class Q>
void compareMotions(const std::string& what, const std::vector<Q>& q, const std::vector<Motion>& cpu,
                    const std::vector<Motion>& gpu, Mismatches& bad) {
  ASSERT_EQ(cpu.size(), gpu.size());
  for (size_t i = 0; i < q.size(); ++i)
    if (cpu[i].hit != gpu[i].hit || !sameAmount(cpu[i].amount, gpu[i].amount))
      bad.add(what + " query " + std::to_string(i) + " (moving mesh " + std::to_string(q[i].moving) + "): cpu " +
              answer(cpu[i]) + ", cuda " + answer(gpu[i]));
}

/// The CUDA configurations under test: slices per batch, one thread per query (the CPU's loop), an uneven slice
/// count, and one contact slot (every contact query overflows and runs again).
struct Variant {
  const char* name;
  CudaOptions options;
};
const Variant kVariants[] = {
    {"auto", {}},
    {"one thread per query", {1, 0, 0}},
    {"7 slices", {7, 0, 0}},
    {"1 contact slot", {0, 0, 1}},
};

TEST(CudaBackend, MatchesCpuOnRealMeshes) {
  REQUIRE_CUDA();
  REQUIRE_DATA();
  std::printf("[ cuda ] device: %s\n", cudaDeviceName().c_str());
  size_t translations = 0, rotations = 0, contact_queries = 0, contact_points = 0, t_hits = 0, r_hits = 0;
  Mismatches t_bad, r_bad, c_bad;
  for (const AreaCase& c : cases()) {
    BackendOptions o;
    o.tolerance = c.tol;
    auto cpu = withMeshes(makeCpuBackend(o), c);
    std::vector<Motion> ct(c.translations.size()), cr(c.rotations.size());
    cpu->translate(c.translations, ct);
    cpu->rotate(c.rotations, cr);
    // contacts where the CPU's motions stop, at starts within tolerance, and the stops again with 3x the tolerance
    std::vector<ContactQuery> cq = c.start_contacts;
    for (size_t i = 0; i < ct.size(); ++i)
      if (ct[i].hit) {
        const TranslationQuery& t = c.translations[i];
        cq.push_back({t.moving, t.fixed, bench::translatedPose(t, ct[i].amount), t.fixed_pose});
      }
    for (size_t i = 0; i < cr.size(); ++i)
      if (cr[i].hit) {
        const RotationQuery& r = c.rotations[i];
        cq.push_back({r.moving, r.fixed, bench::rotatedPose(r, cr[i].amount), r.fixed_pose});
      }
    for (size_t i = 0, n = cq.size(); i < n; ++i) cq.push_back({cq[i].moving, cq[i].fixed, cq[i].moving_pose,
                                                                 cq[i].fixed_pose, 3 * c.tol});
    std::vector<Contacts> cc(cq.size());
    cpu->contacts(cq, cc);

    translations += ct.size();
    rotations += cr.size();
    contact_queries += cq.size();
    for (const Motion& m : ct) t_hits += m.hit;
    for (const Motion& m : cr) r_hits += m.hit;
    for (const Contacts& k : cc) contact_points += k.size();

    for (const Variant& v : kVariants) {
      auto gpu = withMeshes(makeCudaBackend(o, v.options), c);
      EXPECT_EQ(gpu->name(), "cuda");
      const std::string where = c.name + ", " + v.name + ":";
      std::vector<Motion> gt(ct.size()), gr(cr.size());
      gpu->translate(c.translations, gt);
      gpu->rotate(c.rotations, gr);
      compareMotions(where + " translate", c.translations, ct, gt, t_bad);
      compareMotions(where + " rotate", c.rotations, cr, gr, r_bad);
      // started half way to the CPU's first contact (or limit), as a later round of grouped queries starts
      std::vector<double> searched(cr.size());
      for (size_t i = 0; i < cr.size(); ++i) searched[i] = 0.5 * cr[i].amount;
      std::vector<Motion> gf(cr.size());
      gpu->rotateFrom(c.rotations, searched, gf);
      compareMotions(where + " rotate from half way", c.rotations, cr, gf, r_bad);
      // in groups of three (as the links one joint turns), through the default rounds: each group's least share of
      // its queries' limits is the least of the CPU's answers alone
      const size_t groups = (cr.size() + 2) / 3;
      std::vector<size_t> group(cr.size());
      for (size_t i = 0; i < cr.size(); ++i) group[i] = i / 3;
      std::vector<Motion> gg(cr.size());
      rotateTogether(*gpu, c.rotations, group, groups, gg);
      std::vector<double> least_cpu(groups, 2.0), least_gpu(groups, 2.0);
      for (size_t i = 0; i < cr.size(); ++i) {
        const double limit = c.rotations[i].max_angle;
        if (cr[i].hit) least_cpu[group[i]] = std::min(least_cpu[group[i]], cr[i].amount / limit);
        if (gg[i].hit) least_gpu[group[i]] = std::min(least_gpu[group[i]], gg[i].amount / limit);
      }
      for (size_t g = 0; g < groups; ++g)
        if (!sameAmount(least_cpu[g], least_gpu[g]))
          r_bad.add(where + " grouped rotations, group " + std::to_string(g) + ": cpu " +
                    std::to_string(least_cpu[g]) + ", cuda " + std::to_string(least_gpu[g]));
      std::vector<Contacts> gc(cq.size());
      gpu->contacts(cq, gc);
      for (size_t i = 0; i < cq.size(); ++i) {
        std::string why;
        if (!sameContacts(cc[i], gc[i], c.tol, why))
          c_bad.add(where + " contacts query " + std::to_string(i) + ": " + why);
      }
    }
  }
  std::printf("[ cuda ] %zu translations (%zu hit), %zu rotations (%zu hit), %zu contact queries (%zu points), "
              "each on %zu CUDA configurations\n",
              translations, t_hits, rotations, r_hits, contact_queries, contact_points, std::size(kVariants));
  EXPECT_GE(translations, 400u);
  EXPECT_GE(t_hits, translations / 2);
  EXPECT_GE(r_hits, rotations / 3);
  t_bad.expectNone("translate: cuda differs from cpu");
  r_bad.expectNone("rotate: cuda differs from cpu");
  c_bad.expectNone("contacts: cuda differs from cpu");
}

TEST(CudaBackend, SmallBatchesAndErrors) {
  REQUIRE_CUDA();
  REQUIRE_DATA();
  const AreaCase& c = cases().front();
  BackendOptions o;
  o.tolerance = c.tol;
  auto cpu = withMeshes(makeCpuBackend(o), c);
  auto gpu = withMeshes(makeCudaBackend(o), c);
  // one query at a time, and an empty batch
  for (size_t i = 0; i < std::min<size_t>(c.rotations.size(), 8); ++i) {
    Motion a, b;
    cpu->rotate({&c.rotations[i], 1}, {&a, 1});
    gpu->rotate({&c.rotations[i], 1}, {&b, 1});
    EXPECT_EQ(a.hit, b.hit) << i;
    EXPECT_TRUE(sameAmount(a.amount, b.amount)) << i << ": " << answer(a) << " vs " << answer(b);
  }
  gpu->translate({}, {});
  gpu->contacts({}, {});
  // bad input is refused as the CPU refuses it
  TranslationQuery bad = c.translations.front();
  bad.fixed = 999;
  Motion m;
  EXPECT_THROW(gpu->translate({&bad, 1}, {&m, 1}), Error);
  std::vector<Motion> too_few;
  EXPECT_THROW(gpu->rotate(std::span<const RotationQuery>(c.rotations), too_few), Error);
  EXPECT_THROW(makeCudaBackend(o, {0, 99, 0}), Error);
}

}  // namespace
}  // namespace settle
