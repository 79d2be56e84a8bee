#pragma once
// Finding nodes in a trace by what the planner decided there: the outcome, the step, words of the note ("stuck",
// "penetrates", a joint's name). What a person debugging a planner asks of a trace of thousands of nodes.
#include <optional>
#include <string>
#include <vector>

#include "settle/trace.h"

namespace settle::viewer {

struct NodeFilter {
  std::optional<TraceOutcome> outcome;  // any when empty
  std::optional<TraceStep> step;
  std::string note;  // a part of the note, any case; empty: any note
  bool operator==(const NodeFilter&) const = default;

  bool matches(const TraceNode& node) const;
};

/// The ids of the nodes of `trace` the filter matches, in the trace's order.
std::vector<int> findNodes(const Trace& trace, const NodeFilter& filter);

}  // namespace settle::viewer
