// settle gripper info as users call it: the listing, and one-line errors.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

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

TEST(GripperCli, ErrorsAreOneLine) {
  const Outcome r = settle("gripper info /nonexistent/robot.urdf");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("/nonexistent/robot.urdf: no such file"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

}  // namespace
}  // namespace settle::test
