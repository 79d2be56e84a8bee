// settle: placement and power-grasp planning for sensor-modelled objects.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "commands/commands.h"
#include "settle/error.h"

int main(int argc, char** argv) {
  CLI::App app{"settle: plans where to put an object down and how to power-grasp it, and shows every step."};
  app.set_version_flag("--version", std::string("settle ") + SETTLE_VERSION);
  app.require_subcommand(1);
  settle::app::addMeshCommand(app);
  settle::app::addQueryCommand(app);
  settle::app::addBenchCommand(app);
  settle::app::addSnapshotCommand(app);
  settle::app::addAssetsCommand(app);
  settle::app::addValidateCommand(app);
  settle::app::addPlaceCommand(app);
  settle::app::addGraspCommand(app);
  settle::app::addPlanCommand(app);
  settle::app::addGripperCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const settle::Error& e) {
    std::fprintf(stderr, "settle: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "settle: internal error: %s\n", e.what());
    return 2;
  }
  return 0;
}
