// Rotation queries that turn together (grouped_queries.h): each group's first contact must be the least of its
// queries asked one by one, whichever round finds it, both ways a backend answers groups: the CPU backends' group at a
// time (its queries one after another, each limited by the group's best so far) and the default, one batch a round
// (what the CUDA backend runs), reached here through a backend that forwards only the batches. A later round's queries
// come with how far the round before searched them (rotateFrom), and a backend that starts there answers alike.
#include <algorithm>
#include <random>
#include <vector>

#include "backend_fixture.h"
#include "grouped_rounds.h"
#include "settle/error.h"
#include "settle/grouped_queries.h"

namespace settle::test {
namespace {

// Passes the batches on and nothing else: groups go through QueryBackend's default rounds.
class BatchesOnly final : public QueryBackend {
 public:
  explicit BatchesOnly(QueryBackend& inner) : QueryBackend({inner.tolerance(), 0}), inner_(inner) {}
  std::string name() const override { return "batches of " + inner_.name(); }
  MeshId addMesh(const Mesh& mesh) override { return inner_.addMesh(mesh); }
  void translate(std::span<const TranslationQuery> q, std::span<Motion> out) override { inner_.translate(q, out); }
  void rotate(std::span<const RotationQuery> q, std::span<Motion> out) override { inner_.rotate(q, out); }
  void contacts(std::span<const ContactQuery> q, std::span<Contacts> out) override { inner_.contacts(q, out); }
  std::vector<std::vector<std::pair<double, double>>> rounds;

 protected:
  // each round's batch is kept: its queries' limits and where each is said to be free up to
  void rotatePast(std::span<const RotationQuery> q, std::span<const double> searched,
                  std::span<Motion> out) override {
    std::vector<std::pair<double, double>>& round = rounds.emplace_back();
    for (size_t i = 0; i < q.size(); ++i) round.emplace_back(q[i].max_angle, searched[i]);
    inner_.rotateFrom(q, searched, out);
  }

 private:
  QueryBackend& inner_;
};

// Boxes of a few sizes (a hand's links) beside a post and above a floor.
class GroupedQueries : public BackendTest {
 protected:
  void SetUp() override {
    BackendTest::SetUp();
    batches_ = std::make_unique<BatchesOnly>(*backend_);
    for (int i = 0; i < 4; ++i)
      links_.push_back(backend_->addMesh(makeBox({0, 0, 0}, {0.02 + 0.01 * i, 0.03, 0.015 + 0.005 * i})));
    post_ = backend_->addMesh(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.2}));
    floor_ = backend_->addMesh(makePlane(1.0));
  }
  // A box anywhere within `spread` across and 0.1 up or down of `height`, turned any way.
  static Pose scatteredPose(std::mt19937& rng, double spread, double height) {
    std::uniform_real_distribution<double> u(-1, 1);
    const Vec3 at(spread * u(rng), spread * u(rng), height + 0.1 * u(rng));
    return translation(at.x(), at.y(), at.z()) * rotation(M_PI * u(rng), Vec3(u(rng), u(rng), u(rng)));
  }

  // Groups of one to five boxes (a hand's links) turning about one axis next to a fixed box and a plane, with first
  // contacts spread over every round (a few degrees, most of the limit, none).
  size_t turningGroups(std::vector<RotationQuery>& queries, std::vector<size_t>& group) const {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    const size_t groups = 150;
    for (size_t g = 0; g < groups; ++g) {
      const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
      const Vec3 point(0.12 * u(rng), 0.12 * u(rng), 0.1 + 0.1 * u(rng));
      const double limit = g % 3 == 0 ? 0.3 : M_PI;
      const int n = 1 + static_cast<int>(g % 5);
      for (int k = 0; k < n; ++k) {
        RotationQuery q;
        q.moving = links_[(g + k) % links_.size()];
        q.fixed = k % 2 == 0 ? post_ : floor_;
        q.moving_pose = scatteredPose(rng, 0.12, 0.1);
        q.axis_point = point;
        q.axis = axis;
        q.max_angle = limit * (k == 1 ? 0.5 : 1.0);  // a follower turning at half the rate
        queries.push_back(q);
        group.push_back(g);
      }
    }
    return groups;
  }

  std::vector<MeshId> links_;
  MeshId post_ = 0, floor_ = 0;
  std::unique_ptr<BatchesOnly> batches_;
};

// The group's answer as a share of each query's limit (the motion's, whatever a link's rate); 2 for none.
template <class Query>
double groupAnswer(const std::vector<Query>& queries, const std::vector<size_t>& group, const std::vector<Motion>& m,
                   size_t g, double (*limit)(const Query&), bool& hit) {
  double best = 2;
  hit = false;
  for (size_t i = 0; i < queries.size(); ++i)
    if (group[i] == g && m[i].hit) best = std::min(best, m[i].amount / limit(queries[i])), hit = true;
  return best;
}

// Each group's answer against its queries asked alone.
TEST_P(GroupedQueries, EachRotationGroupGetsTheLeastFirstContactOfItsQueries) {
  std::vector<RotationQuery> queries;
  std::vector<size_t> group;
  const size_t groups = turningGroups(queries, group);
  std::vector<Motion> alone(queries.size());
  backend_->rotate(queries, alone);
  for (QueryBackend* way : {static_cast<QueryBackend*>(backend_.get()), static_cast<QueryBackend*>(batches_.get())}) {
    SCOPED_TRACE(way->name());
    std::vector<Motion> together(queries.size());
    const size_t asked = rotateTogether(*way, queries, group, groups, together);

    auto limit = [](const RotationQuery& q) { return q.max_angle; };
    int early = 0, late = 0, free = 0;
    for (size_t g = 0; g < groups; ++g) {
      bool hit_alone, hit_together;
      const double a = groupAnswer<RotationQuery>(queries, group, alone, g, limit, hit_alone);
      const double t = groupAnswer<RotationQuery>(queries, group, together, g, limit, hit_together);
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
}

// One batch a round: each round after the first says that its queries were searched, with no contact, as far as the
// round before asked them (its share of the limit), and no further.
TEST_P(GroupedQueries, ALaterRoundSaysHowFarTheRoundBeforeSearched) {
  std::vector<RotationQuery> queries;
  std::vector<size_t> group;
  const size_t groups = turningGroups(queries, group);
  std::vector<Motion> together(queries.size());
  rotateTogether(*batches_, queries, group, groups, together);
  const auto& rounds = batches_->rounds;
  ASSERT_GE(rounds.size(), 3u);
  ASSERT_LE(rounds.size(), std::size(detail::kRotationRounds));
  for (size_t r = 0; r < rounds.size(); ++r) {
    EXPECT_FALSE(rounds[r].empty());
    for (const auto& [limit, searched] : rounds[r]) {
      const double share = r == 0 ? 0.0 : detail::kRotationRounds[r - 1] / detail::kRotationRounds[r];
      EXPECT_NEAR(searched, share * limit, 1e-15) << "round " << r;
    }
  }
}

// rotateFrom, told truly that there is no contact before half the first contact (or half the limit), answers as
// rotate does; told sizes that do not match, it refuses.
TEST_P(GroupedQueries, RotateFromAnswersAsRotate) {
  std::vector<RotationQuery> queries;
  std::vector<size_t> group;
  turningGroups(queries, group);
  std::vector<Motion> alone(queries.size()), from(queries.size());
  backend_->rotate(queries, alone);
  std::vector<double> searched(queries.size());
  int past_zero = 0;
  for (size_t i = 0; i < queries.size(); ++i) {
    searched[i] = 0.5 * alone[i].amount;
    past_zero += searched[i] > 0.01;
  }
  EXPECT_GE(past_zero, 100);
  backend_->rotateFrom(queries, searched, from);
  for (size_t i = 0; i < queries.size(); ++i) {
    ASSERT_EQ(from[i].hit, alone[i].hit) << "query " << i;
    EXPECT_NEAR(from[i].amount, alone[i].amount, 1e-12) << "query " << i;
  }
  EXPECT_THROW(backend_->rotateFrom(queries, std::span<const double>(searched).first(1), from), Error);
  EXPECT_THROW(batches_->rotateFrom(queries, std::span<const double>(searched).first(1), from), Error);
}

// A group at a time asks a query only as far as the group's best so far: a link whose first contact comes after an
// earlier link's, in the same round (so that the round's limit alone would find it), is not searched that far.
TEST_P(GroupedQueries, AGroupAtATimeSearchesLaterQueriesOnlyAsFarAsItsBest) {
  std::vector<RotationQuery> queries;
  std::vector<size_t> group;
  const size_t groups = turningGroups(queries, group);
  std::vector<Motion> alone(queries.size()), one_by_one(queries.size());
  backend_->rotate(queries, alone);
  rotateTogether(*backend_, queries, group, groups, one_by_one);
  int cut = 0;
  for (size_t g = 0; g < groups; ++g) {
    // the round of the group's first contact, and the first query that hit in it
    size_t first = queries.size();
    double least = 2;
    for (size_t i = 0; i < queries.size(); ++i)
      if (group[i] == g && alone[i].hit) least = std::min(least, alone[i].amount / queries[i].max_angle);
    if (least > 1) continue;
    double round = 1;
    for (double r : detail::kRotationRoundsOneByOne)
      if (least <= r) round = std::min(round, r);
    for (size_t i = 0; i < queries.size() && first == queries.size(); ++i)
      if (group[i] == g && alone[i].hit && alone[i].amount <= round * queries[i].max_angle) first = i;
    for (size_t i = first + 1; i < queries.size(); ++i) {
      if (group[i] != g || !alone[i].hit) continue;
      const double share = alone[i].amount / queries[i].max_angle;
      if (share <= round && share > alone[first].amount / queries[first].max_angle * (1 + 1e-9)) {
        ++cut;
        EXPECT_FALSE(one_by_one[i].hit) << "group " << g << " query " << i;
      }
    }
  }
  EXPECT_GE(cut, 3);  // the case arises
}

// Boxes moving together toward a post and a floor (a hand's links along its approach), some without a limit.
TEST_P(GroupedQueries, EachTranslationGroupGetsTheLeastFirstContactOfItsQueries) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<TranslationQuery> queries;
  std::vector<size_t> group;
  const size_t groups = 150;
  for (size_t g = 0; g < groups; ++g) {
    const Vec3 d = Vec3(u(rng), u(rng), u(rng) - 0.5).normalized();
    const double limit = g % 4 == 0 ? INFINITY : 0.05 + 0.3 * (0.5 + 0.5 * u(rng));
    for (int k = 0; k < 1 + static_cast<int>(g % 4); ++k) {
      TranslationQuery q;
      q.moving = links_[(g + k) % links_.size()];
      q.fixed = k % 2 == 0 ? post_ : floor_;
      q.moving_pose = scatteredPose(rng, 0.15, 0.12);
      q.direction = d;
      q.max_distance = limit;
      queries.push_back(q);
      group.push_back(g);
    }
  }
  std::vector<Motion> alone(queries.size());
  backend_->translate(queries, alone);
  for (QueryBackend* way : {static_cast<QueryBackend*>(backend_.get()), static_cast<QueryBackend*>(batches_.get())}) {
    SCOPED_TRACE(way->name());
    std::vector<Motion> together(queries.size());
    const size_t asked = translateTogether(*way, queries, group, groups, together);
    int near = 0, far = 0, endless = 0;
    for (size_t g = 0; g < groups; ++g) {
      // the least distance of each side, and whether any hit
      double a = INFINITY, t = INFINITY;
      for (size_t i = 0; i < queries.size(); ++i) {
        if (group[i] != g) continue;
        if (alone[i].hit) a = std::min(a, alone[i].amount);
        if (together[i].hit) t = std::min(t, together[i].amount);
      }
      ASSERT_EQ(std::isfinite(a), std::isfinite(t)) << "group " << g;
      if (!std::isfinite(a)) continue;
      EXPECT_NEAR(t, a, 1e-12) << "group " << g;
      const double limit = queries[std::find(group.begin(), group.end(), g) - group.begin()].max_distance;
      if (!std::isfinite(limit))
        ++endless;
      else if (a <= limit / 2)
        ++near;
      else
        ++far;
    }
    // every round has its cases, and a query without a limit is asked once
    EXPECT_GE(near, 10);
    EXPECT_GE(far, 5);
    EXPECT_GE(endless, 5);
    EXPECT_LT(asked, 2 * queries.size());
  }
}

TEST_P(GroupedQueries, MismatchedSpansAreAnError) {
  const MeshId box = backend_->addMesh(makeBox({0, 0, 0}, {0.1, 0.1, 0.1}));
  std::vector<RotationQuery> q(2, RotationQuery{box, box});
  std::vector<size_t> group{0, 1};
  std::vector<Motion> out(2);
  EXPECT_THROW(rotateTogether(*backend_, q, std::vector<size_t>{0}, 2, out), Error);
  EXPECT_THROW(rotateTogether(*backend_, q, group, 1, out), Error);  // group 1 of 1
  // one motion: its queries' limits are all finite or none (shares of them are compared)
  std::vector<TranslationQuery> t(2, TranslationQuery{box, box});
  t[0].max_distance = 0.1;
  EXPECT_THROW(translateTogether(*backend_, t, std::vector<size_t>{0, 0}, 1, out), Error);
  EXPECT_NO_THROW(translateTogether(*backend_, t, group, 2, out));
}

SETTLE_BACKENDS(GroupedQueries);

}  // namespace
}  // namespace settle::test
