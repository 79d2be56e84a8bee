#pragma once
// The base algorithms for one query: first contact under a translation or a rotation, and the contact points.
// Written once over a Search policy: KdSearch walks the kd-trees (the fast path), BruteSearch offers every primitive
// (the reference). Both run the same primitives in the same order of ideas, so their answers agree exactly.
//
// Frames: m2f maps the moving mesh's frame into the fixed mesh's frame, f2m back. Features of the moving mesh are
// tested in the fixed frame, fixed vertices against moving faces in the moving frame.
#include "settle/geometry/mesh_view.h"
#include "settle/geometry/turn_clusters.h"

namespace settle::geo {

struct KdSearch {
  // a rotation walks the hierarchies: vertices and edges a cluster at a time (turn_clusters.h)
  static constexpr bool kHierarchies = true;
  template <class V>
  SETTLE_HD static bool ray(const KdTreeView& t, uint32_t, V3<double> o, V3<double> d, double limit, V&& visit) {
    return traverseRay(t, o, d, limit, visit);
  }
  template <class V>
  SETTLE_HD static bool arc(const KdTreeView& t, uint32_t, const Circle<double>& c, const ArcSpan& end,
                            const Box3<double>& box, V&& visit) {
    return traverseArc(t, c, end, box, visit);
  }
  template <class V>
  SETTLE_HD static void box(const KdTreeView& t, uint32_t, const Box3<double>& b, V&& visit) {
    queryBox(t, b, visit);
  }
};

/// Whether a Search policy asks for the rotation search over the hierarchies; policies without kHierarchies (brute
/// force, the reference, and wrappers offering only ray, arc and box) keep the per-feature search below, so the
/// reference shares none of the hierarchies' culls.
template <class...> struct VoidOf { using type = void; };
template <class S, class = void> struct UsesHierarchies { static constexpr bool value = false; };
template <class S> struct UsesHierarchies<S, typename VoidOf<decltype(S::kHierarchies)>::type> {
  static constexpr bool value = S::kHierarchies;
};

struct BruteSearch {
  template <class V>
  SETTLE_HD static bool ray(const KdTreeView&, uint32_t n, V3<double>, V3<double>, double limit, V&& visit) {
    for (uint32_t i = 0; i < n; ++i) visit(&i, 1u, 0.0, limit);
    return true;
  }
  template <class V>
  SETTLE_HD static bool arc(const KdTreeView&, uint32_t n, const Circle<double>&, const ArcSpan& end,
                            const Box3<double>&, V&& visit) {
    for (uint32_t i = 0; i < n; ++i) visit(&i, 1u, 0.0, end.limit);
    return true;
  }
  template <class V>
  SETTLE_HD static void box(const KdTreeView&, uint32_t n, const Box3<double>&, V&& visit) {
    for (uint32_t i = 0; i < n; ++i) {
      if constexpr (kVisitStops<V>) {
        if (visit(&i, 1u)) return;
      } else {
        visit(&i, 1u);
      }
    }
  }
};

/// Result of a first-contact search: the amount (distance or angle) and whether anything was hit before the limit.
struct FirstContact {
  double amount;
  bool hit;
};

/// The moving mesh's box in the fixed frame.
SETTLE_HD Box3<double> movingBoxInFixed(const MeshView& moving, const Rigid<double>& m2f) {
  Box3<double> b{m2f.apply(boxCorner(moving.bounds, 0)), m2f.apply(boxCorner(moving.bounds, 0))};
  for (int i = 1; i < 8; ++i) growBox(b, m2f.apply(boxCorner(moving.bounds, i)));
  return b;
}

/// The primitive that the last `...Within` query of a pass found, tried first by the next: a cluster's children sweep
/// about where it did, so the one that kept it mostly keeps them, without a search (on W0 two thirds of the clusters
/// tested are kept).
struct WithinHint {
  uint32_t prim = 0xffffffffu;
};

/// Whether any of a tree's count primitives meets(j) `region`: the hint's first, then a box query that stops at the
/// first one (and keeps it in the hint). Where the search policy walks hierarchies and bvh (over the same primitives)
/// has nodes, the query walks it instead of the kd-tree: its boxes hug their primitives, where the kd-tree's cells
/// reach past them, so a region that holds none is told sooner (W0 of `settle bench base`, the feature edges: 1.1%
/// fewer instructions in all; a hierarchy over the triangles as well saved 0.15% more, and was not kept).
template <class Search, class Meets>
SETTLE_HD bool anyWithin(const KdTreeView& tree, const BvhView& bvh, uint32_t count, const Box3<double>& region,
                         WithinHint* hint, Meets&& meets) {
  if (hint && hint->prim < count && meets(hint->prim)) return true;
  bool any = false;
  auto leaf = [&](const uint32_t* prims, uint32_t n) {
    for (uint32_t j = 0; j < n && !any; ++j) {
      any = meets(prims[j]);
      if (any && hint) hint->prim = prims[j];
    }
    return any;  // one is enough
  };
  if constexpr (UsesHierarchies<Search>::value) {
    if (bvh.node_count > 0) {
      walkClusters(
          bvh, [&] { return !any; }, [&](const BvhNode& n) { return boxesOverlap(n.box, region); }, leaf);
      return any;
    }
  }
  Search::box(tree, count, region, leaf);
  return any;
}

/// Whether any feature edge of `fixed` has its box within `region`: when none has, a whole edge pass is spared (a
/// placement's object mostly moves far from every rim of its area).
template <class Search>
SETTLE_HD bool fixedEdgesWithin(const MeshView& fixed, const Box3<double>& region, WithinHint* hint = nullptr) {
  return anyWithin<Search>(fixed.edge_tree, fixed.edge_bvh, fixed.edge_count, region, hint, [&](uint32_t j) {
    const EdgeSeg<double>& f = fixed.edges[j];
    return segmentBoxOverlaps(f.p, f.q, region);
  });
}

/// Calls each(i) for the features 0..count-1 of a mesh while go(): where the search policy walks the hierarchies and
/// the mesh has one (bvh), only for those in the clusters walk(leaf) keeps (it calls leaf(prims, n) for each); else
/// for every one, as brute force does.
template <class Search, class Go, class Walk, class Each>
SETTLE_HD void eachFeature(const BvhView& bvh, uint32_t count, Go&& go, Walk&& walk, Each&& each) {
  if constexpr (UsesHierarchies<Search>::value) {
    if (bvh.node_count > 0) {
      walk([&](const uint32_t* prims, uint32_t n) {
        for (uint32_t k = 0; k < n && go(); ++k) each(prims[k]);
      });
      return;
    }
  }
  for (uint32_t i = 0; i < count && go(); ++i) each(i);
}

/// Whether any triangle of `m` has its box within `region`.
template <class Search>
SETTLE_HD bool trianglesWithin(const MeshView& m, const Box3<double>& region, WithinHint* hint = nullptr) {
  return anyWithin<Search>(m.tri_tree, BvhView{}, m.tri_count, region, hint,
                           [&](uint32_t j) { return boxesOverlap(triangleBox(m, j), region); });
}

/// Translate the moving mesh along d (unit, world) until first contact; d_f and d_m are d in the fixed and moving
/// frames.
template <class Search>
SETTLE_HD FirstContact translateFirstContact(const MeshView& moving, const MeshView& fixed, const Rigid<double>& m2f,
                                             const Rigid<double>& f2m, V3<double> d_f, V3<double> d_m, double limit,
                                             double tol) {
  double best = limit;
  bool hit = false;
  // The region the moving mesh sweeps up to the best distance so far, in the fixed frame, grown by the tolerance:
  // every contact lies in it.
  const Box3<double> box_m = movingBoxInFixed(moving, m2f);
  auto sweptRegion = [&] {
    Box3<double> swept = box_m;
    const double reach = best < 1e300 ? best : 1e300;
    growBox(swept, box_m.lo + reach * d_f);
    growBox(swept, box_m.hi + reach * d_f);
    return inflated(swept, tol);
  };
  if (!boxesOverlap(sweptRegion(), fixed.tri_tree.bounds)) return {best, false};  // a link far from the object
  // Vertices of the moving mesh cast along d against the fixed triangles.
  for (uint32_t i = 0; i < moving.vertex_count && best > 0.0; ++i) {
    if (!vertexCanLead(moving, i, d_m)) continue;  // it moves into its own solid
    const V3<double> p = m2f.apply(moving.vertices[i]);
    auto visit = [&](const uint32_t* prims, uint32_t count, double, double) {
      for (uint32_t j = 0; j < count; ++j) {
        const double s = translateVertexTriangle(p, d_f, fixed.tris[prims[j]], tol, best);
        if (s >= 0.0 && (!hit || s < best)) best = s, hit = true;
      }
      return hit ? best : -1.0;
    };
    if (!Search::ray(fixed.tri_tree, fixed.tri_count, p, d_f, best, visit))
      BruteSearch::ray(fixed.tri_tree, fixed.tri_count, p, d_f, best, visit);
  }
  // Vertices of the fixed mesh that the moving mesh can sweep over, cast backwards against the moving triangles.
  if (best > 0.0) {
    const V3<double> back = -d_m;
    Search::box(fixed.vertex_tree, fixed.vertex_count, sweptRegion(), [&](const uint32_t* prims, uint32_t count) {
      for (uint32_t j = 0; j < count && best > 0.0; ++j) {
        if (!vertexCanLead(fixed, prims[j], -d_f)) continue;
        const V3<double> q = f2m.apply(fixed.vertices[prims[j]]);
        auto visit = [&](const uint32_t* tris, uint32_t n, double, double) {
          for (uint32_t k = 0; k < n; ++k) {
            const double s = translateVertexTriangle(q, back, moving.tris[tris[k]], tol, best);
            if (s >= 0.0 && (!hit || s < best)) best = s, hit = true;
          }
          return hit ? best : -1.0;
        };
        if (!Search::ray(moving.tri_tree, moving.tri_count, q, back, best, visit))
          BruteSearch::ray(moving.tri_tree, moving.tri_count, q, back, best, visit);
      }
    });
  }
  // Edge against edge: each moving feature edge's swept parallelogram, boxed, against the fixed feature edges; none
  // when no fixed feature edge lies in the whole mesh's swept region.
  const bool edges_near = best > 0.0 && moving.edge_count > 0 && fixedEdgesWithin<Search>(fixed, sweptRegion());
  for (uint32_t i = 0; i < moving.edge_count && best > 0.0 && edges_near; ++i) {
    const EdgeSeg<double>& em = moving.edges[i];
    const EdgeSeg<double> e{m2f.apply(em.p), m2f.apply(em.q), m2f.rotate(em.n), m2f.rotate(em.n1), m2f.rotate(em.n2)};
    if (!edgeCanLead(e, d_f, d_f)) continue;  // its faces look away from the motion
    // A sweep much longer than the edge, across the axes, has a box that is mostly empty: box it in pieces along d,
    // nearest first. A pair crossing at s has its crossing point in the piece holding s, so once the best lies
    // within a piece searched, no later piece can beat it.
    const double reach = best < 1e300 ? best : 1e300;
    const double len = norm(e.q - e.p);
    const int pieces = reach < 1e300 && reach > 2.0 * len ? (reach >= 8.0 * len ? 8 : 2) : 1;
    for (int k = 0; k < pieces && best > 0.0; ++k) {
      const double s0 = reach * k / pieces, s1 = k + 1 == pieces ? reach : reach * (k + 1) / pieces;
      if (s0 > best) break;
      Box3<double> swept{e.p + s0 * d_f, e.p + s0 * d_f};
      growBox(swept, e.q + s0 * d_f);
      growBox(swept, e.p + s1 * d_f);
      growBox(swept, e.q + s1 * d_f);
      swept = inflated(swept, tol);
      Search::box(fixed.edge_tree, fixed.edge_count, swept, [&](const uint32_t* prims, uint32_t count) {
        for (uint32_t j = 0; j < count; ++j) {
          const EdgeSeg<double>& f = fixed.edges[prims[j]];
          if (!segmentBoxOverlaps(f.p, f.q, swept) || !edgeCanLead(f, -d_f, -d_f)) continue;
          const double s = translateEdgeEdge(e, d_f, f, tol, best);
          if (s >= 0.0 && (!hit || s < best)) best = s, hit = true;
        }
      });
      if (hit && best <= s1) break;
    }
  }
  return {best, hit};
}

/// The first contact of a rotation about the axis through c along a (unit) at an angle in [from, limit], given none
/// before from (see rotateFirstContact); c_f, a_f in the fixed frame, c_m, a_m in the moving frame.
template <class Search>
SETTLE_HD FirstContact rotateWithin(const MeshView& moving, const MeshView& fixed, const Rigid<double>& m2f,
                                    const Rigid<double>& f2m, V3<double> c_f, V3<double> a_f, V3<double> c_m,
                                    V3<double> a_m, double from, double limit, double tol) {
  double best = limit;
  bool hit = false;
  // Vertex circles of the moving mesh against the fixed triangles; the arcs share their ends' cos and sin.
  ArcSpan end = arcSpan(from, best);
  // The region the moving mesh sweeps up to the best angle so far, in the fixed frame (the arcs of its box's corners
  // hold it: a rotation is linear, so a point of the box stays a convex combination of the turned corners), grown by
  // the tolerance: every contact lies in it.
  const Box3<double> box_m = movingBoxInFixed(moving, m2f);
  Box3<double> region_now;
  double region_for = -1.0;  // the best angle region_now was computed for: the passes ask again while it holds
  auto sweptRegion = [&] {
    if (region_for == best) return region_now;
    followLimit(end, best);
    Box3<double> swept = arcBox(circleOf(boxCorner(box_m, 0), c_f, a_f), end);
    for (int k = 1; k < 8; ++k) growBox(swept, arcBox(circleOf(boxCorner(box_m, k), c_f, a_f), end));
    region_for = best;
    region_now = inflated(swept, tol);
    // over the hierarchies, within the swept box of the vertices' root ball too, which holds the mesh as well
    if constexpr (UsesHierarchies<Search>::value) {
      if (moving.vertex_bvh.node_count > 0) {
        const BvhNode& root = moving.vertex_bvh.nodes[0];
        const Box3<double> b =
            inflated(arcBox(circleOf(m2f.apply(root.centre), c_f, a_f), end), root.radius + tol);
        region_now = {{maxT(region_now.lo.x, b.lo.x), maxT(region_now.lo.y, b.lo.y), maxT(region_now.lo.z, b.lo.z)},
                      {minT(region_now.hi.x, b.hi.x), minT(region_now.hi.y, b.hi.y), minT(region_now.hi.z, b.hi.z)}};
      }
    }
    return region_now;
  };
  if (!boxesOverlap(sweptRegion(), fixed.tri_tree.bounds)) return {best, false};  // a link far from the object
  // Point p of one mesh on its circle about (c, a), in the frame of `other`, against other's triangles.
  auto turnPoint = [&](V3<double> p, V3<double> c, V3<double> a, const MeshView& other) {
    const Circle<double> circle = circleOf(p, c, a);
    const double r2 = norm2(circle.u);
    followLimit(end, best);
    // the sector of angles a crossing must lie in, [0, best as the traversal starts]: a crossing past it is not
    // tested for being inside its triangle (about half of them, the circle's other crossing of the plane); its cos and
    // sin derived here cost less than carried in every ArcSpan (W0: 0.8% more instructions that way)
    const double sector = end.limit, sector_cos = end.cos_f * end.cos_d - end.sin_f * end.sin_d,
                 sector_sin = end.sin_f * end.cos_d + end.cos_f * end.sin_d;
    const Box3<double> arc_box = arcBox(circle, end);
    // a kd leaf's triangles reach past its cell: on W0 73% of those the arcs visit lie off the arc's box (no triangle
    // is wider than the tree's bounds)
    const Box3<double> reach = triangleReach(arc_box, tol, other.tri_tree.bounds.hi - other.tri_tree.bounds.lo);
    auto visit = [&](const uint32_t* prims, uint32_t count, double, double) {
      for (uint32_t j = 0; j < count; ++j) {
        if constexpr (UsesHierarchies<Search>::value)
          if (!boxesOverlap(triangleBox(other, prims[j]), reach)) continue;
        const double ang =
            rotateCircleTriangle(circle, r2, p, other.tris[prims[j]], tol, best, sector_cos, sector_sin, sector);
        if (ang >= 0.0 && (!hit || ang < best)) best = ang, hit = true;
      }
      return hit ? best : -1.0;
    };
    if (!Search::arc(other.tri_tree, other.tri_count, circle, end, arc_box, visit))
      BruteSearch::arc(other.tri_tree, other.tri_count, circle, end, arc_box, visit);
  };
  // whether moving vertex i can lead: not when it turns into its own solid
  auto canLead = [&](uint32_t i) { return vertexCanLead(moving, i, cross(a_m, moving.vertices[i] - c_m)); };
  auto turnVertex = [&](uint32_t i) {
    if (canLead(i)) turnPoint(m2f.apply(moving.vertices[i]), c_f, a_f, fixed);
  };
  // A cluster of moving vertices (moving.vertex_bvh) whose swept ball meets no fixed triangle's box is dropped at
  // once: on W0 of `settle bench base` 33 vertex arcs a query are searched where 339 were (tests/bench/RESULTS.md).
  auto searching = [&] { return best > 0.0; };
  WithinHint hint_mv, hint_fv, hint_e;
  eachFeature<Search>(
      moving.vertex_bvh, moving.vertex_count, searching,
      [&](auto&& leaf) {
        turnClusters(
            moving.vertex_bvh, m2f, c_f, a_f, tol, end, best,
            // a leaf of one vertex (the hierarchy's leaves mostly hold one) is first asked its cone: a third of those
            // in `bench grasp`'s finger closing turn into their own solid
            [&](const BvhNode& n, V3<double>, double) {
              return n.count != 1 || canLead(moving.vertex_bvh.prims[n.index]);
            },
            [&](const BvhNode&, const SweptBall& b) { return trianglesWithin<Search>(fixed, b.swept, &hint_mv); },
            leaf);
      },
      turnVertex);
  // Fixed vertices on circles the other way round, against the moving triangles, seen from the moving mesh: only
  // those in the moving mesh's swept region can meet it. A cluster of them (fixed.vertex_bvh) is dropped at once when
  // its ball never shares a height along the axis and a distance from it with the moving mesh (the turn keeps both;
  // most of a bin's vertices fail so), or sweeps past every moving triangle's box. These tests come before the
  // cluster's arc box, which they do not need, and a leaf of one vertex is asked the vertex's own tests too.
  const V3<double> back = -a_m;
  const Box3<double> region = sweptRegion();
  // whether fixed vertex j can meet the moving mesh: in its swept region, and not turning into its own solid (its
  // turn seen from the moving mesh is -(a x r))
  auto fixedCanLead = [&](uint32_t j) {
    const V3<double> qf = fixed.vertices[j];
    return boxHolds(region, qf) && vertexCanLead(fixed, j, cross(qf - c_f, a_f));
  };
  auto turnFixedVertex = [&](uint32_t j) {
    if (fixedCanLead(j)) turnPoint(f2m.apply(fixed.vertices[j]), c_m, back, moving);
  };
  const CylinderSpan span_m = boxSpan(c_m, back, moving.bounds, tol);
  eachFeature<Search>(
      fixed.vertex_bvh, fixed.vertex_count, searching,
      [&](auto&& leaf) {
        turnClusters(
            fixed.vertex_bvh, f2m, c_m, back, tol, end, best,
            [&](const BvhNode& n, V3<double> centre, double radius) {
              if (!boxesOverlap(n.box, region)) return false;
              const V3<double> d = centre - c_m;
              const double h = dot(d, back), r = norm(d - h * back);
              if (h + radius < span_m.h_lo || h - radius > span_m.h_hi || r + radius < span_m.r_lo ||
                  r - radius > span_m.r_hi)
                return false;
              return n.count != 1 || fixedCanLead(fixed.vertex_bvh.prims[n.index]);
            },
            [&](const BvhNode&, const SweptBall& b) { return trianglesWithin<Search>(moving, b.swept, &hint_fv); },
            leaf);
      },
      turnFixedVertex);
  // Edge against edge: each moving feature edge sweeps a surface of revolution, boxed by its end circles. None when no
  // fixed feature edge lies in the whole mesh's swept region.
  const bool edges_near = best > 0.0 && moving.edge_count > 0 && fixedEdgesWithin<Search>(fixed, sweptRegion());
  auto turnEdge = [&](uint32_t i) {
    const EdgeSeg<double>& em = moving.edges[i];
    // faces away from the turn (the velocities are the same in either frame, so no transform is needed to tell)
    if (!edgeCanLead(em, cross(a_m, em.p - c_m), cross(a_m, em.q - c_m))) return;
    followLimit(end, best);
    // the face normals n1, n2 are not carried: rotateEdgeEdge reads only the edge's outward direction n
    const EdgeSeg<double> e{m2f.apply(em.p), m2f.apply(em.q), m2f.rotate(em.n)};
    const CylinderSpan span = cylinderSpan(e.p, e.q, c_f, a_f);
    Box3<double> swept = arcBox(circleOf(e.p, c_f, a_f), end);
    growBox(swept, arcBox(circleOf(e.q, c_f, a_f), end));
    swept = inflated(swept, tol);
    auto candidates = [&](const uint32_t* prims, uint32_t count) {
      for (uint32_t j = 0; j < count; ++j) {
        const EdgeSeg<double>& f = fixed.edges[prims[j]];
        if (!segmentBoxOverlaps(f.p, f.q, swept)) continue;  // a leaf's box holds several edges
        if (!edgeCanLead(f, -cross(a_f, f.p - c_f), -cross(a_f, f.q - c_f))) continue;
        if (!spanReaches(span, f.p, f.q, c_f, a_f, tol)) continue;  // never at the same radius and height
        const double ang = rotateEdgeEdge(e, c_f, a_f, f, tol, best);
        if (ang >= 0.0 && (!hit || ang < best)) best = ang, hit = true;
      }
    };
    // The fixed edges from their hierarchy, whose boxes hug them, not from the kd-tree, whose cells reach past them
    // (`settle bench grasp`'s finger closing: 6.5% fewer instructions in all, W0 of `bench base` 1%). Written out
    // here, not in a helper: GCC inlined the helper less, and W0 took 0.7% more.
    if constexpr (UsesHierarchies<Search>::value) {
      if (fixed.edge_bvh.node_count > 0) {
        walkClusters(
            fixed.edge_bvh, [&] { return best > 0.0; }, [&](const BvhNode& n) { return boxesOverlap(n.box, swept); },
            candidates);
        return;
      }
    }
    Search::box(fixed.edge_tree, fixed.edge_count, swept, candidates);
  };
  // The moving edges a cluster at a time (moving.edge_bvh), as the vertices: a cluster whose swept ball holds no fixed
  // feature edge is dropped with one lookup (on W0, 42 edges a query are turned where 601 were).
  if (edges_near)
    eachFeature<Search>(
        moving.edge_bvh, moving.edge_count, searching,
        [&](auto&& leaf) {
          turnClusters(
              moving.edge_bvh, m2f, c_f, a_f, tol, end, best,
              [&](const BvhNode&, const SweptBall& b) { return fixedEdgesWithin<Search>(fixed, b.swept, &hint_e); },
              leaf);
        },
        turnEdge);
  return {best, hit};
}

/// The rotation search's first window of angles: where the moving mesh's box turns its farthest point by this share of
/// its size (arc length); each window after it is kWindowGrowth times as wide.
constexpr double kFirstWindowReach = 0.5;
constexpr double kWindowGrowth = 2.0;

/// Rotate the moving mesh about the axis through c along a (unit) until first contact; c_f, a_f in the fixed frame,
/// c_m, a_m in the moving frame. Over the hierarchies the angles go a window at a time, each twice the last, and every
/// pass searches one window before any searches the next: a pass then never searches far past a contact that a later
/// pass finds early (an edge's, say), and a window's swept boxes are those of its own angles, not of all before it.
/// On W0 this took 1.7x fewer instructions than one window, more than knowing the answer in advance saves
/// (tests/bench/RESULTS.md). from: the caller knows of no contact before this angle (an earlier search up to it found
/// none), so the windows start there; the answer is the same. Brute force, the reference, searches all angles at once.
template <class Search>
SETTLE_HD FirstContact rotateFirstContact(const MeshView& moving, const MeshView& fixed, const Rigid<double>& m2f,
                                          const Rigid<double>& f2m, V3<double> c_f, V3<double> a_f, V3<double> c_m,
                                          V3<double> a_m, double limit, double tol, double from = 0.0) {
  if constexpr (UsesHierarchies<Search>::value) {
    const double reach = boxSpan(c_m, a_m, moving.bounds, 0.0).r_hi;
    // at most 7 windows (an axis far from the mesh would make many small ones)
    const double first = maxT(kFirstWindowReach * norm(moving.bounds.hi - moving.bounds.lo) / maxT(reach, 1e-300),
                              limit / 64.0);
    from = from > 0.0 && from < limit ? from : 0.0;
    if (first > 0.0 && limit > from + first) {
      for (double to = from + first;; to = minT(limit, kWindowGrowth * to)) {
        const FirstContact r = rotateWithin<Search>(moving, fixed, m2f, f2m, c_f, a_f, c_m, a_m, from, to, tol);
        if (r.hit || !(to < limit)) return r;
        from = to;
      }
    }
    return rotateWithin<Search>(moving, fixed, m2f, f2m, c_f, a_f, c_m, a_m, from, limit, tol);
  }
  return rotateWithin<Search>(moving, fixed, m2f, f2m, c_f, a_f, c_m, a_m, 0.0, limit, tol);
}

/// One contact found by contactPairs, in the fixed frame (kind: 0 vertex-face, 1 face-vertex, 2 edge-edge).
struct RawContact {
  V3<double> point, normal;
  int kind;
  uint32_t moving_feature, fixed_feature;
};

/// Every feature pair within tol: emit(RawContact) for each (a pair may come more than once from the kd-trees).
/// The search boxes carry tol themselves, so tol may exceed the tolerance the trees were built with.
template <class Search, class Emit>
SETTLE_HD void contactPairs(const MeshView& moving, const MeshView& fixed, const Rigid<double>& m2f,
                            const Rigid<double>& f2m, double tol, Emit&& emit) {
  const double tol2 = tol * tol;
  // A cluster of moving features (vertex_bvh, edge_bvh) whose ball, grown by tol, holds no fixed triangle's (feature
  // edge's) box is dropped at once: a resting object's features are mostly far from the area.
  auto near = [&](const BvhNode& n, auto&& within) {
    V3<double> centre;
    double radius;
    clusterBall(n, m2f, centre, radius);
    return within(inflated(Box3<double>{centre, centre}, radius + tol));
  };
  auto always = [] { return true; };
  WithinHint hint_v, hint_e;
  auto contactVertex = [&](uint32_t i) {
    const V3<double> p = m2f.apply(moving.vertices[i]);
    Search::box(fixed.tri_tree, fixed.tri_count, inflated(Box3<double>{p, p}, tol), [&](const uint32_t* prims, uint32_t count) {
      for (uint32_t j = 0; j < count; ++j) {
        const Tri<double>& t = fixed.tris[prims[j]];
        if (norm2(closestOnTriangle(p, t) - p) <= tol2) emit(RawContact{p, t.n, 0, i, prims[j]});
      }
    });
  };
  eachFeature<Search>(
      moving.vertex_bvh, moving.vertex_count, always,
      [&](auto&& leaf) {
        walkClusters(
            moving.vertex_bvh, always,
            [&](const BvhNode& n) {
              return near(n, [&](const Box3<double>& b) { return trianglesWithin<Search>(fixed, b, &hint_v); });
            },
            leaf);
      },
      contactVertex);
  const Box3<double> box_f = inflated(movingBoxInFixed(moving, m2f), tol);
  Search::box(fixed.vertex_tree, fixed.vertex_count, box_f, [&](const uint32_t* prims, uint32_t count) {
    for (uint32_t j = 0; j < count; ++j) {
      const V3<double> qf = fixed.vertices[prims[j]];
      const V3<double> q = f2m.apply(qf);
      Search::box(moving.tri_tree, moving.tri_count, inflated(Box3<double>{q, q}, tol), [&](const uint32_t* tris, uint32_t n) {
        for (uint32_t k = 0; k < n; ++k) {
          const Tri<double>& t = moving.tris[tris[k]];
          if (norm2(closestOnTriangle(q, t) - q) <= tol2) emit(RawContact{qf, -m2f.rotate(t.n), 1, tris[k], prims[j]});
        }
      });
    }
  });
  // Most contact computations of a placement find the object resting away from every feature edge of the area (a
  // bin's rims): one lookup of the whole moving box then spares one per moving edge.
  const bool edges_near = fixedEdgesWithin<Search>(fixed, box_f);
  auto contactEdge = [&](uint32_t i) {
    const EdgeSeg<double>& em = moving.edges[i];
    const V3<double> ep = m2f.apply(em.p), eq = m2f.apply(em.q);  // the face normals only for a contact found
    Box3<double> box{ep, ep};
    growBox(box, eq);
    Search::box(fixed.edge_tree, fixed.edge_count, inflated(box, tol), [&](const uint32_t* prims, uint32_t count) {
      for (uint32_t j = 0; j < count; ++j) {
        const EdgeSeg<double>& f = fixed.edges[prims[j]];
        const V3<double> e1 = eq - ep, e2 = f.q - f.p;
        const V3<double> n = cross(e1, e2);
        const double l1 = norm(e1), l2 = norm(e2);
        if (!(norm(n) > 1e-12 * l1 * l2)) continue;  // parallel: vertex contacts cover it
        double s, t;
        closestSegmentSegment(ep, eq, f.p, f.q, s, t);
        // Ends of either edge are vertex contacts, reported as such.
        if (s * l1 <= tol || (1.0 - s) * l1 <= tol || t * l2 <= tol || (1.0 - t) * l2 <= tol) continue;
        const V3<double> x = ep + s * e1, y = f.p + t * e2;
        if (norm2(x - y) > tol2) continue;
        const EdgeSeg<double> e{ep, eq, m2f.rotate(em.n), m2f.rotate(em.n1), m2f.rotate(em.n2)};
        emit(RawContact{0.5 * (x + y), edgeContactNormal(n, e, f, dot(x - y, n)), 2, i, prims[j]});
      }
    });
  };
  if (edges_near)
    eachFeature<Search>(
        moving.edge_bvh, moving.edge_count, always,
        [&](auto&& leaf) {
          walkClusters(
              moving.edge_bvh, always,
              [&](const BvhNode& n) {
                return near(n, [&](const Box3<double>& b) { return fixedEdgesWithin<Search>(fixed, b, &hint_e); });
              },
              leaf);
        },
        contactEdge);
}

}  // namespace settle::geo
