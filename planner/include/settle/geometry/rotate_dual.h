#pragma once
// Rotation search by dual traversal (dual_tree.h): vertices of one mesh turning about an axis against the triangles of
// the other, both clustered in bounding-volume hierarchies, whole clusters dropped at once by their heights, distances
// and angles about the axis.
//
// Where it is used, and why (measured on W0 of `settle bench base`, tests/bench/RESULTS.md): for the fixed mesh's
// vertices against the moving triangles. Most fixed vertices lie at heights and distances from the axis that the
// moving mesh never has, and the dual traversal drops them in ~80 node pairs with ~7 pair tests a query, where the
// per-arc search boxed 69 of them and made 2,500 pair tests (a quarter of the rotation time). For the moving vertices
// against the fixed triangles it was measured slower than the restart traversal of each arc (1.7 ms against 0.8 ms a
// query on a loaded machine): the pair tests that remain (~5,500, a quarter of them against the bin's four big floor
// triangles, which every circle that reaches the floor must test) are as many either way, and the node pairs cost more
// than the restarts. A dual traversal of the feature edges was slower still (2.4 ms against 0.6 ms): the arc boxes of
// the per-edge search, shrunk to the best angle so far, cull better than angle intervals about the axis.
//
// Exactness: a pair's contact point (a rotated vertex on the triangle) lies in the triangle's tol-inflated box
// (insideTriangle keeps to the box, give or take 1e-9 relative), and a start contact within tol more. The nodes hold
// those boxes and the bounds grow them by tol again, so a culled pair of nodes holds no pair the primitive would
// accept: the answer is brute force's (rotate_dual_test and the property test hold them equal). The pair tests run in
// the same arithmetic as the brute-force path (queries.h), so each pair gives the same angle.
#include "settle/geometry/dual_tree.h"
#include "settle/geometry/mesh_view.h"

namespace settle::geo {

/// Whether the vertices of `turning` and the triangles of `still` carry the hierarchies the dual search walks (a view
/// made without them falls back to the per-arc kd-tree search).
SETTLE_HD bool canRotateDual(const MeshView& turning, const MeshView& still) {
  return (turning.vertex_count == 0 || turning.vertex_bvh.node_count > 0) &&
         (still.tri_count == 0 || still.tri_bvh.node_count > 0);
}

/// Vertices of `turning` (carried by `xf` into the frame of `still`, turning about (c, a) there) against the
/// triangles of `still`; only those in `region` (turning's frame) can meet them. Lowers best, sets hit.
SETTLE_HD void rotateVerticesDual(const MeshView& turning, const MeshView& still, const Rigid<double>& xf,
                                  V3<double> c, V3<double> a, const Box3<double>& region, double tol, double& best,
                                  bool& hit) {
  if (turning.vertex_count == 0 || still.tri_count == 0) return;
  const CylFrame f = cylFrame(c, a, xf);
  dualTraverse(turning.vertex_bvh, still.tri_bvh, f, tol, region, best,
               [&](const uint32_t* verts, uint32_t nv, const CylBound&, const uint32_t* tris, uint32_t nt,
                   const CylBound& bt) {
                 for (uint32_t i = 0; i < nv && best > 0.0; ++i) {
                   const V3<double> p = xf.apply(turning.vertices[verts[i]]);
                   if (!vertexCanLead(turning, verts[i], xf.rotateInverse(cross(a, p - c)))) continue;
                   // This vertex's height, distance and angle against the static leaf's.
                   const CylBound bp = cylBoundOfPoint(f, p);
                   if (!cylOverlap(bp, bt) || cylLeastTurn(bp, bt) > best) continue;
                   const Circle<double> k = circleOf(p, c, a);
                   const double r2 = norm2(k.u);
                   for (uint32_t j = 0; j < nt; ++j) {
                     const double ang = rotateCircleTriangle(k, r2, p, still.tris[tris[j]], tol, best);
                     if (ang >= 0.0 && (!hit || ang < best)) best = ang, hit = true;
                   }
                 }
               });
}

}  // namespace settle::geo
