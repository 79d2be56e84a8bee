#pragma once
// A typed device allocation (plain cudaMalloc, never managed memory), owned and move-only, with synchronous copies.
#include <cstddef>
#include <utility>

#include <cuda_runtime_api.h>

#include "cuda_check.h"

namespace settle::cuda {

template <class T>
class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  explicit DeviceBuffer(size_t n) { resize(n); }
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  DeviceBuffer(DeviceBuffer&& o) noexcept : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
  DeviceBuffer& operator=(DeviceBuffer&& o) noexcept {
    if (this != &o) {
      release();
      data_ = std::exchange(o.data_, nullptr);
      size_ = std::exchange(o.size_, 0);
    }
    return *this;
  }
  ~DeviceBuffer() { release(); }

  /// Drops the contents; the buffer then holds exactly n elements.
  void resize(size_t n) {
    release();
    if (n == 0) return;
    check(cudaMalloc(reinterpret_cast<void**>(&data_), n * sizeof(T)), "cudaMalloc");
    size_ = n;
  }
  /// Grows (dropping the contents) when fewer than n elements fit; scratch buffers reused across batches.
  T* reserve(size_t n) {
    if (n > size_) resize(n + n / 2);
    return data_;
  }
  void upload(const T* host, size_t n, size_t offset = 0) {
    if (n) check(cudaMemcpy(data_ + offset, host, n * sizeof(T), cudaMemcpyHostToDevice), "copy to the device");
  }
  void download(T* host, size_t n, size_t offset = 0) const {
    if (n) check(cudaMemcpy(host, data_ + offset, n * sizeof(T), cudaMemcpyDeviceToHost), "copy from the device");
  }

  T* data() const { return data_; }
  size_t size() const { return size_; }

 private:
  void release() noexcept {
    if (data_) (void)cudaFree(data_);  // never throws: a failed free in a destructor has nowhere to go
    data_ = nullptr;
    size_ = 0;
  }
  T* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace settle::cuda
