// Every YCB object (simplified to 1000 triangles) on the counter top, in the bus bin and in the dish rack: at least
// one stable placement each, and the top-10 placements released in Bullet (the independent check of settle
// validate). Prints the table the issue asks for; the share that holds must reach the 90% on the counter top
// and in the bus bin (94% each when the floors were raised: steadiness in the quality and the failure direction
// across the nearest hull edge, see README "settle place"). The dish rack (wire only: no support on a face of the area
// there, so steadiness cannot help) went from about 25% to 42% (25 of 59) with the failure direction alone, and to 52%
// (25 of 48) with support on wires tipping about their crest (edge_radius): boxes balanced on one 4 mm post end or
// wire are no longer rated stable. Most failures left are cans (MasterChefCan 2 of 10) rolling off inclined wires.
// Session 5 made Bullet's object tetrahedra stay inside its surface (Bullet's own stuck out by up to 4 mm, little
// feet that caught on the wires): the same placements then hold 20 of 48 (42%; MasterChefCan 1 of 10), and the
// floor follows. Counter top 95% and bus bin 92% with the new shape. Session 7 looked at the MasterChefCan's top
// placements in the rack: lying tilted about 19 degrees on two wires with its rim against the side wires, a ladder
// whose every contact normal pushes it down the slope (with friction 0.5-0.6 it needs 28-37 degrees to stand), which
// Bullet slides flat. Equilibrium with friction (balance) rejects it, but on for every pose it leaves the Banana no
// placement, and every can pose has wire contacts steeper than 80 degrees, so no steepness threshold singles out
// walls: it needs contact normals of the wires' crests, or a rolling rule for round objects on wires. Session 8 added
// both (cradles: equilibrium with friction, torques included, for poses on wires that the plane heuristic rejects,
// with the object's normals where it is smooth): every object now has a placement (the Banana had none that held
// before either), 23 of 52 hold (44%). Most failures left move a few millimetres and turn 5 to 10 degrees, and
// Bullet itself does that on wires: released again where Bullet let a placement come to rest (SETTLE_INTEGRATION_SELF),
// the CrackerBox's held 5 of 9; the CrackerBox settled from 12 drops on a synthetic grid of 2 mm rods and released
// again held 8 of 12 (7 without the 1 mm release lift, 5 with two friction directions, 3 of 10 with 100 solver
// iterations, 2 of 11 as GImpact's triangles). The 1 cm and 5 degree rule then cannot confirm 90% of any planner's
// wire placements. Session 15 looked at the MasterChefCan again: its best placements lay on its side across a post's
// end and the rim wire, hanging outside the rack, held only by the width of one facet of the simplified can (1.5 cm,
// a margin of 9 degrees a round can lacks); Bullet dropped them. Smooth support (a curved part of the object on a
// wire touches it at one point: requireSmoothSupport) took them out: 32 of 58 hold (55%; MasterChefCan 6 of 10,
// CrackerBox 9 of 10, TomatoSoupCan 5 of 10), counter top 74 of 80 as without it, bus bin 75 of 80 (76 without).
// Session 16 planned the rack from 24 initial orientations instead of 6 (faces down and turns about gravity; on wires
// few starts end stable: the Banana had one stable pose): 45 of 79 hold (57%), where 32 of 58 did, and every object
// has at least three that hold (the Banana 3 of 9, Scissors 7 of 10, MustardBottle 7 of 10, where they had 0 of 1,
// 1 of 5, 3 of 5). The counter top with 24 held 71 of 80 (89%; 74 with 6), so the other areas keep 6.
// Session 17: steadiness on the rack (nothing there rests on a face, so it rated zero for every pose) from the tipping
// margin (steadyMargin), and trees 8 deep (2-3 times the distinct stable poses to rank): 51 of 80 hold (64%; PowerDrill
// 8 of 10 where 4, Banana 5 of 10 where 3 of 9); the floor follows to 60%.
// Session 19: the judge's collision margins, 0.5 mm a shape since the first commit, made the rack's 4 mm wires touch
// as 6 mm ones, and poses on them settled 3-15 degrees away from where the meshes rest; at 0.1 mm (BulletParams)
// the same placements hold 65 of 80 (81%), the counter top 80 of 80 and the bus bin 79 of 80, and poses the planner
// rejects with the centre of mass 5 mm or more outside the support still fail (of 30 such poses of three objects,
// 2 held at 0.5 mm, 1 at 0.1 mm). The floors follow.
// Session 20: a second judge, ODE (physics/ode_check.h), beside Bullet, whose verdicts on thin wires are chaotic (a
// faceted can across two 4 mm rods rolls off its own rest there; ODE keeps it): counter top 80 of 80 in ODE, bus bin
// 73 of 80, rack 66 of 80, where only 6 of the rack's 80 fail in both engines. Its floors: 95%, 85%, 75%.
// Session 21: the object's pieces look for contacts 5 mm out instead of Bullet's default 4 cm (bullet_shapes.cpp):
// the rack's 80 holds take a minute instead of 40, and hold 67 (84%); counter top 80, bus bin 80 of 80.
// Session 23: Bullet's distances were millimetres wrong between millimetre pieces in a world of metres (its tolerances
// are tuned for bodies of a metre; the shake test already ran 100 times larger): in Bullet's world 100 times the
// scene (kWorldScale, bullet_shapes.h) the same rack placements hold 78 of 80 (98%), where 69; counter top and bus bin
// 80 of 80 as before, and poses the planner leaves unstable still fail (4 of 80 held either way). The rack's floor
// is the 90%.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "physics/bullet_check.h"
#include "physics/forked_runs.h"
#include "physics/ode_check.h"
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
  int orientations;  // extra initial orientations (PlacementParams::orientations)
  int depth;         // largest tree depth (PlacementParams::depth)
  double min_ode_share;  // the same in ODE, the second judge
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
  // For looking into failures (the share is then not checked): SETTLE_INTEGRATION_OBJECTS=Banana,PowerDrill plans only
  // these, SETTLE_INTEGRATION_TOP=N keeps N placements, SETTLE_INTEGRATION_TIPPING=DEG sets the tipping angle,
  // SETTLE_INTEGRATION_EDGE_MM=MM the edge radius, SETTLE_INTEGRATION_FRICTION=MU the planner's friction,
  // SETTLE_INTEGRATION_SMOOTH=0|1 smooth support, SETTLE_INTEGRATION_ORIENTATIONS=N the initial orientations,
  // SETTLE_INTEGRATION_DEPTH=N the largest tree depth and
  // SETTLE_INTEGRATION_BALANCE=0|1 the equilibrium check, SETTLE_INTEGRATION_MARGIN_MM=MM Bullet's collision margin,
  // SETTLE_INTEGRATION_ITERATIONS=N Bullet's solver iterations;
  // SETTLE_INTEGRATION_VERBOSE prints one line per placement (hull, margins, what Bullet did) either way, and
  // SETTLE_INTEGRATION_SELF also lets Bullet settle each placement and releases it again where Bullet came to rest:
  // how far Bullet agrees with itself there.
  const char* only = std::getenv("SETTLE_INTEGRATION_OBJECTS");
  const char* top = std::getenv("SETTLE_INTEGRATION_TOP");
  const char* tip = std::getenv("SETTLE_INTEGRATION_TIPPING");
  const char* edge = std::getenv("SETTLE_INTEGRATION_EDGE_MM");
  const char* balance = std::getenv("SETTLE_INTEGRATION_BALANCE");
  const char* friction = std::getenv("SETTLE_INTEGRATION_FRICTION");
  const char* smooth = std::getenv("SETTLE_INTEGRATION_SMOOTH");
  const char* orientations = std::getenv("SETTLE_INTEGRATION_ORIENTATIONS");
  const char* margin = std::getenv("SETTLE_INTEGRATION_MARGIN_MM");
  const char* iterations = std::getenv("SETTLE_INTEGRATION_ITERATIONS");
  const bool exploring =
      only || top || tip || edge || balance || friction || smooth || orientations || margin || iterations;
  const bool verbose = std::getenv("SETTLE_INTEGRATION_VERBOSE") != nullptr;
  if (only) {
    const std::string list = std::string(",") + only + ",";
    std::erase_if(objects, [&](const fs::path& f) { return list.find("," + f.stem().string() + ",") == std::string::npos; });
  }

  PlacementParams p;
  if (top) p.top = std::max(1, std::atoi(top));
  if (tip) p.tipping_angle = std::atof(tip);
  if (edge) p.edge_radius = std::atof(edge) / 1000;
  if (balance) p.balance = std::atoi(balance) != 0;
  if (friction) p.friction = std::atof(friction);
  if (smooth) p.smooth_support = std::atoi(smooth) != 0;
  p.orientations = orientations ? std::max(0, std::atoi(orientations)) : c.orientations;
  p.com = CentreOfMass::VolumeCentroid;  // what Bullet's rigid body has
  p.depth = c.depth;
  if (const char* d = std::getenv("SETTLE_INTEGRATION_DEPTH")) p.depth = std::max(1, std::atoi(d));
  int checked = 0, held = 0, ode_held = 0, both_held = 0;
  std::printf("%-14s %-22s %7s %9s %s\n", "object", "area", "stable", "plan ms", "held in Bullet");
  for (const fs::path& file : objects) {
    const Mesh object = simplifyMesh(loadMesh(file.string()), 1000);
    BackendOptions bo;
    bo.tolerance = defaultTolerance(object, area);
    auto backend = makeCpuBackend(bo);
    const PlacementResult r = planPlacements(object, area, p, *backend);
    EXPECT_GE(r.placements.size(), 1u) << file.stem() << " on " << c.file << ": no stable placement";
    physics::BulletParams judge;
    if (margin) judge.margin = std::atof(margin) / 1000;
    if (iterations) judge.solver_iterations = std::max(1, std::atoi(iterations));
    physics::BulletScene bullet(loadMesh(file.string()), area, judge);
    // the holds side by side, one process a core (Bullet is not thread-safe)
    std::vector<physics::HoldResult> holds;
    physics::runForked(
        r.placements.size(), int(std::max(1u, std::thread::hardware_concurrency())), physics::kHoldRecord,
        [&](size_t i) { return physics::toRecord(bullet.hold(r.placements[i].pose, r.gravity)); },
        [&](size_t, const std::vector<double>& record) { holds.push_back(physics::holdFromRecord(record)); });
    // the second judge beside it (seconds where Bullet takes minutes on the rack): a verdict both give is physics
    physics::OdeScene ode(loadMesh(file.string()), area);
    int ok = 0, ode_ok = 0, both_ok = 0;
    for (size_t i = 0; i < r.placements.size(); ++i) {
      const Placement& pl = r.placements[i];
      const physics::HoldResult& h = holds[i];
      const bool ode_held = ode.hold(pl.pose, r.gravity).held;
      ok += h.held;
      ode_ok += ode_held;
      both_ok += h.held && ode_held;
      if (std::getenv("SETTLE_INTEGRATION_SELF")) {
        const physics::SettleResult s = bullet.settle(pl.pose, r.gravity, 5.0);
        const physics::HoldResult h2 = bullet.hold(s.final_pose, r.gravity);
        std::printf("  #%d planned pose %s; Bullet's rest (%s after %.2f s) released again: moved %.2f cm turned %.1f "
                    "deg %s\n", pl.rank, h.held ? "held" : "FAILS", s.rested ? "still" : "not still", s.simulated_s,
                    100 * h2.moved, h2.turned * 180 / M_PI, h2.held ? "held" : "FAILS");
      }
      if (verbose) {
        double width = INFINITY;  // of the support hull: the least extent across one of its edges
        const auto& hull = pl.support_hull;
        for (size_t i = 0; i < hull.size(); ++i) {
          const Vec3 e = (hull[(i + 1) % hull.size()] - hull[i]).normalized();
          double w = 0;
          for (const Vec3& q : hull) w = std::max(w, ((q - hull[i]) - e * e.dot(q - hull[i])).norm());
          width = std::min(width, w);
        }
        const double height = hull.empty() ? 0 : (pl.com - hull[0]).dot(-r.gravity);
        std::printf("  #%d q %.3f contacts %2zu hull %zu width %5.1f mm (%.3f of size) h %5.1f mm d %5.1f mm "
                    "margin %5.1f deg level %5.1f deg%s  moved %6.2f cm turned %6.1f deg %s\n",
                    pl.rank, pl.quality, pl.contacts.size(), hull.size(), 1000 * width, width / object.diagonal(),
                    1000 * height, 1000 * height * std::tan(pl.margin), pl.margin * 180 / M_PI,
                    pl.level_margin * 180 / M_PI, pl.leaning ? " leaning" : "", 100 * h.moved, h.turned * 180 / M_PI,
                    h.held ? "held" : "FAILS");
        if (!h.held) {
          const Eigen::AngleAxisd turn(h.final_pose.linear() * pl.pose.linear().transpose());
          const Vec3 shift = h.final_pose * (pl.pose.inverse() * pl.com) - pl.com;
          std::printf("      at %.3f %.3f %.3f: com moved by %.1f %.1f %.1f mm, turned about %.2f %.2f %.2f\n",
                      pl.com.x(), pl.com.y(), pl.com.z(), 1000 * shift.x(), 1000 * shift.y(), 1000 * shift.z(),
                      turn.axis().x(), turn.axis().y(), turn.axis().z());
        }
      }
    }
    checked += static_cast<int>(r.placements.size());
    held += ok;
    ode_held += ode_ok;
    both_held += both_ok;
    std::printf("%-14s %-22s %7d %9.0f %d of %zu (ODE %d, both %d)\n", file.stem().c_str(), c.file, r.stable_count,
                r.timing.total_ms, ok, r.placements.size(), ode_ok, both_ok);
    std::fflush(stdout);
  }
  const double share = checked ? double(held) / checked : 0;
  const double ode_share = checked ? double(ode_held) / checked : 0;
  std::printf("%s: %d of %d top-10 placements held (%.0f%%); in ODE %d (%.0f%%), in both %d (%.0f%%)\n", c.file, held,
              checked, 100 * share, ode_held, 100 * ode_share, both_held, checked ? 100.0 * both_held / checked : 0.0);
  if (!exploring) EXPECT_GE(share, c.min_share) << c.file;
  if (!exploring) EXPECT_GE(ode_share, c.min_ode_share) << c.file << " (ODE)";
}

// The dish rack (19,568 triangles of wire, 24 orientations, trees 8 deep): its own executable, a minute on 2 cores.
#ifdef SETTLE_INTEGRATION_RACK
INSTANTIATE_TEST_SUITE_P(YcbRack, PlacementIntegration,
                         ::testing::Values(AreaCase{"dishwasher_rack_yup.stl", 'y', 0.90, 24, 8, 0.75}),
                         [](const auto& info) { return std::string(fs::path(info.param.file).stem()); });
#else
INSTANTIATE_TEST_SUITE_P(YcbAreas, PlacementIntegration,
                         ::testing::Values(AreaCase{"countertop.stl", 'z', 0.95, 6, 5, 0.95},
                                           AreaCase{"busbin.stl", 'z', 0.95, 6, 5, 0.85}),
                         [](const auto& info) { return std::string(fs::path(info.param.file).stem()); });
#endif

}  // namespace
}  // namespace settle
