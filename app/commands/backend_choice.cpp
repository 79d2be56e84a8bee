#include "commands/backend_choice.h"

#include <fstream>

#include "settle/error.h"
#ifdef SETTLE_HAVE_CUDA
#include "settle/cuda_backend.h"
#endif

namespace settle::app {

bool cudaCompiledIn() {
#ifdef SETTLE_HAVE_CUDA
  return true;
#else
  return false;
#endif
}

std::string resolveBackend(const std::string& choice) {
  if (choice != "auto" && choice != "cpu" && choice != "cuda")
    throw Error("--backend: expected auto, cpu or cuda, got '" + choice + "'");
  // auto is the CPU, device or not: on every workload measured the CUDA backend is slower than the CPU's cores (on an
  // H200 against 16 cores, 0.07x for W0 rotations, 4-6x longer planning; tests/bench/RESULTS.md, session 9). It goes
  // back to the GPU when the GPU wins.
  if (choice != "cuda") return "cpu";
#ifdef SETTLE_HAVE_CUDA
  if (cudaAvailable()) return "cuda";
  try {
    (void)cudaDeviceName();  // throws the runtime's reason: "cuda: no CUDA device found (cudaErrorNoDevice)"
  } catch (const Error& e) {
    throw Error(std::string("--backend ") + e.what() + "; use --backend cpu");  // "--backend cuda: no ..."
  }
  throw Error("--backend cuda: no CUDA device found; use --backend cpu");
#else
  throw Error("--backend cuda: this build has no CUDA backend (nvcc was not found); use --backend cpu");
#endif
}

std::unique_ptr<QueryBackend> makeBackend(const std::string& choice, const BackendOptions& options) {
#ifdef SETTLE_HAVE_CUDA
  if (resolveBackend(choice) == "cuda") return makeCudaBackend(options);
#else
  (void)resolveBackend(choice);
#endif
  return makeCpuBackend(options);
}

std::string backendDevice(const QueryBackend& backend) {
#ifdef SETTLE_HAVE_CUDA
  if (backend.name() == "cuda") return cudaDeviceName();
#endif
  (void)backend;
  return cpuModel();
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const size_t start = line.find_first_not_of(" \t", line.find(':') + 1);
      if (line.find(':') != std::string::npos && start != std::string::npos) return line.substr(start);
    }
  return "unknown";
}

}  // namespace settle::app
