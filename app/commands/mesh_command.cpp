// settle mesh info: what the loader sees in a mesh file, optionally simplified and written out.
#include <cstdio>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands/cli_checks.h"
#include "commands/common.h"
#include "commands/commands.h"
#include "settle/io/mesh_io.h"
#include "settle/simplify.h"

namespace settle::app {
namespace {

struct MeshInfoOptions {
  std::string file;
  double scale = 1.0;
  std::string up = "z";
  size_t triangles = 0;  // 0: no simplification
  std::string out;
  bool json = false;
};

nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json report(const Mesh& loaded, const Mesh& mesh, const MeshInfoOptions& o) {
  const MeshStats& s = mesh.stats;
  const MeshStats& l = loaded.stats;
  nlohmann::json j;
  j["file"] = o.file;
  j["scale"] = o.scale;
  j["up"] = o.up;
  j["triangles"] = mesh.triangles.size();
  j["vertices"] = mesh.vertices.size();
  j["edges"] = mesh.edges.size();
  j["bounds"] = {{"min", vec(mesh.bounds.min())}, {"max", vec(mesh.bounds.max())}, {"size", vec(mesh.bounds.sizes())}};
  j["open_edges"] = s.open_edges;
  j["nonmanifold_edges"] = s.nonmanifold_edges;
  j["inconsistent_edges"] = s.inconsistent_edges;
  j["components"] = s.components;
  j["watertight"] = s.watertight;
  // what cleaning did to the file as loaded
  j["input_triangles"] = l.input_triangles;
  j["input_vertices"] = l.input_vertices;
  j["degenerate_removed"] = l.degenerate_removed;
  j["vertices_welded"] = l.welded_vertices;
  j["duplicate_faces_removed"] = l.duplicate_faces_removed;
  j["flipped_faces"] = l.flipped_faces;
  if (o.triangles > 0)
    j["simplified"] = {{"target", o.triangles}, {"from_triangles", loaded.triangles.size()}};
  if (!o.out.empty()) j["written"] = o.out;
  return j;
}

void printText(const nlohmann::json& j) {
  auto v3 = [](const nlohmann::json& a) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.6g %.6g %.6g", a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
    return std::string(buf);
  };
  auto n = [&](const char* key) { return j[key].get<size_t>(); };
  std::printf("file                     %s\n", j["file"].get<std::string>().c_str());
  if (j.contains("simplified"))
    std::printf("simplified               %zu -> %zu triangles (target %zu)\n",
                j["simplified"]["from_triangles"].get<size_t>(), n("triangles"),
                j["simplified"]["target"].get<size_t>());
  std::printf("triangles                %zu\n", n("triangles"));
  std::printf("vertices                 %zu\n", n("vertices"));
  std::printf("unique edges             %zu\n", n("edges"));
  std::printf("bounds min               %s\n", v3(j["bounds"]["min"]).c_str());
  std::printf("bounds max               %s\n", v3(j["bounds"]["max"]).c_str());
  std::printf("bounds size              %s\n", v3(j["bounds"]["size"]).c_str());
  std::printf("open edges               %zu\n", n("open_edges"));
  std::printf("non-manifold edges       %zu\n", n("nonmanifold_edges"));
  std::printf("inconsistent edges       %zu\n", n("inconsistent_edges"));
  std::printf("components               %zu\n", n("components"));
  std::printf("watertight               %s\n", j["watertight"].get<bool>() ? "yes" : "no");
  std::printf("as loaded: %zu triangles, %zu vertices in the file; %zu degenerate triangles removed, %zu vertices "
              "welded, %zu duplicate faces removed, %zu faces flipped\n",
              n("input_triangles"), n("input_vertices"), n("degenerate_removed"), n("vertices_welded"),
              n("duplicate_faces_removed"), n("flipped_faces"));
  if (j.contains("written")) std::printf("written                  %s\n", j["written"].get<std::string>().c_str());
}

void runMeshInfo(const MeshInfoOptions& o) {
  MeshLoadOptions load;
  load.scale = o.scale;
  load.up = o.up.empty() ? 'z' : o.up[0];
  const Mesh loaded = loadMesh(o.file, load);
  const Mesh mesh = o.triangles > 0 ? simplifyMesh(loaded, o.triangles) : loaded;
  if (!o.out.empty()) {
    requireNotInput(o.out, {o.file});
    saveMesh(mesh, o.out);
  }
  const nlohmann::json j = report(loaded, mesh, o);
  if (o.json)
    std::printf("%s\n", j.dump(2).c_str());
  else
    printText(j);
}

}  // namespace

void addMeshCommand(CLI::App& root) {
  CLI::App* mesh = root.add_subcommand("mesh", "Mesh files: what the loader sees, simplification");
  mesh->require_subcommand(1);
  auto opts = std::make_shared<MeshInfoOptions>();
  CLI::App* info = mesh->add_subcommand("info", "Load a mesh and report triangles, edges, bounds and defects");
  info->add_option("file", opts->file, "Mesh file (OBJ, STL, PLY, OFF, glTF/GLB, DAE, ...)")->required();
  // a non-positive or non-finite scale is rejected by loadMesh, with the file named
  info->add_option("--scale", opts->scale, "Multiply file coordinates by this (0.01 for centimetres)");
  info->add_option("--up", opts->up, "The file's up axis")->check(CLI::IsMember({"x", "y", "z"}));
  info->add_option("--triangles", opts->triangles, "Simplify to at most this many triangles first")
      ->check(triangleTarget(false));
  info->add_option("--out", opts->out, "Write the (simplified) mesh here: .obj or .ply");
  info->add_flag("--json", opts->json, "Print a JSON object instead of text");
  info->callback([opts] { runMeshInfo(*opts); });
}

}  // namespace settle::app
