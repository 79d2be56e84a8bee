// Static equilibrium with Coulomb friction on wire-like support: rods, slots, steep flanks.
#include <cmath>

#include <gtest/gtest.h>

#include "settle/error.h"
#include "settle/static_equilibrium.h"

namespace settle {
namespace {

constexpr double kDeg = M_PI / 180;
const Vec3 kDown(0, 0, -1);

// A flat-bottomed box on rods along y at the given x, touching each at y = -0.05 and 0.05 (normals up).
Contacts onRods(std::initializer_list<double> xs) {
  Contacts c;
  for (double x : xs)
    for (double y : {-0.05, 0.05}) c.push_back({{x, y, 0}, {0, 0, 1}, ContactKind::FaceVertex});
  return c;
}

TEST(StaticEquilibrium, ABoxOnTwoRodsBalancesOnlyWithItsCentreOfMassBetweenThem) {
  const Contacts rods = onRods({-0.04, 0.04});
  EXPECT_TRUE(balances(rods, {0, 0, 0.03}, kDown, 0.2));
  EXPECT_FALSE(balances(rods, {0.06, 0, 0.03}, kDown, 0.2));
  // between: tips only when tilted atan(0.04 / 0.03) = 53 deg toward a rod; friction caps it at atan(0.5), the
  // linearised cone (8 edges) at atan(0.5 cos 22.5 deg) between its edges
  const double margin = balanceMargin(rods, {0, 0, 0.03}, kDown, 0.2, 45 * kDeg);
  EXPECT_GT(margin, std::atan(0.5 * std::cos(M_PI / 8)) - 0.2 * kDeg);
  EXPECT_LT(margin, std::atan(0.5) + 0.2 * kDeg);
  // off-centre, 1 cm inside one rod: atan(0.01 / 0.03) = 18.4 deg
  EXPECT_NEAR(balanceMargin(rods, {0.03, 0, 0.03}, kDown, 0.2, 45 * kDeg), std::atan(1.0 / 3), 1 * kDeg);
  EXPECT_EQ(balanceMargin(rods, {0.06, 0, 0.03}, kDown, 0.2, 45 * kDeg), 0.0);
}

TEST(StaticEquilibrium, BalancedTiltedAgreesWithTheMargin) {
  const Contacts rods = onRods({-0.04, 0.04});
  for (double x : {0.0, 0.01, 0.02, 0.03, 0.035, 0.06}) {
    const Vec3 com(x, 0, 0.03);
    const double margin = balanceMargin(rods, com, kDown, 0.2, 45 * kDeg);
    for (double tilt : {0.0, 3.0, 10.0, 20.0, 30.0}) {
      if (std::abs(margin - tilt * kDeg) < 0.2 * kDeg) continue;  // the margin's bisection is 0.05 degrees coarse
      EXPECT_EQ(balancesTilted(rods, com, kDown, 0.2, tilt * kDeg), margin >= tilt * kDeg && margin > 0)
          << "centre of mass at x = " << x << ", tilt " << tilt << " deg, margin " << margin / kDeg << " deg";
    }
  }
}

TEST(StaticEquilibrium, ABoxBalancedOnOneRodIsAKnifeEdge) {
  const Contacts rod = onRods({0.0});
  const Vec3 com(0, 0, 0.03);
  EXPECT_TRUE(balances(rod, com, kDown, 0.2));  // exactly above it
  Vec3 weakest;
  EXPECT_LT(balanceMargin(rod, com, kDown, 0.2, 45 * kDeg, {}, &weakest), 0.5 * kDeg);
  EXPECT_NEAR(std::abs(weakest.x()), 1.0, 1e-9);  // it tips across the rod
}

TEST(StaticEquilibrium, ACanCradledBetweenTwoRodsHoldsWithoutASupportPlane) {
  // A can lying along y in the slot between two rods, touching each 45 degrees below its axis: two lines of contact
  // that span no area on any plane below the centre of mass, yet it holds.
  Contacts slot;
  const double r = 0.03, s = std::sqrt(0.5);
  for (double side : {-1.0, 1.0})
    for (double y : {-0.04, 0.04}) slot.push_back({{side * r * s, y, -r * s}, {-side * s, 0, s}, ContactKind::EdgeEdge});
  const Vec3 axis(0, 0, 0);
  EXPECT_TRUE(balances(slot, axis, kDown, 0.2));
  Vec3 weakest;
  const double margin = balanceMargin(slot, axis, kDown, 0.2, 45 * kDeg, {}, &weakest);
  // across the rods the cradle holds up to 45 degrees and more with friction; along them only friction holds it
  EXPECT_GT(margin, 10 * kDeg);
  EXPECT_NEAR(std::abs(weakest.y()), 1.0, 0.1);
  // along the rods: more than friction on the weight's share of each normal, atan(0.5 / s), as wedging the can
  // between the rods presses them harder; at most tan = mu sqrt(2 / (1 - mu^2)), the exact cones' limit
  EXPECT_GT(margin, std::atan(0.5 / s));
  EXPECT_LT(margin, std::atan(0.5 * std::sqrt(2 / 0.75)) + 0.2 * kDeg);
  // without friction nothing stops it sliding along the rods
  EXPECT_EQ(balanceMargin(slot, axis, kDown, 0.2, 45 * kDeg, {0.0, 8, 8, 1e-4}), 0.0);
}

TEST(StaticEquilibrium, AContactOnTheSteepFlankOfARodCarriesOnlyWhatItsConeAllows) {
  // Two contacts under the centre of mass, on the flanks of rods, normals 60 degrees from the vertical, both leaning
  // the same way: friction 0.5 (26.6 degrees) cannot hold the weight, friction 2 (63.4 degrees) can.
  const Vec3 n(std::sin(60 * kDeg), 0, std::cos(60 * kDeg));
  const Contacts flank{{{0, -0.05, 0}, n, ContactKind::EdgeEdge}, {{0, 0.05, 0}, n, ContactKind::EdgeEdge}};
  EXPECT_FALSE(balances(flank, {0, 0, 0.03}, kDown, 0.2));
  EXPECT_TRUE(balances(flank, {0, 0, 0.03}, kDown, 0.2, {2.0, 8, 8, 1e-4}));
}

TEST(StaticEquilibrium, BadParametersAreRefused) {
  const Contacts rods = onRods({-0.04, 0.04});
  EXPECT_THROW(balances(rods, Vec3::Zero(), kDown, 0), Error);
  EXPECT_THROW(balances(rods, Vec3::Zero(), kDown, 0.2, {-1.0, 8, 8, 1e-4}), Error);
  EXPECT_THROW(balanceMargin(rods, Vec3::Zero(), kDown, 0.2, 0.1, {0.5, 2, 8, 1e-4}), Error);
  EXPECT_FALSE(balances({}, Vec3::Zero(), kDown, 0.2));
}

}  // namespace
}  // namespace settle
