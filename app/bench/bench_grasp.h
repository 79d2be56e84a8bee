#pragma once
// `settle bench grasp`: the grasp planner with the Schunk SDH on the MustardBottle simplified to 1000 triangles, all
// approach candidates, on the CPU backend; and in the same run the stepping alternative for the finger closing:
// each closing joint turned in 1-degree steps with a collision check (FCL) per step, as GraspIt!'s auto-grasp does,
// from the same start states, against the exact rotations of those same steps; once the steps alone (contacts to a
// degree), once with the first colliding step bisected by distance until the links are within 0.05 mm of the object, as
// GraspIt!'s auto-grasp goes on to do (`Robot::interpolateJoints`, half its 0.1 mm contact threshold). Every exact
// contact is checked against FCL's distance. Then each step once more, timed alone by the exact search and the steps,
// the times summed by where the step's exact contact lies (none, at the start, under 1, 5, 15, 45 degrees, farther).
#include <string>

#include <nlohmann/json.hpp>

namespace settle::bench {

struct GraspBenchOptions {
  std::string data_dir = "../shared/data";
  std::string hand;          // the SDH's hand file (default: assets/grippers/hands/schunk_sdh.hand.json)
  int threads = 0;           // 0: all cores
  int turns = 1;
  int repeats = 3;           // the finger closing's exact and stepping runs, in turns (medians)
  std::string backend = "cpu";
};

nlohmann::json runGraspBench(const GraspBenchOptions& options);
void printGraspBench(const nlohmann::json& result);

}  // namespace settle::bench
