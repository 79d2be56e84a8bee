// settle assets: writes the bundled default scene and its meshes, made by the project's own code (asset_shapes.h),
// so `settle demo` needs no downloaded data. Run it again after changing the shapes; the lead commits the output.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands/commands.h"
#include "settle/asset_gripper.h"
#include "settle/asset_shapes.h"
#include "settle/error.h"
#include "settle/io/atomic_write.h"
#include "settle/io/gripper_io.h"
#include "settle/io/mesh_io.h"
#include "settle/io/scene.h"

namespace settle::app {
namespace {

namespace fs = std::filesystem;

void makeFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": cannot create the folder");
}

void report(const Mesh& m, const fs::path& path) {
  std::printf("%-32s %5zu triangles, %.3f x %.3f x %.3f m%s\n", path.string().c_str(), m.triangles.size(),
              m.bounds.sizes().x(), m.bounds.sizes().y(), m.bounds.sizes().z(), m.stats.watertight ? ", watertight" : "");
}

/// The project's own gripper: URDF, link meshes and hand file, loaded back to check them.
void writeGripper(const fs::path& root) {
  const fs::path urdf = root / "grippers" / "settle_hand" / "settle_hand.urdf";
  makeFolder(urdf.parent_path());
  saveGripper(makeSettleHand(), urdf);
  const Gripper g = loadGripper(urdf);
  size_t triangles = 0;
  for (const GripperLink& l : g.links) triangles += l.mesh.triangles.size();
  std::printf("%-32s %zu links, %zu joints, %zu fingers, %zu triangles\n", urdf.string().c_str(), g.links.size(),
              g.joints.size(), g.hand.fingers.size(), triangles);
}

void runAssets(const std::string& out) {
  const fs::path root(out);
  makeFolder(root / "objects");
  makeFolder(root / "areas");
  makeFolder(root / "scenes");
  const Mesh mug = makeMug();
  const Mesh bin = makeBin();
  const Mesh shelf = makeShelf();
  const fs::path mug_path = root / "objects" / "mug.obj", bin_path = root / "areas" / "bin.obj",
                 shelf_path = root / "areas" / "shelf.obj", scene_path = root / "scenes" / "default.json";
  saveMesh(mug, mug_path.string());
  saveMesh(bin, bin_path.string());
  saveMesh(shelf, shelf_path.string());
  const nlohmann::ordered_json scene = {{"schema", kSceneSchema},
                                        {"object", {{"mesh", "../objects/mug.obj"}}},
                                        {"area", {{"mesh", "../areas/bin.obj"}}},
                                        {"gravity", {0, 0, -1}},
                                        // the mug is a closed solid, and its handle's dense vertices would pull a
                                        // vertex mean off its centre of mass; six faces down find its poses
                                        {"planner", {{"spacing", 0.06}, {"orientations", 6}, {"com", "volume"}}}};
  writeFileAtomically(scene.dump(2) + "\n", scene_path.string());
  loadScene(scene_path.string());  // what we wrote must load
  report(mug, mug_path);
  report(bin, bin_path);
  report(shelf, shelf_path);
  std::printf("%-32s the mug in the bin, gravity 0 0 -1\n", scene_path.string().c_str());
  writeGripper(root);
}

}  // namespace

void addAssetsCommand(CLI::App& root) {
  auto* cmd = root.add_subcommand("assets", "write the bundled default scene and the meshes it uses (made by settle)");
  auto out = std::make_shared<std::string>("assets");
  cmd->add_option("--out", *out, "folder to write objects/, areas/, scenes/ and grippers/ into")->capture_default_str();
  cmd->callback([out] { runAssets(*out); });
}

}  // namespace settle::app
