#pragma once
// The fixture of the `settle snapshot` command-line tests: a folder per test with a unit cube in it, a scene file
// writer, the binary run with its output caught, and a check that a failure names its cause and leaves no PNG.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "settle/render/image.h"

namespace settle::test {

namespace fs = std::filesystem;

struct CliRun {
  int code;
  std::string output;  // stdout and stderr
};

inline CliRun settle(const std::string& args) {
  const fs::path log = fs::path(::testing::TempDir()) / ("snapshot_cli_" + std::to_string(::getpid()) + ".log");
  const std::string cmd = std::string(SETTLE_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  return {WEXITSTATUS(status), s.str()};
}

class SnapshotCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("snapshot_cli_" + std::string(
        ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cube_ = (dir_ / "cube.obj").string();
    std::ofstream(cube_) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
                            "f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\nf 3 7 4\nf 4 7 8\n"
                            "f 1 5 3\nf 3 5 7\nf 2 4 6\nf 4 8 6\n";
  }
  std::string scene(const std::string& body) {
    const std::string path = (dir_ / "scene.json").string();
    std::ofstream(path) << body;
    return path;
  }
  bool anyPng(const fs::path& where) {
    if (!fs::exists(where)) return false;
    if (fs::is_regular_file(where)) return true;
    for (const auto& e : fs::recursive_directory_iterator(where))
      if (e.path().extension() == ".png" || e.path().string().find(".tmp") != std::string::npos) return true;
    return false;
  }
  void expectFailure(const CliRun& r, const std::string& needle, const fs::path& out) {
    EXPECT_NE(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
    EXPECT_FALSE(anyPng(out)) << out;
  }
  fs::path dir_;
  std::string cube_;
};

/// Pixels of one colour family in a picture: how many, and where their centre lies (x, y). The legend's swatches
/// (the first 24 columns, in pictures up to 540 pixels tall) are left out.
struct ColourBlob {
  size_t count = 0;
  double x = 0, y = 0;
};

template <typename Pick>
ColourBlob blob(const render::Image& image, Pick pick) {
  ColourBlob b;
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    const int r = image.rgba[i], g = image.rgba[i + 1], bl = image.rgba[i + 2];
    if (!pick(r, g, bl)) continue;
    const size_t p = i / 4;
    if (p % image.width < 24) continue;
    ++b.count;
    b.x += double(p % image.width);
    b.y += double(p / image.width);
  }
  if (b.count) b.x /= double(b.count), b.y /= double(b.count);
  return b;
}

/// The object's green, shaded.
inline ColourBlob greenBlob(const render::Image& image) {
  return blob(image, [](int r, int g, int b) { return g > r + 40 && g > b + 40; });
}

/// The gripper's tan, shaded (not the contacts' red and orange).
inline ColourBlob tanBlob(const render::Image& image) {
  return blob(image, [](int r, int g, int b) { return r >= g && g > b + 12 && r > b + 30 && r - g < 45; });
}

}  // namespace settle::test
