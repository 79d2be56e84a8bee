#pragma once
// The rotation search a cluster at a time: a hierarchy (BvhView) over the features of one mesh turning about an axis,
// walked top-down, each cluster dropped with everything below it when the region it sweeps cannot hold a contact.
//
// Why clusters (measured on `settle bench base`, `place` and `grasp`, tests/bench/RESULTS.md): a rotation's first
// contact is near the start for most features, and most clusters sweep nowhere near the other mesh. One box lookup
// per cluster drops them (on W0, 33 moving vertex arcs a query are searched where 339 were, 42 moving edges where
// 601 were). The cluster's own features then take the per-feature searches (an arc through the other mesh's kd-tree,
// an edge's swept box), which cull better than any bound on a pair of nodes: a dual traversal of the two hierarchies,
// with bounds in cylindrical coordinates, was tried for every pass and lost to this everywhere but on W0's fixed
// vertices, by 8%, while costing 1.25x on `bench grasp`.
#include "settle/geometry/arc_box.h"
#include "settle/geometry/bvh_view.h"

namespace settle::geo {

/// A cluster's ball turning about an axis: the box it sweeps up to the best angle so far, its centre and radius.
struct SweptBall {
  Box3<double> swept;
  V3<double> centre;
  double radius;
};

/// The clusters of a hierarchy (boxes in the turning frame, carried into the static one by m2f) turning about (c, a)
/// there, up to the best angle so far: a cluster's box lies within a ball, and the ball's swept box (the arc box of
/// its centre, grown by its radius and pad) holds every point the cluster passes. Calls leaf(prims, count) for each
/// leaf whose clusters all pass keep(node, SweptBall); a cluster that fails is dropped with all below it. Depth-first,
/// the left child first; best is read again at every node (leaf lowers it).
///
/// part of parts: only the leaves whose node index lies in that share of the nodes (the nodes are in depth-first
/// order, so a share is a run of neighbouring clusters), for threads that split one query between them.
template <class Keep, class Leaf>
SETTLE_HD void turnClusters(const BvhView& bvh, const Rigid<double>& m2f, V3<double> c, V3<double> a, double pad,
                            const double& best, Keep&& keep, Leaf&& leaf, uint32_t part = 0, uint32_t parts = 1) {
  if (bvh.node_count == 0) return;
  const uint32_t lo = static_cast<uint32_t>(static_cast<uint64_t>(bvh.node_count) * part / parts);
  const uint32_t hi = static_cast<uint32_t>(static_cast<uint64_t>(bvh.node_count) * (part + 1) / parts);
  ArcEnd end = arcEnd(best);
  struct Entry {
    uint32_t id, end;  // a node and the end of its subtree's indices
  };
  Entry stack[kMaxBvhDepth + 2];
  int top = 0;
  stack[top++] = {0u, bvh.node_count};
  while (top > 0 && best > 0.0) {
    const Entry e = stack[--top];
    const uint32_t id = e.id;
    if (e.end <= lo || id >= hi) continue;  // the subtree holds none of this share's leaves
    const BvhNode& n = bvh.nodes[id];
    if (end.limit != best) end = arcEnd(best);
    const V3<double> mid = 0.5 * (n.box.lo + n.box.hi);
    const double radius = 0.5 * norm(n.box.hi - n.box.lo);
    const V3<double> centre = m2f.apply(mid);
    const SweptBall ball{inflated(arcBox(circleOf(centre, c, a), end), radius + pad), centre, radius + pad};
    if (!keep(n, ball)) continue;
    if (n.count > 0) {
      if (id >= lo) leaf(bvh.prims + n.index, n.count);
    } else {
      stack[top++] = {n.index, e.end};
      stack[top++] = {id + 1, n.index};
    }
  }
}

}  // namespace settle::geo
