#pragma once
// The batch kernels' inputs and their launchers, shared by query_kernels.cu (nvcc, C++17) and the host backend.
// Queries arrive in the frames the geometry works in (see geo::translateFirstContact), converted on the host exactly
// as the CPU backend converts them; meshes are named by index into a device table of MeshViews.
//
// Slices: with slices > 1, `slices` threads share a query, each running the base algorithm on a slice of the moving
// mesh's vertices and feature edges with the fixed mesh's vertex pass switched off; the fixed vertices then get a
// pass of their own (after the slices for translations and rotations, limited by what they found, as in the CPU's
// order; beside them for contacts). The first contact is the smallest over the passes, the contacts their union, so
// the answer is the CPU's; slices = 1 runs the whole algorithm in one thread, the CPU's own loop.
#include <cstdint>

#include <cuda_runtime_api.h>

#include "settle/geometry/queries.h"

namespace settle::cuda {

struct DeviceTranslation {
  uint32_t moving, fixed;
  geo::Rigid<double> m2f, f2m;
  geo::V3<double> d_f, d_m;
  double limit;
};

struct DeviceRotation {
  uint32_t moving, fixed;
  geo::Rigid<double> m2f, f2m;
  geo::V3<double> c_f, a_f, c_m, a_m;
  double limit;
  double from;  // no contact before it is known (a grouped round's start): the search starts there
};

struct DeviceContactQuery {
  uint32_t moving, fixed;
  geo::Rigid<double> m2f, f2m;
  double tol;
};

/// Scratch the first-contact launchers need: one 64-bit word per query.
using BestBits = unsigned long long;

/// Threads per block of every kernel: the queries branch apart at once, so a small block spreads them over more SMs.
constexpr int kBlockSize = 128;

/// First contact of each translation; best: count words of scratch. Returns the launch error, if any.
cudaError_t launchTranslate(const geo::MeshView* meshes, const DeviceTranslation* queries, int count, int slices,
                            double tol, BestBits* best, geo::FirstContact* out);
cudaError_t launchRotate(const geo::MeshView* meshes, const DeviceRotation* queries, int count, int slices, double tol,
                         BestBits* best, geo::FirstContact* out);

/// Contacts of queries[which[k]] (which == nullptr: of queries[k]) for k < count, into out[k * capacity + j]; counts[k]
/// (zeroed by the caller) ends as the number found, which may exceed capacity (those past it are not stored).
cudaError_t launchContacts(const geo::MeshView* meshes, const DeviceContactQuery* queries, const uint32_t* which,
                           int count, int slices, geo::RawContact* out, uint32_t* counts, uint32_t capacity);

/// The largest per-thread local memory (stack frame) of the kernels, in bytes.
cudaError_t kernelStackBytes(size_t* bytes);

}  // namespace settle::cuda
