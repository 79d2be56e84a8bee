// A trace node moved into another frame (what pictures of a trace in a scene need): every point and direction it
// holds moves with the frame, and distances and angles between them stay as they were.
#include "settle/trace.h"

#include <gtest/gtest.h>

namespace settle {
namespace {

TraceNode someNode(bool rotation) {
  TraceNode n;
  n.pose = Pose::Identity();
  n.pose.linear() = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  n.pose.translation() = Vec3(0.1, -0.2, 0.3);
  n.motion = rotation ? TraceMotion::turn(Vec3(0.4, 0.5, 0.6), Vec3(0, 0, 1), 0.7, true)
                      : TraceMotion::translation(Vec3(0, -1, 0), 0.25, true);
  n.contacts = {{Vec3(1, 0, 0), Vec3(0, 1, 0), ContactKind::VertexFace},
                {Vec3(0, 2, 0), Vec3(0, 0, -1), ContactKind::EdgeEdge}};
  Stability s;
  s.com = Vec3(0.1, 0.1, 0.5);
  s.com_projection = Vec3(0.1, 0.1, 0);
  s.plane_point = Vec3(0, 0, 0.01);
  s.plane_normal = Vec3(0, 0, 1);
  s.hull = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  s.failure_direction = Vec3(1, 0, 0);
  s.gravity = Vec3(0, 0, -1);
  n.stability = s;
  n.joints = {{"finger", 0.5}};
  n.note = "kept";
  return n;
}

void expectNear(const Vec3& a, const Vec3& b) {
  EXPECT_LT((a - b).norm(), 1e-12) << a.transpose() << " / " << b.transpose();
}

TEST(TraceNode, MovedByAFrameMovesEveryPointAndDirection) {
  Pose world = Pose::Identity();
  world.linear() = Eigen::AngleAxisd(1.1, Vec3(-1, 0.5, 2).normalized()).toRotationMatrix();
  world.translation() = Vec3(2, -3, 0.5);
  for (bool rotation : {false, true}) {
    const TraceNode a = someNode(rotation);
    const TraceNode b = movedBy(world, a);
    EXPECT_LT((b.pose.matrix() - (world * a.pose).matrix()).norm(), 1e-12);
    expectNear(b.motion->axis_point, world * a.motion->axis_point);
    expectNear(b.motion->axis, world.linear() * a.motion->axis);
    expectNear(b.motion->direction, world.linear() * a.motion->direction);
    EXPECT_EQ(b.motion->angle, a.motion->angle);
    EXPECT_EQ(b.motion->distance, a.motion->distance);
    ASSERT_EQ(b.contacts.size(), a.contacts.size());
    for (size_t i = 0; i < a.contacts.size(); ++i) {
      expectNear(b.contacts[i].point, world * a.contacts[i].point);
      expectNear(b.contacts[i].normal, world.linear() * a.contacts[i].normal);
      EXPECT_EQ(b.contacts[i].kind, a.contacts[i].kind);
    }
    const Stability& s = *a.stability;
    const Stability& t = *b.stability;
    expectNear(t.com, world * s.com);
    expectNear(t.com_projection, world * s.com_projection);
    expectNear(t.plane_point, world * s.plane_point);
    expectNear(t.plane_normal, world.linear() * s.plane_normal);
    expectNear(t.failure_direction, world.linear() * s.failure_direction);
    expectNear(t.gravity, world.linear() * s.gravity);
    ASSERT_EQ(t.hull.size(), s.hull.size());
    for (size_t i = 0; i < s.hull.size(); ++i) expectNear(t.hull[i], world * s.hull[i]);
    // what is not geometry stays
    EXPECT_EQ(b.joints, a.joints);
    EXPECT_EQ(b.note, a.note);
    // and back again
    const TraceNode c = movedBy(world.inverse(), b);
    EXPECT_LT((c.pose.matrix() - a.pose.matrix()).norm(), 1e-12);
    expectNear(c.stability->com, s.com);
    expectNear(c.contacts[1].point, a.contacts[1].point);
  }
}

// Where a step began: its motion undone. A translation moves back along its direction; a turn turns back about its
// axis (the axis point stays); a finger's step leaves the base where it is; no motion, no change.
TEST(TraceNode, PoseBeforeUndoesTheStepsMotion) {
  const TraceNode moved = someNode(false);
  const Pose back = poseBefore(moved);
  expectNear(back.translation(), moved.pose.translation() - 0.25 * Vec3(0, -1, 0));
  EXPECT_LT((back.linear() - moved.pose.linear()).norm(), 1e-12);

  const TraceNode turned = someNode(true);
  const Pose start = poseBefore(turned);
  const Vec3 c(0.4, 0.5, 0.6);
  const Eigen::AngleAxisd turn(0.7, Vec3::UnitZ());
  EXPECT_LT(((turn * (start.linear())) - turned.pose.linear()).norm(), 1e-12) << "turned by the angle from there";
  expectNear(c + turn * (start.translation() - c), turned.pose.translation());

  TraceNode finger = someNode(true);
  finger.step = TraceStep::FingerClose;
  EXPECT_LT((poseBefore(finger).matrix() - finger.pose.matrix()).norm(), 1e-15);
  TraceNode still = someNode(false);
  still.motion.reset();
  EXPECT_LT((poseBefore(still).matrix() - still.pose.matrix()).norm(), 1e-15);
}

TEST(Trace, PathRunsFromTheRootDownToTheNode) {
  Trace t;
  for (int parent : {-1, 0, -1, 1, 3}) {  // two trees: 0 -> 1 -> 3 -> 4, and 2 alone
    TraceNode n;
    n.id = static_cast<int>(t.nodes.size());
    n.parent = parent;
    t.nodes.push_back(n);
  }
  EXPECT_EQ(tracePath(t, 4), (std::vector<int>{0, 1, 3, 4}));
  EXPECT_EQ(tracePath(t, 2), (std::vector<int>{2}));
  EXPECT_EQ(tracePath(t, 0), (std::vector<int>{0}));
}

TEST(Trace, EveryStepAndOutcomeIsListedAndNamed) {
  const std::vector<TraceStep> steps = traceSteps();
  ASSERT_EQ(steps.size(), 7u);
  for (TraceStep s : steps) EXPECT_EQ(parseTraceStep(traceStepName(s)), s);
  const std::vector<TraceOutcome> outcomes = traceOutcomes();
  ASSERT_EQ(outcomes.size(), 5u);
  for (TraceOutcome o : outcomes) EXPECT_EQ(parseTraceOutcome(traceOutcomeName(o)), o);
}

}  // namespace
}  // namespace settle
