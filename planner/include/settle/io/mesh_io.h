#pragma once
// Mesh files in and out. Loading goes through assimp; every error names the file.
#include <string>

#include "settle/mesh.h"

namespace settle {

/// The file's units and up axis. Loaded meshes are converted to metres, Z up.
struct MeshLoadOptions {
  double scale = 1.0;  // multiply file coordinates by this (0.01 for centimetres)
  char up = 'z';       // the file's up axis: 'x', 'y' or 'z'
};

/// Loads OBJ, STL (ASCII and binary), PLY, OFF, glTF/GLB, DAE and whatever else assimp reads, merges all its meshes,
/// applies units and up axis, and finalizes it (finalizeMesh). Throws settle::Error naming the file for a missing or
/// unreadable file, a truncated binary STL, a file without triangles, non-finite coordinates, or bad options (an up
/// axis other than x, y, z; a scale that is not positive and finite).
Mesh loadMesh(const std::string& path, const MeshLoadOptions& options = {});

/// Writes OBJ or PLY, chosen by the extension. Writes to a temporary file first, so a failure leaves nothing behind.
void saveMesh(const Mesh& mesh, const std::string& path);

}  // namespace settle
