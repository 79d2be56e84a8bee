// The base algorithms as CUDA kernels, compiled from the same host-and-device headers the CPU backend runs
// (planner/include/settle/geometry). How a query is split over threads ("slices") is described in query_kernels.h.
#include "query_kernels.h"

namespace settle::cuda {
namespace {

using geo::FirstContact;
using geo::KdSearch;
using geo::MeshView;
using geo::RawContact;

constexpr BestBits kNoHit = ~0ull;  // above the bits of every non-negative double, +inf included

/// Non-negative doubles order as their bit patterns do, so atomicMin on the bits keeps the smallest amount.
__device__ BestBits bitsOf(double amount) {
  return static_cast<BestBits>(__double_as_longlong(amount + 0.0));  // + 0.0 turns -0 into +0
}

/// The moving mesh with only slice s of n of its vertices and feature edges; its triangles, their trees and its bounds
/// stay whole (the fixed vertex pass reads them). The per-vertex arrays (positions, cones) start at the slice; the
/// hierarchies over its vertices would index the whole array, so they are dropped (a search without them falls back
/// to the loop over the vertices). vertex0 and edge0: where the slice starts in the whole mesh.
struct Slice {
  MeshView view;
  uint32_t vertex0, edge0;
};

__device__ Slice sliceOf(const MeshView& m, int s, int n) {
  auto at = [&](uint32_t count, int k) { return static_cast<uint32_t>(static_cast<uint64_t>(count) * k / n); };
  Slice r{m, at(m.vertex_count, s), at(m.edge_count, s)};
  r.view.vertices = m.vertices + r.vertex0;
  // each vertex keeps its own cone: with the whole array, vertices were dropped by other vertices' cones
  if (m.vertex_cones != nullptr) r.view.vertex_cones = m.vertex_cones + r.vertex0;
  r.view.vertex_count = at(m.vertex_count, s + 1) - r.vertex0;
  r.view.edges = m.edges + r.edge0;
  r.view.edge_count = at(m.edge_count, s + 1) - r.edge0;
  r.view.edge_bvh.node_count = 0;  // its leaves index the whole edge array: a slice walks its own edges
  r.view.vertex_tree.node_count = 0;
  r.view.vertex_bvh.node_count = 0;
  return r;
}

/// The fixed mesh with its vertex pass switched off: no vertices, and no tree or hierarchy to find them by.
__device__ MeshView withoutVertexPass(MeshView fixed) {
  fixed.vertex_count = 0;
  fixed.vertex_tree.node_count = 0;
  fixed.vertex_bvh.node_count = 0;
  return fixed;
}

/// The moving mesh with no vertices and edges of its own to test: only the fixed vertex pass remains.
__device__ MeshView withoutMovingFeatures(MeshView moving) {
  moving.vertex_count = 0;
  moving.edge_count = 0;
  return moving;
}

__device__ long long threadIndex() { return blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x; }

int blocksFor(long long threads) { return static_cast<int>((threads + kBlockSize - 1) / kBlockSize); }

struct TranslateOp {
  using Query = DeviceTranslation;
  __device__ static FirstContact solve(const MeshView& m, const MeshView& f, const Query& q, double limit,
                                       double tol) {
    return geo::translateFirstContact<KdSearch>(m, f, q.m2f, q.f2m, q.d_f, q.d_m, limit, tol);
  }
};

struct RotateOp {
  using Query = DeviceRotation;
  __device__ static FirstContact solve(const MeshView& m, const MeshView& f, const Query& q, double limit,
                                       double tol) {
    return geo::rotateFirstContact<KdSearch>(m, f, q.m2f, q.f2m, q.c_f, q.a_f, q.c_m, q.a_m, limit, tol, q.from);
  }
};

/// One thread per query, the whole algorithm: the CPU's loop.
template <class Op>
__global__ void wholeKernel(const MeshView* meshes, const typename Op::Query* queries, int count, double tol,
                            FirstContact* out) {
  const long long i = threadIndex();
  if (i >= count) return;
  const typename Op::Query q = queries[i];
  out[i] = Op::solve(meshes[q.moving], meshes[q.fixed], q, q.limit, tol);
}

/// `slices` threads per query, each on a slice of the moving features; the smallest hit goes to best[query].
template <class Op>
__global__ void slicesKernel(const MeshView* meshes, const typename Op::Query* queries, int count, int slices,
                             double tol, BestBits* best) {
  const long long t = threadIndex();
  if (t >= static_cast<long long>(count) * slices) return;
  const int i = static_cast<int>(t / slices), s = static_cast<int>(t % slices);
  const typename Op::Query q = queries[i];
  // Flat runs of the moving vertices and edges, searched without their hierarchies: measured on an H100, giving each
  // slice a share of the clusters instead made the sliced rotations slower than one thread a query (RESULTS.md).
  const Slice m = sliceOf(meshes[q.moving], s, slices);
  const FirstContact r = Op::solve(m.view, withoutVertexPass(meshes[q.fixed]), q, q.limit, tol);
  if (r.hit) atomicMin(best + i, bitsOf(r.amount));
}

/// The fixed vertex pass of each query, limited by what its slices found (the CPU runs it second, so limited too).
template <class Op>
__global__ void fixedVerticesKernel(const MeshView* meshes, const typename Op::Query* queries, int count, double tol,
                                    const BestBits* best, FirstContact* out) {
  const long long i = threadIndex();
  if (i >= count) return;
  const typename Op::Query q = queries[i];
  FirstContact r{q.limit, false};
  if (best[i] != kNoHit) r = {__longlong_as_double(static_cast<long long>(best[i])), true};
  if (r.amount > 0.0) {
    const FirstContact f = Op::solve(withoutMovingFeatures(meshes[q.moving]), meshes[q.fixed], q, r.amount, tol);
    if (f.hit) r = f;  // at most r.amount: it was the limit
  }
  out[i] = r;
}

template <class Op>
cudaError_t launchFirstContact(const MeshView* meshes, const typename Op::Query* queries, int count, int slices,
                               double tol, BestBits* best, FirstContact* out) {
  if (count <= 0) return cudaSuccess;
  if (slices <= 1) {
    wholeKernel<Op><<<blocksFor(count), kBlockSize>>>(meshes, queries, count, tol, out);
    return cudaGetLastError();
  }
  cudaError_t e = cudaMemset(best, 0xff, sizeof(BestBits) * count);  // kNoHit
  if (e != cudaSuccess) return e;
  slicesKernel<Op><<<blocksFor(static_cast<long long>(count) * slices), kBlockSize>>>(meshes, queries, count, slices,
                                                                                     tol, best);
  if ((e = cudaGetLastError()) != cudaSuccess) return e;
  fixedVerticesKernel<Op><<<blocksFor(count), kBlockSize>>>(meshes, queries, count, tol, best, out);
  return cudaGetLastError();
}

/// Contacts: with slices > 1, slices + 1 threads per query: the moving feature slices, then the fixed vertex pass.
/// Every thread appends to its query's slots; counts[k] counts past the capacity, so an overflow is never silent.
__global__ void contactsKernel(const MeshView* meshes, const DeviceContactQuery* queries, const uint32_t* which,
                               int count, int slices, RawContact* out, uint32_t* counts, uint32_t capacity) {
  const int parts = slices > 1 ? slices + 1 : 1;
  const long long t = threadIndex();
  if (t >= static_cast<long long>(count) * parts) return;
  const int k = static_cast<int>(t / parts), s = static_cast<int>(t % parts);
  const DeviceContactQuery q = queries[which ? which[k] : static_cast<uint32_t>(k)];
  MeshView moving = meshes[q.moving], fixed = meshes[q.fixed];
  uint32_t vertex0 = 0, edge0 = 0;
  if (parts > 1 && s == slices) {
    moving = withoutMovingFeatures(moving);
  } else if (parts > 1) {
    const Slice m = sliceOf(moving, s, slices);
    moving = m.view;
    vertex0 = m.vertex0;
    edge0 = m.edge0;
    fixed = withoutVertexPass(fixed);
  }
  RawContact* slots = out + static_cast<size_t>(k) * capacity;
  geo::contactPairs<KdSearch>(moving, fixed, q.m2f, q.f2m, q.tol, [&](const RawContact& c) {
    RawContact r = c;
    if (r.kind == 0) r.moving_feature += vertex0;  // a moving vertex, numbered within the slice
    if (r.kind == 2) r.moving_feature += edge0;    // a moving feature edge, likewise
    const uint32_t j = atomicAdd(counts + k, 1u);
    if (j < capacity) slots[j] = r;
  });
}

}  // namespace

cudaError_t launchTranslate(const MeshView* meshes, const DeviceTranslation* queries, int count, int slices,
                            double tol, BestBits* best, FirstContact* out) {
  return launchFirstContact<TranslateOp>(meshes, queries, count, slices, tol, best, out);
}

cudaError_t launchRotate(const MeshView* meshes, const DeviceRotation* queries, int count, int slices, double tol,
                         BestBits* best, FirstContact* out) {
  return launchFirstContact<RotateOp>(meshes, queries, count, slices, tol, best, out);
}

cudaError_t launchContacts(const MeshView* meshes, const DeviceContactQuery* queries, const uint32_t* which,
                           int count, int slices, RawContact* out, uint32_t* counts, uint32_t capacity) {
  if (count <= 0) return cudaSuccess;
  const int parts = slices > 1 ? slices + 1 : 1;
  contactsKernel<<<blocksFor(static_cast<long long>(count) * parts), kBlockSize>>>(meshes, queries, which, count,
                                                                                  slices, out, counts, capacity);
  return cudaGetLastError();
}

cudaError_t kernelStackBytes(size_t* bytes) {
  const void* kernels[] = {
      reinterpret_cast<const void*>(wholeKernel<TranslateOp>),
      reinterpret_cast<const void*>(slicesKernel<TranslateOp>),
      reinterpret_cast<const void*>(fixedVerticesKernel<TranslateOp>),
      reinterpret_cast<const void*>(wholeKernel<RotateOp>),
      reinterpret_cast<const void*>(slicesKernel<RotateOp>),
      reinterpret_cast<const void*>(fixedVerticesKernel<RotateOp>),
      reinterpret_cast<const void*>(contactsKernel),
  };
  *bytes = 0;
  for (const void* k : kernels) {
    cudaFuncAttributes a{};
    const cudaError_t e = cudaFuncGetAttributes(&a, k);
    if (e != cudaSuccess) return e;
    if (a.localSizeBytes > *bytes) *bytes = a.localSizeBytes;
  }
  return cudaSuccess;
}

}  // namespace settle::cuda
