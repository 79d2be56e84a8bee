#include "settle/kdtree.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace settle {
namespace {

using Box = geo::Box3<double>;

double area(const Box& b) {
  const double x = b.hi.x - b.lo.x, y = b.hi.y - b.lo.y, z = b.hi.z - b.lo.z;
  return 2.0 * (x * y + y * z + z * x);
}
double lo(const Box& b, int k) { return b.lo[k]; }
double hi(const Box& b, int k) { return b.hi[k]; }
void setLo(Box& b, int k, double v) { (k == 0 ? b.lo.x : k == 1 ? b.lo.y : b.lo.z) = v; }
void setHi(Box& b, int k, double v) { (k == 0 ? b.hi.x : k == 1 ? b.hi.y : b.hi.z) = v; }

constexpr int kBins = 16;
constexpr double kTraversalCost = 1.0;
constexpr double kIntersectCost = 0.5;

struct Builder {
  std::span<const Box> boxes;
  int leaf_size;
  std::vector<geo::KdNode>& nodes;
  std::vector<uint32_t>& slots;
  int max_depth_seen = 0;

  void build(std::vector<uint32_t>& ids, const Box& cell, int depth) {
    max_depth_seen = std::max(max_depth_seen, depth);
    const uint32_t self = static_cast<uint32_t>(nodes.size());
    nodes.push_back({});
    int axis = -1;
    double split = 0;
    if (static_cast<int>(ids.size()) > leaf_size && depth < geo::kMaxKdDepth) chooseSplit(ids, cell, axis, split);
    if (axis < 0) {
      nodes[self] = {0.0, -1, static_cast<uint32_t>(slots.size()), static_cast<uint32_t>(ids.size())};
      slots.insert(slots.end(), ids.begin(), ids.end());
      return;
    }
    std::vector<uint32_t> left, right;
    for (uint32_t id : ids) {
      if (lo(boxes[id], axis) <= split) left.push_back(id);
      if (hi(boxes[id], axis) >= split) right.push_back(id);
    }
    ids.clear();
    ids.shrink_to_fit();
    Box lcell = cell, rcell = cell;
    setHi(lcell, axis, split);
    setLo(rcell, axis, split);
    build(left, lcell, depth + 1);
    const uint32_t right_index = static_cast<uint32_t>(nodes.size());
    build(right, rcell, depth + 1);
    nodes[self] = {split, axis, right_index, 0};
  }

  // Binned SAH over the cell; axis stays -1 when a leaf is cheaper.
  void chooseSplit(const std::vector<uint32_t>& ids, const Box& cell, int& axis, double& split) const {
    const double n = static_cast<double>(ids.size());
    const double parent_area = area(cell);
    double best_cost = kIntersectCost * n;
    for (int k = 0; k < 3; ++k) {
      const double a = lo(cell, k), b = hi(cell, k);
      if (!(b > a)) continue;
      std::array<int, kBins> starts{}, ends{};
      for (uint32_t id : ids) {
        const double l = (lo(boxes[id], k) - a) / (b - a) * kBins, h = (hi(boxes[id], k) - a) / (b - a) * kBins;
        starts[std::clamp(static_cast<int>(l), 0, kBins - 1)]++;
        ends[std::clamp(static_cast<int>(h), 0, kBins - 1)]++;
      }
      // Candidate plane i sits at the start of bin i; left holds boxes starting before it, right those ending after.
      int left_count = 0, ended = 0;
      for (int i = 1; i < kBins; ++i) {
        left_count += starts[i - 1];
        ended += ends[i - 1];
        const int right_count = static_cast<int>(ids.size()) - ended;
        const double s = a + (b - a) * i / kBins;
        Box lb = cell, rb = cell;
        setHi(lb, k, s);
        setLo(rb, k, s);
        const double cost = kTraversalCost + kIntersectCost * (area(lb) * left_count + area(rb) * right_count) / parent_area;
        if (cost < best_cost && left_count < n && right_count < n) {
          best_cost = cost;
          axis = k;
          split = s;
        }
      }
    }
  }
};

}  // namespace

KdTree KdTree::build(std::span<const geo::Box3<double>> boxes, double inflate, int leaf_size) {
  KdTree tree;
  tree.prim_count_ = static_cast<uint32_t>(boxes.size());
  if (boxes.empty()) return tree;
  std::vector<Box> grown(boxes.size());
  Box bounds = geo::inflated(boxes[0], inflate);
  for (size_t i = 0; i < boxes.size(); ++i) {
    grown[i] = geo::inflated(boxes[i], inflate);
    geo::growBox(bounds, grown[i]);
  }
  std::vector<uint32_t> ids(boxes.size());
  for (uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
  Builder builder{grown, leaf_size, tree.nodes_, tree.prims_};
  builder.build(ids, bounds, 0);
  tree.bounds_ = bounds;
  tree.depth_ = builder.max_depth_seen;
  return tree;
}

geo::KdTreeView KdTree::view() const {
  geo::KdTreeView v;
  v.nodes = nodes_.data();
  v.prims = prims_.data();
  v.bounds = bounds_;
  v.node_count = static_cast<uint32_t>(nodes_.size());
  v.prim_count = prim_count_;
  return v;
}

}  // namespace settle

// ---- bounding-volume hierarchy ----------------------------------------------------------------------------------

namespace settle {
namespace {

struct BvhBuilder {
  std::span<const geo::Box3<double>> boxes;  // inflated
  std::vector<geo::V3<double>> centres;
  // the points whose inflated boxes the clusters' balls hold: a primitive's box corners, or where given its ends (an
  // edge's two), which hold all of it; inflate, the boxes' inflation
  std::span<const geo::V3<double>> ends;
  double inflate = 0.0;
  std::vector<geo::BvhNode>& nodes;
  std::vector<uint32_t>& prims;
  int max_depth_seen = 0;

  static constexpr int kBvhBins = 12;
  static constexpr int kSahDepth = 32;  // below this only median splits, so the depth stays bounded
  // A primitive's cost in a leaf against one node test (the surface-area heuristic's ratio). Below 1 the leaves grow:
  // the rotation search's cluster tests cost about as much as turning a leaf's vertices there (callgrind, W0 of
  // `settle bench base`: 1.1% fewer instructions at 0.7 than at 1, finger closing of `bench grasp` the same; 2 was
  // 2.8% more; 0.5 cost finger closing 2.7% more).
  static constexpr double kPrimitiveCost = 0.7;

  // ids[begin, end) become the subtree at nodes.size().
  void build(std::vector<uint32_t>& ids, size_t begin, size_t end, int depth) {
    max_depth_seen = std::max(max_depth_seen, depth);
    const uint32_t self = static_cast<uint32_t>(nodes.size());
    nodes.push_back({});
    Box box = boxes[ids[begin]];
    Box cbox{centres[ids[begin]], centres[ids[begin]]};
    for (size_t i = begin; i < end; ++i) {
      geo::growBox(box, boxes[ids[i]]);
      geo::growBox(cbox, centres[ids[i]]);
    }
    const size_t n = end - begin;
    geo::V3<double> centre;
    double radius;
    ball(ids, begin, end, box, centre, radius);
    size_t mid = begin;
    if (n > 1) mid = chooseSplit(ids, begin, end, box, cbox, depth);
    if (mid == begin) {
      nodes[self] = {box, static_cast<uint32_t>(prims.size()), static_cast<uint32_t>(n), centre, radius};
      prims.insert(prims.end(), ids.begin() + static_cast<std::ptrdiff_t>(begin),
                   ids.begin() + static_cast<std::ptrdiff_t>(end));
      return;
    }
    build(ids, begin, mid, depth + 1);
    const uint32_t right = static_cast<uint32_t>(nodes.size());
    build(ids, mid, end, depth + 1);
    nodes[self] = {box, right, 0, centre, radius};
  }

  // The least radius about c of a ball holding the balls around ids[begin, end)'s boxes (each about its centre, of
  // its half-diagonal) or, where ends are given, around its ends (of the inflation's half-diagonal): the margin a
  // leaf of one vertex had as its box's half-diagonal, which the searches' slacks rely on.
  double ballRadius(const std::vector<uint32_t>& ids, size_t begin, size_t end, geo::V3<double> c) const {
    const double end_radius = std::sqrt(3.0) * inflate;
    double r = 0.0;
    for (size_t i = begin; i < end; ++i) {
      if (ends.empty()) {
        const Box& b = boxes[ids[i]];
        r = std::max(r, geo::norm(centres[ids[i]] - c) + 0.5 * geo::norm(b.hi - b.lo));
      } else {
        for (size_t k = 0; k < 2; ++k) r = std::max(r, geo::norm(ends[2 * ids[i] + k] - c) + end_radius);
      }
    }
    return r;
  }

  // The cluster's ball: about a centre near the least ball's (Badoiu and Clarkson's steps toward the farthest box
  // centre or end, from the box's centre), or about the box's centre where that ends no better, and then no wider
  // than the box's own ball (its half-diagonal, the bound before).
  void ball(const std::vector<uint32_t>& ids, size_t begin, size_t end, const Box& box, geo::V3<double>& centre,
            double& radius) const {
    const geo::V3<double> start = 0.5 * (box.lo + box.hi);
    geo::V3<double> c = start;
    // a large cluster's steps look at every stride-th primitive only (its radius below holds them all): the steps over
    // all of them made building the dish rack's hierarchies 2.2x slower
    const size_t stride = (end - begin + kBallSample - 1) / kBallSample;
    for (int step = 1; step <= kBallSteps && end - begin > 1; ++step) {
      geo::V3<double> far = c;
      double d2 = -1.0;
      auto farther = [&](geo::V3<double> p) {
        const double d = geo::norm2(p - c);
        if (d > d2) d2 = d, far = p;
      };
      for (size_t i = begin; i < end; i += stride) {
        if (ends.empty()) {
          farther(centres[ids[i]]);
        } else {
          farther(ends[2 * ids[i]]);
          farther(ends[2 * ids[i] + 1]);
        }
      }
      c = c + (1.0 / (step + 1)) * (far - c);
    }
    const double r_start = std::min(ballRadius(ids, begin, end, start), 0.5 * geo::norm(box.hi - box.lo));
    const double r = ballRadius(ids, begin, end, c);
    centre = r < r_start ? c : start;
    radius = r < r_start ? r : r_start;
  }
  static constexpr int kBallSteps = 32;
  static constexpr size_t kBallSample = 256;

  // Partitions ids and returns the split point, or begin for a leaf.
  size_t chooseSplit(std::vector<uint32_t>& ids, size_t begin, size_t end, const Box& box, const Box& cbox,
                     int depth) {
    const size_t n = end - begin;
    int best_axis = -1;
    int best_bin = 0;
    double best_cost = kPrimitiveCost * static_cast<double>(n);  // a leaf
    if (depth < kSahDepth) {
      for (int k = 0; k < 3; ++k) {
        const double a = lo(cbox, k), b = hi(cbox, k);
        if (!(b > a)) continue;
        std::array<int, kBvhBins> count{};
        std::array<Box, kBvhBins> bbox;
        for (size_t i = begin; i < end; ++i) {
          const int bin = std::clamp(static_cast<int>((centres[ids[i]][k] - a) / (b - a) * kBvhBins), 0, kBvhBins - 1);
          bbox[bin] = count[bin]++ ? unionOf(bbox[bin], boxes[ids[i]]) : boxes[ids[i]];
        }
        // Sweep: right sides first, then left.
        std::array<double, kBvhBins> right_cost{};
        Box acc{};
        int acc_n = 0;
        for (int bin = kBvhBins - 1; bin > 0; --bin) {
          if (count[bin]) acc = acc_n ? unionOf(acc, bbox[bin]) : bbox[bin], acc_n += count[bin];
          right_cost[bin] = acc_n ? area(acc) * acc_n : 0.0;
        }
        acc_n = 0;
        for (int bin = 0; bin + 1 < kBvhBins; ++bin) {
          if (count[bin]) acc = acc_n ? unionOf(acc, bbox[bin]) : bbox[bin], acc_n += count[bin];
          if (acc_n == 0 || acc_n == static_cast<int>(n)) continue;
          const double cost = 1.0 + kPrimitiveCost * (area(acc) * acc_n + right_cost[bin + 1]) / area(box);
          if (cost < best_cost) best_cost = cost, best_axis = k, best_bin = bin + 1;
        }
      }
    }
    auto first = ids.begin() + static_cast<std::ptrdiff_t>(begin);
    auto last = ids.begin() + static_cast<std::ptrdiff_t>(end);
    if (best_axis >= 0) {
      const int k = best_axis;
      const double a = lo(cbox, k), b = hi(cbox, k);
      auto it = std::partition(first, last, [&](uint32_t id) {
        return std::clamp(static_cast<int>((centres[id][k] - a) / (b - a) * kBvhBins), 0, kBvhBins - 1) < best_bin;
      });
      return begin + static_cast<size_t>(it - first);
    }
    if (n <= static_cast<size_t>(geo::kBvhMaxLeaf)) return begin;
    // Too many for a leaf and no useful plane: halve along the longest axis of the centres (or in any order).
    int k = 0;
    for (int j = 1; j < 3; ++j)
      if (hi(cbox, j) - lo(cbox, j) > hi(cbox, k) - lo(cbox, k)) k = j;
    auto middle = first + static_cast<std::ptrdiff_t>(n / 2);
    std::nth_element(first, middle, last, [&](uint32_t x, uint32_t y) { return centres[x][k] < centres[y][k]; });
    return begin + n / 2;
  }

  static Box unionOf(Box a, const Box& b) {
    geo::growBox(a, b);
    return a;
  }
};

}  // namespace

Bvh Bvh::build(std::span<const geo::Box3<double>> boxes, double inflate, std::span<const geo::V3<double>> ends) {
  Bvh bvh;
  if (boxes.empty()) return bvh;
  std::vector<Box> grown(boxes.size());
  std::vector<geo::V3<double>> centres(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) {
    grown[i] = geo::inflated(boxes[i], inflate);
    centres[i] = 0.5 * (boxes[i].lo + boxes[i].hi);
  }
  std::vector<uint32_t> ids(boxes.size());
  for (uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
  BvhBuilder builder{grown, std::move(centres), ends, inflate, bvh.nodes_, bvh.prims_};
  builder.build(ids, 0, ids.size(), 0);
  bvh.depth_ = builder.max_depth_seen;
  return bvh;
}

geo::BvhView Bvh::view() const {
  geo::BvhView v;
  v.nodes = nodes_.data();
  v.prims = prims_.data();
  v.node_count = static_cast<uint32_t>(nodes_.size());
  return v;
}

}  // namespace settle
