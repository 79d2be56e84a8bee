// The grasp planner: surface patches, approach candidates, base positioning and finger closing with the project's
// own hand, checked against brute force and against analytic boxes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "settle/asset_gripper.h"
#include "settle/asset_shapes.h"
#include "settle/backend.h"
#include "settle/error.h"
#include "settle/grasp.h"
#include "settle/grasp_approach.h"
#include "settle/shapes.h"
#include "settle/trace.h"
#include "back_contacts.h"
#include "settle/contact_normals.h"
#include "self_collision.h"
#include "test_support.h"

namespace settle {
namespace {

// Whether segment pq enters the box shrunk by tol on every side (slab test).
bool segmentEntersBox(const Vec3& p, const Vec3& q, const Vec3& lo, const Vec3& hi, double tol) {
  double t0 = 0, t1 = 1;
  const Vec3 d = q - p;
  for (int k = 0; k < 3; ++k) {
    const double a = lo[k] + tol, b = hi[k] - tol;
    if (std::abs(d[k]) < 1e-15) {
      if (p[k] <= a || p[k] >= b) return false;
      continue;
    }
    double s0 = (a - p[k]) / d[k], s1 = (b - p[k]) / d[k];
    if (s0 > s1) std::swap(s0, s1);
    t0 = std::max(t0, s0), t1 = std::min(t1, s1);
    if (t0 >= t1) return false;
  }
  return true;
}

// How far the gripper's geometry enters the box: true if any link edge passes through its inside shrunk by tol.
bool handEntersBox(const Gripper& g, const Grasp& grasp, const Vec3& lo, const Vec3& hi, double tol) {
  const JointValues q = jointValues(g, grasp.joints, zeroValues(g));
  const std::vector<Pose> poses = linkPoses(g, q, grasp.base_pose);
  for (size_t l = 0; l < g.links.size(); ++l)
    for (const MeshEdge& e : g.links[l].mesh.edges)
      if (segmentEntersBox(poses[l] * g.links[l].mesh.vertices[e.v[0]], poses[l] * g.links[l].mesh.vertices[e.v[1]],
                           lo, hi, tol))
        return true;
  return false;
}

TEST(SurfacePatches, ABoxHasSixFlatPatches) {
  const Mesh box = makeBox({-0.03, -0.02, 0}, {0.03, 0.02, 0.1});
  const auto patches = surfacePatches(box, 0.35);
  ASSERT_EQ(patches.size(), 6u);
  double area = 0;
  for (const SurfacePatch& p : patches) {
    area += p.area;
    EXPECT_NEAR(p.normal.cwiseAbs().maxCoeff(), 1.0, 1e-12);  // axis-aligned
    // the centre lies on the face the normal names
    const int k = p.normal.cwiseAbs().maxCoeff() == std::abs(p.normal.x()) ? 0 : (std::abs(p.normal.y()) > 0.5 ? 1 : 2);
    EXPECT_NEAR(p.centre[k], p.normal[k] > 0 ? box.bounds.max()[k] : box.bounds.min()[k], 1e-12);
  }
  EXPECT_NEAR(area, 2 * (0.06 * 0.04 + 0.06 * 0.1 + 0.04 * 0.1), 1e-12);
  EXPECT_NEAR(patches[0].area, 0.06 * 0.1, 1e-12);  // largest first
}

TEST(SurfacePatches, ASphereSplitsIntoManyPatchesThatCoverIt) {
  const Mesh sphere = makeSphere(0.05, 12, 24);
  const auto patches = surfacePatches(sphere, 0.35);
  EXPECT_GT(patches.size(), 6u);
  size_t triangles = 0;
  for (const SurfacePatch& p : patches) {
    triangles += p.triangles.size();
    EXPECT_GT(p.normal.dot(p.centre.normalized()), 0.9);  // outward, at its own place on the sphere
  }
  EXPECT_EQ(triangles, sphere.triangles.size());
}

TEST(ApproachCandidates, PalmOnTheNormalRayAndFixedFingerAlongTheMainAxis) {
  const Gripper hand = makeSettleHand();
  const Mesh box = makeBox({-0.02, -0.03, -0.08}, {0.02, 0.03, 0.08});  // main axis z
  const Vec3 axis = mainAxis(box);
  EXPECT_NEAR(std::abs(axis.z()), 1.0, 1e-9);
  const auto patches = surfacePatches(box, 0.35);
  const auto cands = approachCandidates(hand, patches, axis, box.bounds.center(), 0.5 * box.diagonal(), 0.2, 3);
  ASSERT_EQ(cands.size(), 3 * patches.size());
  const Finger& thumb = hand.hand.fingers[0];
  ASSERT_TRUE(thumb.fixed);
  for (const ApproachCandidate& c : cands) {
    const SurfacePatch& p = patches[c.patch];
    const Pose palm = c.base * hand.hand.palm;
    EXPECT_NEAR((palm.linear().col(2) + p.normal).norm(), 0, 1e-9);  // approach = -normal
    const Vec3 off = palm.translation() - p.centre;
    EXPECT_NEAR(off.cross(p.normal).norm(), 0, 1e-9);  // on the normal ray
    EXPECT_GT(off.dot(p.normal), 0.2);                 // outside the sphere plus the hand
    if (c.turn != 0 || std::abs(p.normal.z()) > 0.5) continue;
    // the thumb's first closing axis, in the object frame, lies along the main axis
    const GripperJoint& j = hand.joints[thumb.closing_joints[0]];
    const std::vector<Pose> poses = linkPoses(hand, openValues(hand), c.base);
    const Vec3 a = (poses[j.parent_link] * j.origin).linear() * j.axis;
    EXPECT_NEAR(std::abs(a.normalized().dot(axis)), 1.0, 1e-9);
  }
}

class GraspBox : public ::testing::Test {
 protected:
  const Gripper hand_ = makeSettleHand();
  const Vec3 lo_{-0.025, -0.03, -0.06}, hi_{0.025, 0.03, 0.06};
  const Mesh box_ = makeBox(lo_, hi_);
};

TEST_F(GraspBox, FindsForceClosureGraspsWithoutPenetration) {
  GraspParams p;
  p.top = 50;
  p.max_turns = 1;  // one pass
  auto backend = makeCpuBackend({1e-6, 0});
  Trace trace;
  const GraspResult r = planGrasps(box_, hand_, p, *backend, &trace);
  EXPECT_EQ(r.candidates, 6 * 3);  // six faces, three presets
  ASSERT_GE(r.grasps.size(), 1u);
  EXPECT_EQ(r.force_closure >= static_cast<int>(r.grasps.size()), true);
  for (const Grasp& g : r.grasps) {
    EXPECT_TRUE(g.quality.force_closure);
    EXPECT_GT(g.quality.epsilon, 0);
    EXPECT_FALSE(handEntersBox(hand_, g, lo_, hi_, 1e-5)) << "grasp " << g.rank;
    // the two turning fingers move together (finger_2's knuckle mimics finger_1's)
    EXPECT_NEAR(g.joints.at("finger_2_knuckle_joint"), g.joints.at("finger_1_knuckle_joint"), 1e-12);
    // every contact lies on the box's surface, on two links at least
    std::vector<std::string> links;
    for (const GraspContactPoint& c : g.contacts) {
      const Vec3 d = (c.point - lo_).cwiseMin(hi_ - c.point);
      EXPECT_LT(d.minCoeff(), 1e-5);
      EXPECT_GT(d.minCoeff(), -1e-5);
      links.push_back(c.link);
    }
    std::sort(links.begin(), links.end());
    EXPECT_GE(std::unique(links.begin(), links.end()) - links.begin(), 2);
    // scores are ranked
    if (g.rank > 0) EXPECT_LE(g.quality.score, r.grasps[g.rank - 1].quality.score);
  }
}

// Fewer grasps than asked for: the planner plans again with twice the turns, the first pass's approaches among
// them, until it has enough or reaches max_turns; the counts add up over the passes, the trace is the last pass's.
TEST_F(GraspBox, PlansAgainWithMoreTurnsWhenTooFewGraspsAreKept) {
  auto backend = makeCpuBackend({1e-6, 0});
  GraspParams one;
  one.top = 50;
  one.max_turns = 1;
  const GraspResult r1 = planGrasps(box_, hand_, one, *backend);
  ASSERT_GE(r1.grasps.size(), 1u);
  ASSERT_LT(r1.grasps.size(), 50u);
  EXPECT_EQ(r1.passes, 1);
  EXPECT_EQ(r1.turns, 1);

  GraspParams more = one;
  more.max_turns = 4;
  Trace trace;
  const GraspResult r4 = planGrasps(box_, hand_, more, *backend, &trace);
  EXPECT_EQ(r4.passes, 3);
  EXPECT_EQ(r4.turns, 4);
  EXPECT_EQ(r4.candidates, 6 * 3 * 4);  // faces, presets, turns
  EXPECT_GT(r4.grasps.size(), r1.grasps.size());
  EXPECT_GE(r4.grasps[0].quality.score, r1.grasps[0].quality.score);  // the first pass's best is planned again
  int roots = 0;
  for (const TraceNode& n : trace.nodes) roots += n.parent < 0;
  EXPECT_EQ(roots, r4.candidates);
  EXPECT_GT(r4.timing.nodes, trace.nodes.size());  // all three passes' nodes
  EXPECT_GT(r4.timing.total_ms, 0);

  // enough grasps at once: one pass
  GraspParams enough = more;
  enough.top = 1;
  const GraspResult r = planGrasps(box_, hand_, enough, *backend);
  EXPECT_EQ(r.passes, 1);
  EXPECT_EQ(r.turns, 1);
  GraspParams bad = more;
  bad.max_turns = 0;
  EXPECT_THROW(planGrasps(box_, hand_, bad, *backend), Error);
}

// Force-closure grasps that carry the object's weight only under a squeeze of more than 1 / min_weight weights are
// rejected, counted in `weak`, and marked in the trace; the others come out as without the rejection, in order.
TEST_F(GraspBox, RejectsGraspsThatCarryTheirWeightOnlyUnderAHardSqueeze) {
  auto backend = makeCpuBackend({1e-6, 0});
  GraspParams all;
  all.top = 50;
  all.min_weight = 0;
  const GraspResult r0 = planGrasps(box_, hand_, all, *backend);
  EXPECT_EQ(r0.weak, 0);
  std::vector<double> weights;
  for (const Grasp& g : r0.grasps) weights.push_back(g.quality.weight);
  ASSERT_GE(weights.size(), 2u);
  std::sort(weights.begin(), weights.end());
  for (const Grasp& g : r0.grasps) EXPECT_GE(g.quality.weight, g.quality.epsilon);
  GraspParams p = all;
  p.min_weight = 0.5 * (weights.front() + weights.back());  // between the weakest and the strongest
  Trace trace;
  const GraspResult r = planGrasps(box_, hand_, p, *backend, &trace);
  EXPECT_EQ(r.force_closure, r0.force_closure);
  EXPECT_GT(r.weak, 0);
  ASSERT_GE(r.grasps.size(), 1u);
  EXPECT_LT(r.grasps.size(), r0.grasps.size());
  std::vector<const Grasp*> kept;
  for (const Grasp& g : r0.grasps)
    if (g.quality.weight >= p.min_weight) kept.push_back(&g);
  ASSERT_EQ(r.grasps.size(), kept.size());
  for (size_t i = 0; i < kept.size(); ++i) {
    EXPECT_GE(r.grasps[i].quality.weight, p.min_weight);
    EXPECT_EQ(r.grasps[i].candidate, kept[i]->candidate);
    EXPECT_EQ(r.grasps[i].quality.score, kept[i]->quality.score);
  }
  int rejected = 0;
  for (const TraceNode& n : trace.nodes) rejected += n.note.find("; weight ") != std::string::npos;
  EXPECT_EQ(rejected, r.weak);
  // the default keeps only grasps of weight 0.05 or more
  EXPECT_DOUBLE_EQ(GraspParams{}.min_weight, 0.05);
  p.min_weight = 1e3;
  const GraspResult none = planGrasps(box_, hand_, p, *backend);
  EXPECT_TRUE(none.grasps.empty());
  EXPECT_EQ(none.weak, none.force_closure);
  p.min_weight = -1;
  EXPECT_THROW(planGrasps(box_, hand_, p, *backend), Error);
}

TEST_F(GraspBox, FingersStopWhereBruteForceStopsThem) {
  GraspParams p;
  p.top = 50;
  auto kd = makeCpuBackend({1e-6, 0});
  auto brute = makeBruteForceBackend({1e-6, 0});
  const GraspResult a = planGrasps(box_, hand_, p, *kd);
  const GraspResult b = planGrasps(box_, hand_, p, *brute);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  EXPECT_EQ(a.base_reached, b.base_reached);
  for (size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].candidate, b.grasps[i].candidate);
    for (const auto& [name, angle] : a.grasps[i].joints) EXPECT_NEAR(angle, b.grasps[i].joints.at(name), 1e-9) << name;
    EXPECT_LT((a.grasps[i].base_pose.matrix() - b.grasps[i].base_pose.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST_F(GraspBox, TraceRecordsEveryStepOfEveryTree) {
  auto backend = makeCpuBackend({1e-6, 0});
  Trace trace;
  const GraspResult r = planGrasps(box_, hand_, {}, *backend, &trace);
  EXPECT_EQ(trace.planner, "grasp");
  int roots = 0, touching = 0;
  int rests = 0;
  for (const TraceNode& n : trace.nodes) {
    // each of a node's notes said once (the base's rest is told where it came to rest, not again at later turns)
    const size_t rest = n.note.find("base rests on");
    rests += rest != std::string::npos;
    if (rest != std::string::npos) EXPECT_EQ(n.note.find("base rests on", rest + 1), std::string::npos) << n.note;
    if (n.parent < 0) {
      ++roots;
      EXPECT_EQ(n.step, TraceStep::BaseTranslate);
      continue;
    }
    const TraceNode& parent = trace.nodes.at(n.parent);
    EXPECT_EQ(parent.root, n.root);
    EXPECT_EQ(parent.depth + 1, n.depth);
    EXPECT_EQ(parent.outcome, TraceOutcome::Expanded);
    // finger steps come after every base step of their tree
    if (parent.step == TraceStep::FingerClose) EXPECT_EQ(n.step, TraceStep::FingerClose);
    ASSERT_TRUE(n.motion.has_value());
    EXPECT_TRUE(n.motion->rotation);
    // a finger step shows where it touches, on the box's surface; a step that reached its limit touches nothing new
    if (n.step == TraceStep::FingerClose && n.outcome == TraceOutcome::Expanded) {
      const bool touches = n.note.find(" touches") != std::string::npos;
      EXPECT_EQ(!n.contacts.empty(), touches) << "node " << n.id << " (" << n.note << ")";
      touching += touches;
      for (const Contact& c : n.contacts) {
        const Vec3 d = (c.point - lo_).cwiseMin(hi_ - c.point);
        EXPECT_NEAR(d.minCoeff(), 0.0, 1e-5) << "node " << n.id;
      }
    }
  }
  EXPECT_GT(touching, r.candidates);  // most trees' fingers touch at several steps
  EXPECT_GT(rests, 0);
  EXPECT_EQ(roots, r.candidates);
  for (const Grasp& g : r.grasps) {
    const TraceNode& leaf = trace.nodes.at(g.trace_node);
    EXPECT_EQ(leaf.outcome, TraceOutcome::Stable);
    EXPECT_EQ(leaf.joints, g.joints);
  }
}

TEST_F(GraspBox, AFloorUnderTheBoxKeepsTheHandAbove) {
  // the box standing on a floor: approaches from below are dropped, and at no step of any other tree does a link go
  // under the floor (starts that reach through it are dropped before they move)
  const Mesh floor = makePlane(0.5, lo_.z(), 1);
  auto backend = makeCpuBackend({1e-6, 0});
  Trace trace;
  const GraspResult r = planGrasps(box_, hand_, {}, *backend, &trace, {&floor});
  int below = 0, closing = 0, checked = 0;
  for (const TraceNode& n : trace.nodes) {
    if (n.note.find("blocks the approach") != std::string::npos) {
      ++below;  // started under the floor and stopped by it: dropped
      continue;
    }
    if (n.note.find("starts inside the area") != std::string::npos) continue;
    closing += n.step == TraceStep::FingerClose;
    const JointValues q = jointValues(hand_, n.joints, zeroValues(hand_));
    const std::vector<Pose> poses = linkPoses(hand_, q, n.pose);
    double lowest = 1e9;
    for (size_t l = 0; l < hand_.links.size(); ++l)
      for (const Vec3& v : hand_.links[l].mesh.vertices) lowest = std::min(lowest, (poses[l] * v).z());
    EXPECT_GT(lowest, lo_.z() - 1e-5) << "node " << n.id << " (" << n.note << ")";
    ++checked;
  }
  EXPECT_GE(below, 3);     // the bottom face, once per preset
  EXPECT_GT(closing, 0);   // some trees got as far as closing their fingers
  EXPECT_GT(checked, r.candidates);
}

TEST(GraspPlanner, InATightBinTheHandStartsNearerAndOpensLess) {
  // a tall box standing in a bin narrower than the open hand: from the bounding-sphere standoff every start reaches
  // through a wall or is stopped by one, so without sliding the start and opening less no base is reached; no grasp
  // may reach into the bin
  const Gripper hand = makeSettleHand();
  const Mesh box = makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.24});
  const Mesh bin = transformed(makeBin(0.30, 0.30, 0.10, 0.01), Pose(Eigen::Translation3d(0, 0, -0.01)));
  auto backend = makeCpuBackend({1e-6, 0});
  Trace trace;
  const GraspResult r = planGrasps(box, hand, {}, *backend, &trace, {&bin});
  int nearer = 0, narrower = 0;
  for (const TraceNode& n : trace.nodes) {
    nearer += n.note.find("nearer") != std::string::npos;
    narrower += n.note.find("opened 60%") != std::string::npos || n.note.find("opened 30%") != std::string::npos;
  }
  EXPECT_GT(nearer, 0);
  EXPECT_GT(narrower, 0);
  ASSERT_GE(r.grasps.size(), 1u);
  for (const Grasp& g : r.grasps) {
    const JointValues q = jointValues(hand, g.joints, zeroValues(hand));
    const std::vector<Pose> poses = linkPoses(hand, q, g.base_pose);
    for (size_t l = 0; l < hand.links.size(); ++l)
      for (const Vec3& v : hand.links[l].mesh.vertices) {
        const Vec3 w = poses[l] * v;
        if (w.z() > 0.09 + 1e-5) continue;  // above the walls
        EXPECT_GT(w.z(), -1e-5) << "grasp " << g.rank << " reaches under the bin's floor";
        EXPECT_LT(w.cwiseAbs().head<2>().maxCoeff(), 0.14 + 1e-5) << "grasp " << g.rank << " reaches into a wall";
      }
  }
}

// Around a rod thinner than a finger, the fingers meet behind it: each stops at the other (or the palm) as at the
// object, so that at no finger step of any tree does a vertex of one link lie inside another (brute-force parity).
TEST(GraspPlanner, FingersStopAtEachOtherAroundAThinRod) {
  const Gripper hand = makeSettleHand();
  const Mesh rod = makeBox({-0.004, -0.004, -0.06}, {0.004, 0.004, 0.06});
  auto backend = makeCpuBackend({1e-6, 0});
  Trace trace;
  planGrasps(rod, hand, {}, *backend, &trace);
  const detail::LinkPairs pairs = detail::selfCollisionPairs(hand, {}, 1e-5);
  int stopped = 0, checked = 0;
  for (const TraceNode& n : trace.nodes) {
    if (n.step != TraceStep::FingerClose) continue;
    stopped += n.note.find("stopped by") != std::string::npos && n.note.find("the area") == std::string::npos;
    const std::vector<Pose> poses = linkPoses(hand, jointValues(hand, n.joints), n.pose);
    for (const auto& [a, b] : pairs) {
      const Mesh inner = transformed(hand.links[a].mesh, poses[a]), outer = transformed(hand.links[b].mesh, poses[b]);
      for (const auto& [m, other] : {std::pair(&inner, &outer), std::pair(&outer, &inner)})
        for (const Vec3& v : m->vertices)
          if (other->bounds.contains(v) && test::insideClosedMesh(*other, v))
            ASSERT_LT(test::distanceToSurface(*other, v), 1e-4)
                << "node " << n.id << ": " << hand.links[a].name << " and " << hand.links[b].name << " overlap";
      ++checked;
    }
  }
  EXPECT_GT(stopped, 0);  // the rod makes them meet
  EXPECT_GT(checked, 100);
}

// A cube touching a floor (normal +z) with a corner or a face: from above, head on; from below, from behind.
TEST(BackContacts, ALinkOnTheBackOfTheSurfaceIsTold) {
  const Mesh floor = makePlane(0.5);
  const Mesh cube = makeBox({-0.01, -0.01, -0.01}, {0.01, 0.01, 0.01});
  const ObjectNormals floor_normals(floor), cube_normals(cube);
  auto vertexAt = [&](const Vec3& p) {
    for (size_t v = 0; v < cube.vertices.size(); ++v)
      if ((cube.vertices[v] - p).norm() < 1e-12) return static_cast<int>(v);
    return -1;
  };
  auto faceAlong = [&](const Vec3& n) {
    for (size_t f = 0; f < cube.face_normals.size(); ++f)
      if (cube.face_normals[f].dot(n) > 0.999) return static_cast<int>(f);
    return -1;
  };
  ASSERT_GT(floor.face_normals[0].z(), 0.999);
  const Pose at = Pose::Identity();
  // a corner on a floor face: the bottom corner from above, the top corner from below
  const Contact below_corner{Vec3::Zero(), Vec3::UnitZ(), ContactKind::VertexFace, vertexAt({-0.01, -0.01, -0.01}), 0};
  const Contact top_corner{Vec3::Zero(), Vec3::UnitZ(), ContactKind::VertexFace, vertexAt({0.01, 0.01, 0.01}), 0};
  EXPECT_FALSE(detail::touchesFromBehind(below_corner, cube, cube_normals, at, floor, floor_normals));
  EXPECT_TRUE(detail::touchesFromBehind(top_corner, cube, cube_normals, at, floor, floor_normals));
  // a face of the cube on a floor vertex: its bottom face from above, its top face from below
  const Contact bottom_face{Vec3::Zero(), Vec3::UnitZ(), ContactKind::FaceVertex, faceAlong(-Vec3::UnitZ()), 0};
  const Contact top_face{Vec3::Zero(), Vec3::UnitZ(), ContactKind::FaceVertex, faceAlong(Vec3::UnitZ()), 0};
  EXPECT_FALSE(detail::touchesFromBehind(bottom_face, cube, cube_normals, at, floor, floor_normals));
  EXPECT_TRUE(detail::touchesFromBehind(top_face, cube, cube_normals, at, floor, floor_normals));
  // the cube turned over: its top corner is now the lowest, on the floor from above
  Pose flipped = Pose::Identity();
  flipped.linear() = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
  const Contact flipped_corner{Vec3::Zero(), Vec3::UnitZ(), ContactKind::VertexFace, vertexAt({0.01, -0.01, 0.01}), 0};
  EXPECT_FALSE(detail::touchesFromBehind(flipped_corner, cube, cube_normals, flipped, floor, floor_normals));
  // edge-edge contacts and contacts without features are not judged
  EXPECT_FALSE(detail::touchesFromBehind({Vec3::Zero(), Vec3::UnitZ(), ContactKind::EdgeEdge, 0, 0}, cube,
                                         cube_normals, at, floor, floor_normals));
  EXPECT_FALSE(detail::touchesFromBehind({Vec3::Zero(), Vec3::UnitZ(), ContactKind::VertexFace, -1, 0}, cube,
                                         cube_normals, at, floor, floor_normals));
}

// A can seen from one side only (the shell of a cylinder, a fifth of its round cut away and more): a hand can reach
// through the open side and touch the shell from inside, where the real can's unseen side is. Those grasps are
// rejected, with the reason in the trace; the whole can has none.
TEST(GraspPlanner, AnOpenShellIsNotGraspedFromBehind) {
  const Mesh can = makeCylinder(0.033, 0.1, 64);
  Mesh shell;
  shell.vertices = can.vertices;
  for (const auto& t : can.triangles)
    if ((can.vertices[t[0]] + can.vertices[t[1]] + can.vertices[t[2]]).x() / 3 > 0.015) shell.triangles.push_back(t);
  finalizeMesh(shell);
  ASSERT_FALSE(shell.stats.watertight);
  const Gripper hand = makeSettleHand();
  GraspParams p;
  p.top = 50;
  p.turns = 4;
  auto backend = makeCpuBackend({1e-6, 0});
  Trace trace;
  const GraspResult r = planGrasps(shell, hand, p, *backend, &trace);
  EXPECT_GT(r.behind, 0);
  EXPECT_GT(r.grasps.size(), 5u);  // the rest are kept
  int noted = 0;
  for (const TraceNode& n : trace.nodes)
    if (n.note.find("touches the object's surface from behind") != std::string::npos) {
      ++noted;
      EXPECT_EQ(n.outcome, TraceOutcome::Rejected);
    }
  EXPECT_EQ(noted, r.behind);
  // no kept grasp touches from behind: its leaf's contacts (with their features) judged again
  const ObjectNormals shell_normals(shell);
  int judged = 0;
  for (const Grasp& g : r.grasps) {
    const TraceNode& leaf = trace.nodes.at(g.trace_node);
    const std::vector<Pose> poses = linkPoses(hand, jointValues(hand, leaf.joints), leaf.pose);
    for (const Contact& c : leaf.contacts)
      for (size_t l = 0; l < hand.links.size(); ++l) {
        // the contact's link is not in the trace: the link whose feature lies at the contact point is it
        const Mesh& m = hand.links[l].mesh;
        if (c.moving_feature < 0 || c.kind == ContactKind::EdgeEdge) continue;
        const auto f = static_cast<size_t>(c.moving_feature);
        if (c.kind == ContactKind::VertexFace &&
            (f >= m.vertices.size() || (poses[l] * m.vertices[f] - c.point).norm() > 1e-6))
          continue;
        if (c.kind == ContactKind::FaceVertex) {
          if (f >= m.triangles.size()) continue;
          Eigen::AlignedBox3d box;
          for (uint32_t v : m.triangles[f]) box.extend(poses[l] * m.vertices[v]);
          const Vec3 n = poses[l].linear() * m.face_normals[f];
          if (std::abs(n.dot(c.point - poses[l] * m.vertices[m.triangles[f][0]])) > 1e-6 ||
              box.exteriorDistance(c.point) > 1e-6)
            continue;
        }
        EXPECT_FALSE(detail::touchesFromBehind(c, m, ObjectNormals(m), poses[l], shell, shell_normals))
            << "grasp " << g.rank << ", " << hand.links[l].name;
        ++judged;
      }
  }
  EXPECT_GT(judged, 10);
  EXPECT_EQ(planGrasps(can, hand, p, *backend).behind, 0);
}

TEST(GraspPlanner, RejectsAGripperWithoutAHand) {
  Gripper g = makeSettleHand();
  g.hand = Hand{};
  auto backend = makeCpuBackend();
  EXPECT_THROW(planGrasps(makeBox({0, 0, 0}, {0.05, 0.05, 0.05}), g, {}, *backend), Error);
  GraspParams bad;
  bad.turns = 0;
  EXPECT_THROW(planGrasps(makeBox({0, 0, 0}, {0.05, 0.05, 0.05}), makeSettleHand(), bad, *backend), Error);
}

}  // namespace
}  // namespace settle
