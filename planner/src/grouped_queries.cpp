#include "settle/grouped_queries.h"

#include <cmath>
#include <string>
#include <vector>

#include "settle/error.h"

namespace settle {
namespace {

double& limitOf(RotationQuery& q) { return q.max_angle; }
double& limitOf(TranslationQuery& q) { return q.max_distance; }
double limitOf(const RotationQuery& q) { return q.max_angle; }
double limitOf(const TranslationQuery& q) { return q.max_distance; }

void ask(QueryBackend& b, std::span<const RotationQuery> q, std::span<Motion> out) { b.rotate(q, out); }
void ask(QueryBackend& b, std::span<const TranslationQuery> q, std::span<Motion> out) { b.translate(q, out); }

// A query's cost grows with its arc or path, while most groups stop early and most of their queries never hit at
// all: rounds make each query search only about as far as its group's answer. Exact: a hit within a round's limit
// is that query's first contact, and the group's other queries have none before that limit. A query with no finite
// limit is asked whole in the first round (its fractions are infinite too) and not again.
template <class Query>
size_t inRounds(QueryBackend& backend, std::span<const Query> queries, std::span<const size_t> group, size_t groups,
                std::span<Motion> out, std::span<const double> rounds) {
  if (group.size() != queries.size() || out.size() != queries.size())
    throw Error("grouped queries: " + std::to_string(queries.size()) + " queries, " + std::to_string(group.size()) +
                " groups given, " + std::to_string(out.size()) + " answers");
  for (size_t g : group)
    if (g >= groups) throw Error("grouped queries: group " + std::to_string(g) + " of " + std::to_string(groups));
  std::vector<char> done(groups, 0);
  std::vector<Query> asked_now;
  std::vector<size_t> index;
  std::vector<Motion> got;
  size_t asked = 0;
  for (size_t round = 0; round < rounds.size(); ++round) {
    asked_now.clear();
    index.clear();
    for (size_t i = 0; i < queries.size(); ++i) {
      if (done[group[i]] || (round > 0 && !std::isfinite(limitOf(queries[i])))) continue;
      asked_now.push_back(queries[i]);
      limitOf(asked_now.back()) *= rounds[round];
      index.push_back(i);
    }
    if (asked_now.empty()) break;
    got.assign(asked_now.size(), Motion{});
    ask(backend, asked_now, got);
    asked += asked_now.size();
    for (size_t k = 0; k < asked_now.size(); ++k) {
      out[index[k]] = got[k];
      if (got[k].hit) done[group[index[k]]] = 1;
    }
  }
  return asked;
}

}  // namespace

// The fractions were picked with `settle bench grasp` (tests/bench/RESULTS.md), SDH on the MustardBottle. Rotations:
// a base turns a median 0.04 rad of its pi/2 before a link touches, a finger joint 0.5 of 1.6; 8.8 -> 1.5 s, and the
// last step, 1/2 to 1, matters most (a finger turning all the way sweeps far). Translations: the hand's approach
// meets the object at 0.29 to 0.46 of its limit (10% to 90%): 0.69 -> 0.45 s with one half-way round.
size_t rotateTogether(QueryBackend& backend, std::span<const RotationQuery> queries, std::span<const size_t> group,
                      size_t groups, std::span<Motion> out) {
  constexpr double kRounds[] = {1.0 / 32, 1.0 / 8, 1.0 / 2, 1.0};
  return inRounds(backend, queries, group, groups, out, kRounds);
}

size_t translateTogether(QueryBackend& backend, std::span<const TranslationQuery> queries,
                         std::span<const size_t> group, size_t groups, std::span<Motion> out) {
  constexpr double kRounds[] = {1.0 / 2, 1.0};
  return inRounds(backend, queries, group, groups, out, kRounds);
}

}  // namespace settle
