#include "viewer/trace_browser.h"

#include <algorithm>
#include <map>

namespace settle::viewer {

void TraceBrowser::reset(const Trace* trace) {
  trace_ = trace;
  roots_.clear();
  tree_of_.clear();
  children_.clear();
  selected_ = -1;
  if (!trace_) return;
  const size_t count = trace_->nodes.size();
  children_.resize(count);
  tree_of_.resize(count, 0);
  for (const TraceNode& n : trace_->nodes) {
    if (n.parent < 0) {
      tree_of_[size_t(n.id)] = int(roots_.size());
      roots_.push_back(n.id);
    } else {  // parents come first, so theirs is known
      children_[size_t(n.parent)].push_back(n.id);
      tree_of_[size_t(n.id)] = tree_of_[size_t(n.parent)];
    }
  }
  if (!roots_.empty()) selected_ = roots_.front();
}

std::vector<int> TraceBrowser::treeNodes(int k) const {
  std::vector<int> order, stack{roots_.at(size_t(k))};
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    order.push_back(id);
    const std::vector<int>& c = children_[size_t(id)];
    stack.insert(stack.end(), c.rbegin(), c.rend());
  }
  return order;
}

std::string TraceBrowser::treeSummary(int k) const {
  std::map<TraceOutcome, int> counts;
  for (int id : treeNodes(k))
    if (children_[size_t(id)].empty()) ++counts[trace_->nodes[size_t(id)].outcome];
  std::vector<std::pair<int, TraceOutcome>> order;
  for (const auto& [outcome, count] : counts) order.push_back({-count, outcome});
  std::sort(order.begin(), order.end());
  std::string text;
  for (const auto& [count, outcome] : order)
    text += (text.empty() ? "" : ", ") + std::to_string(-count) + " " + std::string(traceOutcomeName(outcome));
  return text;
}

void TraceBrowser::select(int id) {
  if (trace_ && id >= 0 && id < int(trace_->nodes.size())) selected_ = id;
}

void TraceBrowser::moveInTree(int step) {
  if (selected_ < 0) return;
  const std::vector<int> order = treeNodes(treeOf(selected_));
  const auto at = std::find(order.begin(), order.end(), selected_) - order.begin();
  selected_ = order[size_t(std::clamp<long>(at + step, 0, long(order.size()) - 1))];
}

void TraceBrowser::next() { moveInTree(1); }
void TraceBrowser::previous() { moveInTree(-1); }

void TraceBrowser::parent() {
  if (selected_ >= 0 && trace_->nodes[size_t(selected_)].parent >= 0)
    selected_ = trace_->nodes[size_t(selected_)].parent;
}

void TraceBrowser::firstChild() {
  if (selected_ >= 0 && !children_[size_t(selected_)].empty()) selected_ = children_[size_t(selected_)].front();
}

void TraceBrowser::nextTree() {
  if (selected_ >= 0) selected_ = roots_[size_t(std::min(treeOf(selected_) + 1, int(roots_.size()) - 1))];
}

void TraceBrowser::previousTree() {
  if (selected_ >= 0) selected_ = roots_[size_t(std::max(treeOf(selected_) - 1, 0))];
}

int TraceBrowser::bestNode() const {
  const std::vector<int> best = rankedNodes(1);
  return best.empty() ? -1 : best.front();
}

std::vector<int> TraceBrowser::rankedNodes(size_t limit) const {
  std::vector<int> stable;
  if (!trace_) return stable;
  for (const TraceNode& n : trace_->nodes)
    if (n.outcome == TraceOutcome::Stable) stable.push_back(n.id);
  const auto better = [&](int a, int b) {
    const double qa = trace_->nodes[size_t(a)].quality, qb = trace_->nodes[size_t(b)].quality;
    return qa != qb ? qa > qb : a < b;
  };
  const size_t keep = std::min(limit, stable.size());
  std::partial_sort(stable.begin(), stable.begin() + long(keep), stable.end(), better);
  stable.resize(keep);
  return stable;
}

}  // namespace settle::viewer
