// settle place end to end: the result file carries the margins; a run that finds no stable placement writes the trace
// (to debug it by) and no result file; bad input writes nothing.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "settle/io/mesh_io.h"
#include "settle/io/results_io.h"
#include "settle/shapes.h"
#include "test_support.h"

namespace settle::test {
namespace {

namespace fs = std::filesystem;

class PlaceCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::freshTempDir("settle_place_cli");
    cube_ = path("cube.obj");
    plane_ = path("plane.obj");
    slope_ = path("slope.obj");
    saveMesh(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.1}), cube_);
    saveMesh(makePlane(0.3), plane_);
    // 40 degrees: steeper than friction 0.5 holds (26.6 degrees), so the cube slides off and nothing is stable
    Pose tilt = Pose::Identity();
    tilt.linear() = Eigen::AngleAxisd(40 * M_PI / 180, Vec3::UnitX()).toRotationMatrix();
    saveMesh(transformed(makePlane(0.3), tilt), slope_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // the cube on an area, small and quick: no simplification, a coarse grid
  CliOutcome place(const std::string& area, const std::string& more) const {
    return runSettle("place --object " + cube_ + " --area " + area + " --triangles 0 --spacing 0.15 " + more);
  }
  fs::path dir_;
  std::string cube_, plane_, slope_;
};

TEST_F(PlaceCli, ResultCarriesTheMargins) {
  const CliOutcome r = place(plane_, "--out " + path("r.json") + " --trace " + path("t.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(path("r.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_GE(j["placements"].size(), 1u);
  // a 10 cm cube standing on a face: it tips after 45 degrees over any edge, all on a face of the plane
  const nlohmann::json& best = j["placements"][0];
  EXPECT_NEAR(best["tipping_margin"].get<double>(), M_PI / 4, 1e-3);
  EXPECT_NEAR(best["level_margin"].get<double>(), M_PI / 4, 1e-3);
  EXPECT_EQ(best["leaning"], false);
  EXPECT_NEAR(readPlacements(path("r.json")).placements[0].margin, M_PI / 4, 1e-3);
  EXPECT_TRUE(fs::exists(path("t.json")));
}

TEST_F(PlaceCli, BalanceAsksForEquilibriumUnderTheTippingAngle) {
  // 25 degrees: within friction 0.5 (26.6 degrees), so the plane heuristic holds the cube, but tilted 3 degrees more
  // no friction force inside the cones balances it; --no-balance leaves the heuristic's verdict
  Pose tilt = Pose::Identity();
  tilt.linear() = Eigen::AngleAxisd(25 * M_PI / 180, Vec3::UnitX()).toRotationMatrix();
  saveMesh(transformed(makePlane(0.3), tilt), path("slope25.obj"));
  const CliOutcome balanced = place(path("slope25.obj"), "--friction 0.5 --out " + path("balanced.json"));
  EXPECT_NE(balanced.code, 0);  // nothing stable: no result
  EXPECT_NE(balanced.err.find("no stable placement"), std::string::npos) << balanced.err;
  EXPECT_FALSE(fs::exists(path("balanced.json")));
  const CliOutcome heuristic = place(path("slope25.obj"), "--friction 0.5 --no-balance --out " + path("heuristic.json"));
  ASSERT_EQ(heuristic.code, 0) << heuristic.err;
  EXPECT_GE(readPlacements(path("heuristic.json")).placements.size(), 1u);
  EXPECT_TRUE(readPlacements(path("heuristic.json")).placements[0].stable);
}

// A scene's "planner" object sets the planner's parameters; an option given on the command line wins over it.
TEST_F(PlaceCli, TheScenesPlannerValuesGiveWayToTheCommandLine) {
  Pose tilt = Pose::Identity();
  tilt.linear() = Eigen::AngleAxisd(25 * M_PI / 180, Vec3::UnitX()).toRotationMatrix();
  saveMesh(transformed(makePlane(0.3), tilt), path("slope25.obj"));
  std::ofstream(path("s.json")) << R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj"},
    "area": {"mesh": "slope25.obj"}, "planner": {"balance": false, "spacing": 0.15, "friction": 0.5, "top": 1}})";
  const std::string scene = "place --scene " + path("s.json") + " --triangles 0 ";
  const CliOutcome heuristic = runSettle(scene + "--out " + path("h.json"));
  ASSERT_EQ(heuristic.code, 0) << heuristic.err;  // held by the heuristic alone, as the scene asks
  EXPECT_EQ(readPlacements(path("h.json")).placements.size(), 1u);  // "top": 1
  const CliOutcome balanced = runSettle(scene + "--balance --out " + path("b.json"));
  EXPECT_NE(balanced.code, 0);
  EXPECT_NE(balanced.err.find("no stable placement"), std::string::npos) << balanced.err;
  const CliOutcome more = runSettle(scene + "--top 3 --out " + path("m.json"));
  ASSERT_EQ(more.code, 0) << more.err;
  EXPECT_GT(readPlacements(path("m.json")).placements.size(), 1u);
  // the bundled scene plans as it is: its planner object holds what the mug needs
  const CliOutcome bundled =
      runSettle("place --scene " + std::string(SETTLE_SOURCE_DIR) + "/assets/scenes/default.json --out " + path("d.json"));
  ASSERT_EQ(bundled.code, 0) << bundled.err;
  EXPECT_GE(readPlacements(path("d.json")).placements.size(), 5u);
}

TEST_F(PlaceCli, AnOutputNamingAnInputIsRefusedBeforePlanning) {
  // --out or --trace over the object or the area, by any path to it, would lose the mesh
  const auto size = fs::file_size(cube_);
  const std::string other_path = (dir_ / "." / "cube.obj").string();
  for (const std::string& more : {"--out " + cube_, "--trace " + other_path, "--out " + plane_}) {
    const CliOutcome r = place(plane_, more);
    EXPECT_EQ(r.code, 1) << more;
    EXPECT_NE(r.err.find(": is an input of this run ("), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;  // before the planning
  }
  EXPECT_EQ(fs::file_size(cube_), size);
  EXPECT_EQ(loadMesh(cube_).triangles.size(), 12u);
  EXPECT_EQ(loadMesh(plane_).triangles.size(), makePlane(0.3).triangles.size());
  // and mesh info --out over its own input
  const CliOutcome info = runSettle("mesh info " + cube_ + " --out " + cube_);
  EXPECT_EQ(info.code, 1);
  EXPECT_NE(info.err.find("is an input of this run"), std::string::npos) << info.err;
  EXPECT_EQ(fs::file_size(cube_), size);
}

TEST_F(PlaceCli, NoStablePlacementWritesTheTraceAndNoResult) {
  const std::string trace = path("t.json"), out = path("r.json");
  const fs::path pictures = dir_ / "pictures";
  const CliOutcome r = place(slope_, "--depth 3 --out " + out + " --trace " + trace + " --snapshot " + pictures.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("no stable placement found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(trace), std::string::npos) << r.err;  // says where the trace went
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".tmp"));
  EXPECT_FALSE(fs::exists(trace + ".tmp"));
  ASSERT_TRUE(fs::exists(trace));
  std::ifstream in(trace);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["schema"], "settle.trace/1");
  ASSERT_GE(j["nodes"].size(), 1u);
  const Trace t = readTrace(trace);
  for (const TraceNode& n : t.nodes) EXPECT_NE(n.outcome, TraceOutcome::Stable);
  // and the pictures of the longest path, from its drop on
  EXPECT_TRUE(fs::exists(pictures / "best_step_0.png"));
  EXPECT_TRUE(fs::exists(pictures / "best_step_2.png"));
}

TEST_F(PlaceCli, BadInputWritesNothing) {
  const std::string trace = path("t.json"), out = path("r.json");
  const std::string files = " --out " + out + " --trace " + trace;
  for (const std::string& bad : {std::string("--depth 0"), std::string("--gravity 0,0,0")}) {
    const CliOutcome r = place(plane_, bad + files);
    EXPECT_EQ(r.code, 1) << bad;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << bad;
    EXPECT_FALSE(fs::exists(trace)) << bad;
  }
  const CliOutcome missing = place(path("missing.stl"), files);
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("missing.stl"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(trace));
}

TEST_F(PlaceCli, AnOutputThatCannotBeWrittenFailsBeforePlanning) {
  // a typo in an output path is told at once, not after the planning (whose summary table would come first)
  const std::string trace = path("t.json");
  std::ofstream(path("a_file")) << "x";
  const struct {
    std::string options, says;
  } cases[] = {
      {"--out " + path("no_such_folder/r.json") + " --trace " + trace, "does not exist"},
      {"--out " + path("a_file/r.json") + " --trace " + trace, "is not a folder"},
      {"--out " + dir_.string() + " --trace " + trace, "it is a folder"},
      {"--trace " + trace + " --snapshot " + path("a_file"), "it is a file"},
  };
  for (const auto& c : cases) {
    const CliOutcome r = place(plane_, c.options);
    EXPECT_EQ(r.code, 1) << c.options;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << "planned first:\n" << r.out;
    EXPECT_FALSE(fs::exists(trace)) << c.options;
  }
  // a snapshot folder that does not exist yet is made
  const CliOutcome made = place(plane_, "--snapshot " + path("new/pictures"));
  EXPECT_EQ(made.code, 0) << made.err;
  EXPECT_TRUE(fs::is_directory(path("new/pictures")));
}

}  // namespace
}  // namespace settle::test
