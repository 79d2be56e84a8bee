// CudaBackend: meshes and kd-trees uploaded once; each batch converted to the geometry's frames on the host exactly as
// cpu_backend.cpp converts it, solved on the device (query_kernels.cu), and finished on the host as the CPU does.
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include <cuda_runtime_api.h>

#include "backend_internal.h"
#include "cuda_check.h"
#include "device_buffer.h"
#include "query_kernels.h"
#include "settle/cuda_backend.h"
#include "settle/mesh_data.h"

namespace settle {
namespace {

using cuda::check;
using cuda::DeviceBuffer;

/// Raw contact slots per query before the overflow pass. A resting face finds a few dozen raw pairs (a pair comes
/// once per kd-tree leaf it lies in); queries finding more are run again with room for all.
constexpr uint32_t kContactCapacity = 64;
/// Most threads sharing one query: a warp, so that a query's slices run side by side.
constexpr int kMaxSlices = 32;
/// Stack beyond the kernels' static frames, for geo::polyRoots' recursion (4 levels of a few hundred bytes).
constexpr size_t kRecursionStackBytes = 4096;
/// Threads per multiprocessor a batch should give the device to keep it busy.
constexpr size_t kThreadsPerSm = 1024;

/// One mesh's flat arrays on the device, and the view of them the kernels read: every pointer of geo::MeshView
/// (arrays, kd-trees, hierarchies) must point here, or a kernel reads host memory.
struct DeviceMesh {
  DeviceBuffer<geo::V3<double>> vertices;
  DeviceBuffer<geo::VertexCone> vertex_cones;
  DeviceBuffer<geo::Tri<double>> tris;
  DeviceBuffer<geo::Box3<double>> tri_boxes;
  DeviceBuffer<geo::EdgeSeg<double>> edges;
  DeviceBuffer<geo::KdNode> nodes[3];
  DeviceBuffer<uint32_t> prims[3];
  DeviceBuffer<geo::BvhNode> bvh_nodes[2];
  DeviceBuffer<uint32_t> bvh_prims[2];
  geo::MeshView view;
};

template <class T>
DeviceBuffer<T> uploaded(const T* data, size_t n) {
  DeviceBuffer<T> b(n);
  b.upload(data, n);
  return b;
}

geo::KdTreeView uploadTree(const KdTree& tree, DeviceBuffer<geo::KdNode>& nodes, DeviceBuffer<uint32_t>& prims) {
  geo::KdTreeView v = tree.view();
  nodes = uploaded(v.nodes, tree.nodeCount());
  prims = uploaded(v.prims, tree.slotCount());
  v.nodes = nodes.data();
  v.prims = prims.data();
  return v;
}

geo::BvhView uploadBvh(const Bvh& bvh, DeviceBuffer<geo::BvhNode>& nodes, DeviceBuffer<uint32_t>& prims) {
  geo::BvhView v = bvh.view();
  size_t slots = 0;  // the leaves' slots end where the last leaf's do
  for (uint32_t i = 0; i < v.node_count; ++i)
    if (v.nodes[i].count > 0) slots = std::max<size_t>(slots, size_t(v.nodes[i].index) + v.nodes[i].count);
  nodes = uploaded(v.nodes, v.node_count);
  prims = uploaded(v.prims, slots);
  v.nodes = nodes.data();
  v.prims = prims.data();
  return v;
}

int batchSize(size_t n, const char* what) {
  if (n > static_cast<size_t>(std::numeric_limits<int>::max() / (kMaxSlices + 1)))
    throw Error(std::string(what) + ": batch of " + std::to_string(n) + " queries is too large for one launch");
  return static_cast<int>(n);
}

class CudaBackend final : public QueryBackend {
 public:
  CudaBackend(BackendOptions options, CudaOptions cuda) : QueryBackend(options), cuda_(cuda) {
    cuda::requireDevice(cuda_.device);
    if (cuda_.slices < 0) throw Error("cuda: slices must be >= 0");
    select();
    check(cudaDeviceGetAttribute(&sm_count_, cudaDevAttrMultiProcessorCount, cuda_.device),
          "reading the multiprocessor count");
    // The traversals keep fixed stacks and the rotation kernels' frames are large (over 10 KB, the compiler's
    // figure, where the default is 1 KB); the quartic solver (geo::polyRoots) recurses up to 4 deep, which that
    // figure does not count: give each thread the largest frame plus room for the recursion.
    size_t need = 0, have = 0;
    check(cuda::kernelStackBytes(&need), "reading the kernels' attributes");
    need += kRecursionStackBytes;
    check(cudaDeviceGetLimit(&have, cudaLimitStackSize), "reading the stack size");
    if (need > have) check(cudaDeviceSetLimit(cudaLimitStackSize, need), "raising the stack size");
  }

  std::string name() const override { return "cuda"; }

  MeshId addMesh(const Mesh& mesh) override {
    if (mesh.triangles.empty()) throw Error("mesh '" + mesh.name + "' has no triangles");
    select();
    const MeshData data(mesh, options_.tolerance);
    DeviceMesh d;
    d.view = data.view();
    d.vertices = uploaded(data.vertices().data(), data.vertices().size());
    d.tris = uploaded(data.tris().data(), data.tris().size());
    d.tri_boxes = uploaded(data.triBoxes().data(), data.triBoxes().size());
    d.edges = uploaded(data.edges().data(), data.edges().size());
    d.view.vertices = d.vertices.data();
    if (!data.vertexCones().empty()) {
      d.vertex_cones = uploaded(data.vertexCones().data(), data.vertexCones().size());
      d.view.vertex_cones = d.vertex_cones.data();
    }
    d.view.tris = d.tris.data();
    d.view.tri_boxes = d.tri_boxes.data();
    d.view.edges = d.edges.data();
    d.view.tri_tree = uploadTree(data.triTree(), d.nodes[0], d.prims[0]);
    d.view.edge_tree = uploadTree(data.edgeTree(), d.nodes[1], d.prims[1]);
    d.view.vertex_tree = uploadTree(data.vertexTree(), d.nodes[2], d.prims[2]);
    d.view.vertex_bvh = uploadBvh(data.vertexBvh(), d.bvh_nodes[0], d.bvh_prims[0]);
    d.view.edge_bvh = uploadBvh(data.edgeBvh(), d.bvh_nodes[1], d.bvh_prims[1]);
    meshes_.push_back(std::move(d));
    std::vector<geo::MeshView> views;
    for (const DeviceMesh& m : meshes_) views.push_back(m.view);
    views_.resize(views.size());
    views_.upload(views.data(), views.size());
    return static_cast<MeshId>(meshes_.size() - 1);
  }

  void translate(std::span<const TranslationQuery> queries, std::span<Motion> out) override {
    detail::checkBatch(queries, out, meshes_.size(), "translate");
    std::vector<cuda::DeviceTranslation> dq(queries.size());
    for (size_t i = 0; i < queries.size(); ++i) {
      const TranslationQuery& q = queries[i];
      const Pose m2f = q.fixed_pose.inverse() * q.moving_pose;
      const Vec3 d_f = q.fixed_pose.linear().transpose() * q.direction;
      const Vec3 d_m = q.moving_pose.linear().transpose() * q.direction;
      dq[i] = {q.moving,           q.fixed,           detail::toRigid(m2f), detail::toRigid(m2f.inverse()),
               detail::toV3(d_f), detail::toV3(d_m), q.max_distance};
    }
    const std::vector<geo::FirstContact> r = firstContacts(dq, translations_, cuda::launchTranslate, "translate");
    for (size_t i = 0; i < queries.size(); ++i) out[i] = {r[i].hit ? r[i].amount : queries[i].max_distance, r[i].hit};
  }

  void rotate(std::span<const RotationQuery> queries, std::span<Motion> out) override { rotateBatch(queries, {}, out); }


  void contacts(std::span<const ContactQuery> queries, std::span<Contacts> out) override {
    detail::checkBatch(queries, out, meshes_.size(), "contacts");
    const size_t n = static_cast<size_t>(batchSize(queries.size(), "contacts"));
    if (n == 0) return;
    select();
    std::vector<cuda::DeviceContactQuery> dq(n);
    for (size_t i = 0; i < n; ++i) {
      const ContactQuery& q = queries[i];
      const Pose m2f = q.fixed_pose.inverse() * q.moving_pose;
      const double tol = q.tolerance > 0 ? q.tolerance : options_.tolerance;
      dq[i] = {q.moving, q.fixed, detail::toRigid(m2f), detail::toRigid(m2f.inverse()), tol};
    }
    contact_queries_.reserve(n);
    contact_queries_.upload(dq.data(), n);
    const int slices = slicesFor(n);

    const uint32_t capacity = cuda_.contact_capacity > 0 ? static_cast<uint32_t>(cuda_.contact_capacity) : kContactCapacity;
    std::vector<uint32_t> counts(n);
    std::vector<geo::RawContact> raw;
    runContacts(nullptr, n, slices, capacity, counts, raw);

    // queries that found more than their slots: again, with room for the most any of them found
    std::vector<uint32_t> over;
    uint32_t over_capacity = 0;
    for (size_t i = 0; i < n; ++i)
      if (counts[i] > capacity) {
        over.push_back(static_cast<uint32_t>(i));
        over_capacity = std::max(over_capacity, counts[i]);
      }
    std::vector<uint32_t> over_counts(over.size());
    std::vector<geo::RawContact> over_raw;
    if (!over.empty()) {
      which_.reserve(over.size());
      which_.upload(over.data(), over.size());
      runContacts(which_.data(), over.size(), slices, over_capacity, over_counts, over_raw);
      for (size_t j = 0; j < over.size(); ++j)
        if (over_counts[j] != counts[over[j]])
          throw Error("cuda: contacts: query " + std::to_string(over[j]) + " found " + std::to_string(counts[over[j]]) +
                      " contacts, then " + std::to_string(over_counts[j]) + " on the second run");
    }

    size_t next_over = 0;
    for (size_t i = 0; i < n; ++i) {
      const geo::RawContact* first = raw.data() + i * capacity;
      if (counts[i] > capacity) first = over_raw.data() + (next_over++) * over_capacity;
      out[i] = detail::finishContacts({first, first + counts[i]}, queries[i].fixed_pose, dq[i].tol);
    }
  }

 protected:
  // the default rounds of grouped queries ask each round after the first here: its windows start where the last ended
  void rotatePast(std::span<const RotationQuery> queries, std::span<const double> searched,
                  std::span<Motion> out) override {
    rotateBatch(queries, searched, out);
  }

 private:
  // searched: empty, or how far each query is known to have no contact
  void rotateBatch(std::span<const RotationQuery> queries, std::span<const double> searched, std::span<Motion> out) {
    detail::checkBatch(queries, out, meshes_.size(), "rotate");
    std::vector<cuda::DeviceRotation> dq(queries.size());
    for (size_t i = 0; i < queries.size(); ++i) {
      const RotationQuery& q = queries[i];
      const Pose m2f = q.fixed_pose.inverse() * q.moving_pose;
      const Pose fi = q.fixed_pose.inverse(), mi = q.moving_pose.inverse();
      dq[i] = {q.moving,
               q.fixed,
               detail::toRigid(m2f),
               detail::toRigid(m2f.inverse()),
               detail::toV3(fi * q.axis_point),
               detail::toV3(fi.linear() * q.axis),
               detail::toV3(mi * q.axis_point),
               detail::toV3(mi.linear() * q.axis),
               q.max_angle,
               searched.empty() ? 0.0 : searched[i]};
    }
    const std::vector<geo::FirstContact> r = firstContacts(dq, rotations_, cuda::launchRotate, "rotate");
    for (size_t i = 0; i < queries.size(); ++i) out[i] = {r[i].hit ? r[i].amount : queries[i].max_angle, r[i].hit};
  }

  void select() const { check(cudaSetDevice(cuda_.device), "cudaSetDevice"); }

  /// Threads per query for a batch of n: enough to fill the device, up to a warp; or what the options fix.
  int slicesFor(size_t n) const {
    if (cuda_.slices > 0) return std::min(cuda_.slices, kMaxSlices);
    const size_t want = static_cast<size_t>(sm_count_) * kThreadsPerSm;
    return static_cast<int>(std::clamp<size_t>((want + n - 1) / n, 1, kMaxSlices));
  }

  template <class Q, class Launch>
  std::vector<geo::FirstContact> firstContacts(const std::vector<Q>& dq, DeviceBuffer<Q>& device_queries,
                                               Launch launch, const char* what) {
    const int n = batchSize(dq.size(), what);
    std::vector<geo::FirstContact> r(dq.size());
    if (n == 0) return r;
    select();
    device_queries.reserve(dq.size());
    device_queries.upload(dq.data(), dq.size());
    check(launch(views_.data(), device_queries.data(), n, slicesFor(dq.size()), options_.tolerance,
                 best_.reserve(dq.size()), results_.reserve(dq.size())),
          (std::string(what) + " kernel launch").c_str());
    check(cudaDeviceSynchronize(), (std::string(what) + " kernel").c_str());
    results_.download(r.data(), r.size());
    return r;
  }

  /// One contacts launch over n queries (which: their indices, or null for 0..n-1) into `capacity` slots each; reads
  /// back the counts and the slots in use.
  void runContacts(const uint32_t* which, size_t n, int slices, uint32_t capacity, std::vector<uint32_t>& counts,
                   std::vector<geo::RawContact>& raw) {
    uint32_t* d_counts = counts_.reserve(n);
    geo::RawContact* d_raw = raw_.reserve(n * capacity);
    check(cudaMemset(d_counts, 0, n * sizeof(uint32_t)), "cudaMemset");
    check(cuda::launchContacts(views_.data(), contact_queries_.data(), which, static_cast<int>(n), slices, d_raw,
                               d_counts, capacity),
          "contacts kernel launch");
    check(cudaDeviceSynchronize(), "contacts kernel");
    counts_.download(counts.data(), n);
    uint32_t used = 0;
    for (size_t i = 0; i < n; ++i) used = std::max(used, std::min(counts[i], capacity));
    raw.resize(n * capacity);
    if (used == 0) return;
    // only the slots in use: n rows of `used` contacts out of rows of `capacity`
    const size_t pitch = capacity * sizeof(geo::RawContact);
    check(cudaMemcpy2D(raw.data(), pitch, d_raw, pitch, used * sizeof(geo::RawContact), n, cudaMemcpyDeviceToHost),
          "copy from the device");
  }

  CudaOptions cuda_;
  int sm_count_ = 1;
  std::vector<DeviceMesh> meshes_;
  DeviceBuffer<geo::MeshView> views_;
  DeviceBuffer<cuda::DeviceTranslation> translations_;
  DeviceBuffer<cuda::DeviceRotation> rotations_;
  DeviceBuffer<cuda::DeviceContactQuery> contact_queries_;
  DeviceBuffer<cuda::BestBits> best_;
  DeviceBuffer<geo::FirstContact> results_;
  DeviceBuffer<uint32_t> counts_, which_;
  DeviceBuffer<geo::RawContact> raw_;
};

}  // namespace

std::unique_ptr<QueryBackend> makeCudaBackend(BackendOptions options, CudaOptions cuda) {
  return std::make_unique<CudaBackend>(options, cuda);
}

}  // namespace settle
