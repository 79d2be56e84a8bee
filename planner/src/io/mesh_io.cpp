// Mesh files in (assimp) and out (OBJ, PLY).
#include "settle/io/mesh_io.h"
#include "settle/io/atomic_write.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "settle/error.h"

namespace settle {
namespace fs = std::filesystem;
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// assimp's messages can span lines; ours are one line.
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  std::string out;
  for (char c : text)
    if (c != ' ' || (!out.empty() && out.back() != ' ')) out.push_back(c);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  if (out.size() > 300) out = out.substr(0, 297) + "...";
  return out.empty() ? std::string("unknown error") : out;
}

/// assimp takes a binary STL whose header starts with "solid" for ASCII and a short one for whatever it reads, so
/// check the size that the triangle count implies before handing it over.
void checkStl(const std::string& path, uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  std::array<char, 512> head{};
  in.read(head.data(), head.size());
  const auto got = static_cast<size_t>(in.gcount());
  if (size >= 84) {
    uint32_t count = 0;
    std::memcpy(&count, head.data() + 80, sizeof count);
    if (84 + 50 * static_cast<uintmax_t>(count) == size) return;  // a well-formed binary STL
  }
  size_t i = 0;
  while (i < got && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  // ASCII: starts with "solid" and reads as text (a stray control byte is allowed; float data is not text)
  size_t binary_bytes = 0;
  for (size_t k = 0; k < got; ++k) {
    const auto c = static_cast<unsigned char>(head[k]);
    binary_bytes += !(c < 128 && (c >= 32 || std::isspace(c)));
  }
  if (got - i >= 5 && std::strncmp(head.data() + i, "solid", 5) == 0 && 20 * binary_bytes < got) return;
  if (size < 84)
    throw Error(path + ": truncated binary STL (" + std::to_string(size) + " bytes, shorter than the 84-byte header)");
  uint32_t count = 0;
  std::memcpy(&count, head.data() + 80, sizeof count);
  throw Error(path + ": truncated binary STL (header says " + std::to_string(count) + " triangles, " +
              std::to_string(84 + 50 * static_cast<uintmax_t>(count)) + " bytes, the file has " +
              std::to_string(size) + ")");
}

/// Debian's assimp reads in float. A text file's "0.3" becomes 0.30000001; the shortest decimal that gives back the
/// same float is what the file said (to float precision), so read that as a double: 0.3 stays 0.3.
double widen(float x) {
  if (!std::isfinite(x)) return x;
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, x).ptr;
  double out = x;
  std::from_chars(text, end, out);
  return out;
}

/// A NaN or infinite coordinate, before post-processing: welding would merge a NaN vertex into another (NaN
/// compares unequal to everything, and the spatial sort then misplaces it), hiding it behind a "degenerate triangle".
/// Named by face: importers copy vertices per face corner, so a vertex's number is not the file's.
void checkFinite(const std::string& path, const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& src = *scene.mMeshes[m];
    for (unsigned f = 0; f < src.mNumFaces; ++f)
      for (unsigned k = 0; k < src.mFaces[f].mNumIndices; ++k) {
        const unsigned v = src.mFaces[f].mIndices[k];
        if (v >= src.mNumVertices) continue;
        const aiVector3D& p = src.mVertices[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          throw Error(path + ": non-finite coordinate (NaN or infinity) in a vertex of face " + std::to_string(f + 1) +
                      (scene.mNumMeshes > 1 ? " of mesh " + std::to_string(m + 1) : std::string()));
      }
  }
}

/// Row-major 4x4 from assimp's matrix (a1..d4 are rows).
Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out.unaryExpr([](double x) { return widen(static_cast<float>(x)); });
}

/// Appends the triangles of node and its children, each in the scene's root frame.
void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent, Mesh& mesh, bool& non_finite) {
  const Eigen::Matrix4d world = parent * toEigen(node.mTransformation);
  const bool mirrored = world.topLeftCorner<3, 3>().determinant() < 0.0;  // keeps outside outside
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& src = *scene.mMeshes[node.mMeshes[m]];
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < src.mNumVertices; ++v) {
      const aiVector3D& p = src.mVertices[v];
      const Vec3 q(widen(p.x), widen(p.y), widen(p.z));
      if (!q.allFinite()) non_finite = true;
      mesh.vertices.push_back((world * q.homogeneous()).head<3>());
    }
    for (unsigned f = 0; f < src.mNumFaces; ++f) {
      const aiFace& face = src.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      if (face.mIndices[0] >= src.mNumVertices || face.mIndices[1] >= src.mNumVertices ||
          face.mIndices[2] >= src.mNumVertices)
        continue;  // validation rejects these; never index past the vertices
      std::array<uint32_t, 3> t{base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]};
      if (mirrored) std::swap(t[1], t[2]);
      mesh.triangles.push_back(t);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], world, mesh, non_finite);
}

Eigen::Matrix4d fileToSettle(const std::string& path, const MeshLoadOptions& options) {
  if (!std::isfinite(options.scale) || !(options.scale > 0.0))
  {
    char text[64];
    std::snprintf(text, sizeof text, "%g", options.scale);
    throw Error(path + ": scale must be a positive finite number, got " + text);
  }
  Eigen::Matrix3d r;
  switch (options.up) {
    case 'z': r.setIdentity(); break;
    case 'y': r << 1, 0, 0, 0, 0, -1, 0, 1, 0; break;  // (x, y, z) -> (x, -z, y)
    case 'x': r << 0, 1, 0, 0, 0, 1, 1, 0, 0; break;   // (x, y, z) -> (y, z, x)
    default: throw Error(path + ": up axis must be x, y or z, got '" + std::string(1, options.up) + "'");
  }
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = options.scale * r;
  return m;
}

}  // namespace

Mesh loadMesh(const std::string& path, const MeshLoadOptions& options) {
  const Eigen::Matrix4d from_file = fileToSettle(path, options);
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw Error(path + ": no such file");
  if (fs::is_directory(status)) throw Error(path + ": is a directory, not a mesh file");
  const uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error(path + ": cannot read the file size: " + ec.message());
  if (!std::ifstream(path, std::ios::binary)) throw Error(path + ": cannot open the file");
  if (size == 0) throw Error(path + ": empty file");
  if (lowerExtension(path) == ".stl") checkStl(path, size);

  Assimp::Importer importer;
  // points and lines are not surfaces: drop them rather than fail on them
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // read first, then check: a file with no faces is "no triangles", not a validation failure
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene == nullptr) throw Error(path + ": cannot read the mesh: " + oneLine(importer.GetErrorString()));
  bool faces = false;
  for (unsigned m = 0; m < scene->mNumMeshes && !faces; ++m)
    for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces && !faces; ++f)
      faces = scene->mMeshes[m]->mNumVertices > 0 && scene->mMeshes[m]->mFaces[f].mNumIndices >= 3;
  if (!faces) throw Error(path + ": no triangles in the file");
  checkFinite(path, *scene);
  scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                       aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr) throw Error(path + ": invalid mesh data: " + oneLine(importer.GetErrorString()));
  Mesh mesh;
  mesh.name = path;
  mesh.from_file = from_file;
  bool non_finite = false;
  if (scene->mRootNode != nullptr) collect(*scene, *scene->mRootNode, from_file, mesh, non_finite);
  if (non_finite) throw Error(path + ": non-finite coordinate (NaN or infinity) in the file");
  if (mesh.triangles.empty()) throw Error(path + ": no triangles in the file");
  finalizeMesh(mesh);
  return mesh;
}

void saveMesh(const Mesh& mesh, const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext != ".obj" && ext != ".ply")
    throw Error(path + ": cannot write '" + ext + "' files; use .obj or .ply");
  const std::string tmp = temporaryPath(path);
  std::FILE* out = std::fopen(tmp.c_str(), "w");
  if (out == nullptr) throw Error(path + ": cannot write: " + std::strerror(errno));
  if (ext == ".obj") {
    std::fprintf(out, "# settle mesh: %zu vertices, %zu triangles\n", mesh.vertices.size(), mesh.triangles.size());
    for (const Vec3& p : mesh.vertices) std::fprintf(out, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    for (const auto& t : mesh.triangles) std::fprintf(out, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
  } else {
    std::fprintf(out,
                 "ply\nformat ascii 1.0\ncomment settle mesh\nelement vertex %zu\nproperty double x\n"
                 "property double y\nproperty double z\nelement face %zu\nproperty list uchar int vertex_indices\n"
                 "end_header\n",
                 mesh.vertices.size(), mesh.triangles.size());
    for (const Vec3& p : mesh.vertices) std::fprintf(out, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    for (const auto& t : mesh.triangles) std::fprintf(out, "3 %u %u %u\n", t[0], t[1], t[2]);
  }
  const bool failed = std::ferror(out) != 0;
  const bool closed = std::fclose(out) == 0;
  commitWrite(path, !failed && closed);
}

}  // namespace settle
