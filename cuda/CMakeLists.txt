# settle_cuda: the CUDA path. Built when nvcc is found; everything runs on the CPU without it.
include(CheckLanguage)
check_language(CUDA)
if(SETTLE_CUDA AND CMAKE_CUDA_COMPILER)
  enable_language(CUDA)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 90)  # Hopper (H100/H200), the cards the project runs on
  endif()
  add_library(settle_cuda STATIC src/query_kernels.cu)
  target_include_directories(settle_cuda PRIVATE ${PROJECT_SOURCE_DIR}/planner/include)
  # The geometry headers are C++17 on purpose (what nvcc and CMake 3.25 agree on); the host code is C++20.
  set_target_properties(settle_cuda PROPERTIES CUDA_STANDARD 17 CUDA_EXTENSIONS OFF)
  target_compile_options(settle_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr>)
  message(STATUS "settle: CUDA kernels built (${CMAKE_CUDA_COMPILER})")
else()
  message(STATUS "settle: CUDA path disabled (no nvcc found or SETTLE_CUDA=OFF)")
endif()
