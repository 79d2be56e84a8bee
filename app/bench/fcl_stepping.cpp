#include "bench/fcl_stepping.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>

namespace settle::bench {

struct FclMesh::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> model;
};

FclMesh::FclMesh(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  impl_->model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  impl_->model->beginModel(static_cast<int>(tris.size()), static_cast<int>(points.size()));
  impl_->model->addSubModel(points, tris);
  impl_->model->endModel();
}

FclMesh::~FclMesh() = default;

bool fclCollide(const FclMesh& a, const Pose& pose_a, const FclMesh& b, const Pose& pose_b) {
  fcl::CollisionRequestd request;  // one contact is enough: stop at the first intersecting pair
  fcl::CollisionResultd result;
  fcl::collide(a.impl().model.get(), pose_a, b.impl().model.get(), pose_b, request, result);
  return result.isCollision();
}

double fclDistance(const FclMesh& a, const Pose& pose_a, const FclMesh& b, const Pose& pose_b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(a.impl().model.get(), pose_a, b.impl().model.get(), pose_b, request, result);
  return result.min_distance;
}

Pose translatedPose(const TranslationQuery& q, double distance) {
  Pose p = q.moving_pose;
  p.pretranslate(distance * q.direction);
  return p;
}

Pose rotatedPose(const RotationQuery& q, double angle) {
  const Eigen::AngleAxisd r(angle, q.axis);
  Pose turn = Pose::Identity();
  turn.linear() = r.toRotationMatrix();
  turn.translation() = q.axis_point - turn.linear() * q.axis_point;
  return turn * q.moving_pose;
}

namespace {

/// Steps amounts 0, step, 2 step, ... up to max, then bisects the first colliding step.
template <class Collides>
Motion stepThenBisect(double max, double step, double precision, Collides&& collides) {
  if (collides(0.0)) return {0.0, true};
  const int steps = static_cast<int>(std::ceil(max / step));
  double prev = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double at = std::min(k * step, max);
    if (collides(at)) {
      double lo = prev, hi = at;
      while (hi - lo > precision) {
        const double mid = 0.5 * (lo + hi);
        (collides(mid) ? hi : lo) = mid;
      }
      return {lo, true};
    }
    prev = at;
  }
  return {max, false};
}

}  // namespace

Motion fclStepTranslate(const FclMesh& moving, const FclMesh& fixed, const TranslationQuery& q, double step,
                        double precision) {
  const double max = std::isfinite(q.max_distance) ? q.max_distance : 1e3 * step;
  return stepThenBisect(max, step, precision, [&](double s) {
    return fclCollide(moving, translatedPose(q, s), fixed, q.fixed_pose);
  });
}

Motion fclStepRotate(const FclMesh& moving, const FclMesh& fixed, const RotationQuery& q, double step,
                     double precision) {
  return stepThenBisect(q.max_angle, step, precision, [&](double a) {
    return fclCollide(moving, rotatedPose(q, a), fixed, q.fixed_pose);
  });
}

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    const Vec3 v(g(rng), g(rng), g(rng));
    if (v.norm() > 1e-6) return v.normalized();
  }
}

Mat3 randomOrientation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
    if (q.norm() > 1e-6) return q.normalized().toRotationMatrix();
  }
}

std::vector<NearContactPose> sampleNearContact(const Mesh& moving, const Mesh& fixed, const FclMesh& fcl_moving,
                                               const FclMesh& fcl_fixed, size_t count, double tolerance,
                                               std::mt19937_64& rng) {
  std::vector<double> cumulative;
  cumulative.reserve(fixed.triangles.size());
  double total = 0;
  for (const auto& t : fixed.triangles) {
    const Vec3& a = fixed.vertices[t[0]];
    total += 0.5 * (fixed.vertices[t[1]] - a).cross(fixed.vertices[t[2]] - a).norm();
    cumulative.push_back(total);
  }
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double size = moving.diagonal();
  std::vector<NearContactPose> out;
  for (size_t attempt = 0; out.size() < count && attempt < 200 * count + 1000; ++attempt) {
    const size_t f = std::min<size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), u01(rng) * total) - cumulative.begin(),
        fixed.triangles.size() - 1);
    const auto& t = fixed.triangles[f];
    double b1 = u01(rng), b2 = u01(rng);
    if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
    NearContactPose s;
    s.surface_point = fixed.vertices[t[0]] + b1 * (fixed.vertices[t[1]] - fixed.vertices[t[0]]) +
                      b2 * (fixed.vertices[t[2]] - fixed.vertices[t[0]]);
    s.surface_normal = fixed.face_normals[f];
    const Mat3 r = randomOrientation(rng);
    // the vertex that reaches furthest toward the surface
    size_t lowest = 0;
    double reach = -1e300;
    for (size_t i = 0; i < moving.vertices.size(); ++i) {
      const double h = -(r * moving.vertices[i]).dot(s.surface_normal);
      if (h > reach) reach = h, lowest = i;
    }
    // some starts within the tolerance (in contact), most a small gap away
    s.gap = u01(rng) < 0.15 ? tolerance * (0.05 + 0.85 * u01(rng)) : tolerance + 0.15 * size * std::pow(u01(rng), 2);
    s.lowest_point = s.surface_point + s.gap * s.surface_normal;
    s.moving_pose.linear() = r;
    s.moving_pose.translation() = s.lowest_point - r * moving.vertices[lowest];
    if (fclCollide(fcl_moving, s.moving_pose, fcl_fixed, Pose::Identity())) continue;
    out.push_back(s);
  }
  return out;
}

TranslationQuery randomTranslation(const NearContactPose& start, const Mesh& moving, MeshId moving_id,
                                   MeshId fixed_id, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  TranslationQuery q;
  q.moving = moving_id;
  q.fixed = fixed_id;
  q.moving_pose = start.moving_pose;
  if (u01(rng) < 0.2) {
    q.direction = -Vec3::UnitZ();
  } else {
    Vec3 d = -start.surface_normal + 0.7 * randomUnit(rng);
    if (d.dot(-start.surface_normal) < 0.1 * d.norm()) d = -start.surface_normal;
    q.direction = d.normalized();
  }
  q.max_distance = moving.diagonal() * (0.3 + 1.2 * u01(rng));
  return q;
}

RotationQuery randomRotation(const NearContactPose& start, const Mesh& moving, MeshId moving_id, MeshId fixed_id,
                             std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  RotationQuery q;
  q.moving = moving_id;
  q.fixed = fixed_id;
  q.moving_pose = start.moving_pose;
  q.axis = randomUnit(rng);
  const double pick = u01(rng);
  if (pick < 0.6) {
    q.axis_point = start.lowest_point;
  } else if (pick < 0.85) {
    const size_t n = moving.vertices.size();
    const size_t v = std::min<size_t>(static_cast<size_t>(u01(rng) * n), n - 1);
    q.axis_point = start.moving_pose * moving.vertices[v];
  } else {
    q.axis_point = start.surface_point;
  }
  q.max_angle = 0.05 + (M_PI - 0.05) * u01(rng);
  return q;
}

}  // namespace settle::bench
