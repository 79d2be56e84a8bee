#include "settle/initial_poses.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "settle/error.h"
#include "settle/geometry/primitives.h"
#include "settle/mesh_data.h"

namespace settle {
namespace {
// W0 is 1218; a million takes minutes on 2 cores, more is a mistaken spacing
constexpr double kMaxGridPoints = 1e6;
}  // namespace

std::vector<Vec3> visibleAreaPoints(const Mesh& area, const Vec3& gravity, double spacing) {
  const Vec3 g = gravity.normalized();
  const Vec3 u = g.unitOrthogonal(), v = g.cross(u);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double ulo = kInf, uhi = -kInf, vlo = kInf, vhi = -kInf, top = kInf;
  for (const Vec3& p : area.vertices) {
    ulo = std::min(ulo, p.dot(u)), uhi = std::max(uhi, p.dot(u));
    vlo = std::min(vlo, p.dot(v)), vhi = std::max(vhi, p.dot(v));
    top = std::min(top, p.dot(g));  // the highest point against gravity
  }
  const MeshData data(area, 0.0);
  const geo::MeshView& view = data.view();
  const double start = top - 1.0 - area.diagonal();
  // a spacing far too fine for the area would loop for hours (and overflow the counts): refused, with the numbers
  const double cells_u = std::floor((uhi - ulo) / spacing), cells_v = std::floor((vhi - vlo) / spacing);
  if (!((cells_u + 1) * (cells_v + 1) <= kMaxGridPoints)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "spacing %g m gives %.3g initial positions over the area's %.3g x %.3g m (at most %.0f): "
                  "choose a larger spacing",
                  spacing, (cells_u + 1) * (cells_v + 1), uhi - ulo, vhi - vlo, kMaxGridPoints);
    throw Error(text);
  }
  const int nu = static_cast<int>(cells_u), nv = static_cast<int>(cells_v);
  // Centre the grid on the area.
  const double u0 = 0.5 * (ulo + uhi - nu * spacing), v0 = 0.5 * (vlo + vhi - nv * spacing);
  std::vector<Vec3> points;
  const geo::V3<double> d{g.x(), g.y(), g.z()};
  // The first point of the area a ray along gravity from o hits, if any.
  auto firstHit = [&](const Vec3& o, Vec3& hit) {
    const geo::V3<double> origin{o.x(), o.y(), o.z()};
    double best = -1;
    auto visit = [&](const uint32_t* prims, uint32_t count, double, double) {
      for (uint32_t k = 0; k < count; ++k) {
        const double s = geo::translateVertexTriangle(origin, d, view.tris[prims[k]], 0.0, kInf);
        if (s >= 0 && (best < 0 || s < best)) best = s;
      }
      return best;
    };
    geo::traverseRay(view.tri_tree, origin, d, kInf, visit);
    if (best >= 0) hit = o + best * g;
    return best >= 0;
  };
  // Where the grid point itself sees nothing (the gaps of a wire rack), the nearest point of its cell that does.
  constexpr int kSub = 4;
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const Vec3 o = (u0 + i * spacing) * u + (v0 + j * spacing) * v + start * g;
      Vec3 hit;
      if (firstHit(o, hit)) {
        points.push_back(hit);
        continue;
      }
      double nearest = kInf;
      Vec3 best_hit;
      for (int a = -kSub; a <= kSub; ++a)
        for (int b = -kSub; b <= kSub; ++b) {
          const double du = 0.5 * spacing * a / kSub, dv = 0.5 * spacing * b / kSub;
          if (du * du + dv * dv >= nearest) continue;
          if (firstHit(o + du * u + dv * v, hit)) nearest = du * du + dv * dv, best_hit = hit;
        }
      if (nearest < kInf) points.push_back(best_hit);
    }
  return points;
}

std::vector<Mat3> initialOrientations(const Mat3& given, const Vec3& gravity, int extra) {
  std::vector<Mat3> out{given};
  const Vec3 down = gravity.normalized();
  // Rotations taking each object axis (+x, -x, +y, -y, +z, -z) onto the down direction.
  std::vector<Mat3> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      const Vec3 a = sign * Vec3::Unit(axis);
      faces.push_back(Eigen::Quaterniond::FromTwoVectors(a, down).toRotationMatrix());
    }
  const int turns = std::max(1, (extra + 5) / 6);
  for (int i = 0; static_cast<int>(out.size()) < extra + 1 && i < 6 * turns; ++i) {
    const double turn = (i / 6) * (M_PI / 2) / turns;
    out.push_back(Eigen::AngleAxisd(turn, down).toRotationMatrix() * faces[i % 6]);
  }
  return out;
}

Vec3 centreOfMass(const Mesh& object, CentreOfMass how) {
  if (how == CentreOfMass::VertexMean) return vertexCentroid(object);
  Vec3 surface = Vec3::Zero(), volume = Vec3::Zero();
  double area = 0, vol = 0;
  for (const auto& t : object.triangles) {
    const Vec3 &a = object.vertices[t[0]], &b = object.vertices[t[1]], &c = object.vertices[t[2]];
    const double ta = 0.5 * (b - a).cross(c - a).norm();
    surface += ta * (a + b + c) / 3.0;
    area += ta;
    const double tv = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron with the origin
    volume += tv * (a + b + c) / 4.0;
    vol += tv;
  }
  if (how == CentreOfMass::VolumeCentroid && object.stats.watertight && vol > 0) return volume / vol;
  return area > 0 ? Vec3(surface / area) : vertexCentroid(object);
}

}  // namespace settle
