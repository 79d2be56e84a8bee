# settle_cuda: the CUDA backend. Built when nvcc is found; everything runs on the CPU without it.
include(CheckLanguage)
check_language(CUDA)
if(SETTLE_CUDA AND CMAKE_CUDA_COMPILER)
  enable_language(CUDA)
  find_package(CUDAToolkit REQUIRED)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 90)  # Hopper (H100/H200), the cards the project runs on
  endif()
  add_library(settle_cuda STATIC src/query_kernels.cu src/cuda_backend.cpp src/cuda_device.cpp)
  target_include_directories(settle_cuda PUBLIC include PRIVATE src ${PROJECT_SOURCE_DIR}/planner/src)
  # The static runtime: the binary then needs only the driver (libcuda) on the machine it runs on.
  target_link_libraries(settle_cuda PUBLIC settle_core PRIVATE CUDA::cudart_static)
  # The geometry headers are C++17 on purpose (what nvcc and CMake 3.25 agree on); the host code is C++20.
  set_target_properties(settle_cuda PROPERTIES CUDA_STANDARD 17 CUDA_EXTENSIONS OFF CUDA_RUNTIME_LIBRARY Static)
  # No fused multiply-add contraction: the host compiler emits none, so both backends round alike.
  target_compile_options(settle_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr --fmad=false>
                                             $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra>)
  message(STATUS "settle: CUDA backend built (${CMAKE_CUDA_COMPILER})")
else()
  message(STATUS "settle: CUDA path disabled (no nvcc found or SETTLE_CUDA=OFF)")
endif()
