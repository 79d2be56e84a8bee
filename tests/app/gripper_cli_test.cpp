// settle gripper info as users call it: the listing, and one-line errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.h"

namespace settle::test {
namespace {

namespace fs = std::filesystem;

using Outcome = CliOutcome;
Outcome settle(const std::string& args) { return runSettle(args); }

TEST(GripperCli, InfoListsJointsAndFingers) {
  const fs::path urdf = fs::path(SETTLE_SOURCE_DIR) / "assets" / "grippers" / "settle_hand" / "settle_hand.urdf";
  if (!fs::exists(urdf)) GTEST_SKIP() << urdf << " is absent; run settle assets";
  const Outcome r = settle("gripper info " + urdf.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* part : {"root     palm", "finger_2_knuckle_joint", "mimic finger_1_knuckle_joint",
                           "-90 deg .. 90 deg", "finger thumb", "fixed", "preset spherical", "watertight"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part << "\n" << r.out;
}

// The real SDH and Robotiq URDFs come without hand files: the bundled ones written for their robots are used, and
// stderr says which.
TEST(GripperCli, RealGrippersFindTheirBundledHandFiles) {
  const fs::path data = SETTLE_DATA_DIR;
  if (!fs::exists(data)) GTEST_SKIP() << "test data ../shared/data is absent";
  const struct {
    std::string urdf, hand, part;
  } cases[] = {
      {"schunk_description/urdf/sdh.urdf", "schunk_sdh.hand.json", "finger thumb"},
      {"robotiq_3f_gripper_visualization/cfg/robotiq-3f-gripper_articulated.urdf", "robotiq_3f.hand.json", "finger "},
  };
  for (const auto& c : cases) {
    const fs::path urdf = data / "grippers" / c.urdf;
    const Outcome r = settle("gripper info " + urdf.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find(urdf.string() + ": no hand file beside it; using the bundled "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("assets/grippers/hands/" + c.hand), std::string::npos) << r.err;
    EXPECT_NE(r.out.find(c.part), std::string::npos) << r.out;
  }
  // a hand file given is used as it is, with no word of the bundled one
  const fs::path urdf = data / "grippers" / cases[0].urdf;
  const Outcome given = settle("gripper info " + urdf.string() + " --hand " + SETTLE_SOURCE_DIR +
                               "/assets/grippers/hands/schunk_sdh.hand.json");
  ASSERT_EQ(given.code, 0) << given.err;
  EXPECT_EQ(given.err.find("bundled"), std::string::npos) << given.err;
  EXPECT_NE(given.out.find("finger thumb"), std::string::npos) << given.out;
}

TEST(GripperCli, ErrorsAreOneLine) {
  const Outcome r = settle("gripper info /nonexistent/robot.urdf");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("/nonexistent/robot.urdf: no such file"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

}  // namespace
}  // namespace settle::test
