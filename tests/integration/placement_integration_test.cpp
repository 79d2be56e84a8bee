// Every YCB object (simplified to 1000 triangles) on the counter top, in the bus bin and in the dish rack: at least
// one stable placement each, and the top-10 placements released in Bullet (the independent check of settle
// validate). Prints the table the issue asks for; the share that holds must stay at or above what it reached when
// this test was written (the target, 90% everywhere, is not reached yet: see tests/bench/RESULTS.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "physics/bullet_check.h"
#include "settle/backend.h"
#include "settle/io/mesh_io.h"
#include "settle/placement.h"
#include "settle/simplify.h"
#include "test_support.h"

namespace settle {
namespace {

namespace fs = std::filesystem;

struct AreaCase {
  const char* file;
  char up;
  double min_share;  // of all top-10 placements of the eight objects that hold in Bullet
};

class PlacementIntegration : public ::testing::TestWithParam<AreaCase> {};

TEST_P(PlacementIntegration, EveryYcbObjectHasStablePlacementsThatHoldInBullet) {
  const fs::path data = test::dataDir();
  if (data.empty()) GTEST_SKIP() << "test data (../shared/data) not found";
  const AreaCase& c = GetParam();
  const Mesh area = loadMesh((data / "areas" / c.file).string(), {1.0, c.up});
  std::vector<fs::path> objects;
  for (const auto& e : fs::directory_iterator(data / "objects" / "ycb"))
    if (e.path().extension() == ".obj") objects.push_back(e.path());
  std::sort(objects.begin(), objects.end());
  ASSERT_EQ(objects.size(), 8u);

  PlacementParams p;
  p.orientations = 6;
  p.com = CentreOfMass::VolumeCentroid;  // what Bullet's rigid body has
  int checked = 0, held = 0;
  std::printf("%-14s %-22s %7s %9s %s\n", "object", "area", "stable", "plan ms", "held in Bullet");
  for (const fs::path& file : objects) {
    const Mesh object = simplifyMesh(loadMesh(file.string()), 1000);
    BackendOptions bo;
    bo.tolerance = defaultTolerance(object, area);
    auto backend = makeCpuBackend(bo);
    const PlacementResult r = planPlacements(object, area, p, *backend);
    EXPECT_GE(r.placements.size(), 1u) << file.stem() << " on " << c.file << ": no stable placement";
    physics::BulletScene bullet(loadMesh(file.string()), area);
    int ok = 0;
    for (const Placement& pl : r.placements) ok += bullet.hold(pl.pose, r.gravity).held;
    checked += static_cast<int>(r.placements.size());
    held += ok;
    std::printf("%-14s %-22s %7d %9.0f %d of %zu\n", file.stem().c_str(), c.file, r.stable_count, r.timing.total_ms, ok,
                r.placements.size());
    std::fflush(stdout);
  }
  const double share = checked ? double(held) / checked : 0;
  std::printf("%s: %d of %d top-10 placements held (%.0f%%)\n", c.file, held, checked, 100 * share);
  EXPECT_GE(share, c.min_share) << c.file;
}

// The dish rack (19,568 triangles of wire) makes Bullet slow, minutes an object: its own executable, label slow.
#ifdef SETTLE_INTEGRATION_RACK
INSTANTIATE_TEST_SUITE_P(YcbRack, PlacementIntegration, ::testing::Values(AreaCase{"dishwasher_rack_yup.stl", 'y', 0.20}),
                         [](const auto& info) { return std::string(fs::path(info.param.file).stem()); });
#else
INSTANTIATE_TEST_SUITE_P(YcbAreas, PlacementIntegration,
                         ::testing::Values(AreaCase{"countertop.stl", 'z', 0.70}, AreaCase{"busbin.stl", 'z', 0.70}),
                         [](const auto& info) { return std::string(fs::path(info.param.file).stem()); });
#endif

}  // namespace
}  // namespace settle
