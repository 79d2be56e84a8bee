#include "commands/scene_content.h"

#include <filesystem>
#include <memory>

#include "settle/error.h"
#include "settle/io/mesh_io.h"

namespace settle::app {
namespace {

namespace fs = std::filesystem;

std::shared_ptr<const Mesh> shareMesh(Mesh mesh) { return std::make_shared<const Mesh>(std::move(mesh)); }

}  // namespace

render::SceneContent sceneContent(const Scene& scene) {
  render::SceneContent content;
  content.title = fs::path(scene.file).filename().string();
  content.object = render::PlacedMesh{shareMesh(loadSceneMesh(scene, scene.object, "object")), scene.object.pose};
  if (scene.area)
    content.area = render::PlacedMesh{shareMesh(loadSceneMesh(scene, *scene.area, "area")), scene.area->pose};
  content.gravity = scene.gravity;
  return content;
}

render::SceneContent meshesContent(const std::string& object, const std::string& area, const std::string& up,
                                   double scale, const Pose& pose) {
  if (up.size() != 1 || up.find_first_of("xyz") != 0) throw Error("--up: expected x, y or z, got '" + up + "'");
  if (!(scale > 0)) throw Error("--scale: must be positive");
  const MeshLoadOptions load{scale, up[0]};
  render::SceneContent content;
  content.title = fs::path(object).filename().string();
  content.object = render::PlacedMesh{shareMesh(loadMesh(object, load)), pose};
  if (!area.empty()) {
    content.area = render::PlacedMesh{shareMesh(loadMesh(area, load)), Pose::Identity()};
    content.title += " in " + fs::path(area).filename().string();
  }
  return content;
}

}  // namespace settle::app
