// Roots of the trigonometric equations against dense sampling and known roots.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "settle/geometry/trig_roots.h"

namespace settle::geo {
namespace {

TEST(PolyRoots, FindsKnownRootsOfAQuartic) {
  // (x - 0.1)(x - 0.3)(x - 0.7)(x - 0.9)
  const double r[4] = {0.1, 0.3, 0.7, 0.9};
  double c[5] = {1, 0, 0, 0, 0};
  for (double root : r) {  // multiply by (x - root)
    for (int i = 4; i >= 1; --i) c[i] = c[i - 1] - root * c[i];
    c[0] = -root * c[0];
  }
  double out[4];
  ASSERT_EQ(polyRoots(c, 4, 0.0, 1.0, out), 4);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(out[i], r[i], 1e-13);
  ASSERT_EQ(polyRoots(c, 4, 0.2, 0.8, out), 2);
  EXPECT_NEAR(out[0], 0.3, 1e-13);
  EXPECT_NEAR(out[1], 0.7, 1e-13);
}

TEST(PolyRoots, HandlesDegreeDropAndNoRoots) {
  const double linear[5] = {-0.5, 1, 0, 0, 0};
  double out[4];
  ASSERT_EQ(polyRoots(linear, 4, 0.0, 1.0, out), 1);
  EXPECT_DOUBLE_EQ(out[0], 0.5);
  const double positive[5] = {1, 0, 1, 0, 1};  // 1 + x^2 + x^4 > 0
  EXPECT_EQ(polyRoots(positive, 4, -10.0, 10.0, out), 0);
}

TEST(Trig1Roots, MatchesClosedForm) {
  double roots[2];
  // 0.5 - cos t = 0 -> t = pi/3, 5 pi/3
  ASSERT_EQ(trig1Roots(0.5, -1.0, 0.0, roots), 2);
  EXPECT_NEAR(roots[0], M_PI / 3, 1e-15);
  EXPECT_NEAR(roots[1], 5 * M_PI / 3, 1e-14);
  EXPECT_EQ(trig1Roots(2.0, 1.0, 1.0, roots), 0);
}

// Every sign change seen by dense sampling is a root reported within the sampling step, and every reported root is a
// zero of the function.
TEST(Trig2Roots, AgreesWithDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int samples = 20000;
  for (int trial = 0; trial < 300; ++trial) {
    const Trig2<double> f{u(rng), u(rng), u(rng), u(rng), u(rng)};
    const double hi = 2 * M_PI * std::abs(u(rng));
    double roots[16];
    const int n = trig2Roots(f, 0.0, hi, roots, 16);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(f(roots[i]), 0.0, 1e-12) << "trial " << trial;
      if (i > 0) EXPECT_GT(roots[i], roots[i - 1]);
    }
    std::vector<double> changes;
    double prev = f(0.0);
    for (int s = 1; s <= samples; ++s) {
      const double t = hi * s / samples, v = f(t);
      if ((v < 0) != (prev < 0)) changes.push_back(t);
      prev = v;
    }
    ASSERT_LE(changes.size(), static_cast<size_t>(n)) << "trial " << trial;
    for (double c : changes) {
      bool found = false;
      for (int i = 0; i < n; ++i) found |= std::abs(roots[i] - c) <= 2 * hi / samples;
      EXPECT_TRUE(found) << "trial " << trial << " sign change near " << c;
    }
  }
}

TEST(Trig2Roots, FloatAgreesWithDouble) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Trig2<double> fd{u(rng), u(rng), u(rng), u(rng), u(rng)};
    const Trig2<float> ff{float(fd.a0), float(fd.a1), float(fd.b1), float(fd.a2), float(fd.b2)};
    double rd[16];
    float rf[16];
    const int nd = trig2Roots(fd, 0.0, M_PI, rd, 16);
    const int nf = trig2Roots(ff, 0.0f, float(M_PI), rf, 16);
    if (nd != nf) continue;  // a near-tangent root may appear in one precision only
    for (int i = 0; i < nd; ++i, ++compared) EXPECT_NEAR(rf[i], rd[i], 2e-3) << "trial " << trial;
  }
  EXPECT_GT(compared, 100);
}

}  // namespace
}  // namespace settle::geo
