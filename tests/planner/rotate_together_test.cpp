// Rotation queries that turn together (rotate_together.h): each group's first contact must be the least of its
// queries asked one by one, whichever round finds it.
#include <algorithm>
#include <random>
#include <vector>

#include "backend_fixture.h"
#include "settle/error.h"
#include "settle/rotate_together.h"

namespace settle::test {
namespace {

class RotateTogether : public BackendTest {};

// Groups of one to five boxes (a hand's links) turning about one axis next to a fixed box and a plane, with first
// contacts spread over every round (a few degrees, most of the limit, none), against each query asked alone.
TEST_P(RotateTogether, EachGroupGetsTheLeastFirstContactOfItsQueries) {
  std::vector<MeshId> links;
  for (int i = 0; i < 4; ++i)
    links.push_back(backend_->addMesh(makeBox({0, 0, 0}, {0.02 + 0.01 * i, 0.03, 0.015 + 0.005 * i})));
  const MeshId post = backend_->addMesh(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.2}));
  const MeshId floor = backend_->addMesh(makePlane(1.0));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<RotationQuery> queries;
  std::vector<size_t> group;
  const size_t groups = 150;
  for (size_t g = 0; g < groups; ++g) {
    const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Vec3 point(0.12 * u(rng), 0.12 * u(rng), 0.1 + 0.1 * u(rng));
    const double limit = g % 3 == 0 ? 0.3 : M_PI;
    const int n = 1 + static_cast<int>(g % 5);
    for (int k = 0; k < n; ++k) {
      RotationQuery q;
      q.moving = links[(g + k) % links.size()];
      q.fixed = k % 2 == 0 ? post : floor;
      q.moving_pose = translation(0.12 * u(rng), 0.12 * u(rng), 0.1 + 0.1 * u(rng)) *
                      rotation(M_PI * u(rng), Vec3(u(rng), u(rng), u(rng)));
      q.axis_point = point;
      q.axis = axis;
      q.max_angle = limit * (k == 1 ? 0.5 : 1.0);  // a follower turning at half the rate
      queries.push_back(q);
      group.push_back(g);
    }
  }
  std::vector<Motion> alone(queries.size()), together(queries.size());
  backend_->rotate(queries, alone);
  const size_t asked = rotateTogether(*backend_, queries, group, groups, together);

  // the group's answer as a fraction of each query's limit (the motion's angle, whatever a link's rate)
  auto first = [&](const std::vector<Motion>& m, size_t g, bool& hit) {
    double best = 2;
    hit = false;
    for (size_t i = 0; i < queries.size(); ++i)
      if (group[i] == g && m[i].hit) best = std::min(best, m[i].amount / queries[i].max_angle), hit = true;
    return best;
  };
  int early = 0, late = 0, free = 0;
  for (size_t g = 0; g < groups; ++g) {
    bool hit_alone, hit_together;
    const double a = first(alone, g, hit_alone), t = first(together, g, hit_together);
    ASSERT_EQ(hit_alone, hit_together) << "group " << g;
    if (!hit_alone) {
      ++free;
      continue;
    }
    EXPECT_NEAR(t, a, 1e-12) << "group " << g;
    early += a < 1.0 / 32;
    late += a > 0.5;
  }
  // the case mix reaches every round, and rounds spared queries
  EXPECT_GE(early, 10);
  EXPECT_GE(late, 5);
  EXPECT_GE(free, 5);
  EXPECT_LT(asked, 4 * queries.size());
  EXPECT_GE(asked, queries.size());
}

TEST_P(RotateTogether, MismatchedSpansAreAnError) {
  const MeshId box = backend_->addMesh(makeBox({0, 0, 0}, {0.1, 0.1, 0.1}));
  std::vector<RotationQuery> q(2, RotationQuery{box, box});
  std::vector<size_t> group{0, 1};
  std::vector<Motion> out(2);
  EXPECT_THROW(rotateTogether(*backend_, q, std::vector<size_t>{0}, 2, out), Error);
  EXPECT_THROW(rotateTogether(*backend_, q, group, 1, out), Error);  // group 1 of 1
}

SETTLE_BACKENDS(RotateTogether);

}  // namespace
}  // namespace settle::test
