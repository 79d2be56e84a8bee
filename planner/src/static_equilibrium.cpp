#include "settle/static_equilibrium.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "settle/error.h"

namespace settle {
namespace {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// The cone edges of every contact as wrenches about com: force, then torque / scale.
Matrix6X coneWrenches(const Contacts& contacts, const Vec3& com, double scale, const EquilibriumParams& p) {
  const int k = p.friction > 0 ? p.cone_edges : 1;
  Matrix6X a(6, static_cast<Eigen::Index>(contacts.size()) * k);
  Eigen::Index col = 0;
  for (const Contact& c : contacts) {
    const Vec3 n = c.normal.normalized();
    const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    for (int j = 0; j < k; ++j) {
      const double t = 2 * M_PI * j / k;
      const Vec3 f = n + p.friction * (std::cos(t) * t1 + std::sin(t) * t2);
      a.col(col).head<3>() = f;
      a.col(col++).tail<3>() = (c.point - com).cross(f) / scale;
    }
  }
  return a;
}

// Lawson-Hanson non-negative least squares: the residual of min |A x - b| over x >= 0.
double nnlsResidual(const Matrix6X& a, const Vector6& b) {
  const Eigen::Index m = a.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m);
  std::vector<bool> passive(m, false);
  const double eps = 1e-12;
  for (int outer = 0; outer < 3 * m + 6; ++outer) {
    const Eigen::VectorXd w = a.transpose() * (b - a * x);
    Eigen::Index j = -1;
    for (Eigen::Index i = 0; i < m; ++i)
      if (!passive[i] && w[i] > eps && (j < 0 || w[i] > w[j])) j = i;
    if (j < 0) break;  // no edge lowers the residual: optimal
    passive[j] = true;
    for (int inner = 0; inner < 3 * m + 6; ++inner) {
      std::vector<Eigen::Index> set;
      for (Eigen::Index i = 0; i < m; ++i)
        if (passive[i]) set.push_back(i);
      Eigen::MatrixXd ap(6, set.size());
      for (size_t i = 0; i < set.size(); ++i) ap.col(i) = a.col(set[i]);
      const Eigen::VectorXd z = ap.completeOrthogonalDecomposition().solve(b);
      double alpha = 1;
      for (size_t i = 0; i < set.size(); ++i)
        if (z[i] <= eps) alpha = std::min(alpha, x[set[i]] / std::max(x[set[i]] - z[i], eps));
      for (size_t i = 0; i < set.size(); ++i) x[set[i]] += alpha * (z[i] - x[set[i]]);
      if (alpha >= 1) break;  // every passive weight positive
      for (size_t i = 0; i < set.size(); ++i)
        if (x[set[i]] <= eps) passive[set[i]] = false, x[set[i]] = 0;
    }
  }
  return (a * x - b).norm();
}

void checkParams(double scale, const EquilibriumParams& p) {
  if (!(scale > 0) || !(p.friction >= 0) || p.cone_edges < 3 || p.directions < 3 || !(p.tolerance > 0))
    throw Error("equilibrium: scale and tolerance must be positive, friction not negative, at least 3 cone edges "
                "and 3 directions");
}

// Balance of the weight along unit g: force -g, no torque about the centre of mass.
bool balanced(const Matrix6X& a, const Vec3& g, double tolerance) {
  Vector6 b = Vector6::Zero();
  b.head<3>() = -g;
  return nnlsResidual(a, b) <= tolerance;
}

}  // namespace

bool balances(const Contacts& contacts, const Vec3& com, const Vec3& gravity, double scale,
              const EquilibriumParams& params) {
  checkParams(scale, params);
  if (contacts.empty() || !(gravity.norm() > 0)) return false;
  return balanced(coneWrenches(contacts, com, scale, params), gravity.normalized(), params.tolerance);
}

bool balancesTilted(const Contacts& contacts, const Vec3& com, const Vec3& gravity, double scale, double tilt,
                    const EquilibriumParams& params) {
  checkParams(scale, params);
  if (contacts.empty() || !(gravity.norm() > 0)) return false;
  const Matrix6X a = coneWrenches(contacts, com, scale, params);
  const Vec3 g = gravity.normalized();
  if (!balanced(a, g, params.tolerance)) return false;  // where most poses that are not at rest fail, at once
  if (!(tilt > 0)) return true;
  const Vec3 u = g.unitOrthogonal(), v = g.cross(u);
  for (int k = 0; k < params.directions; ++k) {
    const double az = 2 * M_PI * k / params.directions;
    const Vec3 side = std::cos(az) * u + std::sin(az) * v;
    if (!balanced(a, std::cos(tilt) * g + std::sin(tilt) * side, params.tolerance)) return false;
  }
  return true;
}

double balanceMargin(const Contacts& contacts, const Vec3& com, const Vec3& gravity, double scale, double cap,
                     const EquilibriumParams& params, Vec3* weakest) {
  checkParams(scale, params);
  if (weakest) *weakest = Vec3::Zero();
  if (contacts.empty() || !(gravity.norm() > 0)) return 0;
  const Matrix6X a = coneWrenches(contacts, com, scale, params);
  const Vec3 g = gravity.normalized();
  if (!balanced(a, g, params.tolerance)) return 0;
  const Vec3 u = g.unitOrthogonal(), v = g.cross(u);
  double least = cap;
  for (int k = 0; k < params.directions; ++k) {
    const double az = 2 * M_PI * k / params.directions;
    const Vec3 side = std::cos(az) * u + std::sin(az) * v;
    auto holds = [&](double tilt) { return balanced(a, std::cos(tilt) * g + std::sin(tilt) * side, params.tolerance); };
    // only an azimuth that fails before the least so far can lower it (the balanced tilts form one interval)
    if (holds(least)) continue;
    double lo = 0, hi = least;
    for (int i = 0; i < 10; ++i) {
      const double mid = 0.5 * (lo + hi);
      (holds(mid) ? lo : hi) = mid;
    }
    least = lo;
    if (weakest) *weakest = side;
  }
  return least;
}

}  // namespace settle
