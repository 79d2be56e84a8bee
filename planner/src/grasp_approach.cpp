#include "settle/grasp_approach.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "settle/error.h"

namespace settle {
namespace {

double triangleArea(const Mesh& m, int t) {
  const auto& f = m.triangles[t];
  return 0.5 * (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).norm();
}

Vec3 triangleCentroid(const Mesh& m, int t) {
  const auto& f = m.triangles[t];
  return (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]) / 3.0;
}

// Any unit vector perpendicular to n.
Vec3 perpendicular(const Vec3& n) {
  const Vec3 e = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(e).normalized();
}

}  // namespace

std::vector<SurfacePatch> surfacePatches(const Mesh& mesh, double max_angle) {
  const int n = static_cast<int>(mesh.triangles.size());
  std::vector<std::vector<int>> neighbours(n);
  for (const MeshEdge& e : mesh.edges)
    if (e.face[0] >= 0 && e.face[1] >= 0) {
      neighbours[e.face[0]].push_back(e.face[1]);
      neighbours[e.face[1]].push_back(e.face[0]);
    }
  std::vector<double> area(n);
  for (int t = 0; t < n; ++t) area[t] = triangleArea(mesh, t);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[a] > area[b]; });

  const double min_cos = std::cos(max_angle);
  std::vector<int> owner(n, -1);
  std::vector<SurfacePatch> patches;
  for (int seed : order) {
    if (owner[seed] >= 0) continue;
    SurfacePatch p;
    const Vec3 seed_normal = mesh.face_normals[seed];
    std::vector<int> stack{seed};
    owner[seed] = static_cast<int>(patches.size());
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      p.triangles.push_back(t);
      for (int u : neighbours[t])
        if (owner[u] < 0 && mesh.face_normals[u].dot(seed_normal) >= min_cos) {
          owner[u] = owner[seed];
          stack.push_back(u);
        }
    }
    Vec3 c = Vec3::Zero(), nsum = Vec3::Zero();
    for (int t : p.triangles) {
      p.area += area[t];
      c += area[t] * triangleCentroid(mesh, t);
      nsum += area[t] * mesh.face_normals[t];
    }
    c /= std::max(p.area, 1e-300);
    p.normal = nsum.norm() > 0 ? Vec3(nsum.normalized()) : seed_normal;
    // a curved patch's centroid lies off its surface: use the centroid of its triangle nearest to it
    int nearest = p.triangles[0];
    for (int t : p.triangles)
      if ((triangleCentroid(mesh, t) - c).squaredNorm() < (triangleCentroid(mesh, nearest) - c).squaredNorm())
        nearest = t;
    p.centre = triangleCentroid(mesh, nearest);
    patches.push_back(std::move(p));
  }
  std::stable_sort(patches.begin(), patches.end(),
                   [](const SurfacePatch& a, const SurfacePatch& b) { return a.area > b.area; });
  return patches;
}

Vec3 mainAxis(const Mesh& mesh) {
  if (mesh.vertices.empty()) throw Error(mesh.name + ": no vertices for the main axis");
  Vec3 mean = Vec3::Zero();
  for (const Vec3& v : mesh.vertices) mean += v;
  mean /= double(mesh.vertices.size());
  Mat3 cov = Mat3::Zero();
  for (const Vec3& v : mesh.vertices) cov += (v - mean) * (v - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
  return eig.eigenvectors().col(2).normalized();  // eigenvalues ascend
}

std::vector<ApproachCandidate> approachCandidates(const Gripper& gripper, const std::vector<SurfacePatch>& patches,
                                                  const Vec3& main_axis, const Vec3& centre, double radius,
                                                  double hand_radius, int turns) {
  if (turns < 1) throw Error("approach candidates: turns must be at least 1");
  const Hand& hand = gripper.hand;
  // The fixed finger's first closing axis in the palm frame (the hand's own x-y plane is the palm plane).
  Vec3 finger_axis = Vec3::UnitY();
  if (!hand.fingers.empty()) {
    const Finger* fixed = &hand.fingers[0];
    for (const Finger& f : hand.fingers)
      if (f.fixed) {
        fixed = &f;
        break;
      }
    if (!fixed->closing_joints.empty()) {
      const GripperJoint& j = gripper.joints[fixed->closing_joints[0]];
      const Vec3 in_root = rigidPose(gripper, j.parent_link).linear() * j.origin.linear() * j.axis;
      finger_axis = hand.palm.linear().transpose() * in_root;
    }
  }
  Vec3 finger_in_plane(finger_axis.x(), finger_axis.y(), 0);
  if (finger_in_plane.norm() < 1e-9) finger_in_plane = Vec3::UnitY();  // along the approach: any turn will do
  const double finger_angle = std::atan2(finger_in_plane.y(), finger_in_plane.x());

  std::vector<ApproachCandidate> out;
  for (size_t i = 0; i < patches.size(); ++i) {
    const SurfacePatch& p = patches[i];
    const Vec3 approach = -p.normal;
    // the palm frame's x and y span the plane normal to the approach; lay its first direction along the main axis
    Vec3 along = main_axis - main_axis.dot(approach) * approach;
    along = along.norm() > 1e-6 ? Vec3(along.normalized()) : perpendicular(approach);
    // standoff s: |patch centre + s n - centre| >= radius + hand radius, the open hand clear of the bounding sphere
    const Vec3 d = p.centre - centre;
    const double b = p.normal.dot(d), reach = radius + hand_radius;
    const double s = std::max(0.0, -b + std::sqrt(std::max(0.0, b * b - d.squaredNorm() + reach * reach))) +
                     1e-3 * reach;
    for (int k = 0; k < turns; ++k) {
      const double turn = 2 * std::numbers::pi * k / turns - finger_angle;
      const Vec3 x0 = along, y0 = approach.cross(x0);
      Mat3 r;
      r.col(0) = std::cos(turn) * x0 + std::sin(turn) * y0;
      r.col(2) = approach;
      r.col(1) = r.col(2).cross(r.col(0));
      Pose palm = Pose::Identity();
      palm.linear() = r;
      palm.translation() = p.centre + s * p.normal;
      ApproachCandidate c;
      c.patch = static_cast<int>(i);
      c.turn = k;
      c.base = palm * hand.palm.inverse();
      c.approach = approach;
      c.standoff = s;
      out.push_back(c);
    }
  }
  return out;
}

double openHandRadius(const Gripper& gripper, const std::vector<std::string>& presets) {
  double r = 0;
  const Vec3 palm = gripper.hand.palm.translation();
  std::vector<std::string> all = presets;
  if (all.empty()) all.push_back("");
  for (const std::string& p : all) {
    const std::vector<Pose> poses = linkPoses(gripper, openValues(gripper, p));
    for (size_t l = 0; l < gripper.links.size(); ++l)
      for (const Vec3& v : gripper.links[l].mesh.vertices) r = std::max(r, (poses[l] * v - palm).norm());
  }
  return r;
}

}  // namespace settle
