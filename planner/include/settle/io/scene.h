#pragma once
// Scene files (schema "settle.scene/1", JSON): which object and area, where they stand, their units and up axis,
// gravity, the gripper and planner parameters. Every error names the file and the key.
#include <optional>
#include <set>
#include <string>

#include "settle/io/mesh_io.h"
#include "settle/mesh.h"
#include "settle/placement.h"
#include "settle/types.h"

namespace settle {

inline constexpr const char* kSceneSchema = "settle.scene/1";

/// One mesh of a scene.
struct SceneMesh {
  std::string path;       // as written in the file
  std::string resolved;   // relative paths resolved against the scene file's folder
  MeshLoadOptions load;   // "scale" and "up"
  Pose pose = Pose::Identity();  // maps the loaded mesh (metres, Z up) into the world
};

/// The placement planner's parameters a scene sets in its "planner" object, named as settle place's options are
/// (spacing, depth, orientations, top, friction, tipping_angle, support, balance, com: vertex, surface or volume):
/// what the scene needs to be planned well (the bundled mug's handle pulls a vertex mean off its centre of mass).
/// Those it does not set are empty.
struct ScenePlacement {
  std::optional<double> spacing, friction, tipping_angle, support;
  std::optional<int> depth, orientations, top;
  std::optional<bool> balance;
  std::optional<CentreOfMass> com;

  /// `params` with the values set here, but for the names in `keep` (options given on the command line win).
  PlacementParams over(PlacementParams params, const std::set<std::string>& keep = {}) const;
};

struct Scene {
  std::string file;  // the scene file, for messages
  SceneMesh object;
  std::optional<SceneMesh> area;
  Vec3 gravity{0, 0, -1};      // unit
  std::string gripper_json;    // the "gripper" object as JSON text; empty when absent (defined by a later issue)
  std::string planner_json;    // the "planner" object as JSON text; empty when absent
  ScenePlacement placement;    // what the "planner" object sets, checked
};

/// Parses and checks a scene file: schema, known keys only, types, rigid poses, mesh files that exist.
/// Throws settle::Error "FILE: KEY: problem" otherwise.
Scene loadScene(const std::string& path);
/// The same from JSON text; `file` names it in messages and relative paths resolve against its folder.
Scene parseScene(const std::string& text, const std::string& file);

/// Writes `scene` as a settle.scene/1 file at `path` (through a temporary file): absolute mesh paths, poses, units,
/// up axes, gravity, and the gripper and planner objects as they are (so paths in the gripper object should be
/// absolute). Throws settle::Error naming `path` when it cannot.
void writeScene(const Scene& scene, const std::string& path);

/// Loads a scene mesh with its units and up axis (loadMesh), naming the scene and key in errors.
Mesh loadSceneMesh(const Scene& scene, const SceneMesh& mesh, const std::string& key);

}  // namespace settle
