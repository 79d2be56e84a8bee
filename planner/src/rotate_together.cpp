#include "settle/rotate_together.h"

#include <string>
#include <vector>

#include "settle/error.h"

namespace settle {

// A query's cost grows with its arc, while most groups stop early: a hand's base turns a median 0.04 rad of its
// pi/2 before a link touches, a finger joint 0.5 of 1.6 (SDH on the MustardBottle), and most links of the group never
// touch within the whole limit. Rounds make each link search only about as far as the group's answer. Exact: a hit
// within a round's limit is that query's first contact, and the group's other queries have none before that limit.
// The fractions were picked with `settle bench grasp` (tests/bench/RESULTS.md): rotations 8.8 -> 1.5 s; the last step,
// 1/2 to 1, matters most (a finger turning all the way sweeps far).
size_t rotateTogether(QueryBackend& backend, std::span<const RotationQuery> queries, std::span<const size_t> group,
                      size_t groups, std::span<Motion> out) {
  if (group.size() != queries.size() || out.size() != queries.size())
    throw Error("rotateTogether: " + std::to_string(queries.size()) + " queries, " + std::to_string(group.size()) +
                " groups given, " + std::to_string(out.size()) + " answers");
  for (size_t g : group)
    if (g >= groups) throw Error("rotateTogether: group " + std::to_string(g) + " of " + std::to_string(groups));
  constexpr double kRounds[] = {1.0 / 32, 1.0 / 8, 1.0 / 2, 1.0};
  std::vector<char> done(groups, 0);
  std::vector<RotationQuery> ask;
  std::vector<size_t> index;
  std::vector<Motion> got;
  size_t asked = 0;
  for (double fraction : kRounds) {
    ask.clear();
    index.clear();
    for (size_t i = 0; i < queries.size(); ++i) {
      if (done[group[i]]) continue;
      ask.push_back(queries[i]);
      ask.back().max_angle = fraction * queries[i].max_angle;
      index.push_back(i);
    }
    if (ask.empty()) break;
    got.assign(ask.size(), Motion{});
    backend.rotate(ask, got);
    asked += ask.size();
    for (size_t k = 0; k < ask.size(); ++k) {
      out[index[k]] = got[k];
      if (got[k].hit) done[group[index[k]]] = 1;
    }
  }
  return asked;
}

}  // namespace settle
