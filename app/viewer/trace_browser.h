#pragma once
// Where the viewer stands in a trace: the trees (one per node without a parent), each node's children, and the node
// selected, with the moves a person steps through a planner's decisions by. No GUI here, so it is tested alone.
#include <string>
#include <vector>

#include "settle/trace.h"

namespace settle::viewer {

class TraceBrowser {
 public:
  /// `trace` must outlive the browser (or the next reset); its parents come before their children (readTrace checks).
  explicit TraceBrowser(const Trace* trace = nullptr) { reset(trace); }
  void reset(const Trace* trace);

  bool empty() const { return !trace_ || trace_->nodes.empty(); }
  const Trace* trace() const { return trace_; }
  /// The ids of the trees' roots, in the trace's order.
  const std::vector<int>& roots() const { return roots_; }
  const std::vector<int>& children(int id) const { return children_.at(size_t(id)); }
  /// Which tree a node is in (an index into roots()).
  int treeOf(int id) const { return tree_of_.at(size_t(id)); }
  /// Tree k's nodes, depth first (a node before its children, children in the trace's order).
  std::vector<int> treeNodes(int k) const;
  /// "3 stable, 1 rejected": the outcomes of tree k's leaves, the most common first (equals in TraceOutcome's order).
  std::string treeSummary(int k) const;

  /// The node shown (-1 for an empty trace).
  int selected() const { return selected_; }
  /// Selects node id; ignored when the trace has no such node.
  void select(int id);
  /// The node after (before) the selected one in its tree, depth first; stays at the tree's last (first) node.
  void next();
  void previous();
  void parent();
  void firstChild();
  /// The root of the next (previous) tree; stays at the last (first) tree.
  void nextTree();
  void previousTree();
  /// The stable node of highest quality (the best placement, or the best grasp's closed hand; the first of equals);
  /// -1 when no node is stable.
  int bestNode() const;
  /// The stable nodes, the highest quality first (equals by id), at most `limit` of them.
  std::vector<int> rankedNodes(size_t limit) const;

 private:
  void moveInTree(int step);

  const Trace* trace_ = nullptr;
  std::vector<int> roots_, tree_of_;
  std::vector<std::vector<int>> children_;
  int selected_ = -1;
};

}  // namespace settle::viewer
