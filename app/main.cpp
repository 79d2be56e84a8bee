// settle: placement and power-grasp planning for sensor-modelled objects.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "commands/commands.h"
#include "settle/error.h"

int main(int argc, char** argv) {
  CLI::App app{"settle: plans where to put an object down and how to power-grasp it, and shows every step."};
  app.set_version_flag("--version", std::string("settle ") + SETTLE_VERSION);
  app.require_subcommand(1);
  // one line, as settle's own errors read (CLI11's default adds "Run with --help for more information." below)
  app.failure_message([](const CLI::App* root, const CLI::Error& e) {
    std::string command = "settle";  // and the subcommands parsed before the failure
    const CLI::App* last = root;
    for (; !last->get_subcommands().empty(); last = last->get_subcommands().front())
      command += " " + last->get_subcommands().front()->get_name();
    std::string message = e.what();
    // CLI11 calls a word that names no command (or an option that settle lacks) a missing subcommand
    // and "The following argument was not expected" for an option a command lacks
    const bool has_commands = !last->get_subcommands([](const CLI::App*) { return true; }).empty();
    const bool extra = dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr;
    if ((has_commands || extra) && !last->remaining().empty()) {
      const std::string word = last->remaining().front();
      const bool option = word.rfind('-', 0) == 0;
      const char* what = option ? "unknown option '" : has_commands ? "unknown command '" : "unexpected argument '";
      message = what + word + "'";
    }
    return "settle: error: " + message + " (see " + command + " --help)\n";
  });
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
  settle::app::addTraceCommand(app);
  settle::app::addViewCommand(app);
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
