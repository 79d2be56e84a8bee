// Finding the CUDA device: a clean "no" without a GPU or driver, a one-line error where one is required.
#include <string>

#include <cuda_runtime_api.h>

#include "cuda_check.h"
#include "settle/cuda_backend.h"

namespace settle {
namespace cuda {

void requireDevice(int device) {
  int count = 0;
  const cudaError_t e = cudaGetDeviceCount(&count);
  if (e != cudaSuccess || count == 0) {
    (void)cudaGetLastError();
    throw Error(std::string("cuda: no CUDA device found (") + cudaGetErrorName(e == cudaSuccess ? cudaErrorNoDevice : e) +
                ")");
  }
  if (device < 0 || device >= count)
    throw Error("cuda: device " + std::to_string(device) + " does not exist (" + std::to_string(count) + " found)");
}

}  // namespace cuda

bool cudaAvailable() {
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess) {
    (void)cudaGetLastError();  // no driver or no device: the runtime reports it, we answer no
    return false;
  }
  return count > 0;
}

std::string cudaDeviceName(int device) {
  cuda::requireDevice(device);
  cudaDeviceProp p{};
  cuda::check(cudaGetDeviceProperties(&p, device), "cudaGetDeviceProperties");
  return p.name;
}

}  // namespace settle
