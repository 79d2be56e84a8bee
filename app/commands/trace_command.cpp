// settle trace info: a trace read as text, to find the step worth a picture: the trees and their outcomes at a
// glance, every node of one tree, or the path from a tree's root down to one node.
#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/cli_checks.h"
#include "commands/commands.h"
#include "commands/trace_pictures.h"
#include "settle/error.h"
#include "settle/io/results_io.h"

namespace settle::app {
namespace {

struct TraceInfoOptions {
  std::string file;
  int node = -1, root = -1, notes = 10;
};

// One node a line: id, parent, depth, step, outcome, motion, contacts, quality where it has one, note.
void printNode(const TraceNode& n) {
  char quality[32] = "";
  if (n.quality > 0) std::snprintf(quality, sizeof quality, "quality %.3f", n.quality);
  const std::string note = std::string(quality) + (quality[0] && !n.note.empty() ? "; " : "") + n.note;
  std::printf("  %6d %6d %5d  %-15s %-10s %-22s %8zu  %s\n", n.id, n.parent, n.depth,
              std::string(traceStepName(n.step)).c_str(), std::string(traceOutcomeName(n.outcome)).c_str(),
              traceMotionText(n.motion).c_str(), n.contacts.size(), note.c_str());
}

void printHeader() {
  std::printf("  %6s %6s %5s  %-15s %-10s %-22s %8s  %s\n", "node", "parent", "depth", "step", "outcome", "motion",
              "contacts", "note");
}

void printSummary(const Trace& t, const std::string& file, int notes) {
  const char* tree = t.planner == "grasp" ? "approach candidates" : "initial positions";
  std::map<int, int> roots;
  int deepest = 0, trees = 0;
  std::map<std::pair<TraceStep, TraceOutcome>, int> counts;
  std::map<std::string, int> by_note;
  for (const TraceNode& n : t.nodes) {
    ++roots[n.root];
    trees += n.parent < 0;
    deepest = std::max(deepest, n.depth);
    ++counts[{n.step, n.outcome}];
    if (!n.note.empty()) ++by_note[n.note];
  }
  std::printf("trace     %s (%s planner%s)\n", file.c_str(), t.planner.c_str(),
              t.gripper.empty() ? "" : (", gripper " + t.gripper).c_str());
  std::printf("nodes     %zu in %d trees from %zu %s, deepest %d\n", t.nodes.size(), trees, roots.size(), tree,
              deepest);
  std::printf("\n  %-15s %7s", "step", "nodes");
  for (TraceOutcome o : traceOutcomes()) std::printf(" %10s", std::string(traceOutcomeName(o)).c_str());
  std::printf("\n");
  for (TraceStep s : traceSteps()) {
    int all = 0;
    for (TraceOutcome o : traceOutcomes()) all += counts[{s, o}];
    if (all == 0) continue;
    std::printf("  %-15s %7d", std::string(traceStepName(s)).c_str(), all);
    for (TraceOutcome o : traceOutcomes()) std::printf(" %10d", counts[{s, o}]);
    std::printf("\n");
  }
  if (by_note.empty() || notes == 0) return;
  std::vector<std::pair<int, std::string>> common;
  for (const auto& [note, count] : by_note) common.push_back({count, note});
  std::sort(common.begin(), common.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::printf("\n  notes, the %d most common of %zu:\n", std::min<int>(notes, static_cast<int>(common.size())),
              common.size());
  for (size_t i = 0; i < common.size() && i < static_cast<size_t>(notes); ++i)
    std::printf("  %7d  %s\n", common[i].first, common[i].second.c_str());
}

void runTraceInfo(const TraceInfoOptions& o) {
  if (o.node >= 0 && o.root >= 0) throw Error("trace info: give --node or --root, not both");
  const Trace t = readTrace(o.file);
  const int count = static_cast<int>(t.nodes.size());
  if (o.node >= 0) {
    if (o.node >= count)
      throw Error(o.file + ": --node " + std::to_string(o.node) + ": the trace has " + std::to_string(count) +
                  " nodes");
    const std::vector<int> path = tracePath(t, o.node);
    std::printf("node %d: %zu steps from the root of %s %d\n", o.node, path.size(),
                t.planner == "grasp" ? "approach" : "initial position", t.nodes[o.node].root);
    printHeader();
    for (int id : path) printNode(t.nodes[id]);
    return;
  }
  if (o.root >= 0) {
    size_t shown = 0;
    for (const TraceNode& n : t.nodes)
      if (n.root == o.root) {
        if (shown++ == 0) {
          std::printf("tree %d (%s)\n", o.root, t.planner == "grasp" ? "approach" : "initial position");
          printHeader();
        }
        printNode(n);
      }
    if (shown == 0) throw Error(o.file + ": --root " + std::to_string(o.root) + ": no tree has that root");
    return;
  }
  printSummary(t, o.file, o.notes);
}

}  // namespace

void addTraceCommand(CLI::App& root) {
  CLI::App* trace = root.add_subcommand("trace", "Read a planner trace (settle.trace/1) as text");
  trace->require_subcommand(1);
  auto o = std::make_shared<TraceInfoOptions>();
  CLI::App* info = trace->add_subcommand(
      "info", "the trees and their outcomes by step, the most common notes; or one tree, or the path to one node");
  info->add_option("file", o->file, "trace file (settle.trace/1)")->required();
  info->add_option("--node", o->node, "the path from this node's root down to it, a line a node")
      ->check(nonNegativeNumber());
  info->add_option("--root", o->root, "every node of the tree of this initial position or approach")
      ->check(nonNegativeNumber());
  info->add_option("--notes", o->notes, "how many of the most common notes the summary lists")
      ->check(nonNegativeNumber());
  info->callback([o] { runTraceInfo(*o); });
}

}  // namespace settle::app
