#pragma once
// --backend auto|cpu|cuda, in one place for every command: which QueryBackend to build, and what it runs on.
#include <memory>
#include <string>

#include "settle/backend.h"

namespace settle::app {

/// Whether this build has the CUDA backend (settle_cuda was built).
bool cudaCompiledIn();

/// "cpu" or "cuda" for a --backend value: auto is cuda where this build has it and a device is present, else cpu.
/// Throws settle::Error for an unknown name, or for cuda without the CUDA backend or without a device.
std::string resolveBackend(const std::string& choice);

/// The backend a --backend value names (see resolveBackend), built with `options`.
std::unique_ptr<QueryBackend> makeBackend(const std::string& choice, const BackendOptions& options);

/// What a backend runs on: the GPU's name for cuda, the CPU model otherwise.
std::string backendDevice(const QueryBackend& backend);

/// The CPU model from /proc/cpuinfo, or "unknown".
std::string cpuModel();

}  // namespace settle::app
