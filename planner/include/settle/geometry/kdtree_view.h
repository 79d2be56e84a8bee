#pragma once
// A kd-tree over primitive boxes as flat arrays (what a GPU reads), and its traversals:
//   - restart traversal of a ray segment (translation), Foley & Sugerman's kd-restart: the leaves are visited in the
//     order the ray passes them and each restart begins at the root, so no stack is needed;
//   - restart traversal of a circular arc (rotation): the same with the arc's crossings of the split planes;
//   - box queries (swept edges, contact search) with a small fixed stack.
// Leaves partition all of space (the root cell is unbounded), primitives straddling a split are in both children, and
// primitive boxes are inflated by the contact tolerance when built, so a primitive within tolerance of a point is in
// that point's leaf.
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "settle/geometry/arc_box.h"
#include "settle/geometry/cylinder_bounds.h"
#include "settle/geometry/primitives.h"

namespace settle::geo {

struct KdNode {
  double split;    // inner nodes: the plane coordinate
  int32_t axis;    // 0, 1, 2 for inner nodes; -1 for a leaf
  uint32_t index;  // inner: index of the right child (the left child follows the node); leaf: first primitive slot
  uint32_t count;  // leaf: number of primitive slots
};

struct KdTreeView {
  const KdNode* nodes = nullptr;
  const uint32_t* prims = nullptr;  // leaf slots -> primitive index
  Box3<double> bounds;              // union of the inflated primitive boxes
  uint32_t node_count = 0;
  uint32_t prim_count = 0;          // primitives indexed (not slots)
};

/// Most restarts before a traversal gives up and tests every primitive (it never should; a guard, not a path).
constexpr int kMaxRestarts = 1 << 14;
/// Deepest tree the builder makes; box queries keep a stack of this size.
constexpr int kMaxKdDepth = 40;

/// Visits the leaves a ray o + s d, s in [0, limit], passes, in order. visit(prims, count, s_lo, s_hi) returns the
/// current best hit distance (or a negative value for none yet); traversal stops once the best hit lies before the
/// next leaf. Returns false when the guard tripped (the caller then tests everything).
template <class T, class Visit>
SETTLE_HD bool traverseRay(const KdTreeView& tree, V3<T> o, V3<T> d, T limit, Visit&& visit) {
  if (tree.node_count == 0) return true;
  // Clip to the root box.
  T t0 = T(0), t1 = limit;
  for (int k = 0; k < 3; ++k) {
    const T lo = T(k == 0 ? tree.bounds.lo.x : (k == 1 ? tree.bounds.lo.y : tree.bounds.lo.z));
    const T hi = T(k == 0 ? tree.bounds.hi.x : (k == 1 ? tree.bounds.hi.y : tree.bounds.hi.z));
    if (d[k] == T(0)) {
      if (o[k] < lo || o[k] > hi) return true;
    } else {
      T ta = (lo - o[k]) / d[k], tb = (hi - o[k]) / d[k];
      if (ta > tb) { T s = ta; ta = tb; tb = s; }
      t0 = maxT(t0, ta);
      t1 = minT(t1, tb);
    }
  }
  if (t0 > t1) return true;
  T t_min = t0;
  for (int restart = 0; restart < kMaxRestarts; ++restart) {
    T t_max = t1;
    uint32_t node = 0;
    while (tree.nodes[node].axis >= 0) {
      const KdNode& nd = tree.nodes[node];
      const int k = nd.axis;
      const T split = T(nd.split);
      const bool left_first = o[k] < split || (o[k] == split && d[k] <= T(0));
      const uint32_t first = left_first ? node + 1 : nd.index;
      const uint32_t second = left_first ? nd.index : node + 1;
      if (d[k] == T(0)) {
        node = first;
        continue;
      }
      const T ts = (split - o[k]) / d[k];
      if (ts >= t_max || ts < T(0)) {
        node = first;
      } else if (ts <= t_min) {
        node = second;
      } else {
        node = first;
        t_max = ts;
      }
    }
    const KdNode& leaf = tree.nodes[node];
    const T best = visit(tree.prims + leaf.index, leaf.count, t_min, t_max);
    if (best >= T(0) && best <= t_max) return true;
    if (t_max >= t1) return true;
    t_min = t_max;
  }
  return false;
}

/// A circle's coordinates as amplitude and phase: x_k(t) = center_k + radius_k cos(t - phase_k). Computed once per
/// traversal, so that split planes out of a coordinate's range cost no trigonometry at all. The fast arctangent's
/// error (kAngleSlack) moves a crossing by radius * 1e-7, far inside the tolerance the leaves' boxes are inflated by.
template <class T>
struct CirclePhases {
  T radius[3], phase[3];
  SETTLE_HD explicit CirclePhases(const Circle<T>& c) {
    for (int k = 0; k < 3; ++k) {
      radius[k] = std::sqrt(c.u[k] * c.u[k] + c.w[k] * c.w[k]);
      phase[k] = atan2Fast(c.w[k], c.u[k]);
    }
  }
};

/// The first angle in (after, after + 2 pi] at which coordinate k of circle c equals value; negative if never.
template <class T>
SETTLE_HD T nextPlaneCrossing(const Circle<T>& c, const CirclePhases<T>& ph, int k, T value, T after) {
  const T r = ph.radius[k];
  const T cosv = (value - c.center[k]) / r;
  if (!(r > T(0)) || cosv >= T(1) || cosv <= T(-1)) return T(-1);
  const T alpha = std::acos(cosv);
  const T two_pi = T(2) * kPi<T>();
  T best = T(-1);
  const T roots[2] = {ph.phase[k] - alpha, ph.phase[k] + alpha};
  for (T root : roots) {
    if (root <= after) root += two_pi * (std::floor((after - root) / two_pi) + T(1));
    while (root <= after) root += two_pi;
    if (best < T(0) || root < best) best = root;
  }
  return best;
}

/// Visits the leaves a circular arc c.at(t), t in [end.from, end.limit], passes, in order; visit as for traverseRay.
/// box is the arc's box (arcBox(c, end)), which the caller computes once and may test primitives against too. Split
/// planes that it lies on one side of are passed without trigonometry: on W0 of `settle bench base` most are, and the
/// search took 1.37x less time for it.
template <class Visit>
SETTLE_HD bool traverseArc(const KdTreeView& tree, const Circle<double>& c, const ArcSpan& end, const Box3<double>& box,
                           Visit&& visit) {
  using T = double;
  if (tree.node_count == 0) return true;
  const T limit = end.limit;
  if (!boxesOverlap(box, tree.bounds)) return true;
  const CirclePhases<T> phases(c);
  T t_min = end.from;
  for (int restart = 0; restart < kMaxRestarts; ++restart) {
    T t_max = limit;
    uint32_t node = 0;
    while (tree.nodes[node].axis >= 0) {
      const KdNode& nd = tree.nodes[node];
      const int k = nd.axis;
      const T split = T(nd.split);
      if (box.hi[k] < split) {  // the arc runs below the plane, or above it
        node = node + 1;
        continue;
      }
      if (box.lo[k] > split) {
        node = nd.index;
        continue;
      }
      const T offset = split - c.center[k];
      if (offset >= phases.radius[k] || -offset >= phases.radius[k]) {  // the whole circle is on one side
        node = offset > T(0) ? node + 1 : nd.index;
        continue;
      }
      const T cross_at = nextPlaneCrossing(c, phases, k, split, t_min);
      if (cross_at > T(0) && cross_at < t_max) t_max = cross_at;
      // The side on which the arc runs during (t_min, t_max): judged at the middle, never on the plane itself.
      const T mid = T(0.5) * (t_min + t_max);
      const T side = c.center[k] + phases.radius[k] * std::cos(mid - phases.phase[k]);
      node = side < split ? node + 1 : nd.index;
    }
    const KdNode& leaf = tree.nodes[node];
    const T best = visit(tree.prims + leaf.index, leaf.count, t_min, t_max);
    if (best >= T(0) && best <= t_max) return true;
    if (t_max >= limit) return true;
    t_min = t_max;
  }
  return false;
}

/// Whether visit, called with (prims, count), answers "stop here" (a bool) rather than nothing.
template <class Visit>
constexpr bool kVisitStops = std::is_same_v<decltype(std::declval<Visit&>()((const uint32_t*)nullptr, 0u)), bool>;

/// Calls visit(prims, count) for every leaf whose cell overlaps box, until a visit that returns bool returns true.
/// Primitives in several leaves come more than once.
template <class T, class Visit>
SETTLE_HD void queryBox(const KdTreeView& tree, const Box3<T>& box, Visit&& visit) {
  if (tree.node_count == 0 || !boxesOverlap(box, tree.bounds)) return;
  uint32_t stack[kMaxKdDepth + 1];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    uint32_t node = stack[--top];
    while (tree.nodes[node].axis >= 0) {
      const KdNode& nd = tree.nodes[node];
      const T split = T(nd.split);
      const T lo = box.lo[nd.axis], hi = box.hi[nd.axis];
      const bool go_left = lo <= split, go_right = hi >= split;
      if (go_left && go_right) stack[top++] = nd.index;  // the build caps the depth well below the stack size
      node = go_left ? node + 1 : nd.index;
    }
    const KdNode& leaf = tree.nodes[node];
    if constexpr (kVisitStops<Visit>) {
      if (visit(tree.prims + leaf.index, leaf.count)) return;
    } else {
      visit(tree.prims + leaf.index, leaf.count);
    }
  }
}

}  // namespace settle::geo
