# settle_cuda: the CUDA backend. Built when nvcc is found; everything runs on the CPU without it.
include(CheckLanguage)
check_language(CUDA)
if(SETTLE_CUDA AND CMAKE_CUDA_COMPILER)
  message(STATUS "settle: CUDA backend enabled (${CMAKE_CUDA_COMPILER})")
else()
  message(STATUS "settle: CUDA backend disabled (no nvcc found or SETTLE_CUDA=OFF)")
endif()
