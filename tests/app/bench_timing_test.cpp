// The benchmarks' timing: medians, and methods timed in turns (so that a slow spell of a shared machine falls on
// all and their ratios hold). No clock is asserted on, only what is timed and in which order.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bench/bench_timing.h"

namespace settle::bench {
namespace {

TEST(BenchTiming, MedianOfOddEvenAndNone) {
  EXPECT_DOUBLE_EQ(medianOf({3, 1, 2}).seconds, 2);
  EXPECT_EQ(medianOf({3, 1, 2}).runs, 3);
  EXPECT_DOUBLE_EQ(medianOf({4, 1, 3, 2}).seconds, 2.5);
  EXPECT_EQ(medianOf({}).runs, 0);
  EXPECT_DOUBLE_EQ(medianOf({}).seconds, 0);
}

TEST(BenchTiming, TwoMethodsTakeTurns) {
  std::string order;
  const auto [a, b] = timeInTurns(3, [&] { order += 'a'; }, [&] { order += 'b'; });
  EXPECT_EQ(order, "ababab");
  EXPECT_EQ(a.runs, 3);
  EXPECT_EQ(b.runs, 3);
  EXPECT_GE(a.seconds, 0);
  std::string once;
  const auto [c, d] = timeInTurns(0, [&] { once += 'c'; }, [&] { once += 'd'; });  // at least one run each
  EXPECT_EQ(once, "cd");
  EXPECT_EQ(c.runs + d.runs, 2);
}

TEST(BenchTiming, ThreeMethodsTakeTurnsInOrder) {
  std::string order;
  const auto t = timeInTurns(2, [&] { order += 'a'; }, [&] { order += 'b'; }, [&] { order += 'c'; });
  EXPECT_EQ(order, "abcabc");
  for (const Timing& m : t) EXPECT_EQ(m.runs, 2);
}

TEST(BenchTiming, MedianOfRepeats) {
  int calls = 0;
  const Timing t = timeMedian(5, [&] { ++calls; });
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(t.runs, 5);
}

}  // namespace
}  // namespace settle::bench
