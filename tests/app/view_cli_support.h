#pragma once
// What the tests of settle view share: the viewer run under Xvfb (xvfb-run), what its screenshots show (colours and
// where), traces made for them, and the fixture with its own folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_support.h"
#include "settle/io/grasps_io.h"
#include "settle/io/results_io.h"
#include "settle/render/image.h"
#include "test_support.h"

namespace settle::test::view {

namespace fs = std::filesystem;

inline const std::string kAssets = std::string(SETTLE_SOURCE_DIR) + "/assets/";
inline const std::string kScene = kAssets + "scenes/default.json";
inline const std::string kMug = kAssets + "objects/mug.obj";
inline const std::string kBin = kAssets + "areas/bin.obj";
inline constexpr int kPanel = 420;  // viewer::kPanelWidth at a scale of 1 (Xvfb)

inline bool haveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// xvfb-run's command line for a display of its own. `-a` takes the first free display number from `-n` up, but two
// runs starting at once (ctest -j) can both find the same one free, and one X server then fails: so each test process
// starts its search somewhere else, and each call of it further on.
inline std::string xvfbRun() {
  static int calls = 0;
  const int start = 100 + int(::getpid() % 1000) * 8 + (calls++ % 8);
  return "xvfb-run -a -n " + std::to_string(start) + " -s '-screen 0 1920x1080x24' ";
}

// settle view ARGS in a display of its own
inline CliOutcome runViewer(const std::string& args) {
  return runCommand(xvfbRun() + std::string(SETTLE_BINARY) + " view " + args);
}
// without any display: what every check before the window must answer
inline CliOutcome runHeadless(const std::string& args) {
  return runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(SETTLE_BINARY) + " view " + args);
}

inline int shownResult(const CliOutcome& r) {
  std::smatch m;
  return std::regex_search(r.out, m, std::regex(R"(\(result (\d+)\))")) ? std::stoi(m[1]) : -99;
}

inline int shownNode(const CliOutcome& r) {
  std::smatch m;
  return std::regex_search(r.out, m, std::regex(R"(\(node (-?\d+)\))")) ? std::stoi(m[1]) : -99;
}

inline Pose lifted(double x, double y) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(x, y, 0.06);
  return p;
}

// Two trees of a placement trace whose nodes put the mug in different places: 0 -> 1 (0.1 m along +x), 2 (along -x);
// 3 (along +y).
inline Trace placesTrace() {
  Trace t;
  t.planner = "placement";
  const int parents[] = {-1, 0, 0, -1};
  const Pose poses[] = {lifted(0, 0), lifted(0.1, 0), lifted(-0.1, 0), lifted(0, 0.1)};
  for (int i = 0; i < 4; ++i) {
    TraceNode n;
    n.id = i, n.parent = parents[i], n.root = i == 3 ? 1 : 0, n.depth = parents[i] < 0 ? 0 : 1;
    n.step = parents[i] < 0 ? TraceStep::Drop : TraceStep::RotateCw;
    n.pose = poses[i];
    t.nodes.push_back(n);
  }
  return t;
}

// placesTrace() with two contacts on node 1, of two kinds, apart by more than a contact's ball.
inline Trace touchingTrace() {
  Trace t = placesTrace();
  t.nodes[1].contacts = {{Vec3(0.1, 0, 0.06), Vec3::UnitZ(), ContactKind::VertexFace},
                         {Vec3(0.13, 0.03, 0.06), Vec3::UnitZ(), ContactKind::EdgeEdge}};
  return t;
}

struct Shares {
  double panel_bg = 0, view_bg = 0;   // ImGui's light window colour in the panel; the renderer's background left of it
  double window_bg = 0;               // ImGui's window colour left of the panel: a window over the picture
  double green_x = -1, green_y = -1;  // mean column and row of the object's green pixels
  size_t green = 0;                   // how many there are
  size_t cyan = 0;                    // pixels of the highlight's cyan (a marked contact) in the picture
  double cyan_x = -1, cyan_y = -1;    // and where they are on average
};

inline Shares shares(const render::Image& im) {
  Shares s;
  auto near = [](const uint8_t* p, int r, int g, int b) {
    return std::abs(p[0] - r) <= 3 && std::abs(p[1] - g) <= 3 && std::abs(p[2] - b) <= 3;
  };
  size_t panel = 0, view = 0, window = 0, green = 0;
  double green_sum = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const uint8_t* p = im.pixel(x, y);
      if (x >= im.width - kPanel) {
        panel += near(p, 240, 240, 240);
      } else {
        view += near(p, 247, 247, 250);
        window += near(p, 240, 240, 240);
        if (p[1] > p[0] + 40 && p[1] > p[2] + 40) ++green, green_sum += x, s.green_y += y;
        if (p[0] < 90 && p[1] > 150 && p[2] > 180 && p[2] > p[1]) ++s.cyan, s.cyan_x += x, s.cyan_y += y;
      }
    }
  s.panel_bg = double(panel) / (double(kPanel) * im.height);
  s.view_bg = double(view) / (double(im.width - kPanel) * im.height);
  s.window_bg = double(window) / (double(im.width - kPanel) * im.height);
  if (green > 500) s.green_x = green_sum / double(green), s.green_y /= double(green);
  if (s.cyan > 0) s.cyan_x = (s.cyan_x + 1) / double(s.cyan), s.cyan_y = (s.cyan_y + 1) / double(s.cyan);
  s.green = green;
  return s;
}

// "X:Y", a pixel of the picture in the middle of a 15 x 15 block of pixels that are all `of` a mesh's colour: where
// a click surely lands on that mesh. "" when there is none.
template <class Of>
inline std::string pixelWithin(const render::Image& im, Of&& of) {
  for (int y = 8; y + 8 < im.height; y += 4)
    for (int x = 8; x + 8 < im.width - kPanel; x += 4) {
      bool all = true;
      for (int dy = -7; dy <= 7 && all; ++dy)
        for (int dx = -7; dx <= 7 && all; ++dx) all = of(im.pixel(x + dx, y + dy));
      if (all) return std::to_string(x) + ":" + std::to_string(y);
    }
  return "";
}
// the gripper's tan and the area's grey blue (render::palette's kGripper and kArea, shaded)
inline bool gripperTan(const uint8_t* p) { return p[0] > 90 && p[0] > p[1] + 12 && p[1] > p[2] + 12; }
inline bool areaBlue(const uint8_t* p) {
  return p[0] > 60 && p[0] < 200 && p[2] > p[0] + 10 && p[2] >= p[1] && p[1] >= p[0];
}

// The share of pixels of the picture (left of the panel) that differ between two screenshots.
inline double changedShare(const render::Image& a, const render::Image& b) {
  size_t changed = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width - kPanel; ++x) {
      const uint8_t *p = a.pixel(x, y), *q = b.pixel(x, y);
      changed += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30;
    }
  return double(changed) / (double(a.width - kPanel) * a.height);
}

// Two grasp results rank the same grasps: rank by rank the same base pose and joint angles.
inline void expectSameGrasps(const GraspResult& a, const GraspResult& b) {
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (size_t k = 0; k < a.grasps.size(); ++k) {
    EXPECT_EQ(a.grasps[k].base_pose.matrix(), b.grasps[k].base_pose.matrix()) << k;
    EXPECT_EQ(a.grasps[k].joints, b.grasps[k].joints) << k;
  }
}

class ViewCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("settle_view_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void needXvfb() {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is absent (Debian's xvfb package): the viewer needs a display";
  }
  fs::path dir_;
};

}  // namespace settle::test::view
