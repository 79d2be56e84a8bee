// Every YCB object (simplified to 1000 triangles) with the project's own hand and, in the slow-labelled build of this
// file, the real Schunk SDH from the test data: at least 5 force-closure grasps each and at least one kept (grasps
// below GraspParams::min_weight are rejected), no link of the top-10 grasps inside the object deeper than a few
// tolerances (brute force, independent of the planner's queries), and the top-10 shaken in Bullet (the independent
// check of `settle validate --grasps`). Prints the table the issue asks for; the share that holds must stay at or
// above what it reached: 89% with the project's hand and 82% with the SDH when this test was written, 96% with the
// project's hand (67 of 70) once weak grasps were rejected (the target is 90%). The SDH fell to 70% (46 of 66) in
// session 4: the shake test's object shape then was Bullet's GImpact, which missed link contacts (2-3 of the 5-6
// links the planner reports touching). With tetrahedra kept inside the surface (physics/bullet_shapes.h) and grasps
// whose fingers cross each other rejected, session 5 measured 92% with the SDH (59 of 64) and 97% with the
// project's hand (64 of 66); with fingers that stop at each other, 91% (58 of 64) and 97% (65 of 67). Session 6
// tried planning again with more turns where fewer than ten grasps were kept (GraspParams::max_turns 4): ten grasps
// on nearly every object, but the project's hand held 75 of 80 (94%) and the SDH 62 of 77 (81%; Banana 3 of 10,
// CrackerBox 4 of 7), so it stays an option. The floors leave room for Bullet's step-to-step noise (a grasp or two
// an object).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "physics/bullet_grasp.h"
#include "physics/forked_runs.h"
#include "settle/asset_gripper.h"
#include "settle/backend.h"
#include "settle/grasp.h"
#include "settle/io/gripper_io.h"
#include "settle/io/mesh_io.h"
#include "settle/simplify.h"
#include "test_support.h"

namespace settle {
namespace {

namespace fs = std::filesystem;

/// The deepest a vertex of a link lies inside the object, or a vertex of the object inside a link (0: none inside).
double deepestInside(const Mesh& object, const Gripper& g, const std::vector<Pose>& poses) {
  double deepest = 0;
  for (size_t l = 0; l < g.links.size(); ++l) {
    const Mesh& link = g.links[l].mesh;
    if (link.triangles.empty()) continue;
    const Mesh posed = transformed(link, poses[l]);
    const Eigen::AlignedBox3d box = posed.bounds;
    for (const Vec3& v : posed.vertices)
      if (object.bounds.contains(v) && test::insideClosedMesh(object, v)) deepest = std::max(deepest, test::distanceToSurface(object, v));
    if (!link.stats.watertight) continue;  // an open link has no inside to test object vertices against
    for (const Vec3& v : object.vertices)
      if (box.contains(v) && test::insideClosedMesh(posed, v)) deepest = std::max(deepest, test::distanceToSurface(posed, v));
  }
  return deepest;
}

struct GripperCase {
  const char* name;
  double min_share;  // of the top-10 grasps of the eight objects that hold in the shake test
};

Gripper loadCase(const GripperCase& c) {
  if (std::string(c.name) == "settle_hand") return makeSettleHand();
  const fs::path urdf = test::dataDir() / "grippers/schunk_description/urdf/sdh.urdf";
  return loadGripper(urdf, fs::path(SETTLE_SOURCE_DIR) / "assets/grippers/hands/schunk_sdh.hand.json");
}

class GraspIntegration : public ::testing::TestWithParam<GripperCase> {};

TEST_P(GraspIntegration, EveryYcbObjectHasForceClosureGraspsThatHoldInTheShakeTest) {
  const fs::path data = test::dataDir();
  if (data.empty()) GTEST_SKIP() << "test data (../shared/data) not found";
  const GripperCase& c = GetParam();
  const Gripper gripper = loadCase(c);
  std::vector<fs::path> objects;
  for (const auto& e : fs::directory_iterator(data / "objects" / "ycb"))
    if (e.path().extension() == ".obj") objects.push_back(e.path());
  std::sort(objects.begin(), objects.end());
  ASSERT_EQ(objects.size(), 8u);
  // SETTLE_INTEGRATION_OBJECTS=Banana,PowerDrill: only these (the share is then not checked)
  const char* only = std::getenv("SETTLE_INTEGRATION_OBJECTS");
  if (only) {
    const std::string list = std::string(",") + only + ",";
    std::erase_if(objects, [&](const fs::path& f) { return list.find("," + f.stem().string() + ",") == std::string::npos; });
  }
  int checked = 0, held = 0;
  std::printf("%-14s %-12s %10s %10s %9s %12s %s\n", "object", "gripper", "candidates", "fc grasps", "plan ms",
              "deepest mm", "held in the shake test");
  for (const fs::path& file : objects) {
    const Mesh object = simplifyMesh(loadMesh(file.string()), 1000);
    BackendOptions bo;
    bo.tolerance = defaultTolerance(object, object);
    auto backend = makeCpuBackend(bo);
    GraspParams params;
    const GraspResult r = planGrasps(object, gripper, params, *backend);
    EXPECT_GE(r.force_closure, 5) << file.stem() << " with " << c.name;
    EXPECT_GE(r.grasps.size(), 1u) << file.stem() << " with " << c.name << ": every grasp rejected as weak";
    physics::GraspShake shake(loadMesh(file.string()), object, gripper);
    int ok = 0;
    double deepest = 0;
    for (const Grasp& g : r.grasps) {
      const JointValues q = jointValues(gripper, g.joints, zeroValues(gripper));
      const double depth = deepestInside(object, gripper, linkPoses(gripper, q, g.base_pose));
      deepest = std::max(deepest, depth);
      EXPECT_LE(depth, 10 * bo.tolerance) << file.stem() << " grasp " << g.rank << ": a link is inside the object";
    }
    // the shakes side by side, one process a core (Bullet is not thread-safe)
    physics::runForked(
        r.grasps.size(), int(std::max(1u, std::thread::hardware_concurrency())), physics::kShakeRecord,
        [&](size_t i) {
          const Grasp& g = r.grasps[i];
          return physics::toRecord(shake.shake(jointValues(gripper, g.joints, zeroValues(gripper)), g.base_pose));
        },
        [&](size_t, const std::vector<double>& record) { ok += physics::shakeFromRecord(record).held; });
    checked += static_cast<int>(r.grasps.size());
    held += ok;
    std::printf("%-14s %-12s %10d %10d %9.0f %12.4f %d of %zu\n", file.stem().c_str(), c.name, r.candidates,
                r.force_closure, r.timing.total_ms, 1000 * deepest, ok, r.grasps.size());
    std::fflush(stdout);
  }
  const double share = checked ? double(held) / checked : 0;
  std::printf("%s: %d of %d top-10 grasps held (%.0f%%)\n", c.name, held, checked, 100 * share);
  if (!only) EXPECT_GE(share, c.min_share) << c.name;
}

// The SDH's links are 400-triangle meshes: planning takes about a minute an object here, so it has its own
// executable, label slow.
#ifdef SETTLE_INTEGRATION_SDH
INSTANTIATE_TEST_SUITE_P(Sdh, GraspIntegration, ::testing::Values(GripperCase{"schunk_sdh", 0.85}),
                         [](const auto& info) { return std::string(info.param.name); });
#else
INSTANTIATE_TEST_SUITE_P(SettleHand, GraspIntegration, ::testing::Values(GripperCase{"settle_hand", 0.95}),
                         [](const auto& info) { return std::string(info.param.name); });
#endif

}  // namespace
}  // namespace settle
