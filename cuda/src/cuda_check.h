#pragma once
// CUDA runtime errors as settle::Error, one line: "cuda: WHAT: DESCRIPTION (cudaErrorName)".
#include <string>

#include <cuda_runtime_api.h>

#include "settle/error.h"

namespace settle::cuda {

inline std::string errorText(cudaError_t e) {
  return std::string(cudaGetErrorString(e)) + " (" + cudaGetErrorName(e) + ")";
}

inline void check(cudaError_t e, const char* what) {
  if (e == cudaSuccess) return;
  (void)cudaGetLastError();  // clear a non-sticky error so that later calls report their own
  throw Error(std::string("cuda: ") + what + ": " + errorText(e));
}

/// Throws "cuda: no CUDA device found (cudaErrorNoDevice)" (or the driver's reason) unless `device` exists.
void requireDevice(int device);

}  // namespace settle::cuda
