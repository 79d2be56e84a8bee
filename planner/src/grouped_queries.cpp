#include "settle/grouped_queries.h"

#include <cmath>
#include <string>
#include <vector>

#include "grouped_rounds.h"
#include "settle/error.h"

namespace settle {
namespace {

using detail::limitOf;

// A query's cost grows with its arc or path, while most groups stop early and most of their queries never hit at
// all: rounds make each query search only about as far as its group's answer. Exact: a hit within a round's limit
// is that query's first contact, and the group's other queries have none before that limit. A query with no finite
// limit is asked whole in the first round (its fractions are infinite too) and not again. Each round is one batch:
// ask(batch, searched, answers), where searched[k] is how far the round before searched query k and found no contact
// (0 in the first round), so that a search may start there.
template <class Query, class Ask>
size_t inRounds(std::span<const Query> queries, std::span<const size_t> group, size_t groups, std::span<Motion> out,
                std::span<const double> rounds, Ask&& ask) {
  std::vector<char> done(groups, 0);
  std::vector<Query> asked_now;
  std::vector<size_t> index;
  std::vector<double> searched;
  std::vector<Motion> got;
  size_t asked = 0;
  for (size_t round = 0; round < rounds.size(); ++round) {
    asked_now.clear();
    index.clear();
    searched.clear();
    for (size_t i = 0; i < queries.size(); ++i) {
      if (done[group[i]] || (round > 0 && !std::isfinite(limitOf(queries[i])))) continue;
      asked_now.push_back(queries[i]);
      limitOf(asked_now.back()) *= rounds[round];
      // its group is not done, so none of its queries touched within the round before
      searched.push_back(round > 0 ? rounds[round - 1] * limitOf(queries[i]) : 0.0);
      index.push_back(i);
    }
    if (asked_now.empty()) break;
    got.assign(asked_now.size(), Motion{});
    ask(std::span<const Query>(asked_now), std::span<const double>(searched), std::span<Motion>(got));
    asked += asked_now.size();
    for (size_t k = 0; k < asked_now.size(); ++k) {
      out[index[k]] = got[k];
      if (got[k].hit) done[group[index[k]]] = 1;
    }
  }
  return asked;
}

}  // namespace

size_t QueryBackend::rotateGrouped(std::span<const RotationQuery> queries, std::span<const size_t> group,
                                   size_t groups, std::span<Motion> out) {
  return inRounds(queries, group, groups, out, detail::kRotationRounds,
                  [&](auto batch, auto searched, auto answers) { rotateFrom(batch, searched, answers); });
}

size_t QueryBackend::translateGrouped(std::span<const TranslationQuery> queries, std::span<const size_t> group,
                                      size_t groups, std::span<Motion> out) {
  return inRounds(queries, group, groups, out, detail::kTranslationRounds,
                  [&](auto batch, auto, auto answers) { translate(batch, answers); });
}

void QueryBackend::rotateFrom(std::span<const RotationQuery> queries, std::span<const double> searched,
                              std::span<Motion> out) {
  if (searched.size() != queries.size()) throw Error("rotate: searched angles differ in size from the batch");
  rotatePast(queries, searched, out);
}

void QueryBackend::rotatePast(std::span<const RotationQuery> queries, std::span<const double>, std::span<Motion> out) {
  rotate(queries, out);
}

size_t rotateTogether(QueryBackend& backend, std::span<const RotationQuery> queries, std::span<const size_t> group,
                      size_t groups, std::span<Motion> out) {
  detail::checkGroups(queries, group, groups, out.size());
  return backend.rotateGrouped(queries, group, groups, out);
}

size_t translateTogether(QueryBackend& backend, std::span<const TranslationQuery> queries,
                         std::span<const size_t> group, size_t groups, std::span<Motion> out) {
  detail::checkGroups(queries, group, groups, out.size());
  return backend.translateGrouped(queries, group, groups, out);
}

}  // namespace settle
