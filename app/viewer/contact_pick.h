#pragma once
// Picking a contact point in the picture: the one drawn nearest the pointer, within a few pixels of its centre, as a
// person clicks the red ball they mean to inspect.
#include <vector>

#include "settle/render/camera.h"
#include "settle/types.h"

namespace settle::viewer {

/// The index of the point of `points` that `camera` (a picture `width` x `height` pixels) draws nearest pixel (x, y)
/// and within `radius` pixels of it; of two as near, the one nearer the eye. -1 when none is (or every one lies
/// behind the eye).
int pickPoint(const std::vector<Vec3>& points, const render::Camera& camera, int width, int height, double x, double y,
              double radius);

}  // namespace settle::viewer
