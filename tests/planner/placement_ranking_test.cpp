// Ranking placements: best first, one per resting pose, at most top.
#include <cmath>

#include <gtest/gtest.h>

#include "settle/placement_ranking.h"

namespace settle {
namespace {

// A placement with its centre of mass at `com`, turned by `angle` about `axis` (through the centre of mass).
Placement placement(double quality, const Vec3& com, double angle = 0, const Vec3& axis = Vec3::UnitZ(), int node = 0) {
  Placement p;
  p.quality = quality;
  p.trace_node = node;
  p.com = com;
  p.pose = Eigen::Translation3d(com) * Eigen::AngleAxisd(angle, axis) * Eigen::Translation3d(Vec3(0.1, 0, 0));
  return p;
}

std::vector<int> nodes(const std::vector<Placement>& ps) {
  std::vector<int> out;
  for (const Placement& p : ps) out.push_back(p.trace_node);
  return out;
}

TEST(PlacementRanking, NearDuplicatesKeepTheBetterOneInQualityOrder) {
  const SamePose same;  // 1 cm, 5 degrees
  const std::vector<Placement> ps = {
      placement(0.5, Vec3(0, 0, 0), 0, Vec3::UnitZ(), 1),
      placement(0.3, Vec3(0.5, 0, 0), 0, Vec3::UnitZ(), 2),                   // distinct: half a metre off
      placement(0.6, Vec3(0.004, 0.003, 0), 2.0 * M_PI / 180, Vec3::UnitX(), 3),  // 5 mm, 2 degrees from node 1
  };
  const std::vector<Placement> ranked = rankDistinct(ps, 10, same);
  EXPECT_EQ(nodes(ranked), (std::vector<int>{3, 2}));
  EXPECT_EQ(ranked[0].rank, 0);
  EXPECT_EQ(ranked[1].rank, 1);
  EXPECT_EQ(ranked[1].quality, 0.3);
}

TEST(PlacementRanking, TurnedAboutGravityAtTheSameSpotIsDistinct) {
  const std::vector<Placement> ps = {placement(0.5, Vec3(0, 0, 0), 0, Vec3::UnitZ(), 1),
                                     placement(0.4, Vec3(0, 0, 0), M_PI / 2, Vec3::UnitZ(), 2),
                                     placement(0.3, Vec3(0, 0, 0), 4.0 * M_PI / 180, Vec3::UnitZ(), 3)};
  EXPECT_EQ(nodes(rankDistinct(ps, 10, SamePose{})), (std::vector<int>{1, 2}));
}

TEST(PlacementRanking, TheCentreOfMassNotTheFrameOriginTellsTheSpot) {
  // the mesh frame's origin 0.1 m from the centre of mass: a 4 degree turn moves it 7 mm, the centre of mass not at all
  Placement a = placement(0.5, Vec3(0, 0, 0), 0, Vec3::UnitZ(), 1);
  Placement b = placement(0.4, Vec3(0, 0, 0), 4.0 * M_PI / 180, Vec3::UnitZ(), 2);
  SamePose tight;
  tight.distance = 0.002;
  EXPECT_TRUE(restSameWay(a, b, tight));
  b.com = Vec3(0.003, 0, 0);
  EXPECT_FALSE(restSameWay(a, b, tight));
}

TEST(PlacementRanking, KeepsAtMostTopAndTiesKeepTheirOrder) {
  std::vector<Placement> ps;
  for (int i = 0; i < 6; ++i) ps.push_back(placement(0.5, Vec3(0.1 * i, 0, 0), 0, Vec3::UnitZ(), i));
  EXPECT_EQ(nodes(rankDistinct(ps, 4, SamePose{})), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(rankDistinct({}, 4, SamePose{}).empty());
}

TEST(PlacementRanking, DefaultsScaleWithTheObject) {
  EXPECT_NEAR(samePoseFor(0.2).distance, 0.01, 1e-12);
  EXPECT_NEAR(samePoseFor(2.0).distance, 0.1, 1e-12);
  EXPECT_NEAR(samePoseFor(0.2).angle, 5.0 * M_PI / 180, 1e-12);
}

}  // namespace
}  // namespace settle
