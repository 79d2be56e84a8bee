// The settle executable as users and scripts call it: exit codes, JSON on stdout, one-line errors on stderr.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.h"
#include "settle/io/grasps_io.h"
#include "settle/io/mesh_io.h"
#include "settle/io/results_io.h"
#include "settle/shapes.h"
#include "test_support.h"

namespace settle::test {
namespace {

namespace fs = std::filesystem;

using Outcome = CliOutcome;
Outcome settle(const std::string& args) { return runSettle(args); }

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::freshTempDir("settle_cli");
    cube_ = (dir_ / "cube.obj").string();
    plane_ = (dir_ / "plane.obj").string();
    saveMesh(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.1}), cube_);
    saveMesh(makePlane(1.0), plane_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string cube_, plane_;
};

TEST_F(Cli, HelpAndVersion) {
  const Outcome help = settle("--help");
  EXPECT_EQ(help.code, 0);
  for (const char* cmd : {"mesh", "query", "bench"}) EXPECT_NE(help.out.find(cmd), std::string::npos) << cmd;
  const Outcome version = settle("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_NE(version.out.find("settle 0."), std::string::npos);
}

TEST_F(Cli, UnknownOptionFails) {
  const Outcome r = settle("query translate --moving " + cube_ + " --fixed " + plane_ + " --bogus 1");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
  // one line, as settle's own errors, naming the command whose help explains it
  EXPECT_EQ(r.err.rfind("settle: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("(see settle query translate --help)"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(Cli, UnknownCommandIsNamed) {
  // CLI11 alone says "A subcommand is required" for a mistyped command
  const Outcome r = settle("palce --object x");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("unknown command 'palce' (see settle --help)"), std::string::npos) << r.err;
  const Outcome o = settle("--verbose");
  EXPECT_NE(o.err.find("unknown option '--verbose'"), std::string::npos) << o.err;
  // below a command too: a mistyped benchmark, an option the command lacks, a stray word
  const Outcome bench = settle("bench plcae");
  EXPECT_NE(bench.code, 0);
  EXPECT_NE(bench.err.find("unknown command 'plcae' (see settle bench --help)"), std::string::npos) << bench.err;
  const Outcome option = settle("mesh info " + cube_ + " --colour red");
  EXPECT_NE(option.code, 0);
  EXPECT_NE(option.err.find("unknown option '--colour' (see settle mesh info --help)"), std::string::npos)
      << option.err;
  const Outcome word = settle("mesh info " + cube_ + " " + plane_);
  EXPECT_NE(word.code, 0);
  EXPECT_NE(word.err.find("unexpected argument '" + plane_ + "'"), std::string::npos) << word.err;
  const Outcome none = settle("");
  EXPECT_NE(none.err.find("A subcommand is required"), std::string::npos) << none.err;
}

TEST_F(Cli, OutOfRangeNumbersReadPlainly) {
  // CLI11's own checks spelled out DBL_MAX (309 digits) as the top of the range
  for (const std::string& bad : {std::string("-1"), std::string("0"), std::string("nan"), std::string("2x")}) {
    const Outcome r = settle("query translate --moving " + cube_ + " --fixed " + plane_ + " --moving-scale " + bad);
    EXPECT_NE(r.code, 0) << bad;
    EXPECT_NE(r.err.find("--moving-scale: must be a positive number, got " + bad), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err;
  }
  const Outcome ok = settle("query translate --moving " + cube_ + " --fixed " + plane_ + " --moving-scale 0.01");
  EXPECT_EQ(ok.code, 0) << ok.err;
  const Outcome none = settle("mesh info " + cube_ + " --triangles 0");
  EXPECT_NE(none.code, 0);
  EXPECT_NE(none.err.find("--triangles: must be a whole number of at least 4, got 0"), std::string::npos) << none.err;
  // a closed surface has at least 4 triangles: fewer used to give back the mesh unsimplified, without a word
  for (const std::string& bad : {std::string("3"), std::string("-1"), std::string("1e3")}) {
    const Outcome r = settle("grasp --object " + cube_ + " --triangles " + bad);
    EXPECT_NE(r.code, 0) << bad;
    EXPECT_NE(r.err.find("--triangles: must be 0 (as it is) or a whole number of at least 4, got " + bad),
              std::string::npos)
        << r.err;
  }
  const Outcome area = settle("place --object " + cube_ + " --area " + plane_ + " --area-triangles 2");
  EXPECT_NE(area.err.find("--area-triangles: must be 0 (as it is)"), std::string::npos) << area.err;
  EXPECT_EQ(settle("mesh info " + cube_ + " --triangles 4").code, 0);
  // turns past one a degree only multiply the time and the trace's memory
  for (const std::string& option : {std::string("--turns"), std::string("--max-turns")})
    for (const std::string& bad : {std::string("0"), std::string("361")}) {
      const Outcome r = settle("grasp --object " + cube_ + " " + option + " " + bad);
      EXPECT_NE(r.err.find(option + ": Value " + bad + " not in range 1 to 360"), std::string::npos) << r.err;
    }
}

TEST_F(Cli, TranslateAnswersJson) {
  const Outcome r = settle("query translate --moving " + cube_ + " --fixed " + plane_ +
                           " --moving-pose 1,0,0,0,0,1,0,0,0,0,1,0.3,0,0,0,1 --direction 0,0,-1");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["hit"].get<bool>());
  EXPECT_NEAR(j["distance"].get<double>(), 0.3, 1e-12);
  ASSERT_EQ(j["contacts"].size(), 4u);
  for (const auto& c : j["contacts"]) {
    EXPECT_EQ(c["kind"], "vertex_face");
    EXPECT_NEAR(c["point"][2].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(c["normal"][2].get<double>(), 1.0, 1e-12);
  }
}

TEST_F(Cli, RotateAnswersJson) {
  // Resting cube tipped about its bottom edge at y = 0.05: its side face lands after 90 degrees.
  const Outcome r =
      settle("query rotate --moving " + cube_ + " --fixed " + plane_ + " --axis-point 0,0.05,0 --axis -1,0,0");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["hit"].get<bool>());
  EXPECT_NEAR(j["angle"].get<double>(), M_PI / 2, 1e-12);
  EXPECT_EQ(j["contacts"].size(), 4u);
}

TEST_F(Cli, ContactsAnswersJson) {
  const Outcome r = settle("query contacts --moving " + cube_ + " --fixed " + plane_ + " --tolerance 1e-4");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["contacts"].size(), 4u);
}

TEST_F(Cli, BadInputIsAOneLineErrorNamingTheFile) {
  const std::string missing = (dir_ / "missing.stl").string();
  const Outcome r = settle("query contacts --moving " + missing + " --fixed " + plane_);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const Outcome pose = settle("query contacts --moving " + cube_ + " --fixed " + plane_ + " --moving-pose 1,2,3");
  EXPECT_EQ(pose.code, 1);
  EXPECT_NE(pose.err.find("--moving-pose"), std::string::npos) << pose.err;
  const Outcome zero = settle("query translate --moving " + cube_ + " --fixed " + plane_ + " --direction 0,0,0");
  EXPECT_EQ(zero.code, 1);
  EXPECT_NE(zero.err.find("--direction"), std::string::npos) << zero.err;
  const Outcome nan = settle("query translate --moving " + cube_ + " --fixed " + plane_ + " --direction nan,0,1");
  EXPECT_EQ(nan.code, 1);
}

TEST_F(Cli, MeshInfoReportsTheCube) {
  const Outcome r = settle("mesh info " + cube_ + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["triangles"], 12);
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["watertight"], true);
}

TEST_F(Cli, DemoPlansPlacementsAndGraspsOfTheBundledScene) {
  const fs::path out = dir_ / "demo";
  const Outcome r = settle("demo --out-dir " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const PlacementResult placed = readPlacements((out / "placements.json").string());
  EXPECT_GE(placed.placements.size(), 1u);
  EXPECT_TRUE(placed.placements[0].stable);
  const GraspResult grasped = readGrasps((out / "grasps.json").string());
  ASSERT_GE(grasped.grasps.size(), 1u);
  EXPECT_TRUE(grasped.grasps[0].quality.force_closure);
  EXPECT_GT(grasped.grasps[0].quality.epsilon, 0);
  EXPECT_TRUE(fs::exists(out / "pictures" / "placement_0.png"));
  EXPECT_TRUE(fs::exists(out / "grasp_pictures" / "grasp_0.png"));
  EXPECT_EQ(readTrace((out / "grasp_trace.json").string()).planner, "grasp");

  // the report: both tables, a row a result, each picture it links there
  std::ifstream in(out / "report.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string report = text.str();
  for (const char* part : {"# settle demo: default.json", "## Placements", "## Grasps", "## Looking further",
                           "settle view ", "| rank | quality |", "| rank | epsilon |"})
    EXPECT_NE(report.find(part), std::string::npos) << part << "\n" << report;
  char best[64];
  std::snprintf(best, sizeof best, "| 0 | %.3f |", placed.placements[0].quality);
  EXPECT_NE(report.find(best), std::string::npos) << best << "\n" << report;
  std::snprintf(best, sizeof best, "| 0 | %.4f |", grasped.grasps[0].quality.epsilon);
  EXPECT_NE(report.find(best), std::string::npos) << best << "\n" << report;
  const std::regex link(R"(!\[[^\]]*\]\(([^)]+)\))");
  size_t links = 0;
  for (std::sregex_iterator it(report.begin(), report.end(), link), end; it != end; ++it, ++links)
    EXPECT_TRUE(fs::is_regular_file(out / (*it)[1].str())) << (*it)[1].str();
  EXPECT_EQ(links, placed.placements.size() + grasped.grasps.size());
  EXPECT_NE(r.out.find("report.md"), std::string::npos) << r.out;
}

TEST_F(Cli, GraspOfABoxWritesRankedForceClosureGrasps) {
  const std::string box = (dir_ / "box.obj").string();
  saveMesh(makeBox({-0.025, -0.03, -0.06}, {0.025, 0.03, 0.06}), box);
  const fs::path out = dir_ / "grasps.json";
  const Outcome r = settle("grasp --object " + box + " --triangles 0 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("force-closure grasps"), std::string::npos);
  const GraspResult g = readGrasps(out.string());
  ASSERT_GE(g.grasps.size(), 1u);
  for (size_t i = 1; i < g.grasps.size(); ++i) EXPECT_LE(g.grasps[i].quality.score, g.grasps[i - 1].quality.score);
  for (const Grasp& k : g.grasps) EXPECT_GE(k.quality.weight, 0.05);  // the default --min-weight
  EXPECT_EQ(g.grasps[0].joints.size(), 8u);                           // the bundled hand's moving joints, by name
  // --min-weight 0 keeps the weak ones too; a bound no grasp reaches keeps none
  const Outcome all = settle("grasp --object " + box + " --triangles 0 --min-weight 0 --top 1000 --out " +
                             (dir_ / "all.json").string());
  ASSERT_EQ(all.code, 0) << all.err;
  const GraspResult a = readGrasps((dir_ / "all.json").string());
  EXPECT_EQ(a.weak, 0);
  EXPECT_GE(a.grasps.size(), g.grasps.size());
  const Outcome none = settle("grasp --object " + box + " --triangles 0 --min-weight 100");
  EXPECT_NE(none.out.find("rejected as weak"), std::string::npos) << none.out;
  const Outcome bad = settle("grasp --object " + box + " --min-weight -1");
  EXPECT_NE(bad.code, 0);
  // an output folder that does not exist is told before planning, not after
  const Outcome nowhere =
      settle("grasp --object " + box + " --triangles 0 --out " + (dir_ / "none" / "g.json").string());
  EXPECT_EQ(nowhere.code, 1);
  EXPECT_NE(nowhere.err.find("does not exist"), std::string::npos) << nowhere.err;
  EXPECT_TRUE(nowhere.out.empty()) << nowhere.out;
  // and the picture of one of them
  const fs::path png = dir_ / "grasp.png";
  const Outcome s =
      settle("snapshot --object " + box + " --grasps " + out.string() + " --grasp 0 --out " + png.string());
  EXPECT_EQ(s.code, 0) << s.err;
  EXPECT_TRUE(fs::exists(png));
  const Outcome negative =
      settle("snapshot --object " + box + " --grasps " + out.string() + " --grasp -1 --out " + png.string());
  EXPECT_NE(negative.err.find("--grasp: must be zero or a positive number, got -1"), std::string::npos) << negative.err;
  // a grasp naming a joint its own gripper lacks: the file is broken, and both commands say where
  nlohmann::json broken = nlohmann::json::parse(std::ifstream(out));
  broken["grasps"][0]["joints"]["elbow"] = 0.5;
  const fs::path broken_file = dir_ / "broken.json";
  std::ofstream(broken_file) << broken.dump();
  for (const std::string& command : {"snapshot --out " + png.string() + " --grasp 0", std::string("validate")}) {
    const Outcome r = settle(command + " --object " + box + " --grasps " + broken_file.string());
    EXPECT_EQ(r.code, 1) << command;
    EXPECT_NE(r.err.find("broken.json: grasps[0].joints: elbow is not a joint of"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the gripper the file names"), std::string::npos) << r.err;
  }
}

TEST_F(Cli, GraspBadInputIsAOneLineError) {
  const Outcome missing = settle("grasp --object " + cube_ + " --gripper " + (dir_ / "none.urdf").string());
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.err.find("none.urdf"), std::string::npos) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  // a trace written over the object's mesh would lose it: refused before the planning
  const auto size = fs::file_size(cube_);
  const Outcome over = settle("grasp --object " + cube_ + " --triangles 0 --trace " + cube_);
  EXPECT_EQ(over.code, 1);
  EXPECT_NE(over.err.find(cube_ + ": is an input of this run"), std::string::npos) << over.err;
  EXPECT_EQ(fs::file_size(cube_), size);
  const Outcome out_of_range = settle("snapshot --object " + cube_ + " --grasps " + cube_ + " --grasp 0 --out x.png");
  EXPECT_NE(out_of_range.code, 0);
  EXPECT_FALSE(fs::exists("x.png"));
}

// settle bench place on W0, briefly: the planner's counts, and Bullet's alternative settled on every core (one process
// a core, as the planner runs on all of them) from a few of the same initial positions.
TEST(BenchPlace, ReportsThePlannerAndBulletOnAllCores) {
  SETTLE_REQUIRE_DATA();
  const Outcome r = settle("bench place --data " + dataDir().string() + " --repeats 1 --bullet-positions 3 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "settle.bench.place/1");
  EXPECT_EQ(j["trees"].get<int>(), j["initial_positions"].get<int>());
  EXPECT_GT(j["planner"]["nodes"].get<int>(), j["trees"].get<int>());
  EXPECT_GT(j["planner"]["trees_stable"].get<int>(), 0);
  const nlohmann::json& b = j["bullet"];
  EXPECT_EQ(b["positions_settled"].get<int>(), 3);
  EXPECT_EQ(b["processes"].get<unsigned>(), std::clamp(std::thread::hardware_concurrency(), 1u, 3u));
  EXPECT_LE(b["rested"].get<int>(), 3);
  EXPECT_GT(b["ms_per_position"].get<double>(), 0);
  EXPECT_NEAR(j["speedup_vs_bullet"].get<double>(),
              b["estimated_all_ms"].get<double>() / j["planner"]["total_ms"].get<double>(), 1e-9);
}

// settle bench grasp, once: the finger closing's steps by where their exact contact lies, each counted once.
TEST(BenchGrasp, ReportsTheFingerClosingByWhereItsContactLies) {
  SETTLE_REQUIRE_DATA();
  const Outcome r = settle("bench grasp --data " + dataDir().string() + " --repeats 1 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "settle.bench.grasp/1");
  const nlohmann::json& c = j["closing"];
  const std::vector<std::string> names{"none",         "at the start", "< 1 degree",   "< 5 degrees",
                                       "< 15 degrees", "< 45 degrees", ">= 45 degrees"};
  ASSERT_EQ(c["by_contact"].size(), names.size());
  size_t with_contact = 0, all = 0;
  double stepping_ms = 0;
  for (size_t k = 0; k < names.size(); ++k) {
    const nlohmann::json& b = c["by_contact"][k];
    EXPECT_EQ(b["contact"], names[k]);
    EXPECT_GE(b["exact_ms"].get<double>(), 0);
    if (k > 0) with_contact += b["steps"].get<size_t>();
    all += b["steps"].get<size_t>();
    stepping_ms += b["stepping_ms"].get<double>();
  }
  // every step with an exact contact falls in one band of contacts, and every step that turns in one band
  EXPECT_EQ(with_contact, c["exact_contacts"].get<size_t>());
  EXPECT_LE(all, c["steps"].get<size_t>());
  EXPECT_GT(c["by_contact"][0]["steps"].get<size_t>(), 0u);  // some fingers close all the way
  EXPECT_GT(c["by_contact"][1]["steps"].get<size_t>(), 0u);  // and some links touch as their joint turns on
  EXPECT_GT(stepping_ms, 0);
}

}  // namespace
}  // namespace settle::test
