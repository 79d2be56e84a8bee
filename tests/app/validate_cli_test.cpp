// settle validate end to end: a hand-written result (a cube resting on a slab, and the same cube tilted on its edge)
// gives a table and the share that held, and --out where Bullet left them; bad input is one line and a non-zero exit.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.h"

#include "settle/io/mesh_io.h"
#include "settle/io/results_io.h"
#include "settle/shapes.h"
#include "test_support.h"

namespace settle {
namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int code;
  std::string out;  // standard output, then standard error
};

CommandRun run(const std::string& args) {
  const test::CliOutcome r = test::runSettle(args);
  return {r.code, r.out + r.err};
}

class ValidateCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::freshTempDir("validate_cli_test");
    saveMesh(makeBox(Vec3(-0.05, -0.05, 0), Vec3(0.05, 0.05, 0.1)), (dir_ / "cube.obj").string());
    saveMesh(makeBox(Vec3(-0.5, -0.5, -0.05), Vec3(0.5, 0.5, 0)), (dir_ / "slab.obj").string());
    std::ofstream(dir_ / "scene.json") << R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj"},
      "area": {"mesh": "slab.obj"}, "gravity": [0, 0, -1]})";
    PlacementResult r;
    r.backend = "hand";
    Placement flat;
    flat.rank = 0;
    flat.quality = 0.9;
    flat.stable = true;
    Placement edge = flat;  // tilted 30 degrees onto its edge at x = -0.05
    edge.rank = 1;
    edge.quality = 0.1;
    edge.pose.translate(Vec3(-0.05, 0, 0));
    edge.pose.rotate(Eigen::AngleAxisd(-30 * std::numbers::pi / 180, Vec3::UnitY()));
    edge.pose.translate(Vec3(0.05, 0, 0));
    Placement moved = flat;  // flat, elsewhere on the slab
    moved.rank = 2;
    moved.pose.translation() = Vec3(0.2, -0.1, 0);
    r.placements = {flat, edge, moved};
    writePlacements(r, (dir_ / "result.json").string());
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(ValidateCliTest, PrintsATableAndTheShareThatHeld) {
  const CommandRun r = run("validate --scene " + path("scene.json") + " --result " + path("result.json"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("rank"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("held: 2 of 3 (67%)"), std::string::npos) << r.out;
  // the tilted cube's row says no
  const size_t row = r.out.find("\n    1 ");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
  EXPECT_EQ(line.substr(line.size() - 2), "no") << line;
}

TEST_F(ValidateCliTest, SolverIterationsAreAnOption) {
  const CommandRun r = run("validate --scene " + path("scene.json") + " --result " + path("result.json") +
                           " --top 2 --seconds 0.5 --iterations 40");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("40 solver iterations"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("held: 1 of 2 (50%)"), std::string::npos) << r.out;
  const CommandRun bad = run("validate --scene " + path("scene.json") + " --result " + path("result.json") +
                             " --iterations 0");
  EXPECT_NE(bad.code, 0) << bad.out;
  EXPECT_NE(bad.out.find("--iterations"), std::string::npos) << bad.out;
}

// The area's shape in Bullet: tetrahedra where there is solid behind it by default, all a triangle mesh on request;
// the same verdicts on these (a flat floor), and the choice named in the header and in --out.
TEST_F(ValidateCliTest, TheAreasShapeIsAnOption) {
  const std::string args = "validate --scene " + path("scene.json") + " --result " + path("result.json") +
                           " --top 2 --seconds 0.5";
  const CommandRun pieces = run(args);
  const CommandRun mesh = run(args + " --area-shape mesh --out " + path("mesh.json"));
  ASSERT_EQ(pieces.code, 0) << pieces.out;
  ASSERT_EQ(mesh.code, 0) << mesh.out;
  EXPECT_NE(pieces.out.find("the area as tetrahedra where solid"), std::string::npos) << pieces.out;
  EXPECT_NE(mesh.out.find("the area as a triangle mesh"), std::string::npos) << mesh.out;
  EXPECT_NE(mesh.out.find("held: 1 of 2 (50%)"), std::string::npos) << mesh.out;
  EXPECT_NE(pieces.out.find("held: 1 of 2 (50%)"), std::string::npos) << pieces.out;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(path("mesh.json")))["validation"]["area_shape"], "mesh");
  for (const std::string bad : {" --area-shape cubes", " --area-shape mesh --engine ode"}) {
    const CommandRun r = run(args + bad);
    EXPECT_NE(r.code, 0) << bad << ": " << r.out;
    EXPECT_NE(r.out.find("--area-shape"), std::string::npos) << bad << ": " << r.out;
  }
}

// Side by side in processes, the table is the same, row for row, as in one.
TEST_F(ValidateCliTest, JobsGiveTheSameTable) {
  auto rows = [](const std::string& out) { return out.substr(out.find("\n rank") + 1); };
  const std::string args = "validate --scene " + path("scene.json") + " --result " + path("result.json") + " --seconds 0.5";
  const CommandRun one = run(args + " --jobs 1");
  const CommandRun three = run(args + " --jobs 3");
  ASSERT_EQ(one.code, 0) << one.out;
  ASSERT_EQ(three.code, 0) << three.out;
  EXPECT_NE(one.out.find("; 1 process\n"), std::string::npos) << one.out;
  EXPECT_NE(three.out.find("; 3 processes\n"), std::string::npos) << three.out;
  EXPECT_EQ(rows(one.out), rows(three.out));
  EXPECT_NE(rows(three.out).find("held: 2 of 3 (67%)"), std::string::npos) << three.out;
}

// The second judge: the same table from ODE, the same verdicts on these three, and its name in --out.
TEST_F(ValidateCliTest, OdeJudgesToo) {
  const CommandRun r = run("validate --scene " + path("scene.json") + " --result " + path("result.json") +
                           " --engine ode --out " + path("ode.json"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("placements in ODE"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("held: 2 of 3 (67%)"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(path("ode.json")));
  EXPECT_EQ(j["validation"]["engine"], "ode");
  EXPECT_EQ(j["placements"][1]["validation"]["held"], false);
  EXPECT_EQ(r.out.find("ODE Message"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("where ODE left them"), std::string::npos) << r.out;
  const CommandRun bad = run("validate --scene " + path("scene.json") + " --result " + path("result.json") +
                             " --engine physx");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.out.find("--engine"), std::string::npos) << bad.out;
  // Bullet's own settings are an error with ODE, not silently dropped
  for (const std::string extra : {" --margin 0.0002", " --iterations 20", " --shape gimpact"}) {
    const CommandRun mixed = run("validate --scene " + path("scene.json") + " --result " + path("result.json") +
                                 " --engine ode" + extra);
    EXPECT_NE(mixed.code, 0) << extra;
    EXPECT_NE(mixed.out.find("not with --engine ode"), std::string::npos) << mixed.out;
  }
}

// Both judges side by side: each placement's verdict in each, the share both hold, ODE's verdict in --out beside
// Bullet's, and Bullet's settings taken.
TEST_F(ValidateCliTest, BothJudgesSideBySide) {
  const CommandRun r = run("validate --scene " + path("scene.json") + " --result " + path("result.json") +
                           " --engine both --iterations 20 --out " + path("both.json"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("placements in Bullet and ODE"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("20 solver iterations"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("held: Bullet 2 of 3 (67%), ODE 2 (67%), both 2 (67%)"), std::string::npos) << r.out;
  const size_t row = r.out.find("\n    1 ");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
  std::istringstream words(line);
  std::vector<std::string> cells{std::istream_iterator<std::string>(words), {}};
  ASSERT_EQ(cells.size(), 10u) << line;
  EXPECT_EQ(cells[5], "no") << line;  // Bullet
  EXPECT_EQ(cells[8], "no") << line;  // ODE
  EXPECT_EQ(cells[9], "no") << line;  // both
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(path("both.json")));
  EXPECT_EQ(j["validation"]["engine"], "both");
  EXPECT_EQ(j["validation"]["solver_iterations"], 20);
  for (int i : {0, 1, 2}) {
    EXPECT_EQ(j["placements"][i]["validation"]["held"], i != 1) << i;
    EXPECT_EQ(j["placements"][i]["validation"]["ode"]["held"], i != 1) << i;
  }
  EXPECT_NE(r.out.find("where Bullet left them"), std::string::npos) << r.out;
}

TEST_F(ValidateCliTest, TopLimitsTheRows) {
  const CommandRun r = run("validate --scene " + path("scene.json") + " --result " + path("result.json") +
                    " --top 1 --seconds 0.25");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("held: 1 of 1 (100%)"), std::string::npos) << r.out;
}

// --out writes the placements where Bullet left them: the flat cube where it was planned, the tilted one fallen flat
// (its pose level again, its planned pose kept under "validation"), readable as a placements file.
TEST_F(ValidateCliTest, OutWritesWhereBulletLeftThem) {
  const CommandRun r = run("validate --scene " + path("scene.json") + " --result " + path("result.json") + " --top 2 --out " +
                           path("settled.json"));
  ASSERT_EQ(r.code, 0) << r.out;
  const PlacementResult planned = readPlacements(path("result.json"));
  const PlacementResult settled = readPlacements(path("settled.json"));
  ASSERT_EQ(settled.placements.size(), 2u);
  EXPECT_TRUE(settled.placements[0].stable);
  EXPECT_FALSE(settled.placements[1].stable);
  EXPECT_TRUE(settled.placements[1].contacts.empty());
  // the flat cube stays put; the tilted one comes down flat: its z axis vertical again, its centre 5 cm up
  EXPECT_LT((settled.placements[0].pose.translation() - planned.placements[0].pose.translation()).norm(), 0.001);
  const Pose& fallen = settled.placements[1].pose;
  EXPECT_GT(std::abs((fallen.linear() * Vec3::UnitZ()).z()), std::cos(2 * std::numbers::pi / 180));
  EXPECT_NEAR((fallen * Vec3(0, 0, 0.05)).z(), 0.05, 0.001);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(path("settled.json")));
  EXPECT_EQ(j["validation"]["engine"], "bullet");
  EXPECT_EQ(j["placements"][1]["validation"]["held"], false);
  EXPECT_GT(j["placements"][1]["validation"]["turned_deg"].get<double>(), 25.0);
  EXPECT_NEAR(j["placements"][1]["validation"]["planned_pose"][0][3].get<double>(),
              planned.placements[1].pose(0, 3), 1e-12);
  EXPECT_FALSE(fs::exists(path("settled.json.tmp")));
}

TEST_F(ValidateCliTest, BadInputIsOneLineAndNonZero) {
  for (const std::string& args :
       {"--scene " + path("scene.json") + " --result " + path("missing.json"),
        "--scene " + path("scene.json") + " --result " + path("scene.json"),
        "--scene " + path("result.json") + " --result " + path("result.json"),
        "--scene " + path("scene.json") + " --result " + path("result.json") + " --seconds 0",
        "--scene " + path("scene.json") + " --result " + path("result.json") + " --out " + path("no/such/v.json")}) {
    const CommandRun r = run("validate " + args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(r.out.rfind("settle: error: ", 0), 0u) << r.out;
    EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << r.out;
  }
  std::ofstream(dir_ / "noarea.json") << R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj"}})";
  const CommandRun r = run("validate --scene " + path("noarea.json") + " --result " + path("result.json"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("area: missing"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace settle
