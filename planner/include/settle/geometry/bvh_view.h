#pragma once
// A bounding-volume hierarchy over primitive boxes as flat arrays: the structure of the rotation search
// (rotate_dual.h). Unlike the kd-tree each primitive sits in exactly one leaf, so a dual traversal never tests a pair
// twice, and every node's box is the union of its primitives' inflated boxes.
#include <cstdint>

#include "settle/geometry/vec3.h"

namespace settle::geo {

struct BvhNode {
  Box3<double> box;  // union of the node's primitives' boxes (inflated by the contact tolerance)
  uint32_t index;    // inner: the right child (the left child follows the node); leaf: first primitive slot
  uint32_t count;    // leaf: number of primitives (1..kBvhMaxLeaf); 0 for an inner node
};

struct BvhView {
  const BvhNode* nodes = nullptr;
  const uint32_t* prims = nullptr;  // leaf slots -> primitive index
  uint32_t node_count = 0;
};

/// Most primitives in a leaf: the rotation search keeps a leaf's per-primitive bounds in a fixed array.
constexpr int kBvhMaxLeaf = 8;
/// Deepest hierarchy the builder makes (it falls back to median splits well before); a dual traversal's stack holds
/// two of these depths.
constexpr int kMaxBvhDepth = 48;

}  // namespace settle::geo
