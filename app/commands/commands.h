#pragma once
// Each subcommand registers itself on the root CLI11 app; one file per command.
#include <CLI/CLI.hpp>
#include <string>

#include "settle/grasp.h"
#include "settle/placement.h"

namespace settle::app {

void addMeshCommand(CLI::App& root);
void addQueryCommand(CLI::App& root);
void addBenchCommand(CLI::App& root);
void addSnapshotCommand(CLI::App& root);
void addAssetsCommand(CLI::App& root);
void addValidateCommand(CLI::App& root);
void addPlaceCommand(CLI::App& root);
void addGripperCommand(CLI::App& root);
void addGraspCommand(CLI::App& root);
void addPlanCommand(CLI::App& root);
void addTraceCommand(CLI::App& root);
void addViewCommand(CLI::App& root);

/// What settle place prints when it is done: the run's figures and the ranked placements.
void printPlacementSummary(const PlacementResult& r);

/// settle demo's second half: grasps of the scene's object (alone, as a robot picks it up) into OUT_DIR; returns them.
GraspResult runDemoGrasps(const std::string& scene, const std::string& out_dir);

}  // namespace settle::app
