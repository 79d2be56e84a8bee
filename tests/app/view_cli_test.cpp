// settle view, the interactive viewer, driven as a test drives it: under Xvfb (xvfb-run), keys pressed by --keys,
// the window written by --screenshot. Bad input must fail before any window opens, so those tests run without a
// display at all.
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

namespace settle::test {
namespace {

namespace fs = std::filesystem;

const std::string kAssets = std::string(SETTLE_SOURCE_DIR) + "/assets/";
const std::string kScene = kAssets + "scenes/default.json";
const std::string kMug = kAssets + "objects/mug.obj";
const std::string kBin = kAssets + "areas/bin.obj";
constexpr int kPanel = 420;  // viewer::kPanelWidth at a scale of 1 (Xvfb)

bool haveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// xvfb-run's command line for a display of its own. `-a` takes the first free display number from `-n` up, but two
// runs starting at once (ctest -j) can both find the same one free, and one X server then fails: so each test process
// starts its search somewhere else, and each call of it further on.
std::string xvfbRun() {
  static int calls = 0;
  const int start = 100 + int(::getpid() % 1000) * 8 + (calls++ % 8);
  return "xvfb-run -a -n " + std::to_string(start) + " -s '-screen 0 1920x1080x24' ";
}

// settle view ARGS in a display of its own
CliOutcome runViewer(const std::string& args) {
  return runCommand(xvfbRun() + std::string(SETTLE_BINARY) + " view " + args);
}
// without any display: what every check before the window must answer
CliOutcome runHeadless(const std::string& args) {
  return runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(SETTLE_BINARY) + " view " + args);
}

int shownResult(const CliOutcome& r) {
  std::smatch m;
  return std::regex_search(r.out, m, std::regex(R"(\(result (\d+)\))")) ? std::stoi(m[1]) : -99;
}

int shownNode(const CliOutcome& r) {
  std::smatch m;
  return std::regex_search(r.out, m, std::regex(R"(\(node (-?\d+)\))")) ? std::stoi(m[1]) : -99;
}

Pose lifted(double x, double y) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(x, y, 0.06);
  return p;
}

// Two trees of a placement trace whose nodes put the mug in different places: 0 -> 1 (0.1 m along +x), 2 (along -x);
// 3 (along +y).
Trace placesTrace() {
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
Trace touchingTrace() {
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

Shares shares(const render::Image& im) {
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

// The share of pixels of the picture (left of the panel) that differ between two screenshots.
// "X:Y", a pixel of the picture in the middle of a 15 x 15 block of pixels that are all `of` a mesh's colour: where
// a click surely lands on that mesh. "" when there is none.
template <class Of>
std::string pixelWithin(const render::Image& im, Of&& of) {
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
bool gripperTan(const uint8_t* p) { return p[0] > 90 && p[0] > p[1] + 12 && p[1] > p[2] + 12; }
bool areaBlue(const uint8_t* p) { return p[0] > 60 && p[0] < 200 && p[2] > p[0] + 10 && p[2] >= p[1] && p[1] >= p[0]; }

double changedShare(const render::Image& a, const render::Image& b) {
  size_t changed = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width - kPanel; ++x) {
      const uint8_t *p = a.pixel(x, y), *q = b.pixel(x, y);
      changed += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30;
    }
  return double(changed) / (double(a.width - kPanel) * a.height);
}

// Two grasp results rank the same grasps: rank by rank the same base pose and joint angles.
void expectSameGrasps(const GraspResult& a, const GraspResult& b) {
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

TEST_F(ViewCli, StepsThroughATraceByKeys) {
  needXvfb();
  writeTrace(placesTrace(), path("t.json"));
  const std::string base = kMug + " " + kBin + " --trace " + path("t.json") + " --screenshot ";
  const CliOutcome plus_x = runViewer(base + path("a.png") + " --keys right");
  ASSERT_EQ(plus_x.code, 0) << plus_x.err;
  EXPECT_EQ(shownNode(plus_x), 1);
  const CliOutcome minus_x = runViewer(base + path("b.png") + " --keys right,right");
  ASSERT_EQ(minus_x.code, 0) << minus_x.err;
  EXPECT_EQ(shownNode(minus_x), 2);
  // the tree's last node stays; Up goes to its parent; Page Down to the next tree's root
  EXPECT_EQ(shownNode(runViewer(base + path("c.png") + " --keys right,right,right,right")), 2);
  EXPECT_EQ(shownNode(runViewer(base + path("c.png") + " --keys right,up")), 0);
  EXPECT_EQ(shownNode(runViewer(base + path("c.png") + " --keys pagedown")), 3);
  EXPECT_EQ(shownNode(runViewer(base + path("c.png") + " --node 3 --keys pageup,down")), 1);

  const render::Image a = render::readPng(path("a.png")), b = render::readPng(path("b.png"));
  EXPECT_EQ(a.width, 1600);
  EXPECT_EQ(a.height, 900);
  const Shares sa = shares(a), sb = shares(b);
  EXPECT_GT(sa.panel_bg, 0.4) << "the panel is missing";
  EXPECT_GT(sa.view_bg, 0.3) << "the picture is missing";
  ASSERT_GT(sa.green_x, 0) << "no object in the picture";
  ASSERT_GT(sb.green_x, 0) << "no object in the picture";
  // the mug 0.2 m further along +x, which the iso view shows to the right
  EXPECT_GT(sa.green_x, sb.green_x + 40);
}

// H opens the help window over the picture (and closes it again); its buttons do what the keys do.
TEST_F(ViewCli, OpensItsHelpByKey) {
  needXvfb();
  const std::string base = kScene + " --screenshot ";
  ASSERT_EQ(runViewer(base + path("plain.png")).code, 0);
  ASSERT_EQ(runViewer(base + path("help.png") + " --keys h").code, 0);
  ASSERT_EQ(runViewer(base + path("closed.png") + " --keys h,h").code, 0);
  const Shares plain = shares(render::readPng(path("plain.png")));
  const Shares help = shares(render::readPng(path("help.png")));
  const Shares closed = shares(render::readPng(path("closed.png")));
  // the help's window, 640 pixels wide and 80% of the height: 43% of the picture, a quarter of it its background
  EXPECT_GT(help.window_bg, plain.window_bg + 0.15) << plain.window_bg << " " << help.window_bg;
  EXPECT_NEAR(closed.window_bg, plain.window_bg, 0.01);
  EXPECT_NEAR(closed.view_bg, plain.view_bg, 0.01);
  // its "do it" buttons do what their keys do: Right's goes to node 0's first child, Page Down's to the next tree
  ASSERT_EQ(runSettle("place --scene " + kScene + " --trace " + path("t.json")).code, 0);
  const std::string traced = kScene + " --trace " + path("t.json") + " --screenshot " + path("d.png") + " --keys h";
  EXPECT_EQ(shownNode(runViewer(traced + " --mouse 'click:@do it Right'")), 294);
  EXPECT_EQ(shownNode(runViewer(traced + " --mouse 'click:@do it Page Down'")), 1);
}

// Scripted mouse gestures over the picture move the camera as a person's would; a click in the panel works its button.
TEST_F(ViewCli, TheMouseTurnsPansZoomsAndClicks) {
  needXvfb();
  auto look = [&](const std::string& mouse) {
    const std::string png = path("m" + std::to_string(std::hash<std::string>{}(mouse)) + ".png");
    const CliOutcome r = runViewer(kScene + " --screenshot " + png + (mouse.empty() ? "" : " --mouse " + mouse));
    EXPECT_EQ(r.code, 0) << mouse << ": " << r.err;
    return render::readPng(png);
  };
  const render::Image plain_image = look(""), turned_image = look("drag:200:0");
  const Shares plain = shares(plain_image);
  ASSERT_GT(plain.green_x, 0) << "no object in the picture";
  const Shares zoomed = shares(look("wheel:5")), panned = shares(look("pan:150:0"));
  const Shares help = shares(look("click:1200:35"));  // the panel's Help button, the first thing in it
  const Shares picture_click = shares(look("click:300:300"));
  EXPECT_GT(changedShare(plain_image, turned_image), 0.1) << "a drag turns the view";
  EXPECT_EQ(changedShare(plain_image, look("drag:0:0")), 0.0) << "a drag that goes nowhere turns nothing";
  EXPECT_GT(zoomed.green, plain.green * 3 / 2) << "the wheel zooms in: the object larger";
  EXPECT_GT(panned.green_x, plain.green_x + 50) << "a right drag to the right moves the picture along";
  EXPECT_NEAR(double(panned.green), double(plain.green), 0.3 * double(plain.green)) << "and does not zoom";
  EXPECT_GT(help.window_bg, plain.window_bg + 0.15) << "the Help button opens the help";
  EXPECT_NEAR(picture_click.window_bg, plain.window_bg, 0.01) << "a click on the picture opens nothing";
}

// click:@NAME clicks the panel's widget of that name wherever the layout puts it, scrolled to where it is out of
// sight: a section, a field typed into, a row of what it found, a result's button, a box, the Plan button.
TEST_F(ViewCli, ClicksThePanelsWidgetsByName) {
  needXvfb();
  ASSERT_EQ(runSettle("place --scene " + kScene + " --trace " + path("t.json") + " --out " + path("p.json")).code, 0);
  const Trace t = readTrace(path("t.json"));
  int stuck = -1;
  for (const TraceNode& n : t.nodes)
    if (n.note.find("stuck") != std::string::npos) {
      stuck = n.id;
      break;
    }
  ASSERT_GT(stuck, 0) << "the default scene's trace has drops that stick";
  const std::string opened = kScene + " --trace " + path("t.json") + " --placements " + path("p.json");
  auto view = [&](const std::string& png, const std::string& mouse) {
    const CliOutcome r =
        runViewer(opened + " --screenshot " + path(png) + (mouse.empty() ? "" : " --mouse '" + mouse + "'"));
    EXPECT_EQ(r.code, 0) << mouse << ": " << r.err;
    return r;
  };
  // Find nodes lies below the results and the trace, out of sight in a 900-pixel window
  const std::string row = std::to_string(stuck) + "  drop";
  EXPECT_EQ(shownNode(view("found.png", "click:@Find nodes,click:@note,type:stuck,click:@" + row)), stuck);
  // the result's own button
  const int node = readPlacements(path("p.json")).placements[0].trace_node;
  EXPECT_EQ(shownNode(view("its.png", "click:@Show its trace node")), node);
  // and where its step began, faint (the drop's start, above it)
  view("before.png", "click:@Show its trace node,click:@before the step");
  EXPECT_GT(changedShare(render::readPng(path("its.png")), render::readPng(path("before.png"))), 0.002);
  EXPECT_EQ(shownResult(view("plain.png", "")), 0);
  // a result's Grasp it where it lies plans as --plan grasps --at-placement does
  auto grasped = [](const CliOutcome& r) {
    const size_t at = r.out.find("planned grasps in");
    return at == std::string::npos ? "none: " + r.out : r.out.substr(r.out.find(" s: ", at));
  };
  const CliOutcome clicked =
      runViewer(opened + " --result 2 --screenshot " + path("g.png") + " --mouse 'click:@Grasp it where it lies'");
  const CliOutcome given = runViewer(kScene + " --placements " + path("p.json") +
                                     " --plan grasps --at-placement 2 --screenshot " + path("g.png"));
  EXPECT_EQ(grasped(clicked), grasped(given));
  EXPECT_EQ(grasped(clicked).find("none"), std::string::npos) << clicked.out;
  // a box: the area hidden
  view("no_area.png", "click:@area");
  EXPECT_GT(changedShare(render::readPng(path("plain.png")), render::readPng(path("no_area.png"))), 0.1);
  // the Plan button plans as --plan does
  const CliOutcome planned = runViewer(kScene + " --screenshot " + path("v.png") + " --mouse 'click:@Plan placements'");
  ASSERT_EQ(planned.code, 0) << planned.err;
  EXPECT_NE(planned.out.find("planned placements in"), std::string::npos) << planned.out;
  EXPECT_EQ(shownNode(planned), node);
  // no such widget, or several: one line that says what there is, and no picture
  fs::remove(path("v.png"));
  const struct {
    std::string mouse, message;
  } bad[] = {{"click:@Launch", "no widget 'Launch' in the window (there are: Help (H), Scene, "},
             {"click:@Find nodes", "no widget 'Find nodes'"},  // a section of a trace's, and there is none
             {"click:@P", "several widgets begin so (Plan, Plan placements, Plan grasps): say which"}};
  for (const auto& b : bad) {
    const CliOutcome r = runViewer(kScene + " --screenshot " + path("v.png") + " --mouse '" + b.mouse + "'");
    EXPECT_NE(r.code, 0) << b.mouse;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.mouse << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(path("v.png"))) << b.mouse;
  }
}

// --contact K marks contact K of --node N: a cyan sphere in the picture, absent without it.
TEST_F(ViewCli, MarksAContactOfTheNode) {
  needXvfb();
  writeTrace(touchingTrace(), path("t.json"));
  const std::string base = kMug + " " + kBin + " --trace " + path("t.json") + " --node 1 --screenshot ";
  ASSERT_EQ(runViewer(base + path("marked.png") + " --contact 1").code, 0);
  ASSERT_EQ(runViewer(base + path("plain.png")).code, 0);
  EXPECT_GT(shares(render::readPng(path("marked.png"))).cyan, 100u);
  EXPECT_EQ(shares(render::readPng(path("plain.png"))).cyan, 0u);
}

TEST_F(ViewCli, PlansInTheBackgroundAndShowsTheBestNode) {
  needXvfb();
  // `settle CLI --out R.json` ranks first what the viewer, planning `what` with the same defaults, shows first
  auto expectSameBest = [&](const std::string& cli, const char* results, const std::string& view, const char* what) {
    const CliOutcome ranked = runSettle(cli + " --out " + path("r.json"));
    ASSERT_EQ(ranked.code, 0) << ranked.err;
    std::ifstream in(path("r.json"));
    const int best = nlohmann::json::parse(in)[results][0]["trace_node"].get<int>();
    const CliOutcome r = runViewer(view + " --plan " + what + " --screenshot " + path("v.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(std::string("planned ") + what + " in"), std::string::npos) << r.out;
    EXPECT_EQ(shownNode(r), best) << r.out;
    EXPECT_GT(shares(render::readPng(path("v.png"))).green_x, 0) << "no object in the picture";
  };
  expectSameBest("grasp --object " + kMug, "grasps", kMug, "grasps");
  // the trace planned there, saved, is the one settle grasp writes
  ASSERT_EQ(runSettle("grasp --object " + kMug + " --trace " + path("cli.json")).code, 0);
  const CliOutcome saved =
      runViewer(kMug + " --plan grasps --save-trace " + path("saved.json") + " --screenshot " + path("v.png"));
  ASSERT_EQ(saved.code, 0) << saved.err;
  const Trace cli = readTrace(path("cli.json")), here = readTrace(path("saved.json"));
  ASSERT_EQ(here.nodes.size(), cli.nodes.size());
  EXPECT_EQ(here.gripper, cli.gripper);
  for (size_t i = 0; i < cli.nodes.size(); ++i) {
    EXPECT_EQ(here.nodes[i].outcome, cli.nodes[i].outcome) << i;
    EXPECT_EQ(here.nodes[i].pose.matrix(), cli.nodes[i].pose.matrix()) << i;
    EXPECT_EQ(here.nodes[i].joints, cli.nodes[i].joints) << i;
  }
  // the bundled scene, with what its planner object sets
  expectSameBest("place --scene " + kScene, "placements", kScene, "placements");
}

// A result file opened in the viewer: its results one by one by key (the first shown at the start), R switching to
// the trace and back, each result's picture its own.
TEST_F(ViewCli, StepsThroughAResultFile) {
  needXvfb();
  ASSERT_EQ(runSettle("place --scene " + kScene + " --out " + path("r.json") + " --trace " + path("t.json")).code, 0);
  const int count = int(readPlacements(path("r.json")).placements.size());
  ASSERT_GE(count, 4);
  const std::string base =
      kScene + " --placements " + path("r.json") + " --trace " + path("t.json") + " --screenshot " + path("v.png");
  EXPECT_EQ(shownResult(runViewer(base)), 0);
  EXPECT_EQ(shownResult(runViewer(base + " --keys right,right")), 2);
  EXPECT_EQ(shownResult(runViewer(base + " --keys left")), 0);  // stays at the first
  EXPECT_EQ(shownResult(runViewer(base + " --keys right,right,right,right,right,right,right,right,right,right")),
            count - 1);  // and at the last
  EXPECT_EQ(shownResult(runViewer(base + " --keys right,right,home")), 0);
  EXPECT_EQ(shownResult(runViewer(base + " --result 3 --keys left")), 2);
  EXPECT_EQ(shownNode(runViewer(base + " --keys r")), 0);            // the trace, where it stood
  EXPECT_EQ(shownNode(runViewer(base + " --keys r,right")), 294);    // and moving in it: node 0's first child
  EXPECT_EQ(shownResult(runViewer(base + " --keys right,r,r")), 1);  // back to the result last shown
  EXPECT_EQ(shownNode(runViewer(base + " --node 24")), 24);          // --node: the trace first

  ASSERT_EQ(runViewer(base + " --result 0").code, 0);
  const Shares first = shares(render::readPng(path("v.png")));
  ASSERT_EQ(runViewer(base + " --result 3").code, 0);
  const Shares fourth = shares(render::readPng(path("v.png")));
  EXPECT_GT(first.panel_bg, 0.3);
  ASSERT_GT(first.green_x, 0) << "no object in the picture";
  ASSERT_GT(fourth.green_x, 0) << "no object in the picture";
  EXPECT_GT(std::abs(first.green_x - fourth.green_x), 20) << "placements 0 and 3 lie 18 cm apart";

  // grasps: the gripper around the object, where settle grasp put it
  ASSERT_EQ(runSettle("grasp --object " + kMug + " --out " + path("g.json")).code, 0);
  const CliOutcome g = runViewer(kMug + " --grasps " + path("g.json") + " --result 2 --screenshot " + path("g.png"));
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_EQ(shownResult(g), 2);
  EXPECT_GT(shares(render::readPng(path("g.png"))).green_x, 0) << "no object in the picture";
}

// JSON files after the scene (or the meshes) are opened by their schema: a trace, a result file, one of each.
TEST_F(ViewCli, OpensTheTracesAndResultFilesGivenAfterTheScene) {
  needXvfb();
  ASSERT_EQ(runSettle("place --scene " + kScene + " --out " + path("r.json") + " --trace " + path("t.json")).code, 0);
  const std::string both = kScene + " " + path("t.json") + " " + path("r.json") + " --screenshot " + path("v.png");
  EXPECT_EQ(shownResult(runViewer(both)), 0);                      // the results first, as with --placements
  EXPECT_EQ(shownNode(runViewer(both + " --keys r,right")), 294);  // and the trace behind them
  EXPECT_EQ(shownNode(runViewer(kScene + " " + path("t.json") + " --node 24 --screenshot " + path("v.png"))), 24);
}

// A click on a contact point in the picture marks it, as --contact does (and says which it is); a click on it again
// unmarks it; a click beside every contact marks none, and says what it landed on (the object, the area, a link).
TEST_F(ViewCli, SaysWhatAClickOnThePictureLandsOn) {
  needXvfb();
  writeTrace(touchingTrace(), path("t.json"));
  const std::string base = kMug + " " + kBin + " --trace " + path("t.json") + " --node 1 --screenshot ";
  ASSERT_EQ(runViewer(base + path("marked.png") + " --contact 1").code, 0);
  const Shares marked = shares(render::readPng(path("marked.png")));
  ASSERT_GT(marked.cyan, 100u);
  const std::string at =
      std::to_string(int(std::lround(marked.cyan_x))) + ":" + std::to_string(int(std::lround(marked.cyan_y)));
  const CliOutcome picked = runViewer(base + path("picked.png") + " --mouse click:" + at);
  ASSERT_EQ(picked.code, 0) << picked.err;
  EXPECT_NE(picked.out.find("contact 1 of node 1: edge_edge at 0.1300 0.0300 0.0600"), std::string::npos) << at << "\n"
                                                                                                          << picked.out;
  EXPECT_GT(shares(render::readPng(path("picked.png"))).cyan, 100u);
  const CliOutcome twice = runViewer(base + path("twice.png") + " --mouse click:" + at + ",click:" + at);
  EXPECT_NE(twice.out.find("contact 1 unmarked"), std::string::npos) << twice.out;
  EXPECT_EQ(shares(render::readPng(path("twice.png"))).cyan, 0u);
  const CliOutcome beside = runViewer(base + path("beside.png") + " --mouse click:200:700");
  EXPECT_EQ(beside.out.find("contact "), std::string::npos) << beside.out;
  EXPECT_EQ(shares(render::readPng(path("beside.png"))).cyan, 0u);

  // beside the contacts, a click says what it landed on: the object, the area
  const Shares plain = shares(render::readPng(path("beside.png")));
  ASSERT_GT(plain.green_x, 0);
  const CliOutcome object = runViewer(base + path("o.png") + " --mouse click:" + std::to_string(int(plain.green_x)) +
                                      ":" + std::to_string(int(plain.green_y)));
  EXPECT_NE(object.out.find("  object at "), std::string::npos) << object.out;
  const std::string bin = pixelWithin(render::readPng(path("beside.png")), areaBlue);
  ASSERT_FALSE(bin.empty()) << "no bin in the picture";
  const CliOutcome area = runViewer(base + path("a.png") + " --mouse click:" + bin);
  EXPECT_NE(area.out.find("  area at "), std::string::npos) << bin << "\n" << area.out;
  // and a gripper's link, by its name
  ASSERT_EQ(runSettle("grasp --object " + kMug + " --top 1 --out " + path("g.json")).code, 0);
  const std::string grasp = kMug + " --grasps " + path("g.json") + " --screenshot ";
  ASSERT_EQ(runViewer(grasp + path("g.png")).code, 0);
  const std::string link = pixelWithin(render::readPng(path("g.png")), gripperTan);
  ASSERT_FALSE(link.empty()) << "no link in the picture";
  const CliOutcome clicked = runViewer(grasp + path("g.png") + " --mouse click:" + link);
  EXPECT_TRUE(std::regex_search(clicked.out, std::regex("  link [a-z_0-9]+ at "))) << link << "\n" << clicked.out;
}

// The panel's Open row, driven by the mouse and typing: a trace opened while the window is open, and a file that is
// none said so in the window's message.
TEST_F(ViewCli, OpensAFileTypedIntoThePanel) {
  needXvfb();
  ASSERT_EQ(runSettle("place --scene " + kScene + " --trace " + path("t.json")).code, 0);
  // the Open row: its field, and its button
  auto open = [&](const std::string& file) {
    return runViewer(kScene + " --screenshot " + path("v.png") + " --mouse click:@open,type:" + file + ",click:@Open");
  };
  const CliOutcome opened = open(path("t.json"));
  ASSERT_EQ(opened.code, 0) << opened.err;
  EXPECT_NE(opened.out.find("opened " + path("t.json") + " (trace)"), std::string::npos) << opened.out;
  EXPECT_EQ(shownNode(opened), 0);  // the trace's first root, where there was no trace
  const CliOutcome scene = open(kScene);
  ASSERT_EQ(scene.code, 0) << scene.err;
  EXPECT_NE(scene.out.find("got 'settle.scene/1'"), std::string::npos) << scene.out;
  EXPECT_EQ(shownNode(scene), -1);  // still the scene alone
}

// What the viewer plans, saved, is what settle place --out and settle grasp --out write: the same ranked results.
TEST_F(ViewCli, SavesTheResultsItPlanned) {
  needXvfb();
  ASSERT_EQ(runSettle("place --scene " + kScene + " --out " + path("cli.json")).code, 0);
  CliOutcome r =
      runViewer(kScene + " --plan placements --save-results " + path("view.json") + " --screenshot " + path("v.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  const PlacementResult cli = readPlacements(path("cli.json")), view = readPlacements(path("view.json"));
  ASSERT_EQ(view.placements.size(), cli.placements.size());
  for (size_t k = 0; k < cli.placements.size(); ++k) {
    EXPECT_EQ(view.placements[k].pose.matrix(), cli.placements[k].pose.matrix()) << k;
    EXPECT_EQ(view.placements[k].trace_node, cli.placements[k].trace_node) << k;
    EXPECT_EQ(view.placements[k].quality, cli.placements[k].quality) << k;
  }
  EXPECT_EQ(view.object, cli.object);

  ASSERT_EQ(runSettle("grasp --object " + kMug + " --out " + path("cli_g.json")).code, 0);
  r = runViewer(kMug + " --plan grasps --save-results " + path("view_g.json") + " --screenshot " + path("v.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  const GraspResult cli_g = readGrasps(path("cli_g.json")), view_g = readGrasps(path("view_g.json"));
  expectSameGrasps(view_g, cli_g);
  EXPECT_EQ(fs::path(view_g.gripper).filename(), fs::path(cli_g.gripper).filename());
  // and the viewer opens them again as a result file
  EXPECT_EQ(shownResult(runViewer(kMug + " --grasps " + path("view_g.json") + " --screenshot " + path("v.png"))), 0);
}

// --at-placement K grasps the object where placement K put it, the area an obstacle: settle plan's grasps, when
// settle plan grasped at that placement.
TEST_F(ViewCli, GraspsTheObjectWhereAPlacementPutIt) {
  needXvfb();
  const CliOutcome plan = runSettle("plan --scene " + kScene + " --out-dir " + path("p"));
  ASSERT_EQ(plan.code, 0) << plan.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(plan.out, m, std::regex(R"(grasped at placement (\d+))"))) << plan.out;
  const std::string k = m[1];
  const CliOutcome r = runViewer(kScene + " --placements " + path("p/placements.json") + " --at-placement " + k +
                                 " --plan grasps --save-results " + path("g.json") + " --screenshot " + path("v.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  const GraspResult planned = readGrasps(path("p/grasps.json")), here = readGrasps(path("g.json"));
  expectSameGrasps(here, planned);
  ASSERT_FALSE(planned.grasps.empty());
  EXPECT_EQ(shownNode(r), planned.grasps[0].trace_node);
}

// The panel's parameters start as settle place --scene's: a scene that asks for shallow trees gets them in the viewer,
// node for node as settle place plans them.
TEST_F(ViewCli, PlansWithTheScenesParameters) {
  needXvfb();
  {
    std::ofstream scene(path("s.json"));
    scene << nlohmann::json{{"schema", "settle.scene/1"},
                            {"object", {{"mesh", kMug}}},
                            {"area", {{"mesh", kBin}}},
                            {"planner", {{"spacing", 0.08}, {"depth", 2}, {"com", "volume"}}}};
  }
  ASSERT_EQ(runSettle("place --scene " + path("s.json") + " --trace " + path("cli.json")).code, 0);
  const CliOutcome r = runViewer(path("s.json") + " --plan placements --save-trace " + path("view.json") +
                                 " --screenshot " + path("v.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  const Trace cli = readTrace(path("cli.json")), view = readTrace(path("view.json"));
  ASSERT_EQ(view.nodes.size(), cli.nodes.size());
  int deepest = 0;
  for (size_t i = 0; i < view.nodes.size(); ++i) {
    deepest = std::max(deepest, view.nodes[i].depth);
    EXPECT_EQ(view.nodes[i].pose.matrix(), cli.nodes[i].pose.matrix()) << i;
  }
  EXPECT_EQ(deepest, 1) << "depth 2: a root and its children";
}

// --steps N holds the planner after N of its steps (waves): the trace shown then holds the nodes of the first N
// levels of the trees that settle place writes, and no more.
TEST_F(ViewCli, HoldsThePlannerAfterItsSteps) {
  needXvfb();
  ASSERT_EQ(runSettle("place --scene " + kScene + " --trace " + path("t.json")).code, 0);
  const Trace full = readTrace(path("t.json"));
  for (int steps : {1, 3}) {
    const CliOutcome r =
        runViewer(kScene + " --plan placements --steps " + std::to_string(steps) + " --screenshot " + path("v.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(held after step (\d+) .*; (\d+) nodes so far)"))) << r.out;
    EXPECT_EQ(std::stoi(m[1]), steps);
    const auto shallower =
        std::count_if(full.nodes.begin(), full.nodes.end(), [&](const TraceNode& n) { return n.depth < steps; });
    EXPECT_EQ(std::stol(m[2]), long(shallower)) << "after step " << steps;
    EXPECT_LT(std::stol(m[2]), long(full.nodes.size()));
  }
}

// The panel's planner buttons, clicked as a person would: "a step at a time" and Plan hold the run after its first
// step, each Step lets it take one more (the trace the same as --steps gives), Resume runs it to its end, Cancel
// drops it. A run held for the person does not keep the script waiting.
TEST_F(ViewCli, DrivesThePlannerByItsButtons) {
  needXvfb();
  ASSERT_EQ(runSettle("place --scene " + kScene + " --trace " + path("t.json")).code, 0);
  const Trace full = readTrace(path("t.json"));
  auto click = [&](const std::string& mouse) {
    const CliOutcome r = runViewer(kScene + " --timeout 60 --screenshot " + path("v.png") +
                                   " --mouse 'click:@a step at a time," + "click:@Plan placements" + mouse + "'");
    EXPECT_EQ(r.code, 0) << mouse << ": " << r.err;
    return r;
  };
  for (int steps : {1, 3}) {
    std::string mouse;
    for (int k = 1; k < steps; ++k) mouse += ",click:@Step";
    const CliOutcome r = click(mouse);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(held after step (\d+) .*; (\d+) nodes so far)"))) << r.out;
    EXPECT_EQ(std::stoi(m[1]), steps);
    EXPECT_EQ(std::stol(m[2]), long(std::count_if(full.nodes.begin(), full.nodes.end(),
                                                  [&](const TraceNode& n) { return n.depth < steps; })));
  }
  const CliOutcome resumed = click(",click:@Step,click:@Resume");
  EXPECT_NE(resumed.out.find("planned placements in"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find(std::to_string(full.nodes.size()) + " nodes"), std::string::npos) << resumed.out;
  const CliOutcome cancelled = click(",click:@Cancel");
  EXPECT_NE(cancelled.out.find("placements: cancelled"), std::string::npos) << cancelled.out;

  // a parameter typed into its field (a click selects what is there): the run plans with it, as settle place does
  ASSERT_EQ(runSettle("place --scene " + kScene + " --depth 2 --trace " + path("d.json")).code, 0);
  const size_t shallow = readTrace(path("d.json")).nodes.size();
  ASSERT_LT(shallow, full.nodes.size());
  const CliOutcome typed = runViewer(kScene + " --timeout 60 --screenshot " + path("v.png") +
                                     " --mouse 'click:@parameters,click:@depth,type:2,click:@Plan placements'");
  ASSERT_EQ(typed.code, 0) << typed.err;
  EXPECT_NE(typed.out.find(": " + std::to_string(shallow) + " nodes"), std::string::npos) << shallow << "\n"
                                                                                          << typed.out;
}

TEST_F(ViewCli, BadInputFailsBeforeAnyWindow) {
  writeTrace(placesTrace(), path("t.json"));
  PlacementResult placements;
  placements.placements.resize(1);
  writePlacements(placements, path("r.json"));
  GraspResult grasps;
  grasps.gripper = kAssets + "grippers/settle_hand/settle_hand.urdf";
  grasps.grasps.resize(1);
  grasps.grasps[0].joints = {{"little_finger", 0.1}};
  writeGrasps(grasps, path("g.json"));
  const std::string shot = " --screenshot " + path("v.png");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {path("missing.obj"), "missing.obj"},
      {kMug + " --trace " + path("none.json"), "none.json"},
      {kMug + " --trace " + path("t.json"), "a placement trace is drawn on its area"},
      {kMug + " " + kBin + " --trace " + path("t.json") + " --node 9" + shot, "--node 9: the trace has 4 nodes"},
      {kMug + " " + kBin + " --trace " + path("t.json") + " --keys right,sideways" + shot, "unknown key 'sideways'"},
      {kMug + " --keys right", "--keys: only with --screenshot"},
      {kMug + " --mouse wheel:1", "--mouse: only with --screenshot"},
      {kMug + " --mouse drag:1x:0" + shot, "--mouse: 'drag:1x:0': '1x' is not a number"},
      {kMug + " --mouse stroke:1:2" + shot, "expected drag:DX:DY, pan:DX:DY, wheel:N, click:X:Y, click:@NAME or"},
      {kMug + " " + kBin + " --trace " + path("t.json") + " --contact 0" + shot, "--contact: give --node too"},
      {kMug + " " + kBin + " --trace " + path("t.json") + " --node 1 --contact 0" + shot, "node 1 has 0 contacts"},
      {kMug + " --plan dinner" + shot, "--plan: expected placements or grasps"},
      {kMug + " --save-trace " + path("s.json") + shot, "--save-trace: only with --plan"},
      {kMug + " --steps 2" + shot, "--steps: only with --plan"},
      {kMug + " --save-results " + path("s.json") + shot, "--save-results: only with --plan"},
      {kMug + " --plan grasps --at-placement 0" + shot, "--at-placement: with --plan grasps and --placements"},
      {kMug + " " + kBin + " --placements " + path("r.json") + " --plan grasps --at-placement 1" + shot,
       "--at-placement 1: the file has 1 placements"},
      {kMug + " --plan grasps --save-results " + kMug + shot, "mug.obj"},
      {kMug + " --result 0" + shot, "--result: give --placements or --grasps too"},
      {kMug + " --placements " + path("r.json") + shot, "placements are drawn on their area"},
      {kMug + " " + kBin + " --placements " + path("none.json") + shot, "none.json"},
      {kMug + " " + kBin + " --placements " + path("r.json") + " --result 1" + shot, "--result 1: the file has 1"},
      {kMug + " " + kBin + " --placements " + path("r.json") + " --grasps " + path("g.json") + shot,
       "one result file at a time"},
      {kMug + " " + kBin + " --placements " + path("r.json") + " --trace " + path("t.json") + " --result 0 --node 0" +
           shot,
       "show one of them first"},
      {kMug + " --grasps " + path("g.json") + shot, "little_finger is not a joint of"},
      {kMug + " --plan grasps --steps 0" + shot, "--steps"},
      {kMug + " --plan grasps --save-trace " + kMug + shot, "mug.obj"},
      {kMug + " --plan placements" + shot, "placements need an area"},
      {kMug + " --screenshot " + kMug, "mug.obj"},
      {kScene + " " + kMug, "give it alone"},
      {kScene + " " + path("t.json") + " " + path("t.json"), "a second trace; give one"},
      {kScene + " " + kScene, "schema: expected settle.trace/1, settle.placements/1 or settle.grasps/1, got"},
      {kScene + " " + path("none.json"), "none.json: cannot open the file"},
      {kMug + " " + path("g.json"), "little_finger is not a joint of"},
      {"", "files is required"},
  };
  const auto mug_size = fs::file_size(kMug);
  const auto mug_time = fs::last_write_time(kMug);
  for (const Case& c : cases) {
    const CliOutcome r = runHeadless(c.args);
    EXPECT_NE(r.code, 0) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.find("no display"), std::string::npos) << c.args << ": checked only after the display";
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(path("v.png")));
  }
  // a screenshot over an input leaves it as it was
  EXPECT_EQ(fs::file_size(kMug), mug_size);
  EXPECT_EQ(fs::last_write_time(kMug), mug_time);
}

// settle demo --view plans, writes its files, then keeps the viewer open until a person closes it: here the window is
// still open when `timeout` ends it (exit 124), the files written before; without a display it fails before planning.
TEST_F(ViewCli, DemoOpensTheViewerAfterPlanning) {
  needXvfb();
  const CliOutcome r =
      runCommand(xvfbRun() + "timeout 30 " + std::string(SETTLE_BINARY) + " demo --view --out-dir " + path("out"));
  EXPECT_EQ(r.code, 124) << r.out << r.err;
  EXPECT_TRUE(fs::exists(path("out/trace.json")));
  EXPECT_TRUE(fs::exists(path("out/grasps.json")));
  const CliOutcome headless = runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(SETTLE_BINARY) +
                                         " demo --view --out-dir " + path("headless"));
  EXPECT_EQ(headless.code, 1);
  EXPECT_NE(headless.err.find("no display"), std::string::npos) << headless.err;
  EXPECT_FALSE(fs::exists(path("headless")));
}

TEST_F(ViewCli, NoDisplayIsOneLine) {
  const CliOutcome r = runHeadless(kScene);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace settle::test
