// Grasp quality: epsilon and volume against hand-derived values, brute-force facet enumeration and sampling.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "settle/error.h"
#include "settle/grasp_quality.h"

namespace settle::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The hull is of joggled input (qhull's QJ, by about 1e-11 of the input's size): epsilons and volumes to 1e-10 of
// the exact ones.
constexpr double kJoggle = 1e-10;

// Hyperplanes a . x = 1 through 6 affinely independent wrenches with every wrench on the origin's side
// (a . w <= 1). For a hull with the origin strictly inside, these are exactly its facet planes, found without qhull.
std::vector<Wrench> supportingPlanes(const std::vector<Wrench>& w) {
  const int n = static_cast<int>(w.size());
  std::vector<Wrench> planes;
  std::vector<int> idx = {0, 1, 2, 3, 4, 5};
  while (true) {
    Eigen::Matrix<double, 6, 6> m;
    for (int r = 0; r < 6; ++r) m.row(r) = w[static_cast<size_t>(idx[static_cast<size_t>(r)])].transpose();
    Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(m);
    lu.setThreshold(1e-10);
    if (lu.isInvertible()) {
      const Wrench a = lu.solve(Wrench::Ones());
      bool supporting = true;
      for (const Wrench& x : w) {
        if (a.dot(x) > 1 + 1e-9) {
          supporting = false;
          break;
        }
      }
      const bool known = std::any_of(planes.begin(), planes.end(), [&](const Wrench& b) { return (a - b).norm() < 1e-7; });
      if (supporting && !known) planes.push_back(a);
    }
    // Next 6-combination of 0..n-1 in lexicographic order.
    int i = 5;
    while (i >= 0 && idx[static_cast<size_t>(i)] == n - 6 + i) --i;
    if (i < 0) break;
    ++idx[static_cast<size_t>(i)];
    for (int j = i + 1; j < 6; ++j) idx[static_cast<size_t>(j)] = idx[static_cast<size_t>(j - 1)] + 1;
  }
  return planes;
}

double bruteForceEpsilon(const std::vector<Wrench>& planes) {
  double eps = std::numeric_limits<double>::infinity();
  for (const Wrench& a : planes) eps = std::min(eps, 1 / a.norm());
  return eps;
}

// The depth of the hull's slice of pure forces (torque 0): the slice is the intersection of the facets' traces
// a_F . f <= 1, so its depth is the smallest 1 / |a_F| (planes without a force part do not bound it).
double bruteForceWeight(const std::vector<Wrench>& planes) {
  double weight = std::numeric_limits<double>::infinity();
  for (const Wrench& a : planes)
    if (a.head<3>().norm() > 1e-12) weight = std::min(weight, 1 / a.head<3>().norm());
  return weight;
}

// min over sampled unit directions u of the support function h(u) = max_i u . w_i. For a hull around the origin,
// epsilon = min over all u of h(u), so the sampled minimum bounds epsilon from above.
double sampledSupportMin(const std::vector<Wrench>& w, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s < samples; ++s) {
    Wrench u;
    for (int k = 0; k < 6; ++k) u(k) = normal(rng);
    u.normalize();
    double h = -std::numeric_limits<double>::infinity();
    for (const Wrench& x : w) h = std::max(h, u.dot(x));
    best = std::min(best, h);
  }
  return best;
}

// Monte Carlo volume of {x : a . x <= 1 for every plane} inside the wrenches' bounding box, with its standard error.
std::pair<double, double> monteCarloVolume(const std::vector<Wrench>& w, const std::vector<Wrench>& planes,
                                           int samples, unsigned seed) {
  Wrench lo = w.front(), hi = w.front();
  for (const Wrench& x : w) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double box = (hi - lo).prod();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  int inside = 0;
  for (int s = 0; s < samples; ++s) {
    Wrench x;
    for (int k = 0; k < 6; ++k) x(k) = lo(k) + (hi(k) - lo(k)) * unit(rng);
    if (std::all_of(planes.begin(), planes.end(), [&](const Wrench& a) { return a.dot(x) <= 1; })) ++inside;
  }
  const double p = static_cast<double>(inside) / samples;
  return {p * box, box * std::sqrt(p * (1 - p) / samples)};
}

// Contacts on the unit sphere at the given outward directions; normals point inward.
std::vector<GraspContact> onSphere(const std::vector<Vec3>& dirs, double r = 1, const Vec3& c = Vec3::Zero()) {
  std::vector<GraspContact> out;
  for (const Vec3& d : dirs) out.push_back({c + r * d.normalized(), -d.normalized()});
  return out;
}

std::vector<Vec3> tetrahedron() {
  return {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
}

std::vector<Vec3> equator3() {
  std::vector<Vec3> d;
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * std::numbers::pi * i / 3;
    d.emplace_back(std::cos(a), std::sin(a), 0);
  }
  return d;
}

// Quality, asserting that qhull wrote nothing to stderr.
GraspQuality quietQuality(const std::vector<GraspContact>& c, const Vec3& centre, double radius,
                          const GraspQualityParams& p = {}) {
  testing::internal::CaptureStderr();
  const GraspQuality q = graspQuality(c, centre, radius, p);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  return q;
}

TEST(WrenchSpaceQuality, CrossPolytope) {
  // Hull of +-e_i: facets x . s = 1 (s in {-1, 1}^6) at distance 1/sqrt(6); volume 2^6 / 6!.
  std::vector<Wrench> w;
  for (int i = 0; i < 6; ++i) {
    w.push_back(Wrench::Unit(i));
    w.push_back(-Wrench::Unit(i));
  }
  GraspQualityParams p;
  const GraspQuality q = wrenchSpaceQuality(w, p);
  EXPECT_TRUE(q.force_closure);
  EXPECT_NEAR(q.epsilon, 1 / std::sqrt(6.0), kJoggle);
  EXPECT_NEAR(q.volume, 64.0 / 720.0, kJoggle);
  EXPECT_NEAR(q.score, q.epsilon + p.volume_weight * std::pow(q.volume, 1.0 / 6), 1e-15);
}

TEST(WrenchSpaceQuality, Hypercube) {
  // Hull of {-1, 1}^6: epsilon 1, volume 2^6.
  std::vector<Wrench> w;
  for (int bits = 0; bits < 64; ++bits) {
    Wrench x;
    for (int k = 0; k < 6; ++k) x(k) = (bits >> k) & 1 ? 1.0 : -1.0;
    w.push_back(x);
  }
  const GraspQuality q = wrenchSpaceQuality(w);
  EXPECT_TRUE(q.force_closure);
  EXPECT_NEAR(q.epsilon, 1, kJoggle);
  EXPECT_NEAR(q.volume, 64, 64 * 10 * kJoggle);  // the joggle moves 64 corners
}

TEST(WrenchSpaceQuality, OriginOutsideOrOnBoundary) {
  std::vector<Wrench> simplex = {Wrench::Zero()};
  for (int i = 0; i < 6; ++i) simplex.push_back(Wrench::Unit(i));
  // The origin is a vertex: not strictly inside.
  GraspQuality q = wrenchSpaceQuality(simplex);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.epsilon, 0);
  EXPECT_EQ(q.volume, 0);
  EXPECT_EQ(q.score, 0);
  for (Wrench& x : simplex) x += Wrench::Constant(0.5);
  q = wrenchSpaceQuality(simplex);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.epsilon, 0);
  // Too few points for a 6D interior.
  q = wrenchSpaceQuality(std::vector<Wrench>(simplex.begin(), simplex.begin() + 6));
  EXPECT_FALSE(q.force_closure);
}

// Random grasps of 2 to 5 contacts on a sphere: every direction separatingDirection() returns has every wrench on its
// positive side (so the origin is outside the hull), and it finds one for nearly every set that is not force closure,
// which is what spares qhull.
TEST(SeparatingDirection, IsACertificateAndCatchesMostSetsThatAreNotForceClosure) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  int not_closure = 0, certified = 0, closure = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<Vec3> dirs;
    const int contacts = 2 + trial % 4;
    for (int i = 0; i < contacts; ++i) dirs.emplace_back(normal(rng), normal(rng), normal(rng));
    GraspQualityParams p;
    p.friction = 0.1 + 0.1 * (trial % 5);
    const std::vector<Wrench> w = primitiveWrenches(onSphere(dirs), Vec3::Zero(), 1, p);
    const std::optional<Wrench> u = separatingDirection(w);
    if (u) {
      ++certified;
      for (const Wrench& x : w) ASSERT_GT(u->dot(x), 0) << "trial " << trial;
    }
    const GraspQuality q = wrenchSpaceQuality(w, p);
    if (q.force_closure) {
      ++closure;
      EXPECT_FALSE(u) << "trial " << trial;
    } else {
      ++not_closure;
    }
  }
  EXPECT_GT(closure, 40);  // both kinds are well represented
  EXPECT_GT(not_closure, 100);
  EXPECT_GE(certified, 0.9 * not_closure) << certified << " of " << not_closure;
  std::printf("certified %d of %d sets that are not force closure\n", certified, not_closure);
}

TEST(SeparatingDirection, NoneForTheOriginInsideOrOnTheHull) {
  std::vector<Wrench> cross;
  for (int i = 0; i < 6; ++i) cross.push_back(Wrench::Unit(i)), cross.push_back(-Wrench::Unit(i));
  EXPECT_FALSE(separatingDirection(cross));
  std::vector<Wrench> simplex = {Wrench::Zero()};  // the origin a vertex
  for (int i = 0; i < 6; ++i) simplex.push_back(Wrench::Unit(i));
  EXPECT_FALSE(separatingDirection(simplex));
  for (Wrench& x : simplex) x += Wrench::Constant(0.5);
  const std::optional<Wrench> u = separatingDirection(simplex);
  ASSERT_TRUE(u);
  for (const Wrench& x : simplex) EXPECT_GT(u->dot(x), 0);
  EXPECT_FALSE(separatingDirection(std::vector<Wrench>{}));
}

// Frictionless cube [-1, 1]^3 (radius sqrt(3)) with two contacts per face, offset by +-d from the face centre:
// on the x faces along y, on the y faces along z, on the z faces along x. A contact (1, +-d, 0) with normal -e_x has
// torque (p x n) / r = +-(d / r) e_z; on the -x face the signs flip, so the x faces give the wrenches
// (F_x, T_z) = (+-1, +-k), k = d / r, all four sign pairs; likewise (F_y, T_x) and (F_z, T_y). The wrenches lie in
// three orthogonal planes, each a rectangle [-1, 1] x [-k, k], and the hull is their free sum. Its support function is
// h(w) = max over planes of (|u_i| + k |v_i|) >= max_i k |w_i| >= k / sqrt(3) for a unit w (k < 1), with equality for
// the pure torque (1, 1, 1) / sqrt(3). So epsilon = k / sqrt(3) = d / 3. The free sum of polytopes P, Q of dimension
// p, q has volume p! q! / (p + q)! vol(P) vol(Q), here 2! 2! 2! / 6! (4 k)^3.
TEST(GraspQuality, FrictionlessCubeByHand) {
  const double d = 0.5, r = std::sqrt(3.0), k = d / r;
  std::vector<GraspContact> c;
  for (double s : {-1.0, 1.0}) {
    for (double o : {-d, d}) {
      c.push_back({Vec3(s, o, 0), Vec3(-s, 0, 0)});
      c.push_back({Vec3(0, s, o), Vec3(0, -s, 0)});
      c.push_back({Vec3(o, 0, s), Vec3(0, 0, -s)});
    }
  }
  GraspQualityParams p;
  p.friction = 0;
  const GraspQuality q = quietQuality(c, Vec3::Zero(), r, p);
  EXPECT_TRUE(q.force_closure);
  EXPECT_NEAR(q.epsilon, d / 3, kJoggle);
  EXPECT_NEAR(q.volume, 8.0 / 720.0 * std::pow(4 * k, 3), kJoggle);
  const std::vector<Wrench> w = primitiveWrenches(c, Vec3::Zero(), r, p);
  EXPECT_NEAR(bruteForceEpsilon(supportingPlanes(w)), d / 3, 1e-12);
  // The weight: a pure force is a mix of the three rectangles with each one's torque (its own coordinate) zero, so
  // the slice is the octahedron |F_x| + |F_y| + |F_z| <= 1 whatever the offsets: depth 1 / sqrt(3), far above epsilon
  // (the offsets d make the torques, not the forces, weak).
  EXPECT_NEAR(q.weight, 1 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(bruteForceWeight(supportingPlanes(w)), 1 / std::sqrt(3.0), 1e-9);
}

// Frictional grasps with the paper's mu = 0.2 and 8 cone edges, checked against facets enumerated by brute force.
void expectMatchesBruteForce(const std::vector<GraspContact>& c, double r) {
  const GraspQuality q = quietQuality(c, Vec3::Zero(), r);
  ASSERT_TRUE(q.force_closure);
  const std::vector<Wrench> w = primitiveWrenches(c, Vec3::Zero(), r);
  const std::vector<Wrench> planes = supportingPlanes(w);
  EXPECT_NEAR(q.epsilon, bruteForceEpsilon(planes), 1e-9);
  EXPECT_NEAR(q.weight, bruteForceWeight(planes), 1e-9);
  EXPECT_GE(q.weight, q.epsilon);
  EXPECT_LE(q.epsilon, sampledSupportMin(w, 20000, 7) + kJoggle);
  const auto [volume, sigma] = monteCarloVolume(w, planes, 200000, 11);
  EXPECT_NEAR(q.volume, volume, 4 * sigma + 1e-12);
  EXPECT_GT(q.volume, 0);
}

TEST(GraspQuality, SphereTetrahedronMatchesBruteForce) { expectMatchesBruteForce(onSphere(tetrahedron()), 1); }

TEST(GraspQuality, SphereThreeOnEquatorMatchesBruteForce) { expectMatchesBruteForce(onSphere(equator3()), 1); }

TEST(GraspQuality, AllContactsOnOneFace) {
  // Every force has F_z = -1: the wrenches lie in a hyperplane that misses the origin.
  std::vector<GraspContact> c;
  for (Vec3 p : {Vec3(0.5, 0.5, 1), Vec3(-0.5, 0.5, 1), Vec3(-0.5, -0.5, 1), Vec3(0.5, -0.5, 1), Vec3(0, 0, 1)}) {
    c.push_back({p, Vec3(0, 0, -1)});
  }
  for (double mu : {0.0, 0.2, 1.0}) {
    GraspQualityParams p;
    p.friction = mu;
    const GraspQuality q = quietQuality(c, Vec3::Zero(), std::sqrt(3.0), p);
    EXPECT_FALSE(q.force_closure) << mu;
    EXPECT_EQ(q.epsilon, 0);
    EXPECT_EQ(q.volume, 0);
    EXPECT_EQ(q.weight, 0);
    EXPECT_EQ(q.score, 0);
  }
}

TEST(GraspQuality, AntipodalPairIsNotForceClosure) {
  // Point contacts on the line through the centre exert no torque about that line (T_x = 0 for every wrench).
  for (double mu : {0.2, 2.0}) {
    GraspQualityParams p;
    p.friction = mu;
    const GraspQuality q = quietQuality(onSphere({Vec3(1, 0, 0), Vec3(-1, 0, 0)}), Vec3::Zero(), 1, p);
    EXPECT_FALSE(q.force_closure);
    EXPECT_EQ(q.epsilon, 0);
    EXPECT_EQ(q.volume, 0);
    EXPECT_EQ(q.weight, 0);
  }
}

TEST(GraspQuality, FewOrCollinearContacts) {
  EXPECT_FALSE(quietQuality({}, Vec3::Zero(), 1).force_closure);
  EXPECT_FALSE(quietQuality(onSphere({Vec3(0, 0, 1)}), Vec3::Zero(), 1).force_closure);
  // Frictionless: one wrench per contact, six contacts are too few in 6D.
  GraspQualityParams p;
  p.friction = 0;
  std::vector<Vec3> six = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  EXPECT_FALSE(quietQuality(onSphere(six), Vec3::Zero(), 1, p).force_closure);
  // Frictionless on a sphere: every torque is zero, however many contacts.
  const std::vector<Vec3> tet = tetrahedron();
  six.insert(six.end(), tet.begin(), tet.end());
  EXPECT_FALSE(quietQuality(onSphere(six), Vec3::Zero(), 1, p).force_closure);
  // Contacts on a line through the centre (a needle), any normals, with friction: no torque about the line.
  std::vector<GraspContact> needle;
  for (int i = 0; i < 5; ++i) needle.push_back({Vec3(-1 + 0.5 * i, 0, 0), Vec3(std::cos(i), std::sin(i), 0.3 * i - 0.6)});
  EXPECT_FALSE(quietQuality(needle, Vec3::Zero(), 1).force_closure);
}

TEST(GraspQuality, InvariantUnderScaleAndTranslation) {
  const GraspQuality q = graspQuality(onSphere(tetrahedron()), Vec3::Zero(), 1);
  ASSERT_TRUE(q.force_closure);
  for (double s : {0.01, 3.7, 250.0}) {
    const Vec3 c(0.3 * s, -2.0, 5.0);
    const GraspQuality qs = graspQuality(onSphere(tetrahedron(), s, c), c, s);
    EXPECT_NEAR(qs.epsilon, q.epsilon, 1e-9) << s;
    EXPECT_NEAR(qs.volume, q.volume, 1e-9 * q.volume) << s;
    EXPECT_NEAR(qs.score, q.score, 1e-9) << s;
  }
}

TEST(GraspQuality, MoreFrictionNeverLowersQuality) {
  // The mu cone edges are convex combinations of the normal (the mean of the mu' edges) and the mu' edges.
  for (const auto& dirs : {tetrahedron(), equator3()}) {
    double last_eps = 0, last_volume = 0;
    for (double mu : {0.05, 0.1, 0.2, 0.4, 0.8}) {
      GraspQualityParams p;
      p.friction = mu;
      const GraspQuality q = graspQuality(onSphere(dirs), Vec3::Zero(), 1, p);
      EXPECT_TRUE(q.force_closure) << mu;
      EXPECT_GE(q.epsilon, last_eps - kJoggle) << mu;
      EXPECT_GT(q.volume, last_volume) << mu;
      last_eps = q.epsilon;
      last_volume = q.volume;
    }
  }
}

// Contacts at the six face centres of the cube [-1, 1]^3 (radius r = sqrt(3)) with friction mu: every normal passes
// through the centre, so torques come from friction alone. Contact s e_a (normal -s e_a) with cone edge t (a unit
// tangent) gives F = -s e_a + mu t, T = kappa s (e_a x t), kappa = mu / r. In a pure-torque direction (0, S) the support
// function is h = kappa max over faces and edges of |(S x e_a) . t|. The documented tangent basis puts the edges of
// these cones along the coordinate axes (4 edges), plus the diagonals (8 edges).
//   4 edges: h = kappa max over b != a of |S_b| = kappa |S|_inf, smallest for S = (1, 1, 1) / sqrt(3):
//            epsilon <= kappa / sqrt(3) = mu / 3.
//   8 edges: for S = (1, 1, 1) / sqrt(3), S x e_a has length sqrt(2 / 3) and lies along a diagonal edge:
//            epsilon <= kappa sqrt(2 / 3) = mu sqrt(2) / 3.
// These are upper bounds; for the lower bound, a direction (G, S) with a force part G has, for 4 edges and the pair
// (a, b) with e_a x e_b = e_c, support at least kappa |S_c| + |G_a -+ mu G_b| (choosing s and t), which grows to first
// order in G while |S| shrinks only to second order: the pure torques are local minima. That they are the global
// minima is checked here: qhull's value matches, the planes are facets (6 affinely independent wrenches on them, none
// beyond), and with 4 edges the facets enumerated by brute force give the same minimum.
std::vector<GraspContact> cubeFaceCentres() {
  std::vector<GraspContact> c;
  for (int a = 0; a < 3; ++a) {
    for (double s : {-1.0, 1.0}) c.push_back({s * Vec3::Unit(a), -s * Vec3::Unit(a)});
  }
  return c;
}

// True when {x : u . x = h} is a facet plane of the hull of w: no wrench beyond it, 6 affinely independent on it.
bool isFacetPlane(const std::vector<Wrench>& w, const Wrench& u, double h) {
  std::vector<Wrench> on;
  for (const Wrench& x : w) {
    if (u.dot(x) > h + 1e-12) return false;
    if (u.dot(x) > h - 1e-12) on.push_back(x);
  }
  if (on.size() < 6) return false;
  Eigen::MatrixXd d(6, static_cast<Eigen::Index>(on.size() - 1));
  for (size_t i = 1; i < on.size(); ++i) d.col(static_cast<Eigen::Index>(i - 1)) = on[i] - on[0];
  return Eigen::FullPivLU<Eigen::MatrixXd>(d).rank() == 5;
}

TEST(GraspQuality, CubeFaceCentresByHand) {
  const double r = std::sqrt(3.0), mu = 0.2;
  Wrench diagonal_torque;
  diagonal_torque << 0, 0, 0, 1, 1, 1;
  diagonal_torque /= std::sqrt(3.0);
  for (const auto& [edges, expected] : {std::pair{4, mu / 3}, std::pair{8, mu * std::sqrt(2.0) / 3}}) {
    GraspQualityParams p;
    p.friction = mu;
    p.cone_edges = edges;
    const GraspQuality q = quietQuality(cubeFaceCentres(), Vec3::Zero(), r, p);
    EXPECT_TRUE(q.force_closure) << edges;
    EXPECT_NEAR(q.epsilon, expected, kJoggle) << edges;
    EXPECT_GT(q.volume, 0);
    const std::vector<Wrench> w = primitiveWrenches(cubeFaceCentres(), Vec3::Zero(), r, p);
    EXPECT_TRUE(isFacetPlane(w, diagonal_torque, expected)) << edges;
    EXPECT_LE(q.epsilon, sampledSupportMin(w, 20000, 3) + kJoggle);
    if (edges == 4) {
      EXPECT_NEAR(bruteForceEpsilon(supportingPlanes(w)), expected, 1e-12);
    }
  }
}

TEST(GraspQuality, InvalidInputThrows) {
  const auto good = onSphere(tetrahedron());
  auto bad = good;
  bad[2].point.y() = kNaN;
  EXPECT_THROW(graspQuality(bad, Vec3::Zero(), 1), Error);
  bad = good;
  bad[0].normal = Vec3(kNaN, 0, 0);
  EXPECT_THROW(graspQuality(bad, Vec3::Zero(), 1), Error);
  bad = good;
  bad[1].normal = Vec3::Zero();
  EXPECT_THROW(graspQuality(bad, Vec3::Zero(), 1), Error);
  EXPECT_THROW(graspQuality(good, Vec3(0, kNaN, 0), 1), Error);
  EXPECT_THROW(graspQuality(good, Vec3::Zero(), kNaN), Error);
  EXPECT_THROW(graspQuality(good, Vec3::Zero(), 0), Error);
  GraspQualityParams p;
  p.friction = kNaN;
  EXPECT_THROW(graspQuality(good, Vec3::Zero(), 1, p), Error);
  p.friction = 0.2;
  p.cone_edges = 2;
  EXPECT_THROW(graspQuality(good, Vec3::Zero(), 1, p), Error);
  std::vector<Wrench> w(8, Wrench::Ones());
  w[3](4) = kNaN;
  EXPECT_THROW(wrenchSpaceQuality(w), Error);
  try {
    bad = good;
    bad[2].point.y() = kNaN;
    graspQuality(bad, Vec3::Zero(), 1);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("contact 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace settle::test
