#pragma once
// `settle bench base`: translation and rotation queries per second for the kd-tree backend (one thread and all
// cores), brute force and the FCL stepping baseline, all in one run on the same seeded queries near contact; with
// the CUDA backend, that too, against the kd-tree on all cores.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace settle::bench {

struct BaseBenchOptions {
  std::string data_dir = "../shared/data";
  size_t queries = 200;  // per kind and workload, for the kd-tree and FCL stepping
  size_t brute_queries = 0;  // per kind; 0 picks by workload (brute force is slow)
  int threads = 0;       // the multi-threaded run; 0 = all cores
  int repeats = 5;       // timings are medians over this many repeats (fewer where a repeat is slow)
  uint64_t seed = 1;
  std::string backend = "auto";  // cuda also times the CUDA backend on the same queries (auto is the CPU)
};

/// Runs the benchmark and returns its figures (schema settle.bench.base/1). Throws settle::Error when the test data
/// is missing.
nlohmann::json runBaseBench(const BaseBenchOptions& options);

/// The figures as a table, the ratios and whether the targets are met.
void printBaseBench(const nlohmann::json& result);

}  // namespace settle::bench
