// GraspIt!'s interpolation back to the contact, the second baseline of `settle bench grasp`: where it ends, and how
// few distances it asks for, on distance functions whose contact is known.
#include <cmath>

#include <gtest/gtest.h>

#include "bench/fcl_stepping.h"

namespace settle::bench {
namespace {

// A surface at `contact` along the motion: the distance falls linearly to it, and FCL answers -1 past it.
struct Wall {
  double contact;
  int asked = 0;
  double operator()(double x) {
    ++asked;
    return x < contact ? contact - x : -1.0;
  }
};

TEST(InterpolateToContact, EndsFreeWithinTheStopOfTheContact) {
  for (double contact : {0.0101, 0.013, 0.0174, 0.0005}) {
    Wall wall{contact};
    const double stop = 5e-5;
    const double at = interpolateToContact(0.0, 0.01745, stop, wall);
    EXPECT_LT(at, contact) << contact;
    EXPECT_GT(at, contact - stop) << contact;
    // bisection: about log2(step / stop) distances, not one per stop's width
    EXPECT_LE(wall.asked, 12) << contact;
  }
}

TEST(InterpolateToContact, AStartInContactStaysThereAfterOneDistance) {
  Wall touching{0.0};  // distance 0 at the start: GraspIt! reports the interpolation failed
  EXPECT_EQ(interpolateToContact(0.2, 0.21745, 5e-5, [&](double x) { return touching(x - 0.2); }), 0.2);
  EXPECT_EQ(touching.asked, 1);
}

TEST(InterpolateToContact, AStartCloserThanTheStopEndsAtOnce) {
  Wall near{2e-5};
  EXPECT_EQ(interpolateToContact(0.0, 0.01745, 5e-5, near), 0.0);
  EXPECT_EQ(near.asked, 1);
}

TEST(InterpolateToContact, FollowsTheMotionBackwardsToo) {
  // a closing joint that turns negative: from 0 toward -1 degree, the surface at -0.012
  int asked = 0;
  const double at = interpolateToContact(0.0, -0.01745, 5e-5, [&](double x) {
    ++asked;
    return x > -0.012 ? x + 0.012 : -1.0;
  });
  EXPECT_GT(at, -0.012);
  EXPECT_LT(at, -0.012 + 5e-5);
  EXPECT_LE(asked, 12);
}

}  // namespace
}  // namespace settle::bench
