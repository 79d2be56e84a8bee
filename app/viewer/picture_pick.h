#pragma once
// What lies under the pointer in the picture, for a click that asks: a contact point (the one drawn nearest the
// pointer, within a few pixels of its centre, as a person clicks the ball they mean), else the first mesh the
// pointer's ray meets (the object, the area, or a gripper link, by name).
#include <optional>
#include <string>
#include <vector>

#include "settle/render/camera.h"
#include "settle/render/scene_builder.h"
#include "settle/types.h"

namespace settle::viewer {

/// The index of the point of `points` that `camera` (a picture `width` x `height` pixels) draws nearest pixel (x, y)
/// and within `radius` pixels of it; of two as near, the one nearer the eye. -1 when none is (or every one lies
/// behind the eye).
int pickPoint(const std::vector<Vec3>& points, const render::Camera& camera, int width, int height, double x, double y,
              double radius);

/// The ray from the eye through pixel (x, y) (its direction a unit vector).
struct PictureRay {
  Vec3 origin, direction;
};
PictureRay rayThrough(const render::Camera& camera, int width, int height, double x, double y);

struct MeshHit {
  std::string what;  // "object", "area" or "link NAME"
  Vec3 point;        // world
  double distance;   // from the ray's origin
};
/// The first of `content`'s meshes (object, area, gripper links) that `ray` meets, where; none when it meets none.
std::optional<MeshHit> pickMesh(const render::SceneContent& content, const PictureRay& ray);

}  // namespace settle::viewer
