// settle bench: benchmarks with their baselines in the same run. `bench base` times the base algorithms.
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include "bench/bench_base.h"
#include "commands/bench_render.h"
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
      ->check(CLI::PositiveNumber);
  base->add_option("--brute-queries", o->bench.brute_queries,
                   "Queries per kind for brute force (default 20 on W0, 3 on the full mesh)")
      ->check(CLI::PositiveNumber);
  base->add_option("--threads", o->bench.threads, "Threads of the multi-threaded run (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  base->add_option("--repeats", o->bench.repeats, "Timings are medians over this many repeats")
      ->check(CLI::PositiveNumber);
  base->add_option("--seed", o->bench.seed, "Seed of the random poses near contact");
  base->add_option("--data", o->bench.data_dir, "The test data folder (../shared/data from the project root)");
  base->callback([o] { runBase(*o); });

  addBenchRenderCommand(*bench);
}

}  // namespace settle::app
