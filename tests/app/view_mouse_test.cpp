// settle view driven by the mouse, as scripts drive it (--mouse): gestures over the picture, clicks on the panel's
// widgets by name and on the picture's contacts and meshes, typing into fields, the planner's buttons.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <regex>
#include <string>

#include "app/view_cli_support.h"

namespace settle::test::view {
namespace {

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

}  // namespace
}  // namespace settle::test::view
