#pragma once
// Median wall times for the benchmarks, and methods timed in turns: on a shared machine a slow spell then falls on
// all of them, and their ratios (the figures the issues ask for) hold steadier than when each runs its repeats first.
#include <algorithm>
#include <array>
#include <chrono>
#include <utility>
#include <vector>

namespace settle::bench {

/// A method's repeats stop once they took this long (one run at least).
inline constexpr double kBudgetSeconds = 20;

struct Timing {
  double seconds = 0;  // median over the runs
  int runs = 0;
};

inline Timing medianOf(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  const size_t n = times.size();
  if (n == 0) return {};
  return {n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]), static_cast<int>(n)};
}

template <class F>
double secondsOf(F&& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The median time of fn over up to `repeats` runs, fewer once the budget is spent.
template <class F>
Timing timeMedian(int repeats, F&& fn) {
  std::vector<double> times;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < std::max(1, repeats); ++r) {
    times.push_back(secondsOf(fn));
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > kBudgetSeconds) break;
  }
  return medianOf(std::move(times));
}

/// The median times of each method over up to `repeats` runs each, the methods taking turns (kd-tree and FCL stepping
/// on W0 of `bench base`: 14.8x in one run when the kd-tree ran all its repeats first, its two-thread rate then 2.4x
/// its one-thread on 2 cores: its repeats had fallen in a slow spell).
template <class... F>
std::array<Timing, sizeof...(F)> timeInTurns(int repeats, F&&... methods) {
  std::array<std::vector<double>, sizeof...(F)> times;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < std::max(1, repeats); ++r) {
    size_t i = 0;
    ((times[i++].push_back(secondsOf(methods))), ...);
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        sizeof...(F) * kBudgetSeconds)
      break;
  }
  std::array<Timing, sizeof...(F)> out;
  for (size_t i = 0; i < out.size(); ++i) out[i] = medianOf(std::move(times[i]));
  return out;
}

}  // namespace settle::bench
