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

/// Walks a hierarchy top-down: calls leaf(prims, count) for each leaf whose clusters all pass keep(node), a cluster
/// that fails being dropped with all below it; depth-first, the left child first, until go() turns false.
template <class Go, class Keep, class Leaf>
SETTLE_HD void walkClusters(const BvhView& bvh, Go&& go, Keep&& keep, Leaf&& leaf) {
  if (bvh.node_count == 0) return;
  uint32_t stack[kMaxBvhDepth + 2];
  int top = 0;
  stack[top++] = 0;
  while (top > 0 && go()) {
    const uint32_t id = stack[--top];
    const BvhNode& n = bvh.nodes[id];
    if (!keep(n)) continue;
    if (n.count > 0) {
      leaf(bvh.prims + n.index, n.count);
    } else {
      stack[top++] = n.index;
      stack[top++] = id + 1;
    }
  }
}

/// A cluster's ball: its centre carried by m2f, and its radius.
SETTLE_HD void clusterBall(const BvhNode& n, const Rigid<double>& m2f, V3<double>& centre, double& radius) {
  centre = m2f.apply(n.centre);
  radius = n.radius;
}

/// The clusters of a hierarchy (boxes in the turning frame, carried into the static one by m2f) turning about (c, a)
/// there, over the angles of end, which is made to follow the best angle so far: a cluster's box lies within a ball,
/// and the ball's swept box (the arc box of its centre, grown by its radius and pad) holds every point the cluster
/// passes. Calls leaf(prims, count) for each leaf whose clusters all pass keep(node, SweptBall); a cluster that fails
/// is dropped with all below it. best is read again at every node (leaf lowers it). end is the caller's, so that the
/// search's other arcs share its cos and sin (W0: a third of the sincos calls were these).
/// near(node, centre, radius), where given, is asked first, before the arc box (the ball grown by pad): a test that
/// needs no arc (the fixed vertices' region and cylinder tests) spares it for the clusters it drops.
template <class Near, class Keep, class Leaf>
SETTLE_HD void turnClusters(const BvhView& bvh, const Rigid<double>& m2f, V3<double> c, V3<double> a, double pad,
                            ArcSpan& end, const double& best, Near&& near, Keep&& keep, Leaf&& leaf) {
  walkClusters(
      bvh, [&] { return best > 0.0; },
      [&](const BvhNode& n) {
        V3<double> centre;
        double radius;
        clusterBall(n, m2f, centre, radius);
        if (!near(n, centre, radius + pad)) return false;
        followLimit(end, best);
        return keep(n, SweptBall{inflated(arcBox(circleOf(centre, c, a), end), radius + pad), centre, radius + pad});
      },
      leaf);
}
template <class Keep, class Leaf>
SETTLE_HD void turnClusters(const BvhView& bvh, const Rigid<double>& m2f, V3<double> c, V3<double> a, double pad,
                            ArcSpan& end, const double& best, Keep&& keep, Leaf&& leaf) {
  turnClusters(
      bvh, m2f, c, a, pad, end, best, [](const BvhNode&, V3<double>, double) { return true; }, keep, leaf);
}

}  // namespace settle::geo
