// physics::runForked: records come back in item order, each item run in a fresh child of the caller; a worker that
// throws or dies is an error naming it, not a hang or a short table.
#include <unistd.h>

#include <cstdlib>
#include <set>
#include <vector>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace settle::physics
