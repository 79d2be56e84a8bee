#pragma once
// The CUDA backend: the same geometry headers as the CPU backend, run as batched kernels on the GPU.
// This header includes no CUDA header, so the app and the tests include it with the plain C++ compiler.
#include <memory>
#include <string>

#include "settle/backend.h"

namespace settle {

struct CudaOptions {
  /// Threads that share one translation, rotation or contact query, each taking a slice of the moving mesh's vertices
  /// and edges (the fixed mesh's vertices get a pass of their own). 0 picks per batch so that the batch fills the
  /// device; 1 runs each query in one thread exactly as the CPU loop does.
  int slices = 0;
  /// The CUDA device ordinal (as CUDA_VISIBLE_DEVICES numbers them).
  int device = 0;
  /// Raw contact slots per contact query (0: the default, 64). Queries that find more are run again with room for
  /// all they found, so this sets only the cost; tests set it to 1 to exercise that second run.
  int contact_capacity = 0;
};

/// True when the CUDA runtime finds a usable device. Never throws and never aborts, with or without a driver.
bool cudaAvailable();

/// The name of a device, e.g. "NVIDIA H100 80GB HBM3". Throws settle::Error "cuda: ..." when there is none.
std::string cudaDeviceName(int device = 0);

/// The kd-tree backend on a CUDA device: meshes and their kd-trees are uploaded once (plain cudaMalloc), each batch is
/// converted to the geometry's frames on the host, as the CPU backend does, and solved by one kernel launch per pass.
/// Throws settle::Error "cuda: ..." when no device is found or the runtime fails.
std::unique_ptr<QueryBackend> makeCudaBackend(BackendOptions options = {}, CudaOptions cuda = {});

}  // namespace settle
