// `settle plan`: the object placed, then grasped where it stands with the area an obstacle, on the bundled scene (the
// mug in the bin, as `settle demo` uses it): the files it writes, the placed scene that reproduces the grasps, a hand
// that stays out of the bin, and a scene it cannot plan.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_support.h"
#include "settle/gripper.h"
#include "settle/io/grasps_io.h"
#include "settle/io/gripper_io.h"
#include "settle/io/mesh_io.h"
#include "settle/io/results_io.h"
#include "settle/io/scene.h"
#include "test_support.h"

namespace settle::test {
namespace {

namespace fs = std::filesystem;

const std::string kScene = std::string(SETTLE_SOURCE_DIR) + "/assets/scenes/default.json";

TEST(PlanCli, GraspsTheObjectWhereItStands) {
  const fs::path out = freshTempDir("settle_plan");
  const CliOutcome r = runSettle("plan --scene " + kScene + " --out-dir " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"placements.json", "trace.json", "placed_scene.json", "grasps.json", "grasp_trace.json",
                        "pictures/placement_0.png", "grasp_pictures/grasp_0.png"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  const size_t at = r.out.find("grasped at placement ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const int k = std::stoi(r.out.substr(at + 21));

  // the placed scene: the same files, the object at placement k
  const PlacementResult placed = readPlacements((out / "placements.json").string());
  ASSERT_LT(k, static_cast<int>(placed.placements.size()));
  const Scene original = loadScene(kScene);
  const Scene scene = loadScene((out / "placed_scene.json").string());
  EXPECT_TRUE(fs::equivalent(scene.object.resolved, original.object.resolved));
  ASSERT_TRUE(scene.area.has_value());
  EXPECT_TRUE(fs::equivalent(scene.area->resolved, original.area->resolved));
  EXPECT_LT((scene.object.pose.matrix() - placed.placements[k].pose.matrix()).norm(), 1e-12);
  EXPECT_EQ(scene.gravity, original.gravity);

  // grasping the placed scene gives the same grasps: plan and grasp --scene agree on every frame
  const GraspResult grasps = readGrasps((out / "grasps.json").string());
  ASSERT_FALSE(grasps.grasps.empty());
  const fs::path again = out / "again.json";
  const CliOutcome g = runSettle("grasp --scene " + (out / "placed_scene.json").string() + " --out " + again.string());
  ASSERT_EQ(g.code, 0) << g.err;
  const GraspResult regrasped = readGrasps(again.string());
  ASSERT_EQ(regrasped.grasps.size(), grasps.grasps.size());
  for (size_t i = 0; i < grasps.grasps.size(); ++i) {
    EXPECT_NEAR(regrasped.grasps[i].quality.epsilon, grasps.grasps[i].quality.epsilon, 1e-9) << i;
    EXPECT_LT((regrasped.grasps[i].base_pose.matrix() - grasps.grasps[i].base_pose.matrix()).norm(), 1e-9) << i;
  }

  // no link of any grasp enters the bin (brute force, apart from the planner): no link vertex inside its walls
  const Mesh bin = loadSceneMesh(scene, *scene.area, "area");
  const Gripper hand = loadGripper(grasps.gripper);
  for (const Grasp& grasp : grasps.grasps) {
    const std::vector<Pose> poses =
        linkPoses(hand, jointValues(hand, grasp.joints), scene.object.pose * grasp.base_pose);
    for (size_t l = 0; l < hand.links.size(); ++l)
      for (const Vec3& v : hand.links[l].mesh.vertices) {
        const Vec3 p = scene.area->pose.inverse() * (poses[l] * v);
        EXPECT_FALSE(insideClosedMesh(bin, p) && distanceToSurface(bin, p) > 1e-4)
            << "grasp " << grasp.rank << ", link " << hand.links[l].name << " at " << p.transpose();
      }
  }
  fs::remove_all(out);
}

// The command line's gripper over the scene's (the real SDH, its hand file found by its robot's name), the grasps
// kept (--grasp-top), and the placements tried (--top): on the bundled scene the best placement stands against the
// bin's wall and allows no grasp, so with only it kept there is none.
TEST(PlanCli, TakesTheGripperAndHowManyToKeep) {
  SETTLE_REQUIRE_DATA();
  const fs::path out = freshTempDir("settle_plan_options");
  const std::string sdh = (dataDir() / "grippers" / "schunk_description" / "urdf" / "sdh.urdf").string();
  const CliOutcome r =
      runSettle("plan --scene " + kScene + " --gripper " + sdh + " --grasp-top 1 --out-dir " + (out / "a").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const GraspResult grasps = readGrasps((out / "a" / "grasps.json").string());
  EXPECT_EQ(grasps.gripper, sdh);
  EXPECT_EQ(grasps.grasps.size(), 1u);  // of 2 that the placement allows
  EXPECT_NE(grasps.grasps.front().joints.count("sdh_knuckle_joint"), 0u);
  EXPECT_NE(loadScene((out / "a" / "placed_scene.json").string()).gripper_json.find(sdh), std::string::npos);
  const size_t at = r.out.find("grasped at placement ");
  ASSERT_NE(at, std::string::npos) << r.out;
  ASSERT_GT(std::stoi(r.out.substr(at + 21)), 0) << "the best placement allows no grasp: " << r.out;

  const CliOutcome one = runSettle("plan --scene " + kScene + " --top 1 --out-dir " + (out / "b").string());
  EXPECT_EQ(one.code, 1);
  EXPECT_NE(one.err.find("no force-closure grasp of the object at any of its 1 placements"), std::string::npos)
      << one.err;
  EXPECT_EQ(readPlacements((out / "b" / "placements.json").string()).placements.size(), 1u);
  EXPECT_FALSE(fs::exists(out / "b" / "grasps.json"));
  fs::remove_all(out);
}

TEST(PlanCli, BadScenesAreErrorsAndWriteNothing) {
  const fs::path dir = freshTempDir("settle_plan_bad");
  const std::string mesh = (dir / "box.obj").string();
  saveMesh(makeBox({0, 0, 0}, {0.05, 0.05, 0.1}), mesh);
  const std::string s = (dir / "scene.json").string();
  std::ofstream(s) << R"({"schema": "settle.scene/1", "object": {"mesh": "box.obj"}})";
  const CliOutcome r = runSettle("plan --scene " + s + " --out-dir " + (dir / "out").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("scene.json: area: plan needs an area"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));

  // a gripper the scene names but that is not there: the scene and its key named, before any planning
  const std::string g = (dir / "gripper.json").string();
  std::ofstream(g) << R"({"schema": "settle.scene/1", "object": {"mesh": "box.obj"}, "area": {"mesh": "box.obj"},
                          "gripper": {"urdf": "hands/none.urdf"}})";
  const CliOutcome missing = runSettle("plan --scene " + g + " --out-dir " + (dir / "out").string());
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.err.find("gripper.json: gripper.urdf: file '"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("none.urdf' does not exist"), std::string::npos) << missing.err;
  EXPECT_EQ(missing.out.find("initial positions"), std::string::npos) << missing.out;  // nothing planned
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace settle::test
