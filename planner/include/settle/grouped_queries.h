#pragma once
// Queries in groups where only each group's first contact matters: the links of a hand turning about one joint (or
// the whole hand about a contact, or translating along its approach), each link a query against one fixed mesh.
#include <span>

#include "settle/backend.h"

namespace settle {

/// Answers rotation queries in groups (group[i] < groups: the group of query i) so that for every group the least
/// angle among its queries' hits is its first contact, exactly as the queries asked one by one would give it. The
/// queries go in rounds of growing limits (a fraction of each query's own), and a group with a hit in a round is
/// asked no more: the rest of its queries report no hit, at the limit they were asked with (that round's, or less
/// where the backend answers a group's queries one after another, each only as far as the group's best so far: the
/// CPU backends do). Returns the queries the backend answered, all rounds together. Throws settle::Error when the
/// spans differ in size, a group is out of range, or a group mixes finite and infinite limits (a group is one motion).
size_t rotateTogether(QueryBackend& backend, std::span<const RotationQuery> queries, std::span<const size_t> group,
                      size_t groups, std::span<Motion> out);

/// The same for translations (distances instead of angles).
size_t translateTogether(QueryBackend& backend, std::span<const TranslationQuery> queries,
                         std::span<const size_t> group, size_t groups, std::span<Motion> out);

}  // namespace settle
