// settle view, the interactive viewer, driven as a test drives it: under Xvfb (xvfb-run), keys pressed by --keys,
// the window written by --screenshot. Bad input must fail before any window opens, so those tests run without a
// display at all. The mouse's tests are in view_mouse_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "app/view_cli_support.h"

namespace settle::test::view {
namespace {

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

// A grasp file remembers its hand file: the viewer plans grasps with a gripper whose hand file lies neither beside
// its URDF nor among the bundled ones, when opened from a grasp file planned with it (and refuses without it).
TEST_F(ViewCli, PlansWithTheHandFileAGraspFileNames) {
  needXvfb();
  fs::copy(kAssets + "grippers/settle_hand", path("hand"), fs::copy_options::recursive);
  fs::create_directories(path("elsewhere"));
  fs::rename(path("hand/settle_hand.hand.json"), path("elsewhere/custom.hand.json"));
  const std::string urdf = path("hand/settle_hand.urdf"), hand = path("elsewhere/custom.hand.json");
  const CliOutcome planned = runSettle("grasp --object " + kMug + " --gripper " + urdf + " --hand " + hand +
                                       " --top 1 --out " + path("g.json") + " --trace " + path("t.json"));
  ASSERT_EQ(planned.code, 0) << planned.err;
  EXPECT_EQ(readGrasps(path("g.json")).hand, hand);
  EXPECT_EQ(readTrace(path("t.json")).hand, hand);
  for (const std::string file : {" --grasps " + path("g.json"), " --trace " + path("t.json")}) {
    const CliOutcome r = runViewer(kMug + file + " --plan grasps --screenshot " + path("v.png"));
    ASSERT_EQ(r.code, 0) << file << ": " << r.err;
    EXPECT_NE(r.out.find("planned grasps in"), std::string::npos) << file << ": " << r.out;
  }
  // the hand file gone: the gripper has no hand, and the window's message says so instead of planning
  fs::remove(hand);
  const CliOutcome gone =
      runViewer(kMug + " --grasps " + path("g.json") + " --plan grasps --screenshot " + path("v.png"));
  EXPECT_NE(gone.out.find("no hand description"), std::string::npos) << gone.out << gone.err;
  EXPECT_EQ(gone.out.find("planned grasps in"), std::string::npos) << gone.out;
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
}  // namespace settle::test::view
