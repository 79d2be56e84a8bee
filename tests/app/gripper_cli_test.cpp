// settle gripper info as users call it: the listing, and one-line errors.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace settle::test {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code;
  std::string out, err;
};

Outcome settle(const std::string& args) {
  const fs::path dir = fs::temp_directory_path() / ("settle_gripper_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string err_file = (dir / "stderr.txt").string();
  Outcome r{-1, "", ""};
  FILE* pipe = popen((std::string(SETTLE_BINARY) + " " + args + " 2>" + err_file).c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  fs::remove_all(dir);
  return r;
}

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
