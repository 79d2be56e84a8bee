#pragma once
// Where the grasp trees start (paper, Section 4, "Grasp Planner"): the surface patches of the object, and for each an
// approach of the open hand along the patch's negative normal, the palm origin on the patch's normal ray, turned
// about the approach axis so that the fixed finger's first joint axis lies along the object's main axis.
#include <vector>

#include "settle/gripper.h"
#include "settle/mesh.h"

namespace settle {

/// A connected region of triangles whose normals stay within a cone: the paper's "surface patch".
struct SurfacePatch {
  Vec3 centre = Vec3::Zero();  // area-weighted centroid of its triangles, moved onto the nearest of them
  Vec3 normal = Vec3::UnitZ(); // area-weighted mean of the outward face normals, unit
  double area = 0;
  std::vector<int> triangles;
};

/// Grows patches over shared edges from the largest triangle left, taking a neighbour while its normal is within
/// max_angle (radians) of the patch's seed normal. Every triangle ends in exactly one patch; largest first.
std::vector<SurfacePatch> surfacePatches(const Mesh& mesh, double max_angle);

/// The unit direction of largest spread of the vertices (principal axis of their covariance).
Vec3 mainAxis(const Mesh& mesh);

/// One start of a grasp tree: the gripper's base (root link) pose with the palm on the patch's normal ray, far
/// enough out that the open hand clears the object's bounding sphere.
struct ApproachCandidate {
  int patch = 0;
  int turn = 0;                   // 0: aligned with the main axis; k: turned by k * 2 pi / turns more
  Pose base = Pose::Identity();   // root link frame -> object frame
  Vec3 approach = Vec3::UnitZ();  // unit, toward the object (the patch's negative normal)
  double standoff = 0;            // palm origin's distance from the patch centre along the normal
};

/// The open hand's size: the largest distance of any link's geometry from the palm origin with the hand open in
/// `preset`, over every preset.
double openHandRadius(const Gripper& gripper, const std::vector<std::string>& presets);

/// Candidates for every patch and `turns` turns about the approach axis (at least 1). hand_radius: the largest
/// distance of the open hand's geometry from the palm origin; `centre`, `radius`: the object's bounding sphere.
/// The fixed finger (the first finger marked fixed, else the first finger) sets the turn: its first closing joint's
/// axis, projected onto the palm plane, is laid along the object's main axis projected likewise.
std::vector<ApproachCandidate> approachCandidates(const Gripper& gripper, const std::vector<SurfacePatch>& patches,
                                                  const Vec3& main_axis, const Vec3& centre, double radius,
                                                  double hand_radius, int turns);

}  // namespace settle
