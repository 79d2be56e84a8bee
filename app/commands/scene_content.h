#pragma once
// What a picture shows of the meshes a command was given: a scene file's, or an object (and area) named on the
// command line. settle snapshot and settle view both start from it.
#include <string>

#include "settle/io/scene.h"
#include "settle/render/scene_builder.h"
#include "settle/types.h"

namespace settle::app {

/// The scene's object and area at their poses, and its gravity, titled by the file's name.
render::SceneContent sceneContent(const Scene& scene);

/// The object at `pose` and, unless `area` is empty, the area at identity, both read with `up` (x, y or z) and
/// `scale`, titled "OBJECT" or "OBJECT in AREA". Throws settle::Error for a bad up axis or scale, or a mesh that does
/// not load.
render::SceneContent meshesContent(const std::string& object, const std::string& area, const std::string& up,
                                   double scale, const Pose& pose);

}  // namespace settle::app
