// The base algorithms as CUDA kernels, one thread per query, compiled from the same host-and-device headers the CPU
// backend runs (planner/include/settle/geometry). The CudaBackend that uploads MeshViews and launches these over a
// batch is the next step; building them here keeps the single-source contract checked by nvcc on every build.
#include "settle/geometry/queries.h"

namespace settle::cuda {

using geo::FirstContact;
using geo::MeshView;
using geo::Rigid;
using geo::V3;

/// One translation query in the frames the geometry works in (see geo::translateFirstContact).
struct DeviceTranslation {
  Rigid<double> m2f, f2m;
  V3<double> d_f, d_m;
  double limit;
};

/// One rotation query (see geo::rotateFirstContact).
struct DeviceRotation {
  Rigid<double> m2f, f2m;
  V3<double> c_f, a_f, c_m, a_m;
  double limit;
};

__global__ void translateKernel(MeshView moving, MeshView fixed, const DeviceTranslation* queries,
                                FirstContact* out, int count, double tol) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count) return;
  const DeviceTranslation& q = queries[i];
  out[i] = geo::translateFirstContact<geo::KdSearch>(moving, fixed, q.m2f, q.f2m, q.d_f, q.d_m, q.limit, tol);
}

__global__ void rotateKernel(MeshView moving, MeshView fixed, const DeviceRotation* queries, FirstContact* out,
                             int count, double tol) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count) return;
  const DeviceRotation& q = queries[i];
  out[i] = geo::rotateFirstContact<geo::KdSearch>(moving, fixed, q.m2f, q.f2m, q.c_f, q.a_f, q.c_m, q.a_m, q.limit,
                                                  tol);
}

}  // namespace settle::cuda
