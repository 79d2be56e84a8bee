// `settle snapshot --trace T --node N`: any node of a placement or grasp trace drawn where it happened, checked
// against the pictures of the results those nodes became; bad requests fail with one line and no PNG.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "render/snapshot_cli_support.h"
#include "settle/io/grasps_io.h"
#include "settle/io/results_io.h"
#include "settle/render/image.h"

namespace settle {
namespace {

namespace fs = std::filesystem;
using test::blob;
using test::CliRun;
using test::greenBlob;
using test::settle;
using test::SnapshotCli;
using test::tanBlob;

using SnapshotTrace = SnapshotCli;

double apart(const test::ColourBlob& a, const test::ColourBlob& b) { return std::hypot(a.x - b.x, a.y - b.y); }

render::Image png(const fs::path& p) { return render::readPng(p.string()); }

// A placement trace of two nodes in the scene's world (the block's top at z = 0): a drop, then a turn that moved
// the object half a metre along x and y.
Trace twoNodes() {
  Trace t;
  t.planner = "placement";
  TraceNode drop;
  drop.pose.translation() = Vec3(-0.3, -0.3, 0);
  drop.motion = TraceMotion::translation(Vec3(0, 0, -1), 0.3, true);
  drop.contacts = {{Vec3(-0.25, -0.25, 0), Vec3(0, 0, 1), ContactKind::VertexFace}};
  drop.outcome = TraceOutcome::Expanded;
  TraceNode turn = drop;
  turn.id = 1;
  turn.parent = 0;
  turn.depth = 1;
  turn.step = TraceStep::RotateCw;
  turn.pose.translation() = Vec3(0.2, 0.2, 0);
  turn.motion = TraceMotion::turn(Vec3(0.2, 0.2, 0), Vec3(1, 0, 0), 0.2, true);
  turn.contacts = {{Vec3(0.25, 0.25, 0), Vec3(0, 0, 1), ContactKind::VertexFace}};
  turn.outcome = TraceOutcome::Stable;
  t.nodes = {drop, turn};
  return t;
}

constexpr const char* kScene = R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj", "scale": 0.1},
    "area": {"mesh": "cube.obj", "pose": [[1, 0, 0, -0.5], [0, 1, 0, -0.5], [0, 0, 1, -1], [0, 0, 0, 1]]},
    "gravity": [0, 0, -1]})";

// A node is drawn where the placement it became is drawn (both in the scene's world), and --path draws
// its root too, elsewhere.
TEST_F(SnapshotTrace, PlacementNodeInItsScene) {
  const std::string s = scene(kScene);
  const std::string trace = (dir_ / "trace.json").string();
  writeTrace(twoNodes(), trace);
  PlacementResult result;
  Placement p;
  p.stable = true;
  p.pose = twoNodes().nodes[1].pose;
  p.contacts = twoNodes().nodes[1].contacts;
  result.placements = {p};
  const std::string placements = (dir_ / "result.json").string();
  writePlacements(result, placements);

  const fs::path out = dir_ / "out";
  const std::string size = " --width 320 --height 240";
  const CliRun r =
      settle("snapshot --scene " + s + " --trace " + trace + " --node 1 --path --out " + out.string() + size);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("node_0.png"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "scene.png"));
  ASSERT_EQ(
      settle("snapshot --scene " + s + " --placements " + placements + " --placement 0 --out " + out.string() + size)
          .code,
      0);

  const test::ColourBlob node = greenBlob(png(out / "node_1.png"));
  const test::ColourBlob placed = greenBlob(png(out / "placement_0.png"));
  const test::ColourBlob root = greenBlob(png(out / "node_0.png"));
  ASSERT_GT(node.count, 50u);
  ASSERT_GT(root.count, 50u);
  EXPECT_LT(apart(node, placed), 3.0) << node.x << "," << node.y << " / " << placed.x << "," << placed.y;
  EXPECT_GT(apart(node, root), 20.0) << node.x << "," << node.y << " / " << root.x << "," << root.y;

  // without --path, the node alone
  const fs::path one = dir_ / "one";
  ASSERT_EQ(settle("snapshot --scene " + s + " --trace " + trace + " --node 1 --out " + one.string() + size).code, 0);
  EXPECT_TRUE(fs::exists(one / "node_1.png"));
  EXPECT_FALSE(fs::exists(one / "node_0.png"));
}

// --before draws too what the step moved, where it began: here a block that slid 30 cm along -x, faint where it
// started, right of where it stopped (both on the area, so that the camera frames both pictures alike).
TEST_F(SnapshotTrace, BeforeDrawsWhereTheStepBegan) {
  const std::string s = scene(kScene);
  const std::string trace = (dir_ / "trace.json").string();
  Trace slid = twoNodes();
  slid.nodes.resize(1);
  slid.nodes[0].step = TraceStep::Translate;
  slid.nodes[0].pose.translation() = Vec3(0.1, -0.3, 0);
  slid.nodes[0].motion = TraceMotion::translation(Vec3(-1, 0, 0), 0.3, true);
  writeTrace(slid, trace);
  const std::string look = "snapshot --scene " + s + " --trace " + trace + " --width 320 --height 240 --camera front";
  ASSERT_EQ(settle(look + " --node 0 --out " + (dir_ / "a").string()).code, 0);
  const CliRun r = settle(look + " --node 0 --before --out " + (dir_ / "b").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const render::Image plain = png(dir_ / "a" / "node_0.png"), before = png(dir_ / "b" / "node_0.png");
  // right of the legend (which names "before the step" too), the changed pixels lie right of the block
  const test::ColourBlob block = greenBlob(plain);
  ASSERT_GT(block.count, 30u);
  size_t right = 0, elsewhere = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 140; x < plain.width; ++x) {
      const uint8_t *p = plain.pixel(x, y), *q = before.pixel(x, y);
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) < 24) continue;
      (x > block.x + 15 ? right : elsewhere) += 1;
    }
  EXPECT_GT(right, 30u) << "the block where the slide began, right of it";
  EXPECT_LT(elsewhere, right / 4) << "and little else";
  EXPECT_GT(greenBlob(before).count, block.count * 9 / 10) << "the block itself is still drawn";
  const CliRun alone = settle("snapshot --scene " + s + " --before --out " + (dir_ / "c.png").string());
  EXPECT_NE(alone.code, 0);
  EXPECT_NE(alone.output.find("--before draws where a step of --trace began"), std::string::npos) << alone.output;
}

// A grasp trace's node is the grasp the planner returned, and the hand moves with the object where --pose puts it.
TEST_F(SnapshotTrace, GraspNodeIsTheGraspAndFollowsItsObject) {
  const fs::path plate = dir_ / "plate.obj";  // 60 x 60 cm at the cube's scale: it fixes the camera's frame
  std::ofstream(plate) << "v -5 -5 -0.2\nv 5 -5 -0.2\nv -5 5 -0.2\nv 5 5 -0.2\n"
                          "v -5 -5 -0.1\nv 5 -5 -0.1\nv -5 5 -0.1\nv 5 5 -0.1\n"
                          "f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\nf 3 7 4\nf 4 7 8\n"
                          "f 1 5 3\nf 3 5 7\nf 2 4 6\nf 4 8 6\n";
  const std::string grasps = (dir_ / "grasps.json").string(), trace = (dir_ / "trace.json").string();
  const CliRun planned =
      settle("grasp --object " + cube_ + " --scale 0.06 --top 1 --out " + grasps + " --trace " + trace);
  ASSERT_EQ(planned.code, 0) << planned.output;
  const int node = readGrasps(grasps).grasps.at(0).trace_node;
  ASSERT_GE(node, 0);
  EXPECT_FALSE(readTrace(trace).gripper.empty());  // the trace names its gripper: no --gripper needed

  const std::string look = "snapshot --object " + cube_ + " --area " + plate.string() +
                           " --scale 0.06 --width 320 --height 240 --camera top";
  const std::string moved = " --pose 1,0,0,0.08,0,1,0,0.04,0,0,1,0,0,0,0,1";
  const fs::path g = dir_ / "grasp.png", n = dir_ / "node.png", m = dir_ / "moved.png", gm = dir_ / "grasp_moved.png";
  ASSERT_EQ(settle(look + " --grasps " + grasps + " --grasp 0 --out " + g.string()).code, 0);
  const CliRun r = settle(look + " --trace " + trace + " --node " + std::to_string(node) + " --out " + n.string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(
      settle(look + moved + " --trace " + trace + " --node " + std::to_string(node) + " --out " + m.string()).code, 0);
  ASSERT_EQ(settle(look + moved + " --grasps " + grasps + " --grasp 0 --out " + gm.string()).code, 0);

  const test::ColourBlob hand_grasp = tanBlob(png(g)), hand_node = tanBlob(png(n)), hand_moved = tanBlob(png(m));
  ASSERT_GT(hand_grasp.count, 200u);
  EXPECT_NEAR(double(hand_node.count), double(hand_grasp.count), 0.15 * double(hand_grasp.count));
  EXPECT_LT(apart(hand_node, hand_grasp), 3.0);
  // moved: the hand goes where the object goes (the object drawn alone, so that no finger hides part of it)
  const fs::path o = dir_ / "object.png", om = dir_ / "object_moved.png";
  ASSERT_EQ(settle(look + " --out " + o.string()).code, 0);
  ASSERT_EQ(settle(look + moved + " --out " + om.string()).code, 0);
  const test::ColourBlob object = greenBlob(png(o)), object_moved = greenBlob(png(om));
  ASSERT_GT(apart(object, object_moved), 12.0);
  EXPECT_NEAR(hand_moved.x - hand_node.x, object_moved.x - object.x, 3.0);
  EXPECT_NEAR(hand_moved.y - hand_node.y, object_moved.y - object.y, 3.0);
  // and a grasp of a result drawn with --pose moves alike
  EXPECT_LT(apart(tanBlob(png(gm)), hand_moved), 3.0);

  // --before: the approach's hand where it started, far off; a finger's links where its joint started turning
  const Trace t = readTrace(trace);
  int finger = -1;
  for (const TraceNode& k : t.nodes)
    if (k.step == TraceStep::FingerClose && k.motion && k.motion->angle > 0.5 && finger < 0) finger = k.id;
  ASSERT_GE(finger, 0) << "no finger turned half a radian";
  for (int id : {t.nodes[size_t(finger)].root, finger}) {
    const std::string at = "snapshot --object " + cube_ + " --scale 0.06 --width 640 --height 480 --trace " + trace +
                           " --node " + std::to_string(id);
    const fs::path a = dir_ / "plain.png", b = dir_ / "before.png";
    ASSERT_EQ(settle(at + " --out " + a.string()).code, 0);
    ASSERT_EQ(settle(at + " --before --out " + b.string()).code, 0);
    // outside the legend's corner (where "before the step" is added), pixels that changed: the faint links
    const render::Image plain = png(a), before = png(b);
    size_t changed = 0;
    for (int y = 0; y < plain.height; ++y)
      for (int x = 0; x < plain.width; ++x) {
        const uint8_t *p = plain.pixel(x, y), *q = before.pixel(x, y);
        changed += (x > 300 || y > 260) && std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 24;
      }
    EXPECT_GT(changed, 40u) << "node " << id;
  }
}

TEST_F(SnapshotTrace, BadRequestsFailWithOneLineAndNoPicture) {
  const std::string s = scene(kScene);
  const std::string trace = (dir_ / "trace.json").string();
  writeTrace(twoNodes(), trace);
  const fs::path out = dir_ / "out.png";
  const std::string look = "snapshot --object " + cube_ + " --area " + cube_ + " --out " + out.string();
  expectFailure(settle(look + " --trace " + trace), "--trace and --node go together", out);
  expectFailure(settle(look + " --node 0"), "--trace and --node go together", out);
  expectFailure(settle(look + " --path"), "--path draws the nodes of --trace", out);
  expectFailure(settle(look + " --trace " + trace + " --node 9"),
                "trace.json: --node 9: the trace has 2 nodes (0 to 1)", out);
  expectFailure(settle(look + " --trace " + trace + " --node 0 --pose 1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1"),
                "--pose: a placement trace's nodes give the object's pose", out);
  expectFailure(settle("snapshot --object " + cube_ + " --trace " + trace + " --node 0 --out " + out.string()),
                "trace.json: a placement trace is drawn on its area", out);
  expectFailure(settle(look + " --trace " + trace + " --node 0 --grasps " + trace + " --grasp 0"),
                "--trace draws a node of a trace", out);
  expectFailure(
      settle("snapshot --object " + cube_ + " --area " + cube_ + " --trace " + trace + " --node 0 --out " + trace),
      "is an input of this run", dir_ / "none");
  EXPECT_NO_THROW(readTrace(trace));  // not overwritten

  // a trace whose node is its own parent would walk forever: refused when read
  nlohmann::json loop = toJson(twoNodes());
  loop["nodes"][1]["parent"] = 1;
  const std::string looped = (dir_ / "loop.json").string();
  std::ofstream(looped) << loop.dump();
  expectFailure(settle(look + " --trace " + looped + " --node 1 --path"), "loop.json: nodes[1].parent", out);

  // a grasp trace whose joints the gripper lacks names the node, the joint and --gripper
  Trace grasp = twoNodes();
  grasp.planner = "grasp";
  grasp.nodes[0].joints = {{"nope", 0.1}};
  const std::string named = (dir_ / "grasp_trace.json").string();
  writeTrace(grasp, named);
  const CliRun r =
      settle("snapshot --object " + cube_ + " --trace " + named + " --node 1 --path --out " + (dir_ / "g").string());
  expectFailure(r, "grasp_trace.json: nodes[0].joints: nope is not a joint of", dir_ / "g");
  EXPECT_NE(r.output.find("--gripper"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
}

}  // namespace
}  // namespace settle
