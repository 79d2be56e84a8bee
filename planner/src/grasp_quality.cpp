// Ferrari-Canny epsilon and wrench-space volume through qhull's reentrant C API (libqhull_r).
#include "settle/grasp_quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include <Eigen/SVD>

#include "settle/error.h"

// Last: qhull's headers define macros such as True, False and FORALLfacets. They declare extern "C" themselves.
#include <libqhull_r/qhull_ra.h>

namespace settle {
namespace {

constexpr int kDim = 6;
// Relative singular-value threshold below which the wrench set counts as lower-dimensional. qhull would fail on it
// ("initial simplex is flat") or return a sliver whose volume is roundoff.
constexpr double kFlatTolerance = 1e-9;
// The origin must be this far inside every facet (relative to the largest wrench) to count as force closure.
constexpr double kInsideTolerance = 1e-9;

bool finite(const Vec3& v) { return v.allFinite(); }

void validate(std::span<const GraspContact> contacts, const Vec3& centre, double radius,
              const GraspQualityParams& params) {
  if (!finite(centre)) throw Error("grasp quality: the centre is not finite");
  if (!std::isfinite(radius) || radius <= 0) {
    throw Error("grasp quality: the radius must be finite and positive, got " + std::to_string(radius));
  }
  if (!std::isfinite(params.friction) || params.friction < 0) {
    throw Error("grasp quality: the friction coefficient must be finite and >= 0, got " +
                std::to_string(params.friction));
  }
  if (params.friction > 0 && params.cone_edges < 3) {
    throw Error("grasp quality: a friction cone needs at least 3 edges, got " + std::to_string(params.cone_edges));
  }
  for (size_t i = 0; i < contacts.size(); ++i) {
    if (!finite(contacts[i].point) || !finite(contacts[i].normal)) {
      throw Error("grasp quality: contact " + std::to_string(i) + " has a non-finite point or normal");
    }
    if (contacts[i].normal.norm() < 1e-12) {
      throw Error("grasp quality: contact " + std::to_string(i) + " has a zero normal");
    }
  }
}

// A right-handed unit tangent basis (t1, t2) of the plane normal to n (unit).
std::pair<Vec3, Vec3> tangentBasis(const Vec3& n) {
  Eigen::Index axis = 0;
  n.cwiseAbs().minCoeff(&axis);
  const Vec3 t1 = n.cross(Vec3::Unit(axis)).normalized();
  return {t1, n.cross(t1)};
}

// A FILE that swallows what qhull writes (warnings and error reports), closed and freed on scope exit.
class QhullErrFile {
 public:
  QhullErrFile() : file_(open_memstream(&buffer_, &size_)) {
    if (!file_) file_ = std::fopen("/dev/null", "w");
  }
  ~QhullErrFile() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  QhullErrFile(const QhullErrFile&) = delete;
  QhullErrFile& operator=(const QhullErrFile&) = delete;
  FILE* get() const { return file_; }

 private:
  char* buffer_ = nullptr;
  size_t size_ = 0;
  FILE* file_ = nullptr;
};

struct HullResult {
  bool ok = false;
  double min_offset = 0;  // smallest distance from the origin to a facet plane, negative when outside that facet
  double min_force_offset = 0;  // smallest -offset / |force part of the facet normal| (see GraspQuality::weight)
  double volume = 0;
};

// The 6D hull of the points (row-major, 6 per point). On a qhull error, ok is false.
HullResult qhullHull(std::vector<double>& coords, const char* options, FILE* err) {
  HullResult result;
  auto qh_storage = std::make_unique<qhT>();
  qhT* qh = qh_storage.get();
  qh_zero(qh, err);
  std::string command = std::string("qhull ") + options;
  const int npoints = static_cast<int>(coords.size() / kDim);
  // Errors inside qh_new_qhull longjmp back to it and come out as the exit code. Nothing qhull-side is called after it
  // returns except the frees (qh.NOerrexit is set again then, so an error there would exit the process).
  const int code = qh_new_qhull(qh, kDim, npoints, coords.data(), False, command.data(), nullptr, err);
  if (code == 0) {
    result.ok = true;
    result.min_offset = std::numeric_limits<double>::infinity();
    result.min_force_offset = std::numeric_limits<double>::infinity();
    for (facetT* facet = qh->facet_list; facet && facet->next; facet = facet->next) {
      if (!facet->normal) continue;
      // The plane is normal . x + offset = 0 with the normal pointing out, so -offset is the origin's depth.
      result.min_offset = std::min(result.min_offset, -facet->offset);
      // Its trace on the pure forces (torque 0): force part . f <= -offset, at -offset / |force part| from the origin.
      // The slice of the hull is the intersection of these, so its depth is their smallest distance. Facets whose
      // normal has no force part do not bound the slice.
      const double force = std::sqrt(facet->normal[0] * facet->normal[0] + facet->normal[1] * facet->normal[1] +
                                     facet->normal[2] * facet->normal[2]);
      if (force > 1e-12) result.min_force_offset = std::min(result.min_force_offset, -facet->offset / force);
    }
    result.volume = qh->hasAreaVolume ? qh->totvol : 0;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return result;
}

}  // namespace

std::vector<Wrench> primitiveWrenches(std::span<const GraspContact> contacts, const Vec3& centre, double radius,
                                      const GraspQualityParams& params) {
  validate(contacts, centre, radius, params);
  const double mu = params.friction;
  const int edges = mu > 0 ? params.cone_edges : 1;
  std::vector<Wrench> wrenches;
  wrenches.reserve(contacts.size() * static_cast<size_t>(edges));
  for (const GraspContact& c : contacts) {
    const Vec3 n = c.normal.normalized();
    const auto [t1, t2] = tangentBasis(n);
    const Vec3 arm = (c.point - centre) / radius;
    for (int j = 0; j < edges; ++j) {
      const double a = 2 * std::numbers::pi * j / edges;
      const Vec3 f = n + mu * (std::cos(a) * t1 + std::sin(a) * t2);
      Wrench w;
      w << f, arm.cross(f);
      wrenches.push_back(w);
    }
  }
  return wrenches;
}

std::optional<Wrench> separatingDirection(std::span<const Wrench> wrenches, int iterations) {
  if (wrenches.empty()) return std::nullopt;
  Wrench x = Wrench::Zero();
  for (const Wrench& w : wrenches) x += w;
  x /= double(wrenches.size());
  double scale2 = 0;
  for (const Wrench& w : wrenches) scale2 = std::max(scale2, w.squaredNorm());
  for (int k = 0; k < iterations; ++k) {
    // the wrench farthest against x: the support point of the hull in direction -x
    size_t s = 0;
    double lowest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < wrenches.size(); ++i) {
      const double v = wrenches[i].dot(x);
      if (v < lowest) lowest = v, s = i;
    }
    if (lowest > 0) return x;
    // the point of the segment from x to that wrench nearest the origin; x stays in the hull and its norm falls
    const Wrench d = wrenches[s] - x;
    const double dd = d.squaredNorm();
    if (!(dd > 0)) return std::nullopt;
    x += std::clamp(-x.dot(d) / dd, 0.0, 1.0) * d;
    if (x.squaredNorm() <= 1e-18 * scale2) return std::nullopt;  // at the origin: it is in the hull
  }
  return std::nullopt;
}

GraspQuality wrenchSpaceQuality(std::span<const Wrench> wrenches, const GraspQualityParams& params) {
  GraspQuality q;
  if (!std::isfinite(params.volume_weight)) throw Error("grasp quality: the volume weight is not finite");
  for (const Wrench& w : wrenches) {
    if (!w.allFinite()) throw Error("grasp quality: a wrench is not finite");
  }
  // A 6D hull with an interior needs at least 7 affinely independent points.
  if (wrenches.size() < kDim + 1) return q;
  if (separatingDirection(wrenches)) return q;  // the origin is outside: not force closure

  const Eigen::Index n = static_cast<Eigen::Index>(wrenches.size());
  Eigen::Matrix<double, kDim, Eigen::Dynamic> m(kDim, n);
  for (Eigen::Index i = 0; i < n; ++i) m.col(i) = wrenches[static_cast<size_t>(i)];
  const double scale = m.colwise().norm().maxCoeff();
  if (scale <= 0) return q;
  // Lower-dimensional sets are answered here rather than by a qhull error.
  const Eigen::Matrix<double, kDim, Eigen::Dynamic> centred = m.colwise() - m.rowwise().mean();
  const auto sv = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
  if (sv(kDim - 1) <= kFlatTolerance * sv(0)) return q;

  std::vector<double> coords(m.data(), m.data() + m.size());  // column-major 6 x n: point after point
  QhullErrFile err;
  // FA: total facet area and volume (qh_getarea). QJ joggles the input (by about 1e-11 of its size, with qhull's
  // fixed seed: the same hull every run) so that every facet is simplicial and nothing needs merging: in 6D it is
  // 1.75x faster than the default merging of coplanar facets (Qx), epsilons within 1e-11 of it (`settle bench grasp`,
  // quality 540 -> 305 ms, the same grasps). The merging stays as the fallback.
  HullResult hull = qhullHull(coords, "QJ FA", err.get());
  if (!hull.ok) {
    coords.assign(m.data(), m.data() + m.size());
    hull = qhullHull(coords, "FA", err.get());
  }
  if (!hull.ok || !(hull.min_offset > kInsideTolerance * scale)) return q;

  q.force_closure = true;
  q.epsilon = hull.min_offset;
  q.volume = hull.volume;
  q.weight = std::max(hull.min_force_offset, q.epsilon);  // the slice holds the epsilon-ball's slice
  q.score = q.epsilon + params.volume_weight * std::pow(q.volume, 1.0 / kDim);
  return q;
}

GraspQuality graspQuality(std::span<const GraspContact> contacts, const Vec3& centre, double radius,
                          const GraspQualityParams& params) {
  const std::vector<Wrench> wrenches = primitiveWrenches(contacts, centre, radius, params);
  return wrenchSpaceQuality(wrenches, params);
}

}  // namespace settle
