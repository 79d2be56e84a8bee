#pragma once
// Builds the flat kd-tree (geometry/kdtree_view.h) over primitive boxes, with a binned surface-area heuristic.
#include <span>
#include <vector>

#include "settle/geometry/bvh_view.h"
#include "settle/geometry/kdtree_view.h"

namespace settle {

class KdTree {
 public:
  /// boxes  #P primitive boxes (triangles, edges or points) in the mesh's frame, inflated by `inflate` before use.
  static KdTree build(std::span<const geo::Box3<double>> boxes, double inflate, int leaf_size = 6);

  geo::KdTreeView view() const;
  size_t nodeCount() const { return nodes_.size(); }
  size_t slotCount() const { return prims_.size(); }
  int depth() const { return depth_; }

 private:
  std::vector<geo::KdNode> nodes_;
  std::vector<uint32_t> prims_;
  geo::Box3<double> bounds_{};
  uint32_t prim_count_ = 0;
  int depth_ = 0;
};

}  // namespace settle

namespace settle {

/// Builds the flat bounding-volume hierarchy (geometry/bvh_view.h) of the rotation search over primitive boxes:
/// binned SAH over the boxes' centres, each primitive in one leaf of at most geo::kBvhMaxLeaf. Kept beside the kd-tree
/// builder, the other hierarchy over the same boxes.
class Bvh {
 public:
  /// ends: empty, or each primitive's two ends (ends[2 i], ends[2 i + 1]; an edge's), which its clusters' balls need
  /// hold rather than all of its box.
  static Bvh build(std::span<const geo::Box3<double>> boxes, double inflate,
                   std::span<const geo::V3<double>> ends = {});

  geo::BvhView view() const;
  size_t nodeCount() const { return nodes_.size(); }
  int depth() const { return depth_; }

 private:
  std::vector<geo::BvhNode> nodes_;
  std::vector<uint32_t> prims_;
  int depth_ = 0;
};

}  // namespace settle
