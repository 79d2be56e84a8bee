#pragma once
// Files are written to PATH.tmp first and moved over PATH only when complete, so a failure leaves nothing half-written.
#include <string>

namespace settle {

/// The temporary name a write of `path` goes to.
inline std::string temporaryPath(const std::string& path) { return path + ".tmp"; }

/// Finishes a write: moves the temporary file over `path`, or, when `ok` is false, the move fails or `path` is a
/// read-only file (no write permission for anyone), removes it and throws settle::Error naming `path`.
void commitWrite(const std::string& path, bool ok);

/// Writes `text` to `path` through its temporary file; throws settle::Error naming `path` when it cannot.
void writeFileAtomically(const std::string& text, const std::string& path);

/// Throws settle::Error naming `path` unless a file can be written there: its folder exists, is a folder and is
/// writable, and `path` is not a read-only file. Asked before a long run, so that a typo in an output path fails at
/// once rather than after the planning.
void requireWritable(const std::string& path);
/// The same for a folder that a run will create (with its parents): the nearest one that exists must be a writable
/// folder.
void requireCreatableFolder(const std::string& dir);

}  // namespace settle
