#pragma once
// Files are written to PATH.tmp first and moved over PATH only when complete, so a failure leaves nothing half-written.
#include <string>

namespace settle {

/// The temporary name a write of `path` goes to.
inline std::string temporaryPath(const std::string& path) { return path + ".tmp"; }

/// Finishes a write: moves the temporary file over `path`, or, when `ok` is false or the move fails, removes it and
/// throws settle::Error naming `path`.
void commitWrite(const std::string& path, bool ok);

}  // namespace settle
