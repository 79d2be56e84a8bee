// The settle hand: an SDH-like three-finger gripper built from the project's own primitives.
#include "settle/asset_gripper.h"

#include <cmath>
#include <numbers>
#include <string>

#include "settle/shapes.h"

namespace settle {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPalmRadius = 0.055, kPalmHeight = 0.075;
constexpr double kKnuckleRadius = 0.018, kKnuckleHeight = 0.03, kProximalJoint = 0.0165;
constexpr double kProximalLength = 0.0865, kDistalLength = 0.055, kFingerRadius = 0.014;

/// A finger segment: a stadium in the x-z plane (half-discs of radius r about (0, 0) and (0, length), so the ends
/// stay round about the joint axes) extruded over y in [-r, r]: n = 2 arc + 2 profile points, 2n triangles on the
/// sides and 2n on the caps.
Mesh makeSegment(double length, double r, int arc, std::string name) {
  // the profile, counter-clockwise seen from -y: the lower half-disc from -x through -z to +x, then the upper one
  std::vector<std::pair<double, double>> profile;
  for (int k = 0; k <= arc; ++k) {
    const double t = kPi + kPi * k / arc;
    profile.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  for (int k = 0; k <= arc; ++k) {
    const double t = kPi * k / arc;
    profile.emplace_back(r * std::cos(t), length + r * std::sin(t));
  }
  const auto n = static_cast<uint32_t>(profile.size());
  Mesh m;
  for (double y : {-r, r})
    for (const auto& [x, z] : profile) m.vertices.emplace_back(x, y, z);
  const uint32_t ca = 2 * n, cb = 2 * n + 1;  // cap centres
  m.vertices.emplace_back(0.0, -r, 0.5 * length);
  m.vertices.emplace_back(0.0, r, 0.5 * length);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t a0 = i, a1 = (i + 1) % n, b0 = n + i, b1 = n + (i + 1) % n;
    m.triangles.push_back({a0, b1, a1});  // sides, outward
    m.triangles.push_back({a0, b0, b1});
    m.triangles.push_back({ca, a0, a1});  // the -y cap faces -y
    m.triangles.push_back({cb, b1, b0});  // the +y cap faces +y
  }
  m.name = std::move(name);
  finalizeMesh(m);
  return m;
}

Mesh named(Mesh m, std::string name) {
  m.name = std::move(name);
  return m;
}

Pose at(const Vec3& p, double yaw = 0.0) {
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  pose.translation() = p;
  return pose;
}

GripperJoint joint(std::string name, JointType type, std::string parent, std::string child, const Pose& origin,
                   const Vec3& axis = Vec3::UnitZ(), double lower = 0.0, double upper = 0.0) {
  GripperJoint j;
  j.name = std::move(name);
  j.type = type;
  j.parent = std::move(parent);
  j.child = std::move(child);
  j.origin = origin;
  j.axis = axis;
  j.lower = lower;
  j.upper = upper;
  return j;
}

}  // namespace

Gripper makeSettleHand() {
  Gripper g;
  g.name = "settle_hand";
  const Mesh knuckle = named(makeCylinder(kKnuckleRadius, kKnuckleHeight, 16), "knuckle");
  const Mesh proximal = makeSegment(kProximalLength, kFingerRadius, 6, "proximal");
  const Mesh distal = makeSegment(kDistalLength, kFingerRadius, 6, "distal");
  g.links.push_back({"palm", named(makeCylinder(kPalmRadius, kPalmHeight, 24), "palm"), -1, {}});

  struct Base {
    const char* name;
    Pose pose;
  };
  // the thumb faces +x; the fingers are turned half a turn so that they face it at knuckle angle 0 (as the SDH's)
  const Base bases[3] = {{"thumb", at({-0.038, 0.0, kPalmHeight})},
                         {"finger_1", at({0.019, 0.033, kPalmHeight}, kPi)},
                         {"finger_2", at({0.019, -0.033, kPalmHeight}, kPi)}};
  for (const Base& b : bases) {
    const std::string f = b.name;
    g.links.push_back({f + "_knuckle", knuckle, -1, {}});
    g.links.push_back({f + "_proximal", proximal, -1, {}});
    g.links.push_back({f + "_distal", distal, -1, {}});
    if (f == "thumb") {
      g.joints.push_back(joint(f + "_base_joint", JointType::Fixed, "palm", f + "_knuckle", b.pose));
    } else {
      // finger_2 turns the other way about the palm normal, so the pair stays symmetric
      const Vec3 axis = f == "finger_1" ? Vec3::UnitZ() : Vec3(-Vec3::UnitZ());
      g.joints.push_back(
          joint(f + "_knuckle_joint", JointType::Revolute, "palm", f + "_knuckle", b.pose, axis, 0.0, 0.5 * kPi));
      if (f == "finger_2") g.joints.back().mimic = Mimic{"finger_1_knuckle_joint", 1.0, 0.0};
    }
    g.joints.push_back(joint(f + "_proximal_joint", JointType::Revolute, f + "_knuckle", f + "_proximal",
                             at({0.0, 0.0, kProximalJoint}), Vec3::UnitY(), -0.5 * kPi, 0.5 * kPi));
    g.joints.push_back(joint(f + "_distal_joint", JointType::Revolute, f + "_proximal", f + "_distal",
                             at({0.0, 0.0, kProximalLength}), Vec3::UnitY(), -0.5 * kPi, 0.5 * kPi));
  }

  Hand& h = g.hand;
  h.palm = palmFromNsa(Vec3(0, 0, kPalmHeight), Vec3(0, -1, 0), Vec3(1, 0, 0), Vec3(0, 0, 1));
  for (const char* f : {"thumb", "finger_1", "finger_2"}) {
    const std::string s = f;
    Finger finger;
    finger.name = s;
    finger.fixed = s == "thumb";
    if (!finger.fixed) finger.positioning = {s + "_knuckle_joint"};
    finger.closing = {s + "_proximal_joint", s + "_distal_joint"};
    h.opening[s + "_proximal_joint"] = -0.25 * kPi;
    h.opening[s + "_distal_joint"] = 0.0;
    h.fingers.push_back(std::move(finger));
  }
  h.presets = {{"cylindrical", {{"finger_1_knuckle_joint", 0.0}}},
               {"spherical", {{"finger_1_knuckle_joint", kPi / 3.0}}},
               {"parallel", {{"finger_1_knuckle_joint", 0.5 * kPi}}}};
  finalizeGripper(g);
  return g;
}

}  // namespace settle
