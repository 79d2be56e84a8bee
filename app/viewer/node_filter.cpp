#include "viewer/node_filter.h"

#include <algorithm>
#include <cctype>

namespace settle::viewer {
namespace {

bool containsIgnoringCase(const std::string& text, const std::string& part) {
  const auto same = [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
  };
  return std::search(text.begin(), text.end(), part.begin(), part.end(), same) != text.end();
}

}  // namespace

bool NodeFilter::matches(const TraceNode& n) const {
  if (outcome && n.outcome != *outcome) return false;
  if (step && n.step != *step) return false;
  return note.empty() || containsIgnoringCase(n.note, note);
}

std::vector<int> findNodes(const Trace& trace, const NodeFilter& filter) {
  std::vector<int> found;
  for (const TraceNode& n : trace.nodes)
    if (filter.matches(n)) found.push_back(n.id);
  return found;
}

}  // namespace settle::viewer
