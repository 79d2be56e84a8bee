// settle validate --grasps end to end: grasps planned by settle grasp on a box are shaken in Bullet and reported as a
// table and the share that held; bad input (both result kinds, a gripper whose mesh is missing, a grasps file whose
// joints the gripper does not have, a joint that is not a number) is one line and a non-zero exit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "cli_support.h"
#include "settle/io/grasps_io.h"
#include "settle/io/mesh_io.h"
#include "settle/shapes.h"
#include "test_support.h"

namespace settle::test {
namespace {

namespace fs = std::filesystem;

class ValidateGraspCli : public ::testing::Test {
 protected:
  // one planning run for all the tests: a 5 x 6 x 12 cm box and the bundled hand
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::freshTempDir("settle_validate_grasp"));
    saveMesh(makeBox({-0.025, -0.03, -0.06}, {0.025, 0.03, 0.06}), path("box.obj"));
    planned_ = new CliOutcome(runSettle("grasp --object " + path("box.obj") +
                                        " --triangles 0 --top 3 --backend cpu --out " + path("g.json")));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete planned_;
  }
  void SetUp() override { ASSERT_EQ(planned_->code, 0) << planned_->err; }
  static std::string path(const std::string& name) { return (*dir_ / name).string(); }
  static std::string text(const std::string& name) {
    std::ifstream in(path(name));
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void expectOneLineError(const CliOutcome& r, const std::string& needle, const std::string& args) {
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(r.err.rfind("settle: error: ", 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.out.find("held:"), std::string::npos) << args << ": " << r.out;
  }
  static fs::path* dir_;
  static CliOutcome* planned_;
};
fs::path* ValidateGraspCli::dir_ = nullptr;
CliOutcome* ValidateGraspCli::planned_ = nullptr;

TEST_F(ValidateGraspCli, PrintsATableAndTheShareThatHeld) {
  const GraspResult planned = readGrasps(path("g.json"));
  ASSERT_GE(planned.grasps.size(), 1u);
  const int n = int(planned.grasps.size());
  const CliOutcome r = runSettle("validate --grasps " + path("g.json") + " --object " + path("box.obj") +
                                 " --triangles 0 --seconds 0.5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rank"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("worst"), std::string::npos) << r.out;
  // one row per grasp, ranks 0 to n - 1, each ending in yes or no
  for (int rank = 0; rank < n; ++rank) {
    const size_t row = r.out.find("\n    " + std::to_string(rank) + " ");
    ASSERT_NE(row, std::string::npos) << r.out;
    const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
    EXPECT_TRUE(line.find(" yes") != std::string::npos || line.find(" no") != std::string::npos) << line;
  }
  const std::regex held("held: ([0-9]+) of " + std::to_string(n) + " \\(([0-9]+)%\\)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, held)) << r.out;
  // the planner's best grasp of a box with the bundled hand is an enveloping one: Bullet keeps it
  EXPECT_GE(std::stoi(m[1]), 1) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

// Side by side in processes, the table is the same, row for row, as in one.
TEST_F(ValidateGraspCli, JobsGiveTheSameTable) {
  auto rows = [](const std::string& out) { return out.substr(out.find("\n rank") + 1); };
  const std::string args =
      "validate --grasps " + path("g.json") + " --object " + path("box.obj") + " --triangles 0 --seconds 0.25";
  const CliOutcome one = runSettle(args + " --jobs 1");
  const CliOutcome two = runSettle(args + " --jobs 2");
  ASSERT_EQ(one.code, 0) << one.err;
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_NE(one.out.find("; 1 process\n"), std::string::npos) << one.out;
  EXPECT_NE(two.out.find("; 2 processes\n"), std::string::npos) << two.out;
  EXPECT_EQ(rows(one.out), rows(two.out));
  EXPECT_NE(rows(two.out).find("held: "), std::string::npos) << two.out;
}

// The object as tetrahedra inside its surface where it is closed; an open mesh (a scan) has no inside to keep them to,
// so by default it is shaken as its triangles, and the table's header says which.
TEST_F(ValidateGraspCli, AnOpenMeshIsShakenAsItsTriangles) {
  Mesh open = makeBox({-0.025, -0.03, -0.06}, {0.025, 0.03, 0.06});
  std::vector<std::array<uint32_t, 3>> kept;
  for (size_t t = 0; t < open.triangles.size(); ++t)
    if (open.face_normals[t].x() < 0.5) kept.push_back(open.triangles[t]);  // the +x side unseen
  open.triangles = kept;
  finalizeMesh(open);
  ASSERT_FALSE(open.stats.watertight);
  saveMesh(open, path("open.obj"));
  const std::string args = " --top 1 --seconds 0.25 --triangles 0 --grasps " + path("g.json") + " --object ";
  const CliOutcome closed = runSettle("validate" + args + path("box.obj"));
  const CliOutcome scan = runSettle("validate" + args + path("open.obj"));
  const CliOutcome forced = runSettle("validate" + args + path("open.obj") + " --shape tetrahedra");
  for (const CliOutcome* r : {&closed, &scan, &forced}) ASSERT_EQ(r->code, 0) << r->err;
  EXPECT_NE(closed.out.find("; object shape tetrahedra;"), std::string::npos) << closed.out;
  EXPECT_NE(scan.out.find("; object shape gimpact (an open mesh);"), std::string::npos) << scan.out;
  EXPECT_NE(forced.out.find("; object shape tetrahedra (an open mesh);"), std::string::npos) << forced.out;
}

TEST_F(ValidateGraspCli, GraspsAreShakenInBulletOnly) {
  const std::string args = "validate --grasps " + path("g.json") + " --object " + path("box.obj") + " --engine ode";
  expectOneLineError(runSettle(args), "--engine ode: only with --result", args);
}

TEST_F(ValidateGraspCli, WithoutFrictionNothingHolds) {
  // no grasp of a box by this hand cages it: each one needs friction
  const CliOutcome r = runSettle("validate --grasps " + path("g.json") + " --object " + path("box.obj") +
                                 " --triangles 0 --seconds 0.5 --top 1 --friction 0");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("held: 0 of 1 (0%)"), std::string::npos) << r.out;
}

// Without --gripper the grasps are shaken with the gripper the file was planned with (here the real SDH, its hand
// file the bundled one), not with settle grasp's default.
TEST_F(ValidateGraspCli, ShakesWithTheGripperTheFileNames) {
  SETTLE_REQUIRE_DATA();
  const std::string sdh = (dataDir() / "grippers" / "schunk_description" / "urdf" / "sdh.urdf").string();
  const CliOutcome planned = runSettle("grasp --object " + path("box.obj") + " --gripper " + sdh +
                                       " --triangles 0 --top 1 --backend cpu --out " + path("sdh.json"));
  ASSERT_EQ(planned.code, 0) << planned.err;
  ASSERT_EQ(readGrasps(path("sdh.json")).gripper, sdh);
  const CliOutcome r = runSettle("validate --grasps " + path("sdh.json") + " --object " + path("box.obj") +
                                 " --triangles 0 --seconds 0.25");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("held: "), std::string::npos) << r.out;
  // the settle hand's joints are not the SDH's: shaken with it, the file would be refused
  const CliOutcome other =
      runSettle("validate --grasps " + path("sdh.json") + " --object " + path("box.obj") + " --gripper " +
                SETTLE_SOURCE_DIR + "/assets/grippers/settle_hand/settle_hand.urdf");
  EXPECT_NE(other.code, 0);
  EXPECT_NE(other.err.find("sdh_"), std::string::npos) << other.err;
}

TEST_F(ValidateGraspCli, BadInputIsOneLineAndNonZero) {
  const std::string grasps = " --grasps " + path("g.json") + " --object " + path("box.obj");
  // a gripper whose collision mesh is missing
  std::ofstream(path("broken.urdf")) << R"(<robot name="broken"><link name="base"><collision><geometry>
    <mesh filename="missing_palm.obj"/></geometry></collision></link></robot>)";
  // grasps planned for another gripper: joint names this one does not have
  std::string other = text("g.json");
  other = std::regex_replace(other, std::regex("\"thumb_distal_joint\""), "\"wrist_joint\"");
  std::ofstream(path("other.json")) << other;
  // a joint angle that is not a number
  std::string bad = text("g.json");
  bad = std::regex_replace(bad, std::regex("\"thumb_distal_joint\": *[-0-9.eE+]+"), "\"thumb_distal_joint\": \"x\"",
                           std::regex_constants::format_first_only);
  std::ofstream(path("bad.json")) << bad;
  const struct {
    std::string args, needle;
  } cases[] = {
      {"validate --result " + path("g.json") + grasps, "exactly one of --result"},
      {"validate --object " + path("box.obj"), "exactly one of --result"},
      {"validate" + grasps + " --gripper " + path("broken.urdf"), "missing_palm.obj"},
      {"validate --grasps " + path("other.json") + " --object " + path("box.obj"), "wrist_joint"},
      {"validate --grasps " + path("bad.json") + " --object " + path("box.obj"), "thumb_distal_joint"},
      {"validate --grasps " + path("missing.json") + " --object " + path("box.obj"), "missing.json"},
      {"validate --grasps " + path("g.json"), "--object"},
      {"validate" + grasps + " --seconds 0", "--seconds"},
  };
  for (const auto& c : cases) expectOneLineError(runSettle(c.args), c.needle, c.args);
}

}  // namespace
}  // namespace settle::test
