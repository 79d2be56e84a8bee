// physics::runForked: records come back in item order, each item run in a fresh child of the caller; a worker that
// throws or dies is an error naming it, not a hang or a short table.
#include <unistd.h>

#include <cstdlib>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "physics/bullet_check.h"
#include "physics/bullet_grasp.h"
#include "physics/forked_runs.h"
#include "settle/error.h"

namespace settle::physics {
namespace {

TEST(ForkedRuns, RecordsComeBackInOrderFromSeveralProcesses) {
  std::vector<size_t> order;
  std::set<double> pids;
  runForked(
      10, 3, 2, [](size_t i) { return std::vector<double>{double(i) * 1.5, double(::getpid())}; },
      [&](size_t i, const std::vector<double>& r) {
        order.push_back(i);
        EXPECT_EQ(r[0], double(i) * 1.5);
        pids.insert(r[1]);
      });
  EXPECT_EQ(order, (std::vector<size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(pids.size(), 10u);  // a process an item
  EXPECT_EQ(pids.count(double(::getpid())), 0u);
}

// Every item starts from the caller's state as it was: what one item changes, the next does not see.
TEST(ForkedRuns, EveryItemStartsFromTheCallersState) {
  for (int jobs : {1, 2}) {
    int counter = 0;
    std::vector<double> seen;
    runForked(
        4, jobs, 1, [&](size_t) { return std::vector<double>{double(++counter)}; },
        [&](size_t, const std::vector<double>& r) { seen.push_back(r[0]); });
    EXPECT_EQ(seen, std::vector<double>(4, 1.0)) << jobs << " jobs";
    EXPECT_EQ(counter, 0);
  }
}

TEST(ForkedRuns, AWorkerThatThrowsIsAnErrorWithItsMessage) {
  size_t done = 0;
  try {
    runForked(
        6, 2, 1,
        [](size_t i) {
          if (i == 3) throw Error("item three: broken");
          return std::vector<double>{0};
        },
        [&](size_t, const std::vector<double>&) { ++done; });
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "item three: broken");
  }
  EXPECT_EQ(done, 3u);  // items 0, 1 and 2 came back before it
}

TEST(ForkedRuns, AWorkerThatDiesIsAnError) {
  EXPECT_THROW(runForked(
                   4, 2, 1,
                   [](size_t i) {
                     if (i == 1) ::_exit(3);
                     return std::vector<double>{0};
                   },
                   [](size_t, const std::vector<double>&) {}),
               Error);
  EXPECT_THROW(runForked(
                   2, 2, 2, [](size_t) { return std::vector<double>{0}; },  // one value where two were promised
                   [](size_t, const std::vector<double>&) {}),
               Error);
}

// What a worker sends back: hold and shake results as records of doubles, every field through and back.
TEST(Records, HoldAndShakeResultsComeBackWhole) {
  HoldResult h;
  h.final_pose = Eigen::Translation3d(0.1, -0.2, 0.3) * Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized());
  h.moved = 0.004, h.turned = 0.05, h.held = true;
  const HoldResult h2 = holdFromRecord(toRecord(h));
  EXPECT_TRUE(h2.final_pose.isApprox(h.final_pose, 0));
  EXPECT_EQ(h2.moved, h.moved);
  EXPECT_EQ(h2.turned, h.turned);
  EXPECT_TRUE(h2.held);

  ShakeResult s;
  for (int i = 0; i < kShakeDirections; ++i) {
    ShakeRun& run = s.runs[size_t(i)];
    run.gravity = Vec3(i, -i, 0.5 * i);
    run.moved = 0.001 * i, run.turned = 0.01 * i, run.start_speed = 0.1 * i;
    run.ejected = i == 2, run.held = i != 2;
  }
  s.worst = 2, s.penetration = 2e-4, s.touching_links = 5, s.contact_points = 17, s.stiffness = 1234.5;
  s.penetrating = false, s.ejected = true, s.held = false;
  const ShakeResult s2 = shakeFromRecord(toRecord(s));
  for (int i = 0; i < kShakeDirections; ++i) {
    const ShakeRun &a = s.runs[size_t(i)], &b = s2.runs[size_t(i)];
    EXPECT_EQ(a.gravity, b.gravity);
    EXPECT_EQ(a.moved, b.moved);
    EXPECT_EQ(a.turned, b.turned);
    EXPECT_EQ(a.start_speed, b.start_speed);
    EXPECT_EQ(a.ejected, b.ejected);
    EXPECT_EQ(a.held, b.held);
  }
  EXPECT_EQ(s2.worst, 2);
  EXPECT_EQ(s2.penetration, s.penetration);
  EXPECT_EQ(s2.touching_links, 5);
  EXPECT_EQ(s2.contact_points, 17);
  EXPECT_EQ(s2.stiffness, s.stiffness);
  EXPECT_FALSE(s2.penetrating);
  EXPECT_TRUE(s2.ejected);
  EXPECT_FALSE(s2.held);
  EXPECT_THROW(holdFromRecord(std::vector<double>(3)), Error);
  EXPECT_THROW(shakeFromRecord(std::vector<double>(3)), Error);
}

}  // namespace
}  // namespace settle::physics
