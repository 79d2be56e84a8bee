#pragma once
// SETTLE_HD marks geometry compiled by both the host compiler and nvcc.
#if defined(__CUDACC__)
#define SETTLE_HD __host__ __device__ __forceinline__
#else
#define SETTLE_HD inline
#endif
