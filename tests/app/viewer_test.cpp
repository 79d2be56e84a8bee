// The viewer's parts that need no window: stepping through a trace's trees (TraceBrowser) and the orbiting camera.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "settle/error.h"
#include "settle/render/camera.h"
#include "viewer/node_filter.h"
#include "viewer/orbit_camera.h"
#include "viewer/planner_session.h"
#include "viewer/trace_browser.h"

namespace settle::test {
namespace {

using viewer::OrbitCamera;
using viewer::PlannerSession;
using viewer::TraceBrowser;

// Two trees, written in the planners' order (a wave at a time, so a tree's nodes interleave with the other's):
//   0 (drop) -> 2, 3;  2 -> 5;   1 (drop) -> 4
Trace twoTrees() {
  Trace t;
  t.planner = "placement";
  const int parents[] = {-1, -1, 0, 0, 1, 2};
  const TraceOutcome outcomes[] = {TraceOutcome::Expanded, TraceOutcome::Expanded, TraceOutcome::Expanded,
                                   TraceOutcome::Rejected, TraceOutcome::Stable,   TraceOutcome::Stable};
  for (int i = 0; i < 6; ++i) {
    TraceNode n;
    n.id = i, n.parent = parents[i], n.outcome = outcomes[i];
    n.root = parents[i] < 0 ? i : t.nodes[size_t(parents[i])].root;
    t.nodes.push_back(n);
  }
  t.nodes[4].quality = 0.4;
  t.nodes[5].quality = 0.7;
  return t;
}

TEST(TraceBrowser, TreesAndTheirNodesDepthFirst) {
  const Trace t = twoTrees();
  TraceBrowser b(&t);
  EXPECT_EQ(b.roots(), (std::vector<int>{0, 1}));
  EXPECT_EQ(b.treeNodes(0), (std::vector<int>{0, 2, 5, 3}));
  EXPECT_EQ(b.treeNodes(1), (std::vector<int>{1, 4}));
  EXPECT_EQ(b.treeOf(5), 0);
  EXPECT_EQ(b.treeOf(4), 1);
  EXPECT_EQ(b.treeSummary(0), "1 stable, 1 rejected");  // equal counts in the outcomes' order
  EXPECT_EQ(b.treeSummary(1), "1 stable");
  EXPECT_EQ(b.selected(), 0);  // the first tree's root
}

TEST(TraceBrowser, MovesStayWithinTheTree) {
  const Trace t = twoTrees();
  TraceBrowser b(&t);
  std::vector<int> seen;
  for (int i = 0; i < 5; ++i) seen.push_back((b.next(), b.selected()));
  EXPECT_EQ(seen, (std::vector<int>{2, 5, 3, 3, 3}));  // stops at the tree's last node, not the next tree's root
  b.previous();
  EXPECT_EQ(b.selected(), 5);
  b.parent();
  EXPECT_EQ(b.selected(), 2);
  b.parent(), b.parent();
  EXPECT_EQ(b.selected(), 0);
  b.firstChild();
  EXPECT_EQ(b.selected(), 2);
  b.nextTree();
  EXPECT_EQ(b.selected(), 1);
  b.nextTree();
  EXPECT_EQ(b.selected(), 1);
  b.firstChild(), b.firstChild();
  EXPECT_EQ(b.selected(), 4);  // a leaf has no child to go to
  b.previousTree();
  EXPECT_EQ(b.selected(), 0);
  b.select(99);  // no such node: nothing moves
  EXPECT_EQ(b.selected(), 0);
}

TEST(TraceBrowser, BestNodeIsTheStableOneOfHighestQuality) {
  Trace t = twoTrees();
  EXPECT_EQ(TraceBrowser(&t).bestNode(), 5);
  EXPECT_EQ(TraceBrowser(&t).rankedNodes(10), (std::vector<int>{5, 4}));
  EXPECT_EQ(TraceBrowser(&t).rankedNodes(1), (std::vector<int>{5}));
  t.nodes[4].quality = 0.7;  // equals rank by id
  EXPECT_EQ(TraceBrowser(&t).rankedNodes(10), (std::vector<int>{4, 5}));
  t.nodes[4].quality = 0.4;
  t.nodes[5].outcome = TraceOutcome::Rejected;  // a rejected grasp (too weak, say) is no best, whatever its quality
  EXPECT_EQ(TraceBrowser(&t).bestNode(), 4);
  t.nodes[4].outcome = TraceOutcome::MaxDepth;
  EXPECT_EQ(TraceBrowser(&t).bestNode(), -1);
}

TEST(TraceBrowser, AnEmptyTraceSelectsNothing) {
  const Trace t;
  TraceBrowser b(&t);
  EXPECT_TRUE(b.empty());
  EXPECT_EQ(b.selected(), -1);
  b.next(), b.parent(), b.nextTree();
  EXPECT_EQ(b.selected(), -1);
  EXPECT_TRUE(TraceBrowser(nullptr).empty());
}

const Eigen::AlignedBox3d kBox(Vec3(-0.1, -0.2, 0.0), Vec3(0.3, 0.2, 0.25));

TEST(NodeFilter, FindsNodesByOutcomeStepAndNote) {
  Trace t = twoTrees();
  t.nodes[3].note = "stuck: it cannot fall further";
  t.nodes[5].step = TraceStep::RotateCw;
  t.nodes[5].note = "came to rest; STUCK before";
  using viewer::findNodes;
  using viewer::NodeFilter;
  EXPECT_EQ(findNodes(t, NodeFilter{}), (std::vector<int>{0, 1, 2, 3, 4, 5}));  // no filter: every node
  EXPECT_EQ(findNodes(t, NodeFilter{TraceOutcome::Stable, {}, ""}), (std::vector<int>{4, 5}));
  EXPECT_EQ(findNodes(t, NodeFilter{{}, TraceStep::RotateCw, ""}), (std::vector<int>{5}));
  EXPECT_EQ(findNodes(t, NodeFilter{{}, {}, "stuck"}), (std::vector<int>{3, 5}));  // any case
  EXPECT_EQ(findNodes(t, NodeFilter{TraceOutcome::Rejected, {}, "Stuck"}), (std::vector<int>{3}));  // all must hold
  EXPECT_TRUE(findNodes(t, NodeFilter{TraceOutcome::MaxDepth, {}, ""}).empty());
  EXPECT_TRUE(findNodes(t, NodeFilter{{}, {}, "penetrates"}).empty());
}

TEST(OrbitCamera, FramesAsTheIsoSnapshotDoes) {
  OrbitCamera c;
  c.frame(kBox, 16.0 / 9.0);
  const render::Camera expected = render::frameCamera(kBox, render::CameraView::Iso, 16.0 / 9.0);
  EXPECT_LT((c.camera().eye - expected.eye).norm(), 1e-9);
  EXPECT_LT((c.camera().target - expected.target).norm(), 1e-12);
}

TEST(OrbitCamera, OrbitKeepsTheTargetAndDistance) {
  OrbitCamera c;
  c.frame(kBox, 1.5);
  const render::Camera before = c.camera();
  c.orbit(120, -40);
  const render::Camera after = c.camera();
  EXPECT_LT((after.target - before.target).norm(), 1e-12);
  EXPECT_NEAR((after.eye - after.target).norm(), (before.eye - before.target).norm(), 1e-9);
  EXPECT_GT((after.eye - before.eye).norm(), 0.1 * c.distance());
  c.orbit(0, 1e6);  // pitched to the limit, short of straight down, where the up vector would be undefined
  const Vec3 d = (c.camera().eye - c.camera().target).normalized();
  EXPECT_GT(d.z(), 0.99);
  EXPECT_LT(d.z(), 1.0);
}

TEST(OrbitCamera, PanMovesAcrossTheViewAndZoomIsBounded) {
  OrbitCamera c;
  c.frame(kBox, 1.5);
  const render::Camera before = c.camera();
  c.pan(100, 0, 720);
  const Vec3 moved = c.camera().target - before.target;
  EXPECT_GT(moved.norm(), 0);
  EXPECT_NEAR(moved.dot((before.target - before.eye).normalized()), 0, 1e-12);  // across the view, not into it
  // the point under the cursor follows it: 100 of 720 pixels at the target's depth
  const double per_pixel = 2 * c.distance() * std::tan(0.5 * before.fov_y) / 720;
  EXPECT_NEAR(moved.norm(), 100 * per_pixel, 1e-9);
  const double framed = c.distance();
  c.zoom(1);
  EXPECT_NEAR(c.distance(), 0.85 * framed, 1e-12);
  c.zoom(1e4);
  EXPECT_NEAR(c.distance(), framed / 100, 1e-12);
  c.zoom(-1e4);
  EXPECT_NEAR(c.distance(), framed * 100, 1e-9);
  EXPECT_LT(c.camera().near_plane, c.camera().far_plane);
}

// Waits (up to 10 s) until `ready` says so, asking it once a turn (it may take what it asks for); the session's
// thread runs meanwhile.
template <class Ready>
bool waitFor(Ready ready) {
  for (int i = 0; i < 1000; ++i) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(PlannerSession, ShowsTheTraceAsItGrowsThenTheFinishedRun) {
  std::atomic<bool> go_on{false};
  PlannerSession session;
  struct Release {  // a failed assertion returns early: let the job end, or the session's destructor waits forever
    std::atomic<bool>& go_on;
    ~Release() { go_on = true; }
  } release{go_on};
  const bool started = session.start("placements", [&](const PlannerSession::Progress& progress) {
    Trace t = twoTrees();
    t.nodes.resize(2);
    progress(1, 2, t);  // half way: two roots
    while (!go_on) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return PlannerSession::Planned{twoTrees()};
  });
  ASSERT_TRUE(started);
  std::optional<Trace> partial;
  ASSERT_TRUE(waitFor([&] { return bool(partial = session.partial()); }));
  EXPECT_EQ(partial->nodes.size(), 2u);
  const PlannerSession::Status running = session.status();
  EXPECT_TRUE(running.running);
  EXPECT_EQ(running.what, "placements");
  EXPECT_EQ(running.done, 1);
  EXPECT_EQ(running.all, 2);
  EXPECT_FALSE(session.partial());  // each report is handed over once
  EXPECT_FALSE(session.sync());     // not finished yet
  EXPECT_FALSE(session.start("grasps", [](const PlannerSession::Progress&) { return PlannerSession::Planned{}; }));  // one at a time
  go_on = true;
  std::optional<PlannerSession::Finished> f;
  ASSERT_TRUE(waitFor([&] { return bool(f = session.sync()); }));
  ASSERT_TRUE(f->planned);
  EXPECT_EQ(f->planned->trace.nodes.size(), 6u);
  EXPECT_EQ(f->what, "placements");
  EXPECT_TRUE(f->error.empty());
  EXPECT_FALSE(session.status().running);
  EXPECT_FALSE(session.sync());  // handed over once
}

TEST(PlannerSession, CancelEndsTheRunAtItsNextReport) {
  PlannerSession session;
  std::atomic<int> reports{0};
  session.start("grasps", [&](const PlannerSession::Progress& progress) {
    for (;;) {  // a planner that would never end
      progress(++reports, 1000000, Trace{});
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return PlannerSession::Planned{};
  });
  ASSERT_TRUE(waitFor([&] { return reports > 3; }));
  session.cancel();
  std::optional<PlannerSession::Finished> f;
  ASSERT_TRUE(waitFor([&] { return bool(f = session.sync()); }));
  EXPECT_FALSE(f->planned);
  EXPECT_EQ(f->error, "cancelled");
  // and a new run starts after it
  EXPECT_TRUE(session.start("grasps", [](const PlannerSession::Progress&) { return PlannerSession::Planned{twoTrees()}; }));
  ASSERT_TRUE(waitFor([&] { return bool(f = session.sync()); }));
  EXPECT_TRUE(f->planned);
}

// A job of five waves, each reported with the trace so far (one node more each).
PlannerSession::Planned fiveWaves(const PlannerSession::Progress& progress) {
  Trace t;
  t.planner = "placement";
  for (int i = 0; i < 5; ++i) {
    TraceNode n;
    n.id = i, n.parent = i - 1, n.depth = i;
    t.nodes.push_back(n);
    progress(i + 1, 5, t);
  }
  return PlannerSession::Planned{t};
}

// The number of nodes of the report a held run holds at (-1 when it does not hold within 10 s).
int heldAt(PlannerSession& session) {
  std::optional<Trace> latest;
  if (!waitFor([&] {
        if (std::optional<Trace> t = session.partial()) latest = std::move(t);
        return session.status().held && latest;
      }))
    return -1;
  return int(latest->nodes.size());
}

TEST(PlannerSession, APausedRunHoldsAtEachReportItIsSteppedTo) {
  PlannerSession session;
  ASSERT_TRUE(session.start("placements", fiveWaves, true));
  EXPECT_EQ(heldAt(session), 1);  // started paused: holds at its first report
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(session.status().held);  // and stays there
  EXPECT_EQ(session.status().done, 1);
  EXPECT_FALSE(session.partial());
  session.step();
  EXPECT_EQ(heldAt(session), 2);
  session.step();
  EXPECT_EQ(heldAt(session), 3);
  EXPECT_EQ(session.status().done, 3);
  EXPECT_FALSE(session.sync());
  session.resume();  // runs to its end
  std::optional<PlannerSession::Finished> f;
  ASSERT_TRUE(waitFor([&] { return bool(f = session.sync()); }));
  ASSERT_TRUE(f->planned);
  EXPECT_EQ(f->planned->trace.nodes.size(), 5u);
  const PlannerSession::Status done = session.status();
  EXPECT_FALSE(done.running || done.pausing || done.held);
}

TEST(PlannerSession, PauseHoldsARunningRunAndCancelEndsAHeldOne) {
  PlannerSession session;
  std::atomic<int> reports{0};
  session.start("grasps", [&](const PlannerSession::Progress& progress) {
    for (;;) {  // a planner that would never end
      Trace t;
      t.nodes.resize(size_t(++reports));
      progress(reports, 1000000, t);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return PlannerSession::Planned{};
  });
  ASSERT_TRUE(waitFor([&] { return reports > 3; }));
  session.pause();
  const int held = heldAt(session);
  ASSERT_GT(held, 3);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(reports, held);  // nothing ran on while held
  session.step();  // a running run's step pauses it; a held one's goes one report on
  EXPECT_EQ(heldAt(session), held + 1);
  session.cancel();
  std::optional<PlannerSession::Finished> f;
  ASSERT_TRUE(waitFor([&] { return bool(f = session.sync()); }));
  EXPECT_EQ(f->error, "cancelled");
  EXPECT_EQ(reports, held + 1);
}

TEST(PlannerSession, EndingTheSessionEndsAHeldRun) {
  std::chrono::steady_clock::time_point ending;
  {
    PlannerSession session;
    session.start("placements", fiveWaves, true);
    ASSERT_EQ(heldAt(session), 1);
    ending = std::chrono::steady_clock::now();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - ending, std::chrono::seconds(5));
}

TEST(PlannerSession, AFailedRunSaysWhy) {
  PlannerSession session;
  session.start("placements", [](const PlannerSession::Progress&) -> PlannerSession::Planned {
    throw Error("bin.obj: the area has no point visible from above");
  });
  std::optional<PlannerSession::Finished> f;
  ASSERT_TRUE(waitFor([&] { return bool(f = session.sync()); }));
  EXPECT_FALSE(f->planned);
  EXPECT_EQ(f->error, "bin.obj: the area has no point visible from above");
}

TEST(PlannerSession, EndingTheSessionEndsItsRun) {
  std::atomic<int> reports{0};
  std::chrono::steady_clock::time_point ending;
  {
    PlannerSession session;
    session.start("grasps", [&](const PlannerSession::Progress& progress) {
      for (;;) progress(++reports, 1000000, Trace{});  // a planner that would never end
      return PlannerSession::Planned{};
    });
    ASSERT_TRUE(waitFor([&] { return reports > 0; }));
    ending = std::chrono::steady_clock::now();
  }  // the destructor cancels the run and waits for its thread
  EXPECT_LT(std::chrono::steady_clock::now() - ending, std::chrono::seconds(5));
}

}  // namespace
}  // namespace settle::test
