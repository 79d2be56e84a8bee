#pragma once
// `settle bench place`: the placement planner on workload W0 (the MustardBottle and the bus bin, both simplified to
// 1000 triangles, about 1218 initial positions, depth 5) on the CPU backend, and in the same run the physics
// alternative: the object settled by Bullet from the same initial positions until it rests.
#include <string>

#include <nlohmann/json.hpp>

namespace settle::bench {

struct PlaceBenchOptions {
  std::string data_dir = "../shared/data";
  int positions = 1218;        // initial positions wanted; the spacing is chosen to give about this many
  int depth = 5;
  int threads = 0;             // 0: all cores
  int repeats = 1;             // planner runs; the median is reported
  int bullet_positions = 40;   // Bullet settles this many of the initial positions, spread evenly; its time for all
                               // positions is the mean per position times their number
  double bullet_seconds = 5;   // simulated time at most per settle
  std::string backend = "cpu";
};

/// Runs the benchmark (schema settle.bench.place/1). Throws settle::Error when the test data is missing.
nlohmann::json runPlaceBench(const PlaceBenchOptions& options);
void printPlaceBench(const nlohmann::json& result);

}  // namespace settle::bench
