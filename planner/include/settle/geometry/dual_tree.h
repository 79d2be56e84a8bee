#pragma once
// Dual-tree traversal for a rotation: a hierarchy (BvhView) whose primitives turn about an axis (carried into the
// static one's frame by CylFrame::to_target) against one that stays. A pair of nodes is dropped when their heights or
// distances from the axis never meet, or when the turning node would have to turn further than the best angle found
// so far to reach the static one; so a whole cluster of arcs is culled at once, where the restart traversal walks
// each arc on its own. Depth-first with a fixed stack (about 11 KB: 98 entries of two bounds), the nearer child
// (least turn) first, so that the best angle shrinks early.
#include "settle/geometry/arc_box.h"
#include "settle/geometry/cylinder_bounds.h"
#include "settle/geometry/bvh_view.h"

namespace settle::geo {

/// Calls leaf(turning prims, count, turning bound, static prims, count, static bound) for every pair of leaves that
/// may meet within `best` (read again after every call: leaf lowers it as it finds contacts). pad grows every node
/// box (on top of the hierarchies' own inflation) to cover contacts the primitives accept a little off their features.
/// `region` (in the turning hierarchy's frame) holds every contact there can be: turning nodes outside it are dropped
/// by one box test, before any cylindrical bound (a short turn sweeps a small region).
template <class Leaf>
SETTLE_HD void dualTraverse(const BvhView& turning, const BvhView& fixed, const CylFrame& f, double pad,
                            const Box3<double>& region, const double& best, Leaf&& leaf) {
  if (turning.node_count == 0 || fixed.node_count == 0) return;
  if (!boxesOverlap(turning.nodes[0].box, region)) return;
  struct Entry {
    uint32_t a, b;  // turning and static node
    double least;   // the least turn at which they can meet
    CylBound ba, bb;
  };
  auto size2 = [](const BvhNode& n) { return norm2(n.box.hi - n.box.lo); };
  // Each pop pushes at most two entries one level deeper: the stack never holds more than the two depths together.
  Entry stack[2 * kMaxBvhDepth + 2];
  int top = 0;
  {
    const CylBound ba = cylBoundOfBox(f, turning.nodes[0].box, pad, true);
    const CylBound bb = cylBoundOfBox(f, fixed.nodes[0].box, pad, false);
    if (!cylOverlap(ba, bb)) return;
    const double least = cylLeastTurn(ba, bb);
    if (least > best) return;
    stack[top++] = {0u, 0u, least, ba, bb};
  }
  while (top > 0 && best > 0.0) {
    const Entry e = stack[--top];
    if (e.least > best) continue;
    const BvhNode& na = turning.nodes[e.a];
    const BvhNode& nb = fixed.nodes[e.b];
    const bool leaf_a = na.count > 0, leaf_b = nb.count > 0;
    if (leaf_a && leaf_b) {
      leaf(turning.prims + na.index, na.count, e.ba, fixed.prims + nb.index, nb.count, e.bb);
      continue;
    }
    // Split the larger node (or the one that is not a leaf).
    const bool split_a = !leaf_a && (leaf_b || size2(na) >= size2(nb));
    Entry kids[2];
    int n = 0;
    for (int side = 0; side < 2; ++side) {
      Entry k = e;
      if (split_a) {
        k.a = side == 0 ? e.a + 1 : na.index;
        if (!boxesOverlap(turning.nodes[k.a].box, region)) continue;
        k.ba = cylBoundOfBox(f, turning.nodes[k.a].box, pad, true);
      } else {
        k.b = side == 0 ? e.b + 1 : nb.index;
        k.bb = cylBoundOfBox(f, fixed.nodes[k.b].box, pad, false);
      }
      if (!cylOverlap(k.ba, k.bb)) continue;
      k.least = cylLeastTurn(k.ba, k.bb);
      if (k.least > best) continue;
      kids[n++] = k;
    }
    // The one that can meet sooner is popped first.
    if (n == 2 && kids[1].least > kids[0].least) {
      stack[top++] = kids[1];
      stack[top++] = kids[0];
    } else {
      for (int i = 0; i < n; ++i) stack[top++] = kids[i];
    }
  }
}

/// The clusters of a hierarchy (boxes in the turning frame, carried into the static one by m2f) turning about (c, a)
/// there, up to the best angle so far: a cluster's box lies within a ball, and the ball's swept box (the arc box of
/// its centre, grown by its radius and pad) holds every point the cluster passes. Calls leaf(prims, count) for each
/// leaf whose clusters all pass keep(swept box); a cluster that fails is dropped with all below it. Depth-first, the
/// left child first; best is read again at every node (leaf lowers it).
template <class Keep, class Leaf>
SETTLE_HD void turnClusters(const BvhView& bvh, const Rigid<double>& m2f, V3<double> c, V3<double> a, double pad,
                            const double& best, Keep&& keep, Leaf&& leaf) {
  if (bvh.node_count == 0) return;
  ArcEnd end = arcEnd(best);
  uint32_t stack[kMaxBvhDepth + 2];
  int top = 0;
  stack[top++] = 0;
  while (top > 0 && best > 0.0) {
    const uint32_t id = stack[--top];
    const BvhNode& n = bvh.nodes[id];
    if (end.limit != best) end = arcEnd(best);
    const V3<double> mid = 0.5 * (n.box.lo + n.box.hi);
    const double radius = 0.5 * norm(n.box.hi - n.box.lo);
    if (!keep(inflated(arcBox(circleOf(m2f.apply(mid), c, a), end), radius + pad))) continue;
    if (n.count > 0) {
      leaf(bvh.prims + n.index, n.count);
    } else {
      stack[top++] = n.index;
      stack[top++] = id + 1;
    }
  }
}

}  // namespace settle::geo
