// settle bench: benchmarks with their baselines in the same run. `bench base` times the base algorithms.
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include "bench/bench_base.h"
#include "bench/bench_place.h"
#include "bench/bench_grasp.h"
#include "commands/bench_render.h"
#include "commands/cli_checks.h"
#include "commands/commands.h"

namespace settle::app {
namespace {

struct BaseOptions {
  bench::BaseBenchOptions bench;
  bool json = false;
};

void runBase(const BaseOptions& o) {
  const nlohmann::json result = bench::runBaseBench(o.bench);
  if (o.json)
    std::printf("%s\n", result.dump(2).c_str());
  else
    bench::printBaseBench(result);
}

}  // namespace

void addBenchCommand(CLI::App& root) {
  CLI::App* bench = root.add_subcommand("bench", "Benchmarks, with their baselines in the same run");
  bench->require_subcommand(1);

  auto o = std::make_shared<BaseOptions>();
  CLI::App* base = bench->add_subcommand(
      "base", "Translation and rotation queries per second: kd-tree (1 thread, all cores), brute force, FCL stepping");
  base->add_flag("--json", o->json, "Print one JSON object instead of a table");
  base->add_option("--queries", o->bench.queries, "Queries per kind and workload (kd-tree and FCL stepping)")
      ->check(positiveNumber());
  base->add_option("--brute-queries", o->bench.brute_queries,
                   "Queries per kind for brute force (default 20 on W0, 3 on the full mesh)")
      ->check(positiveNumber());
  base->add_option("--threads", o->bench.threads, "Threads of the multi-threaded run (0: all cores)")
      ->check(nonNegativeNumber());
  base->add_option("--repeats", o->bench.repeats, "Timings are medians over this many repeats")
      ->check(positiveNumber());
  base->add_option("--seed", o->bench.seed, "Seed of the random poses near contact");
  base->add_option("--data", o->bench.data_dir, "The test data folder (../shared/data from the project root)");
  base->add_option("--backend", o->bench.backend, "auto (cpu), cpu or cuda: cuda also times the CUDA backend");
  base->callback([o] { runBase(*o); });

  auto po = std::make_shared<bench::PlaceBenchOptions>();
  auto pjson = std::make_shared<bool>(false);
  CLI::App* place = bench->add_subcommand(
      "place", "The placement planner on W0 (about 1218 initial positions), against settling in Bullet");
  place->add_flag("--json", *pjson, "Print one JSON object instead of a table");
  place->add_option("--data", po->data_dir, "The test data folder (../shared/data from the project root)");
  place->add_option("--positions", po->positions, "Initial positions wanted")->check(positiveNumber());
  place->add_option("--depth", po->depth, "Largest tree depth")->check(positiveNumber());
  place->add_option("--threads", po->threads, "Threads (0: all cores)")->check(nonNegativeNumber());
  place->add_option("--repeats", po->repeats, "Planner runs (the median is reported)")->check(positiveNumber());
  place->add_option("--bullet-positions", po->bullet_positions, "Initial positions Bullet settles (spread evenly)")
      ->check(nonNegativeNumber());
  place->add_option("--backend", po->backend, "auto, cpu or cuda");
  place->callback([po, pjson] {
    const nlohmann::json r = bench::runPlaceBench(*po);
    if (*pjson)
      std::printf("%s\n", r.dump(2).c_str());
    else
      bench::printPlaceBench(r);
  });

  auto go = std::make_shared<bench::GraspBenchOptions>();
  auto gjson = std::make_shared<bool>(false);
  CLI::App* grasp = bench->add_subcommand(
      "grasp", "The grasp planner, Schunk SDH on the MustardBottle, against 1-degree stepping of the finger closing");
  grasp->add_flag("--json", *gjson, "Print one JSON object instead of a table");
  grasp->add_option("--data", go->data_dir, "The test data folder (../shared/data from the project root)");
  grasp->add_option("--hand", go->hand, "The SDH's hand file (default: the bundled one)");
  grasp->add_option("--threads", go->threads, "Threads of the planner (0: all cores)")->check(nonNegativeNumber());
  grasp->add_option("--turns", go->turns, "Approaches per surface patch")->check(positiveNumber());
  grasp->add_option("--backend", go->backend, "auto, cpu or cuda");
  grasp->add_option("--repeats", go->repeats, "Runs of the finger closing, exact and stepping in turns (medians)")
      ->check(positiveNumber());
  grasp->callback([go, gjson] {
    const nlohmann::json r = bench::runGraspBench(*go);
    if (*gjson)
      std::printf("%s\n", r.dump(2).c_str());
    else
      bench::printGraspBench(r);
  });

  addBenchRenderCommand(*bench);
}

}  // namespace settle::app
