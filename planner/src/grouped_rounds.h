#pragma once
// The rounds of grouped queries (settle/grouped_queries.h), shared by the batched default and the CPU backends'
// group-at-a-time answer.
#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "settle/backend.h"
#include "settle/error.h"

namespace settle::detail {

inline double& limitOf(RotationQuery& q) { return q.max_angle; }
inline double& limitOf(TranslationQuery& q) { return q.max_distance; }
inline double limitOf(const RotationQuery& q) { return q.max_angle; }
inline double limitOf(const TranslationQuery& q) { return q.max_distance; }

// Each round asks every live group's queries up to this share of their own limits. The fractions were picked with
// `settle bench grasp` (tests/bench/RESULTS.md), SDH on the MustardBottle. Rotations: a base turns a median 0.04 rad
// of its pi/2 before a link touches, a finger joint 0.5 of 1.6; 8.8 -> 1.5 s, and the last step, 1/2 to 1, matters
// most (a finger turning all the way sweeps far). Translations: the hand's approach meets the object at 0.29 to 0.46
// of its limit (10% to 90%): 0.69 -> 0.45 s with one half-way round.
inline constexpr double kRotationRounds[] = {1.0 / 32, 1.0 / 8, 1.0 / 2, 1.0};
// A group answered one query after another (firstContactOfGroup) needs fewer rounds: a query after a hit searches only
// as far as that hit already. Measured the same way, alternating: rotations 1.2-1.4 s with the rounds above,
// 1.03-1.15 s with these (1/16, 1/4, 1/2, 1: 1.11-1.21 s; 1/4, 1: 1.11-1.16 s).
inline constexpr double kRotationRoundsOneByOne[] = {1.0 / 8, 1.0 / 2, 1.0};
inline constexpr double kTranslationRounds[] = {1.0 / 2, 1.0};

/// The spans must match, and a group's queries must all have finite limits or none: a group is one motion, and a
/// share of a limit is how the rounds compare its queries.
template <class Query>
void checkGroups(std::span<const Query> queries, std::span<const size_t> group, size_t groups, size_t answers) {
  if (group.size() != queries.size() || answers != queries.size())
    throw Error("grouped queries: " + std::to_string(queries.size()) + " queries, " + std::to_string(group.size()) +
                " groups given, " + std::to_string(answers) + " answers");
  std::vector<signed char> finite(groups, -1);
  for (size_t i = 0; i < queries.size(); ++i) {
    const size_t g = group[i];
    if (g >= groups) throw Error("grouped queries: group " + std::to_string(g) + " of " + std::to_string(groups));
    const signed char f = std::isfinite(limitOf(queries[i])) ? 1 : 0;
    if (finite[g] >= 0 && finite[g] != f)
      throw Error("grouped queries: group " + std::to_string(g) + " mixes finite and infinite limits");
    finite[g] = f;
  }
}

/// One group's queries (members: their indices), in the rounds, one query after another: each is asked only as far as
/// the group has come without a hit, as a share of its own limit (the group's queries are one motion, each link at
/// its own rate), so a link that touches early shortens the search of every link asked after it. A query without a
/// finite limit is asked whole in the first round and not again. ask(query, searched) answers one query, where
/// `searched` is how far an earlier round searched it and found no contact (0 in the first round), so a search may
/// start there. Exact as the batched rounds are: the least hit is the group's first contact. Returns the queries asked.
template <class Query, class Ask>
size_t firstContactOfGroup(std::span<const Query> queries, std::span<const size_t> members,
                           std::span<const double> rounds, std::span<Motion> out, Ask&& ask) {
  double reached = 2;  // the least share of a limit at which a member hit (2: none yet)
  bool hit = false;
  size_t asked = 0;
  for (size_t round = 0; round < rounds.size() && !hit; ++round) {
    for (size_t i : members) {
      const double limit = limitOf(queries[i]);
      const bool finite = std::isfinite(limit);
      if (round > 0 && !finite) continue;
      const double share = std::min(rounds[round], reached);
      Query q = queries[i];
      if (finite) limitOf(q) = share * limit;
      if (finite && !(share > 0)) {  // a member touches at the start: no other can come sooner
        out[i] = {limitOf(q), false};
        continue;
      }
      // a round after the first comes only when no member hit in the one before, which searched to its whole share
      out[i] = ask(q, round > 0 ? rounds[round - 1] * limit : 0.0);
      ++asked;
      if (!out[i].hit) continue;
      hit = true;
      if (finite && limit > 0) reached = std::min(reached, out[i].amount / limit);
    }
  }
  return asked;
}

}  // namespace settle::detail
