// The CPU backends: the kd-tree search (the fast path) and brute force (the reference), one template over the
// search policy, each query of a batch (or each group of grouped queries) on its own TBB task.
#include <memory>
#include <vector>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "backend_internal.h"
#include "grouped_rounds.h"
#include "settle/error.h"
#include "settle/mesh_data.h"

namespace settle {
namespace {

template <class Search>
class HostBackend final : public QueryBackend {
 public:
  HostBackend(BackendOptions options, std::string name)
      : QueryBackend(options),
        name_(std::move(name)),
        arena_(options.threads > 0 ? options.threads : tbb::task_arena::automatic) {}

  std::string name() const override { return name_; }

  MeshId addMesh(const Mesh& mesh) override {
    if (mesh.triangles.empty()) throw Error("mesh '" + mesh.name + "' has no triangles");
    meshes_.push_back(std::make_unique<MeshData>(mesh, options_.tolerance));
    return static_cast<MeshId>(meshes_.size() - 1);
  }

  void translate(std::span<const TranslationQuery> queries, std::span<Motion> out) override {
    detail::checkBatch(queries, out, meshes_.size(), "translate");
    forEach(queries.size(), [&](size_t i) { out[i] = answer(queries[i]); });
  }

  void rotate(std::span<const RotationQuery> queries, std::span<Motion> out) override {
    rotateBatch(queries, {}, out);
  }


  void contacts(std::span<const ContactQuery> queries, std::span<Contacts> out) override {
    detail::checkBatch(queries, out, meshes_.size(), "contacts");
    forEach(queries.size(), [&](size_t i) {
      const ContactQuery& q = queries[i];
      const Pose m2f = q.fixed_pose.inverse() * q.moving_pose;
      std::vector<geo::RawContact> raw;
      const double tol = q.tolerance > 0 ? q.tolerance : options_.tolerance;
      geo::contactPairs<Search>(view(q.moving), view(q.fixed), detail::toRigid(m2f), detail::toRigid(m2f.inverse()),
                                tol, [&](const geo::RawContact& c) { raw.push_back(c); });
      out[i] = detail::finishContacts(std::move(raw), q.fixed_pose, tol);
    });
  }

 protected:
  // A group on its own task, its queries one after another: a link that touches early shortens the search of every
  // link after it, which one batch a round cannot do (`settle bench grasp`: rotations 1.65-1.78 -> 1.21-1.27 s with
  // the rounds retuned, tests/bench/RESULTS.md).
  size_t rotateGrouped(std::span<const RotationQuery> queries, std::span<const size_t> group, size_t groups,
                       std::span<Motion> out) override {
    return byGroup(queries, group, groups, out, detail::kRotationRoundsOneByOne);
  }
  size_t translateGrouped(std::span<const TranslationQuery> queries, std::span<const size_t> group, size_t groups,
                          std::span<Motion> out) override {
    return byGroup(queries, group, groups, out, detail::kTranslationRounds);
  }

 protected:
  void rotatePast(std::span<const RotationQuery> queries, std::span<const double> searched,
                  std::span<Motion> out) override {
    rotateBatch(queries, searched, out);
  }

 private:
  const geo::MeshView& view(MeshId id) const { return meshes_[id]->view(); }

  // searched: empty, or how far each query is known to have no contact (one loop for both, so that the search is
  // compiled once: a second copy for rotate alone took 0.9% more instructions on W0)
  void rotateBatch(std::span<const RotationQuery> queries, std::span<const double> searched, std::span<Motion> out) {
    detail::checkBatch(queries, out, meshes_.size(), "rotate");
    forEach(queries.size(), [&](size_t i) { out[i] = answer(queries[i], searched.empty() ? 0.0 : searched[i]); });
  }

  // searched: how far the query is known to have no contact (an earlier round's search); a translation starts at 0
  Motion answer(const TranslationQuery& q, double = 0.0) const {
    const Pose m2f = q.fixed_pose.inverse() * q.moving_pose;
    const Vec3 d_f = q.fixed_pose.linear().transpose() * q.direction;
    const Vec3 d_m = q.moving_pose.linear().transpose() * q.direction;
    const geo::FirstContact r = geo::translateFirstContact<Search>(
        view(q.moving), view(q.fixed), detail::toRigid(m2f), detail::toRigid(m2f.inverse()), detail::toV3(d_f),
        detail::toV3(d_m), q.max_distance, options_.tolerance);
    return {r.hit ? r.amount : q.max_distance, r.hit};
  }

  Motion answer(const RotationQuery& q, double searched = 0.0) const {
    const Pose m2f = q.fixed_pose.inverse() * q.moving_pose;
    const Pose fi = q.fixed_pose.inverse(), mi = q.moving_pose.inverse();
    const geo::FirstContact r = geo::rotateFirstContact<Search>(
        view(q.moving), view(q.fixed), detail::toRigid(m2f), detail::toRigid(m2f.inverse()),
        detail::toV3(fi * q.axis_point), detail::toV3(fi.linear() * q.axis), detail::toV3(mi * q.axis_point),
        detail::toV3(mi.linear() * q.axis), q.max_angle, options_.tolerance, searched);
    return {r.hit ? r.amount : q.max_angle, r.hit};
  }

  template <class Query>
  size_t byGroup(std::span<const Query> queries, std::span<const size_t> group, size_t groups, std::span<Motion> out,
                 std::span<const double> rounds) {
    for (const auto& q : queries) detail::checkQuery(q, meshes_.size());
    // the members of each group, in the order given
    std::vector<size_t> start(groups + 1, 0), members(queries.size());
    for (size_t g : group) ++start[g + 1];
    for (size_t g = 0; g < groups; ++g) start[g + 1] += start[g];
    std::vector<size_t> fill(start.begin(), start.end() - 1);
    for (size_t i = 0; i < queries.size(); ++i) members[fill[group[i]]++] = i;
    std::vector<size_t> asked(groups, 0);
    forEach(groups, [&](size_t g) {
      const std::span<const size_t> mine(members.data() + start[g], start[g + 1] - start[g]);
      asked[g] = detail::firstContactOfGroup(queries, mine, rounds, out,
                                             [&](const Query& q, double searched) { return answer(q, searched); });
    });
    size_t total = 0;
    for (size_t a : asked) total += a;
    return total;
  }

  template <class F>
  void forEach(size_t n, F&& f) {
    if (n == 1) return f(0);
    arena_.execute([&] { tbb::parallel_for(size_t(0), n, [&](size_t i) { f(i); }); });
  }

  std::string name_;
  tbb::task_arena arena_;
  std::vector<std::unique_ptr<MeshData>> meshes_;
};

}  // namespace

std::unique_ptr<QueryBackend> makeCpuBackend(BackendOptions options) {
  return std::make_unique<HostBackend<geo::KdSearch>>(options, "cpu");
}

std::unique_ptr<QueryBackend> makeBruteForceBackend(BackendOptions options) {
  return std::make_unique<HostBackend<geo::BruteSearch>>(options, "brute-force");
}

}  // namespace settle
