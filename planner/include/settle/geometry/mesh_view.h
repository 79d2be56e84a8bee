#pragma once
// A mesh as the base algorithms read it: flat arrays in the mesh's own frame, and three kd-trees over them.
#include "settle/geometry/kdtree_view.h"

namespace settle::geo {

struct MeshView {
  const V3<double>* vertices = nullptr;
  const Tri<double>* tris = nullptr;       // corners and outward normal, per triangle
  const EdgeSeg<double>* edges = nullptr;  // feature edges only (see MeshEdge::feature)
  uint32_t vertex_count = 0, tri_count = 0, edge_count = 0;
  KdTreeView tri_tree, edge_tree, vertex_tree;
  Box3<double> bounds;  // of the vertices
};

/// The box of the points c.at(t), t in [0, limit].
template <class T>
SETTLE_HD Box3<T> arcBox(const Circle<T>& c, T limit) {
  Box3<T> b{c.at(T(0)), c.at(T(0))};
  T lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
  auto include = [&](V3<T> p) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = minT(lo[k], p[k]);
      hi[k] = maxT(hi[k], p[k]);
    }
  };
  include(c.at(limit));
  for (int k = 0; k < 3; ++k) {
    const T t0 = std::atan2(c.w[k], c.u[k]);  // where coordinate k is extreme
    for (int j = 0; j < 2; ++j) {
      const T t = wrapAngle(t0 + T(j) * kPi<T>());
      if (t <= limit) include(c.at(t));
    }
  }
  return {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
}

}  // namespace settle::geo
