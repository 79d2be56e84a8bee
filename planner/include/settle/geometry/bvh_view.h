#pragma once
// A bounding-volume hierarchy over primitive boxes as flat arrays: the structure of the rotation search a cluster at
// a time (turn_clusters.h). Unlike the kd-tree each primitive sits in exactly one leaf, so no feature is turned
// twice, and every node's box is the union of its primitives' inflated boxes.
#include <cstdint>

#include "settle/geometry/vec3.h"

namespace settle::geo {

struct BvhNode {
  Box3<double> box;  // union of the node's primitives' boxes (inflated by the contact tolerance)
  uint32_t index;    // inner: the right child (the left child follows the node); leaf: first primitive slot
  uint32_t count;    // leaf: number of primitives (1..kBvhMaxLeaf); 0 for an inner node
  // the cluster's ball: a centre near that of the least ball around the primitives' (inflated) boxes, and the least
  // radius about it that holds them, tighter than the box's half-diagonal where the primitives leave its corners empty
  V3<double> centre;
  double radius;
};

struct BvhView {
  const BvhNode* nodes = nullptr;
  const uint32_t* prims = nullptr;  // leaf slots -> primitive index
  uint32_t node_count = 0;
};

/// Most primitives in a leaf.
constexpr int kBvhMaxLeaf = 8;
/// Deepest hierarchy the builder makes (it falls back to median splits well before); a traversal's stack holds one
/// entry a level.
constexpr int kMaxBvhDepth = 48;

}  // namespace settle::geo
