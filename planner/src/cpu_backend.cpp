// The CPU backends: the kd-tree search (the fast path) and brute force (the reference), one template over the
// search policy, each query of a batch on its own TBB task.
#include <memory>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "backend_internal.h"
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
    if (out.size() != queries.size()) throw Error("translate: output size differs from the batch");
    for (const auto& q : queries) detail::checkQuery(q, meshes_.size());
    forEach(queries.size(), [&](size_t i) {
      const TranslationQuery& q = queries[i];
      const Pose m2f = q.fixed_pose.inverse() * q.moving_pose;
      const Vec3 d_f = q.fixed_pose.linear().transpose() * q.direction;
      const Vec3 d_m = q.moving_pose.linear().transpose() * q.direction;
      const geo::FirstContact r = geo::translateFirstContact<Search>(
          view(q.moving), view(q.fixed), detail::toRigid(m2f), detail::toRigid(m2f.inverse()), detail::toV3(d_f),
          detail::toV3(d_m), q.max_distance, options_.tolerance);
      out[i] = {r.hit ? r.amount : q.max_distance, r.hit};
    });
  }

  void rotate(std::span<const RotationQuery> queries, std::span<Motion> out) override {
    if (out.size() != queries.size()) throw Error("rotate: output size differs from the batch");
    for (const auto& q : queries) detail::checkQuery(q, meshes_.size());
    forEach(queries.size(), [&](size_t i) {
      const RotationQuery& q = queries[i];
      const Pose m2f = q.fixed_pose.inverse() * q.moving_pose;
      const Pose fi = q.fixed_pose.inverse(), mi = q.moving_pose.inverse();
      const geo::FirstContact r = geo::rotateFirstContact<Search>(
          view(q.moving), view(q.fixed), detail::toRigid(m2f), detail::toRigid(m2f.inverse()),
          detail::toV3(fi * q.axis_point), detail::toV3(fi.linear() * q.axis), detail::toV3(mi * q.axis_point),
          detail::toV3(mi.linear() * q.axis), q.max_angle, options_.tolerance);
      out[i] = {r.hit ? r.amount : q.max_angle, r.hit};
    });
  }

  void contacts(std::span<const ContactQuery> queries, std::span<Contacts> out) override {
    if (out.size() != queries.size()) throw Error("contacts: output size differs from the batch");
    for (const auto& q : queries) detail::checkQuery(q, meshes_.size());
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

 private:
  const geo::MeshView& view(MeshId id) const { return meshes_[id]->view(); }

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
