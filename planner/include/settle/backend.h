#pragma once
// The batched base-algorithm interface the planners talk to. Meshes are registered once; queries name them by id.
// Directions, axes and points are in world coordinates; poses map each mesh's own frame into the world.
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "settle/contact.h"
#include "settle/mesh.h"

namespace settle {

using MeshId = uint32_t;

/// Translate `moving` along unit `direction` until it first touches `fixed`, at most max_distance.
struct TranslationQuery {
  MeshId moving = 0, fixed = 0;
  Pose moving_pose = Pose::Identity(), fixed_pose = Pose::Identity();
  Vec3 direction{0, 0, -1};
  double max_distance = std::numeric_limits<double>::infinity();
};

/// Rotate `moving` about the line through axis_point along unit axis (right hand) until it first touches `fixed`.
struct RotationQuery {
  MeshId moving = 0, fixed = 0;
  Pose moving_pose = Pose::Identity(), fixed_pose = Pose::Identity();
  Vec3 axis_point{0, 0, 0};
  Vec3 axis{0, 0, 1};
  double max_angle = 3.14159265358979323846;
};

/// All feature pairs within the tolerance at the given poses.
struct ContactQuery {
  MeshId moving = 0, fixed = 0;
  Pose moving_pose = Pose::Identity(), fixed_pose = Pose::Identity();
  double tolerance = 0;  // 0: the backend's
};

/// amount: the distance or angle to first contact; equals the query's maximum when hit is false.
struct Motion {
  double amount = 0;
  bool hit = false;
};

struct BackendOptions {
  /// Absolute contact tolerance in metres. Use defaultTolerance() for a scene-relative value.
  double tolerance = 1e-5;
  /// Worker threads for the CPU backend; 0 means all cores.
  int threads = 0;
};

/// About 1e-5 of the larger bounding-box diagonal of the meshes involved.
double defaultTolerance(const Mesh& a, const Mesh& b, double relative = 1e-5);

class QueryBackend {
 public:
  virtual ~QueryBackend() = default;
  virtual std::string name() const = 0;
  /// Registers a mesh (uploads it, builds its search structures) and returns its id.
  virtual MeshId addMesh(const Mesh& mesh) = 0;
  virtual void translate(std::span<const TranslationQuery> queries, std::span<Motion> out) = 0;
  virtual void rotate(std::span<const RotationQuery> queries, std::span<Motion> out) = 0;
  virtual void contacts(std::span<const ContactQuery> queries, std::span<Contacts> out) = 0;
  /// As rotate, for queries known to have no contact before searched[i] (a later round of grouped queries: the round
  /// before searched that far and found none), so that a search may start there. The answers are rotate's as long as
  /// that holds; searched[i] outside (0, max_angle) means nothing is known. Checks the sizes, then asks rotatePast.
  void rotateFrom(std::span<const RotationQuery> queries, std::span<const double> searched, std::span<Motion> out);
  double tolerance() const { return options_.tolerance; }

 protected:
  explicit QueryBackend(BackendOptions options) : options_(options) {}

  /// rotateFrom's work, the sizes checked. The default ignores searched: a search from 0 gives the same answers.
  virtual void rotatePast(std::span<const RotationQuery> queries, std::span<const double> searched,
                          std::span<Motion> out);

  // Queries in groups of which only each group's least first contact counts (grouped_queries.h, which checks the
  // spans and calls these). The default asks the whole batch in rounds of growing limits, one batch a round; a backend
  // that runs each group on its own may instead ask a group's queries one after another, each limited by the group's
  // best so far. Return the queries answered.
  virtual size_t rotateGrouped(std::span<const RotationQuery> queries, std::span<const size_t> group, size_t groups,
                               std::span<Motion> out);
  virtual size_t translateGrouped(std::span<const TranslationQuery> queries, std::span<const size_t> group,
                                  size_t groups, std::span<Motion> out);
  friend size_t rotateTogether(QueryBackend&, std::span<const RotationQuery>, std::span<const size_t>, size_t,
                               std::span<Motion>);
  friend size_t translateTogether(QueryBackend&, std::span<const TranslationQuery>, std::span<const size_t>, size_t,
                                  std::span<Motion>);

  BackendOptions options_;
};

/// The kd-tree backend on the CPU (TBB over the batch).
std::unique_ptr<QueryBackend> makeCpuBackend(BackendOptions options = {});
/// The reference: every feature pair tested, no search structure. Slow; for tests and benchmarks.
std::unique_ptr<QueryBackend> makeBruteForceBackend(BackendOptions options = {});

}  // namespace settle
