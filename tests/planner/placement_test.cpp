// The placement planner on scenes with known outcomes, and the shape of its trace.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "settle/area_faces.h"
#include "settle/error.h"
#include "settle/initial_poses.h"
#include "settle/placement.h"
#include "settle/shapes.h"
#include "settle/stability.h"
#include "test_support.h"

namespace settle::test {
namespace {

std::unique_ptr<QueryBackend> backendFor(const Mesh& a, const Mesh& b) {
  BackendOptions o;
  o.tolerance = defaultTolerance(a, b);
  return makeCpuBackend(o);
}

PlacementResult plan(const Mesh& object, const Mesh& area, PlacementParams p, Trace* trace = nullptr,
                     const Pose& given = Pose::Identity()) {
  auto backend = backendFor(object, area);
  return planPlacements(object, area, p, *backend, trace, given);
}

// An open box (floor and four walls) of inner size w x w x h, walls of thickness t.
Mesh makeOpenBox(double w, double h, double t) {
  Mesh m;
  auto add = [&](const Mesh& part) {
    const uint32_t base = static_cast<uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (auto tri : part.triangles) m.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
  };
  add(makeBox({-w / 2 - t, -w / 2 - t, -t}, {w / 2 + t, w / 2 + t, 0}));
  add(makeBox({-w / 2 - t, -w / 2 - t, 0}, {-w / 2, w / 2 + t, h}));
  add(makeBox({w / 2, -w / 2 - t, 0}, {w / 2 + t, w / 2 + t, h}));
  add(makeBox({-w / 2, -w / 2 - t, 0}, {w / 2, -w / 2, h}));
  add(makeBox({-w / 2, w / 2, 0}, {w / 2, w / 2 + t, h}));
  finalizeMesh(m);
  return m;
}

// Four contacts at the corners of a 20 cm square on the plane z = 0, pushing up.
Contacts squareSupport() {
  Contacts square;
  for (double x : {-0.1, 0.1})
    for (double y : {-0.1, 0.1}) square.push_back({{x, y, 0}, {0, 0, 1}, ContactKind::VertexFace});
  return square;
}

TEST(Stability, PlanarSupportPolygon) {
  const Contacts square = squareSupport();
  const Stability inside = analyseStability(square, {0.02, 0, 0.1}, {0, 0, -1}, {});
  EXPECT_TRUE(inside.stable);
  EXPECT_EQ(inside.hull.size(), 4u);
  EXPECT_GT(placementQuality(inside), 0.5);
  const Stability outside = analyseStability(square, {0.15, 0, 0.1}, {0, 0, -1}, {});
  EXPECT_FALSE(outside.stable);
  EXPECT_NEAR(outside.failure_direction.x(), 1.0, 1e-9);
  // A centred, low object rates better than an off-centre one.
  EXPECT_GT(placementQuality(analyseStability(square, {0, 0, 0.05}, {0, 0, -1}, {})),
            placementQuality(analyseStability(square, {0.09, 0, 0.05}, {0, 0, -1}, {})));
}

TEST(Stability, SlopeSteeperThanFrictionDoesNotHold) {
  Contacts slope;
  const double a = 40 * M_PI / 180;  // tan 40 deg = 0.84 > 0.5
  const Vec3 n(-std::sin(a), 0, std::cos(a));
  const Vec3 u(std::cos(a), 0, std::sin(a));
  for (double x : {-0.1, 0.1})
    for (double y : {-0.1, 0.1}) slope.push_back({x * u + Vec3(0, y, 0), n, ContactKind::VertexFace});
  const Vec3 com = 0.1 * n;  // over the middle, above the uphill edge
  EXPECT_FALSE(analyseStability(slope, com, {0, 0, -1}, {0.5, 1e-3}).stable);
  EXPECT_TRUE(analyseStability(slope, com, {0, 0, -1}, {1.0, 1e-3}).stable);
}

TEST(Stability, AThinHullTipsAcrossItsNearestEdge) {
  // A sliver of a hull (a curved object's few contacts, nearly on a line) with the centre of mass just beside its long
  // edge: it tips across that edge. The paper's direction, hull centre to projected centre of mass, runs along it.
  Contacts sliver;
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.05, 0.004, 0)})
    sliver.push_back({p, {0, 0, 1}, ContactKind::VertexFace});
  const Stability s = analyseStability(sliver, {0.08, -0.002, 0.03}, {0, 0, -1}, {});
  EXPECT_FALSE(s.stable);
  EXPECT_NEAR(s.failure_direction.y(), -1.0, 1e-9);
  // Inside but nearer its edge than the tipping angle allows: toward that edge too.
  StabilityParams steep;
  steep.tipping_angle = 10 * M_PI / 180;
  const Stability near = analyseStability(sliver, {0.05, 0.001, 0.03}, {0, 0, -1}, steep);
  EXPECT_FALSE(near.stable);
  EXPECT_NEAR(near.failure_direction.y(), -1.0, 1e-9);
}

TEST(Stability, TippingMarginIsTheLeastAngleOverAHullEdge) {
  const Contacts square = squareSupport();
  const Stability s = analyseStability(square, {0.02, 0, 0.1}, {0, 0, -1}, {});
  ASSERT_TRUE(s.stable);
  EXPECT_NEAR(tippingMargin(s), std::atan(0.08 / 0.1), 1e-9);  // over the edge at x = 0.1
  // Only the support on faces of the area counts toward the level margin: two corners on a sharp edge leave two.
  EXPECT_NEAR(levelMargin(s, square, std::vector<bool>(4, true), {}), tippingMargin(s), 1e-9);
  EXPECT_EQ(levelMargin(s, square, {true, true, false, false}, {}), 0.0);
  // Three left: the triangle's margin, smaller than the square's (or none where the centre of mass is outside it).
  EXPECT_EQ(levelMargin(s, square, {true, true, true, false}, {}), 0.0);
  const double three = levelMargin(s, square, {false, true, true, true}, {});
  EXPECT_NEAR(three, std::atan(0.02 / std::sqrt(2.0) / 0.1), 1e-9);
  EXPECT_LT(three, tippingMargin(s));
  // Steadiness enters the rating: the same pose rates lower with less of its support on faces.
  EXPECT_GT(placementQuality(s, tippingMargin(s)), placementQuality(s, three));
}

TEST(Stability, SteadinessOnWiresAloneIsTheTippingMargin) {
  const Contacts square = squareSupport();
  const Stability s = analyseStability(square, {0.02, 0, 0.1}, {0, 0, -1}, {});
  ASSERT_TRUE(s.stable);
  const std::vector<bool> wires(4, false), faces(4, true);
  // Nothing on a face of the area (a wire rack): the whole support's margin.
  EXPECT_NEAR(steadyMargin(s, square, wires, {}), tippingMargin(s), 1e-9);
  EXPECT_GT(steadyMargin(s, square, wires, {}), 0.0);
  // Any contact on a face: only the support on faces counts (a pose on a rim of a bin stays unsteady).
  EXPECT_EQ(steadyMargin(s, square, {true, false, false, false}, {}), 0.0);
  const std::vector<bool> half{true, true, false, false};
  EXPECT_EQ(steadyMargin(s, square, half, {}), levelMargin(s, square, half, {}));
  EXPECT_NEAR(steadyMargin(s, square, faces, {}), tippingMargin(s), 1e-9);
  // On wires a pose that must tip further rates higher, where the level margin alone rated every such pose alike.
  const Stability steep = analyseStability(square, {0.02, 0, 0.4}, {0, 0, -1}, {});
  ASSERT_TRUE(steep.stable);
  EXPECT_EQ(levelMargin(s, square, wires, {}), levelMargin(steep, square, wires, {}));
  EXPECT_GT(placementQuality(s, steadyMargin(s, square, wires, {})), placementQuality(s, 0.0));
  EXPECT_GT(steadyMargin(s, square, wires, {}), steadyMargin(steep, square, wires, {}));
}

// A box face down on rods along y (contacts at y = -0.05 and 0.05 on each), its centre of mass at (x, 0, h).
Contacts boxOnRods(std::initializer_list<double> xs) {
  Contacts c;
  for (double x : xs)
    for (double y : {-0.05, 0.05}) c.push_back({{x, y, 0}, {0, 0, 1}, ContactKind::FaceVertex});
  return c;
}

TEST(Stability, SupportOnAWireTipsAboutItsCrest) {
  // A box on the 4 mm wide flat end of a post (the mesh's facets; the wire is round): the heuristic's margin,
  // atan(2 / 30) = 3.8 degrees, passes 3 degrees; with the crest 1 mm inside each wire edge it does not.
  StabilityParams p;
  p.tipping_angle = 3 * M_PI / 180;
  p.edge_radius = 0.001;
  const Contacts post = boxOnRods({-0.002, 0.002});
  Stability s = analyseStability(post, {0, 0, 0.03}, {0, 0, -1}, p);
  ASSERT_TRUE(s.stable);
  Stability on_face = s;
  requireRoundedEdges(on_face, post, std::vector<bool>(post.size(), true), p);
  EXPECT_TRUE(on_face.stable);  // the same support on a face of the area holds
  requireRoundedEdges(s, post, std::vector<bool>(post.size(), false), p);
  EXPECT_FALSE(s.stable);
  EXPECT_NEAR(std::abs(s.failure_direction.x()), 1.0, 1e-9);  // across the wire
  // On two rods 8 cm apart it holds with the centre of mass between them, not 1 mm inside one.
  const Contacts rods = boxOnRods({-0.04, 0.04});
  const std::vector<bool> wire(rods.size(), false);
  Stability between = analyseStability(rods, {0, 0, 0.03}, {0, 0, -1}, p);
  requireRoundedEdges(between, rods, wire, p);
  EXPECT_TRUE(between.stable);
  Stability edge = analyseStability(rods, {0.0375, 0, 0.03}, {0, 0, -1}, p);
  ASSERT_TRUE(edge.stable);  // 2.5 mm inside: 4.8 degrees
  requireRoundedEdges(edge, rods, wire, p);
  EXPECT_FALSE(edge.stable);
  EXPECT_NEAR(edge.failure_direction.x(), 1.0, 1e-9);
}

TEST(Stability, BalanceAsksForForcesInsideTheFrictionCones) {
  StabilityParams p;
  p.tipping_angle = 3 * M_PI / 180;
  // Two rods, flat-bottomed box between them: balanced, also tilted 3 degrees.
  const Contacts rods = boxOnRods({-0.04, 0.04});
  Stability s = analyseStability(rods, {0, 0, 0.03}, {0, 0, -1}, p);
  requireBalance(s, rods, p);
  EXPECT_TRUE(s.stable);
  // The same points on the steep flanks of the rods (normals 60 degrees from the vertical, all one way): the hull
  // holds the centre of mass, but friction 0.5 cannot carry the weight there.
  Contacts flanks = rods;
  for (Contact& c : flanks) c.normal = Vec3(std::sin(M_PI / 3), 0, std::cos(M_PI / 3));
  Stability steep = analyseStability(flanks, {0, 0, 0.03}, {0, 0, -1}, p);
  ASSERT_TRUE(steep.stable);
  requireBalance(steep, flanks, p);
  EXPECT_FALSE(steep.stable);
}

// A can (radius 3 cm, axis along y, centre of mass on it at the origin) touching rods at the given angles from its
// lowest line (radians, positive toward +x), at y = +-4 cm: each contact's normal points to the axis.
Contacts canOnRods(std::initializer_list<double> angles) {
  Contacts out;
  for (double a : angles)
    for (double y : {-0.04, 0.04}) {
      const Vec3 radial(std::sin(a), 0, -std::cos(a));
      out.push_back({0.03 * radial + Vec3(0, y, 0), -radial, ContactKind::VertexFace, 0, 0});
    }
  return out;
}

TEST(Stability, ACanCradledBetweenRodsAtDifferentHeightsBalances) {
  StabilityParams p;
  p.tipping_angle = 3 * M_PI / 180;
  // One rod under the can, 10 degrees to the right of its lowest line, the other high on its left side: the plane
  // of the contacts tilts 35 degrees, steeper than friction 0.5 holds, so the heuristic calls it sliding; forces
  // along the two normals carry the weight (the can rolls onto the left rod and rests).
  const Contacts cradle = canOnRods({10 * M_PI / 180, -80 * M_PI / 180});
  Stability s = analyseStability(cradle, Vec3::Zero(), {0, 0, -1}, p);
  ASSERT_FALSE(s.stable);
  EXPECT_TRUE(s.sliding);
  acceptBalanced(s, cradle, {0, 0, -1}, p);
  ASSERT_TRUE(s.stable);
  EXPECT_TRUE(s.cradled);
  EXPECT_EQ(s.hull.size(), 4u);
  EXPECT_LT((s.plane_normal - Vec3(0, 0, 1)).norm(), 1e-12);
  EXPECT_NEAR(s.com_projection.z(), -0.03 * std::cos(10 * M_PI / 180), 1e-12);  // level, through the lowest contact
  EXPECT_GT(placementQuality(s), 0.0);
  // Both rods on one side: every normal passes through the axis and none within friction of the vertical.
  const Contacts aside = canOnRods({-35 * M_PI / 180, -80 * M_PI / 180});
  Stability off = analyseStability(aside, Vec3::Zero(), {0, 0, -1}, p);
  acceptBalanced(off, aside, {0, 0, -1}, p);
  EXPECT_FALSE(off.stable);
  EXPECT_FALSE(off.cradled);
  // Friction cannot stop a can rolling: with the lower rod 20 degrees to the left of its lowest line (inside the
  // 26.6 degree cone) the weight's torque about that rod rolls it off to the right.
  const Contacts rolls = canOnRods({-20 * M_PI / 180, -80 * M_PI / 180});
  Stability rolling = analyseStability(rolls, Vec3::Zero(), {0, 0, -1}, p);
  acceptBalanced(rolling, rolls, {0, 0, -1}, p);
  EXPECT_FALSE(rolling.stable);
  // Gravity tilted past 10 degrees to the left rolls it off the lower rod.
  p.tipping_angle = 15 * M_PI / 180;
  Stability strict = analyseStability(cradle, Vec3::Zero(), {0, 0, -1}, p);
  acceptBalanced(strict, cradle, {0, 0, -1}, p);
  EXPECT_FALSE(strict.stable);
}

TEST(Stability, AreaFacesTellFacesFromEdgesAndCorners) {
  const Mesh block = makeBox({-0.1, -0.1, -0.05}, {0.1, 0.1, 0});
  const AreaFaces faces(block, 0.002);
  EXPECT_TRUE(faces.onFace({0, 0, 0}));
  EXPECT_TRUE(faces.onFace({0.09, 0.05, 0}));
  EXPECT_FALSE(faces.onFace({0.1, 0, 0}));       // on the top's edge
  EXPECT_FALSE(faces.onFace({0.099, 0, 0}));     // within the radius of it
  EXPECT_FALSE(faces.onFace({0.1, 0.1, 0}));     // a corner
  EXPECT_FALSE(faces.onFace({0, 0, 0.01}));      // off the area
  const Mesh plane = makePlane(0.3);             // open: its border is an edge too
  const AreaFaces open(plane, 0.002);
  EXPECT_TRUE(open.onFace({0.1, 0.1, 0}));
  EXPECT_FALSE(open.onFace({0.3, 0.1, 0}));
}

TEST(Placement, TiltedCubeLandsFaceDownAtTheRightHeight) {
  const Mesh cube = makeBox({-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05});
  const Mesh floor = makePlane(0.3);
  PlacementParams p;
  p.spacing = 0.2;
  p.depth = 5;
  Trace trace;
  const Pose tilted(Eigen::AngleAxisd(0.4, Vec3(1, 0.3, 0).normalized()));
  const PlacementResult r = plan(cube, floor, p, &trace, tilted);
  ASSERT_FALSE(r.placements.empty());
  const Placement& best = r.placements[0];
  EXPECT_TRUE(best.stable);
  EXPECT_NEAR(best.pose.translation().z(), 0.05, 1e-6);  // the centre one half-edge above the floor
  // Face down: one of the cube's axes is vertical.
  const Mat3 rot = best.pose.linear();
  double vertical = 0;
  for (int k = 0; k < 3; ++k) vertical = std::max(vertical, std::abs(rot.col(k).z()));
  EXPECT_NEAR(vertical, 1.0, 1e-6);
  EXPECT_GE(best.contacts.size(), 4u);
}

TEST(Placement, CylinderStandsOrLiesWithTheRightContacts) {
  const Mesh can = makeCylinder(0.03, 0.12, 24);
  const Mesh floor = makePlane(0.3);
  PlacementParams p;
  p.spacing = 0.15;
  p.orientations = 6;
  p.top = 100;
  const PlacementResult r = plan(can, floor, p);
  ASSERT_FALSE(r.placements.empty());
  bool standing = false, lying = false;
  for (const Placement& pl : r.placements) {
    const Vec3 axis = pl.pose.linear().col(2);
    if (std::abs(axis.z()) > 1 - 1e-6) {
      standing = true;
      EXPECT_GE(pl.contacts.size(), 3u);  // the rim of its base
      for (const Contact& c : pl.contacts) EXPECT_NEAR(c.point.z(), 0.0, 1e-6);
    } else if (std::abs(axis.z()) < 1e-6) {
      lying = true;
      EXPECT_NEAR(pl.com.z(), 0.03, 1e-3);  // its radius, up to the polygon's flats
    }
  }
  EXPECT_TRUE(standing);
  EXPECT_TRUE(lying || standing);
}

TEST(Placement, AStandingCanRanksAboveTheSameCanOnItsSide) {
  // On its side a can rests on one flat of its polygon: stable, but only a facet's half angle (7.5 degrees here)
  // from rolling, and a real can (or Bullet's) rolls. The paper's two quotients rate that sliver of support above
  // the can standing on its base (0.75 against 0.74); steadiness puts the standing can first.
  const Mesh can = makeCylinder(0.03, 0.12, 24);
  const Mesh floor = makePlane(0.3);
  PlacementParams p;
  p.spacing = 0.15;
  p.orientations = 6;
  p.top = 100;
  const PlacementResult r = plan(can, floor, p);
  ASSERT_FALSE(r.placements.empty());
  double standing = 0, lying = 0;
  for (const Placement& pl : r.placements) {
    const double axis_z = std::abs(pl.pose.linear().col(2).z());
    if (axis_z > 1 - 1e-6) standing = std::max(standing, pl.quality);
    if (axis_z < 1e-6) {
      lying = std::max(lying, pl.quality);
      EXPECT_NEAR(pl.margin, M_PI / 24, 1e-3);  // half the angle between two flats
    }
  }
  ASSERT_GT(standing, 0.0);
  ASSERT_GT(lying, 0.0);
  EXPECT_GT(standing, lying);
  EXPECT_NEAR(std::abs(r.placements[0].pose.linear().col(2).z()), 1.0, 1e-6);
}

TEST(Placement, TallBoxInAnOpenBoxEndsLeaningOnAWall) {
  // A slab too thin to stand on its end, dropped upright and tilted into a narrow box: it tips until it leans on a wall.
  const Mesh slab = makeBox({-0.005, -0.02, -0.1}, {0.005, 0.02, 0.1});
  const Mesh box = makeOpenBox(0.12, 0.15, 0.01);
  PlacementParams p;
  p.spacing = 0.05;
  p.depth = 5;
  Trace trace;
  const Pose tilted(Eigen::AngleAxisd(0.15, Vec3::UnitY()));
  const PlacementResult r = plan(slab, box, p, &trace, tilted);
  ASSERT_FALSE(r.placements.empty());
  bool leaning = false;
  for (const Placement& pl : r.placements) {
    bool floor = false, wall = false;
    for (const Contact& c : pl.contacts) {
      floor |= std::abs(c.point.z()) < 1e-4;
      wall |= std::abs(std::abs(c.point.x()) - 0.06) < 1e-4 && c.point.z() > 0.01;
    }
    leaning |= floor && wall;
  }
  EXPECT_TRUE(leaning);
}

// A rod of radius 3 mm (16 facets) along y, its axis at (x, z).
Mesh rodAlongY(double x, double z) {
  Mesh rod = makeCylinder(0.003, 0.3, 16);
  Pose turn = Pose::Identity();
  turn.linear() = Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()).toRotationMatrix();  // z -> y
  turn.translation() = Vec3(x, -0.15, z);
  return transformed(rod, turn);
}

TEST(Placement, ACanBetweenTwoRodsAtDifferentHeightsRestsCradled) {
  // Rods 6 cm apart, one 3.5 cm higher: a can (radius 4 cm) lying across them rests on both, its centre of mass
  // between them. The plane through its contacts tilts 30 degrees, steeper than friction 0.5 holds, and the higher
  // contact lies in that plane (no wall to lean on): the heuristic alone finds no placement. The normals meet at the
  // can's axis, within 24 degrees either side of the vertical: it balances.
  Mesh rods = rodAlongY(-0.03, 0.02);
  const Mesh other = rodAlongY(0.03, -0.015);
  const uint32_t base = static_cast<uint32_t>(rods.vertices.size());
  rods.vertices.insert(rods.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) rods.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  finalizeMesh(rods);
  Mesh can = makeCylinder(0.04, 0.12, 48);
  Pose lying = Pose::Identity();
  lying.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();  // its axis along y
  can = transformed(can, lying);
  PlacementParams p;
  p.spacing = 0.02;
  p.com = CentreOfMass::VolumeCentroid;
  Trace trace;
  const PlacementResult r = plan(can, rods, p, &trace);
  ASSERT_FALSE(r.placements.empty());
  const Placement& best = r.placements.front();
  EXPECT_TRUE(trace.nodes[best.trace_node].stability->cradled);
  const Vec3 axis = best.pose * Vec3(0, 0, 0);  // a point of the can's axis (its mesh frame's origin line)
  // resting on both rods: its axis 4.3 cm from each rod's (radii 4 + 0.3 cm), between them
  const Vec3 dir = best.pose.linear() * Vec3(0, -1, 0);
  auto distanceToRod = [&](double x, double z) {
    const Vec3 d = Vec3(x, 0, z) - axis;
    return (d - dir * dir.dot(d)).norm();
  };
  EXPECT_NEAR(distanceToRod(-0.03, 0.02), 0.043, 5e-4);
  EXPECT_NEAR(distanceToRod(0.03, -0.015), 0.043, 5e-4);
  EXPECT_GT(axis.x(), -0.03);
  EXPECT_LT(axis.x(), 0.03);
}

TEST(Placement, TraceIsABinaryTreeFollowingFromItsSteps) {
  const Mesh slab = makeBox({-0.005, -0.02, -0.1}, {0.005, 0.02, 0.1});
  const Mesh box = makeOpenBox(0.12, 0.15, 0.01);
  PlacementParams p;
  p.spacing = 0.05;
  Trace trace;
  const PlacementResult r = plan(slab, box, p, &trace, Pose(Eigen::AngleAxisd(0.15, Vec3::UnitY())));
  ASSERT_FALSE(trace.nodes.empty());
  std::vector<int> children(trace.nodes.size(), 0);
  for (const TraceNode& n : trace.nodes) {
    EXPECT_EQ(n.id, &n - trace.nodes.data());
    if (n.parent < 0) {
      EXPECT_EQ(n.depth, 0);
      EXPECT_EQ(n.step, TraceStep::Drop);
      continue;
    }
    const TraceNode& parent = trace.nodes[n.parent];
    EXPECT_LT(n.parent, n.id);
    EXPECT_EQ(n.depth, parent.depth + 1);
    EXPECT_EQ(n.root, parent.root);
    EXPECT_EQ(parent.outcome, TraceOutcome::Expanded);
    EXPECT_LE(++children[n.parent], 2);
    // A child starts where its parent ended and moves by its own motion only.
    ASSERT_TRUE(n.motion.has_value());
    Pose expect = parent.pose;
    if (n.motion->rotation)
      expect = Eigen::Translation3d(n.motion->axis_point) * Eigen::AngleAxisd(n.motion->angle, n.motion->axis) *
               Eigen::Translation3d(-n.motion->axis_point) * parent.pose;
    else
      expect = Eigen::Translation3d(n.motion->direction * n.motion->distance) * parent.pose;
    expectNear(n.pose.matrix(), expect.matrix(), 1e-12);
    if (n.step == TraceStep::RotateCw || n.step == TraceStep::RotateCcw) EXPECT_TRUE(n.motion->rotation);
  }
  for (size_t i = 0; i < trace.nodes.size(); ++i) {
    const TraceNode& n = trace.nodes[i];
    if (n.outcome == TraceOutcome::Expanded) EXPECT_GE(children[i], 1) << "node " << i;
    if (n.outcome == TraceOutcome::Stable) {
      EXPECT_EQ(children[i], 0);
      EXPECT_TRUE(n.stability && n.stability->stable);
    }
  }
  EXPECT_EQ(r.timing.nodes, trace.nodes.size());
}

TEST(Placement, BadParametersAreRefused) {
  const Mesh cube = makeBox({-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05});
  const Mesh floor = makePlane(0.3);
  PlacementParams zero_gravity;
  zero_gravity.gravity = Vec3::Zero();
  EXPECT_THROW(plan(cube, floor, zero_gravity), Error);
  PlacementParams no_depth;
  no_depth.depth = 0;
  EXPECT_THROW(plan(cube, floor, no_depth), Error);
  // Two rails with nothing between them, seen through one grid point at the centre: no point of them is visible.
  PlacementParams coarse;
  coarse.spacing = 10.0;
  Mesh two = makeBox({-0.3, -0.3, 0}, {-0.25, 0.3, 0.05});
  const Mesh right = makeBox({0.25, -0.3, 0}, {0.3, 0.3, 0.05});
  const uint32_t base = static_cast<uint32_t>(two.vertices.size());
  two.vertices.insert(two.vertices.end(), right.vertices.begin(), right.vertices.end());
  for (auto t : right.triangles) two.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  finalizeMesh(two);
  EXPECT_THROW(plan(cube, two, coarse), Error);
}

TEST(InitialPoses, VisiblePointsSkipTheUndersideOfAShelf) {
  // Two shelf boards one above the other: from above only the top board is seen where they overlap.
  Mesh shelf;
  const Mesh lower = makeBox({-0.3, -0.3, 0}, {0.3, 0.3, 0.02});
  const Mesh upper = makeBox({-0.3, -0.3, 0.3}, {0.0, 0.3, 0.32});
  for (const Mesh* part : {&lower, &upper}) {
    const uint32_t base = static_cast<uint32_t>(shelf.vertices.size());
    shelf.vertices.insert(shelf.vertices.end(), part->vertices.begin(), part->vertices.end());
    for (auto t : part->triangles) shelf.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  finalizeMesh(shelf);
  const std::vector<Vec3> pts = visibleAreaPoints(shelf, {0, 0, -1}, 0.1);
  ASSERT_FALSE(pts.empty());
  for (const Vec3& p : pts) {
    if (p.x() < -1e-9) EXPECT_NEAR(p.z(), 0.32, 1e-9);
    if (p.x() > 1e-9) EXPECT_NEAR(p.z(), 0.02, 1e-9);
  }
  EXPECT_EQ(initialOrientations(Mat3::Identity(), {0, 0, -1}, 6).size(), 7u);
}

TEST(InitialPoses, ASpacingFarTooFineIsRefusedWithItsNumbers) {
  // 1e-9 m over a 0.6 m board is 3.6e17 grid points: hours of rays, and counts past int; an error at once instead
  const Mesh board = makeBox({-0.3, -0.3, 0}, {0.3, 0.3, 0.02});
  for (double spacing : {1e-9, 1e-300}) {
    try {
      visibleAreaPoints(board, {0, 0, -1}, spacing);
      ADD_FAILURE() << spacing << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("initial positions over the area's 0.6 x 0.6 m (at most 1000000)"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(visibleAreaPoints(board, {0, 0, -1}, 0.001).size(), 601u * 601u);  // 361,201: still allowed
}

}  // namespace
}  // namespace settle::test
