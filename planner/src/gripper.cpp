// The gripper model: tree checks, mimic couplings, limits and forward kinematics.
#include "settle/gripper.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <unordered_map>

#include "settle/error.h"

namespace settle {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kLimitSlack = 1e-9;  // presets and openings written in degrees-to-radians may round past a limit

std::string num(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string prefixOf(const Gripper& g) { return g.source.empty() ? "gripper " + quoted(g.name) : g.source; }

std::string handPrefixOf(const Gripper& g) { return g.hand.source.empty() ? prefixOf(g) + ": hand" : g.hand.source; }

/// The joint's motion of its child in the joint frame for value q.
Pose jointMotion(const GripperJoint& j, double q) {
  Pose m = Pose::Identity();
  switch (j.type) {
    case JointType::Revolute:
    case JointType::Continuous:
      m.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
      break;
    case JointType::Prismatic:
      m.translation() = q * j.axis;
      break;
    case JointType::Fixed:
      break;
  }
  return m;
}

void checkJointFields(const std::string& prefix, GripperJoint& j) {
  const std::string who = prefix + ": joint " + quoted(j.name);
  if (!j.origin.matrix().allFinite()) throw Error(who + ": origin is not finite");
  if (j.type == JointType::Fixed) {
    j.lower = j.upper = 0.0;
    return;
  }
  if (!j.axis.allFinite() || j.axis.norm() < 1e-12) throw Error(who + ": axis is zero or not finite");
  j.axis.normalize();
  if (j.type == JointType::Continuous) {
    j.lower = -kInf;
    j.upper = kInf;
    return;
  }
  if (!std::isfinite(j.lower) || !std::isfinite(j.upper))
    throw Error(who + ": limits must be finite (lower " + num(j.lower) + ", upper " + num(j.upper) + ")");
  if (j.lower > j.upper)
    throw Error(who + ": lower limit " + num(j.lower) + " is above the upper limit " + num(j.upper));
}

/// Follows parents from an unreached link until one repeats, and names the loop.
std::string describeLoop(const Gripper& g, int start) {
  std::vector<int> path;
  std::vector<int> seen(g.links.size(), -1);
  int l = start;
  while (l >= 0 && seen[static_cast<size_t>(l)] < 0) {
    seen[static_cast<size_t>(l)] = static_cast<int>(path.size());
    path.push_back(l);
    const int pj = g.links[static_cast<size_t>(l)].parent_joint;
    l = pj < 0 ? -1 : g.joints[static_cast<size_t>(pj)].parent_link;
  }
  if (l < 0) return "link " + quoted(g.links[static_cast<size_t>(start)].name) + " is not connected to the root";
  std::string text;
  // the loop, written from parent to child
  const std::vector<int> loop(path.begin() + seen[static_cast<size_t>(l)], path.end());
  for (auto it = loop.rbegin(); it != loop.rend(); ++it) text += g.links[static_cast<size_t>(*it)].name + " -> ";
  return "the joints form a loop (" + text + g.links[static_cast<size_t>(loop.back())].name +
         "); a gripper must be a tree";
}

void buildTree(Gripper& g, const std::string& prefix) {
  std::unordered_map<std::string, int> links, joints;
  for (size_t i = 0; i < g.links.size(); ++i) {
    GripperLink& l = g.links[i];
    if (l.name.empty()) throw Error(prefix + ": a link has no name");
    if (!links.emplace(l.name, static_cast<int>(i)).second) throw Error(prefix + ": two links named " + quoted(l.name));
    l.parent_joint = -1;
    l.child_joints.clear();
  }
  if (g.links.empty()) throw Error(prefix + ": no links");
  for (size_t i = 0; i < g.joints.size(); ++i) {
    GripperJoint& j = g.joints[i];
    if (j.name.empty()) throw Error(prefix + ": a joint has no name");
    if (!joints.emplace(j.name, static_cast<int>(i)).second)
      throw Error(prefix + ": two joints named " + quoted(j.name));
    checkJointFields(prefix, j);
    const auto p = links.find(j.parent), c = links.find(j.child);
    if (p == links.end())
      throw Error(prefix + ": joint " + quoted(j.name) + ": unknown parent link " + quoted(j.parent));
    if (c == links.end()) throw Error(prefix + ": joint " + quoted(j.name) + ": unknown child link " + quoted(j.child));
    if (p->second == c->second)
      throw Error(prefix + ": joint " + quoted(j.name) + " joins link " + quoted(j.parent) + " to itself");
    j.parent_link = p->second;
    j.child_link = c->second;
    GripperLink& child = g.links[static_cast<size_t>(j.child_link)];
    if (child.parent_joint >= 0)
      throw Error(prefix + ": link " + quoted(child.name) + " has two parents, through joints " +
                  quoted(g.joints[static_cast<size_t>(child.parent_joint)].name) + " and " + quoted(j.name) +
                  "; a gripper must be a tree");
    child.parent_joint = static_cast<int>(i);
    g.links[static_cast<size_t>(j.parent_link)].child_joints.push_back(static_cast<int>(i));
  }
  g.root = -1;
  for (size_t i = 0; i < g.links.size(); ++i) {
    if (g.links[i].parent_joint >= 0) continue;
    if (g.root >= 0)
      throw Error(prefix + ": two root links, " + quoted(g.links[static_cast<size_t>(g.root)].name) + " and " +
                  quoted(g.links[i].name) + "; every link but one needs a parent joint");
    g.root = static_cast<int>(i);
  }
  if (g.root < 0) throw Error(prefix + ": no root link: " + describeLoop(g, 0));
  // depth first from the root, so each finger's joints come together: a joint comes after the joint above it
  g.joint_order.clear();
  std::vector<bool> reached(g.links.size(), false);
  std::vector<int> stack{g.root};
  while (!stack.empty()) {
    const int l = stack.back();
    stack.pop_back();
    reached[static_cast<size_t>(l)] = true;
    if (g.links[static_cast<size_t>(l)].parent_joint >= 0)
      g.joint_order.push_back(g.links[static_cast<size_t>(l)].parent_joint);
    const std::vector<int>& children = g.links[static_cast<size_t>(l)].child_joints;
    for (auto it = children.rbegin(); it != children.rend(); ++it)
      stack.push_back(g.joints[static_cast<size_t>(*it)].child_link);
  }
  for (size_t i = 0; i < g.links.size(); ++i)
    if (!reached[i]) throw Error(prefix + ": " + describeLoop(g, static_cast<int>(i)));
  for (GripperJoint& j : g.joints) {
    j.moved_links = {j.child_link};
    for (size_t q = 0; q < j.moved_links.size(); ++q)
      for (int cj : g.links[static_cast<size_t>(j.moved_links[q])].child_joints)
        j.moved_links.push_back(g.joints[static_cast<size_t>(cj)].child_link);
  }
}

void resolveMimic(Gripper& g, const std::string& prefix) {
  for (size_t i = 0; i < g.joints.size(); ++i) {
    GripperJoint& j = g.joints[i];
    j.master = static_cast<int>(i);
    j.multiplier = 1.0;
    j.offset = 0.0;
    j.followers.clear();
    if (!j.moves() || !j.mimic) continue;
    // compose the chain: value = m1 * (m2 * (... master) + o2) + o1
    std::vector<int> chain{static_cast<int>(i)};
    int at = static_cast<int>(i);
    while (g.joints[static_cast<size_t>(at)].mimic) {
      const Mimic& m = *g.joints[static_cast<size_t>(at)].mimic;
      if (!std::isfinite(m.multiplier) || !std::isfinite(m.offset))
        throw Error(prefix + ": joint " + quoted(g.joints[static_cast<size_t>(at)].name) +
                    ": mimic multiplier and offset must be finite");
      const int target = findJoint(g, m.joint);
      if (target < 0)
        throw Error(prefix + ": joint " + quoted(g.joints[static_cast<size_t>(at)].name) + " mimics unknown joint " +
                    quoted(m.joint));
      if (!g.joints[static_cast<size_t>(target)].moves())
        throw Error(prefix + ": joint " + quoted(g.joints[static_cast<size_t>(at)].name) + " mimics fixed joint " +
                    quoted(m.joint));
      if (std::find(chain.begin(), chain.end(), target) != chain.end()) {
        std::string text;
        for (int c : chain) text += g.joints[static_cast<size_t>(c)].name + " -> ";
        throw Error(prefix + ": mimic loop (" + text + m.joint + ")");
      }
      j.offset = j.offset + j.multiplier * m.offset;
      j.multiplier *= m.multiplier;
      chain.push_back(target);
      at = target;
    }
    j.master = at;
  }
  for (size_t i = 0; i < g.joints.size(); ++i) {
    GripperJoint& j = g.joints[i];
    j.range_lower = j.lower;
    j.range_upper = j.upper;
    if (j.master != static_cast<int>(i))
      g.joints[static_cast<size_t>(j.master)].followers.push_back(static_cast<int>(i));
  }
  for (GripperJoint& m : g.joints) {
    for (int fi : m.followers) {
      const GripperJoint& f = g.joints[static_cast<size_t>(fi)];
      if (f.multiplier == 0.0) {
        if (f.offset < f.lower - kLimitSlack || f.offset > f.upper + kLimitSlack)
          throw Error(prefix + ": mimic joint " + quoted(f.name) + " is held at " + num(f.offset) +
                      ", outside its limits [" + num(f.lower) + ", " + num(f.upper) + "]");
        continue;
      }
      double lo = (f.lower - f.offset) / f.multiplier, hi = (f.upper - f.offset) / f.multiplier;
      if (lo > hi) std::swap(lo, hi);
      m.range_lower = std::max(m.range_lower, lo);
      m.range_upper = std::min(m.range_upper, hi);
    }
    if (m.range_lower > m.range_upper + kLimitSlack)
      throw Error(prefix + ": no value of joint " + quoted(m.name) +
                  " keeps every joint that mimics it within its limits");
    m.range_upper = std::max(m.range_upper, m.range_lower);
  }
}

bool inRange(const Gripper& g, int j, double v) {
  const auto [lo, hi] = jointRange(g, j);
  return std::isfinite(v) && v >= lo - kLimitSlack && v <= hi + kLimitSlack;
}

std::string rangeText(const Gripper& g, int j) {
  const auto [lo, hi] = jointRange(g, j);
  return "[" + num(lo) + ", " + num(hi) + "]";
}

bool movesLink(const GripperJoint& j, int link) {
  return std::find(j.moved_links.begin(), j.moved_links.end(), link) != j.moved_links.end();
}

void checkHand(Gripper& g) {
  Hand& h = g.hand;
  const std::string prefix = handPrefixOf(g);
  const Mat3 r = h.palm.linear();
  if (!h.palm.matrix().allFinite() || (r.transpose() * r - Mat3::Identity()).norm() > 1e-6 || r.determinant() < 0)
    throw Error(prefix + ": the palm frame is not a rotation (normal, sliding, approach must be orthonormal and "
                "right-handed)");
  if (h.empty() && (!h.presets.empty() || !h.opening.empty()))
    throw Error(prefix + ": presets or openings but no fingers");
  std::map<int, std::string> owner;  // joint -> finger
  std::set<std::string> names;
  std::set<int> positioning_masters, closing;
  for (Finger& f : h.fingers) {
    const std::string who = prefix + ": finger " + quoted(f.name);
    if (f.name.empty()) throw Error(prefix + ": a finger has no name");
    if (!names.insert(f.name).second) throw Error(prefix + ": two fingers named " + quoted(f.name));
    if (f.closing.empty()) throw Error(who + " has no closing joints");
    auto resolve = [&](const std::vector<std::string>& in, std::vector<int>& out) {
      out.clear();
      for (const std::string& n : in) {
        const int j = findJoint(g, n);
        if (j < 0) throw Error(who + ": unknown joint " + quoted(n));
        const auto [it, fresh] = owner.emplace(j, f.name);
        if (!fresh)
          throw Error(prefix + ": joint " + quoted(n) + " is listed twice (fingers " + quoted(it->second) + " and " +
                      quoted(f.name) + ")");
        out.push_back(j);
      }
    };
    resolve(f.positioning, f.positioning_joints);
    resolve(f.closing, f.closing_joints);
    if (f.closing_sign.empty()) f.closing_sign.assign(f.closing.size(), 1);
    if (f.closing_sign.size() != f.closing.size())
      throw Error(who + ": " + std::to_string(f.closing_sign.size()) + " closing signs for " +
                  std::to_string(f.closing.size()) + " closing joints");
    for (int s : f.closing_sign)
      if (s != 1 && s != -1) throw Error(who + ": a closing sign must be 1 or -1, got " + std::to_string(s));
    for (size_t k = 0; k < f.closing_joints.size(); ++k) {
      const GripperJoint& c = g.joints[static_cast<size_t>(f.closing_joints[k])];
      if (c.type != JointType::Revolute && c.type != JointType::Continuous)
        throw Error(who + ": closing joint " + quoted(c.name) + " is " + jointTypeName(c.type) +
                    "; fingers close by turning revolute or continuous joints");
      closing.insert(f.closing_joints[k]);
      if (k > 0 && !movesLink(g.joints[static_cast<size_t>(f.closing_joints[k - 1])], c.parent_link))
        throw Error(who + ": closing joint " + quoted(c.name) + " is not moved by " + quoted(f.closing[k - 1]) +
                    "; list a finger's closing joints from the palm outwards");
    }
    const GripperJoint& first = g.joints[static_cast<size_t>(f.closing_joints.front())];
    for (size_t k = 0; k < f.positioning_joints.size(); ++k) {
      const GripperJoint& p = g.joints[static_cast<size_t>(f.positioning_joints[k])];
      if (!p.moves()) throw Error(who + ": positioning joint " + quoted(p.name) + " is fixed");
      if (!movesLink(p, first.child_link))
        throw Error(who + ": positioning joint " + quoted(p.name) + " does not move its first closing joint " +
                    quoted(first.name));
      positioning_masters.insert(p.master);
    }
    if (f.fixed) {
      if (!f.positioning.empty()) throw Error(who + " is fixed but has positioning joints");
      for (int l = first.parent_link; g.links[static_cast<size_t>(l)].parent_joint >= 0;) {
        const GripperJoint& up = g.joints[static_cast<size_t>(g.links[static_cast<size_t>(l)].parent_joint)];
        if (up.moves()) throw Error(who + " is fixed, but joint " + quoted(up.name) + " moves it relative to the palm");
        l = up.parent_link;
      }
    }
  }
  std::set<std::string> preset_names;
  for (const HandPreset& p : h.presets) {
    const std::string who = prefix + ": preset " + quoted(p.name);
    if (p.name.empty()) throw Error(prefix + ": a preset has no name");
    if (!preset_names.insert(p.name).second) throw Error(prefix + ": two presets named " + quoted(p.name));
    for (const auto& [name, value] : p.joints) {
      const int j = findJoint(g, name);
      if (j < 0) throw Error(who + ": unknown joint " + quoted(name));
      if (!g.joints[static_cast<size_t>(j)].moves() ||
          !positioning_masters.count(g.joints[static_cast<size_t>(j)].master))
        throw Error(who + ": joint " + quoted(name) + " does not position a finger");
      if (!inRange(g, j, value))
        throw Error(who + ": joint " + quoted(name) + " = " + num(value) + " is outside its range " + rangeText(g, j));
    }
  }
  for (const auto& [name, value] : h.opening) {
    const int j = findJoint(g, name);
    if (j < 0) throw Error(prefix + ": opening: unknown joint " + quoted(name));
    if (!closing.count(j)) throw Error(prefix + ": opening: joint " + quoted(name) + " is not a closing joint");
    if (!inRange(g, j, value))
      throw Error(prefix + ": opening: joint " + quoted(name) + " = " + num(value) + " is outside its range " +
                  rangeText(g, j));
  }
}

void checkSize(const Gripper& g, const JointValues& values) {
  if (values.size() != g.joints.size())
    throw Error(prefixOf(g) + ": " + std::to_string(values.size()) + " joint values for " +
                std::to_string(g.joints.size()) + " joints");
}

}  // namespace

const char* jointTypeName(JointType type) {
  switch (type) {
    case JointType::Fixed:
      return "fixed";
    case JointType::Revolute:
      return "revolute";
    case JointType::Continuous:
      return "continuous";
    case JointType::Prismatic:
      return "prismatic";
  }
  return "unknown";
}

Pose palmFromNsa(const Vec3& origin, const Vec3& normal, const Vec3& sliding, const Vec3& approach) {
  if (!origin.allFinite() || !normal.allFinite() || !sliding.allFinite() || !approach.allFinite())
    throw Error("palm: origin, normal, sliding and approach must be finite");
  constexpr double kTiny = 1e-12, kTol = 1e-6;
  if (approach.norm() < kTiny) throw Error("palm: approach must not be zero");
  const bool has_n = normal.norm() >= kTiny, has_s = sliding.norm() >= kTiny;
  if (!has_n && !has_s) throw Error("palm: give sliding or normal (or both) besides approach");
  const Vec3 a = approach.normalized();
  Vec3 n = has_n ? normal.normalized() : Vec3::Zero(), s = has_s ? sliding.normalized() : Vec3::Zero();
  if ((has_n && std::abs(n.dot(a)) > kTol) || (has_s && std::abs(s.dot(a)) > kTol) ||
      (has_n && has_s && std::abs(n.dot(s)) > kTol))
    throw Error("palm: normal, sliding and approach must be orthogonal");
  if (!has_n) n = s.cross(a);
  if (!has_s) s = a.cross(n);
  if (n.dot(s.cross(a)) < 0)
    throw Error("palm: normal, sliding and approach must be right-handed (normal = sliding x approach)");
  Pose palm = Pose::Identity();
  palm.linear().col(0) = n;
  palm.linear().col(1) = s;
  palm.linear().col(2) = a;
  palm.translation() = origin;
  return palm;
}

void finalizeGripper(Gripper& g) {
  const std::string prefix = prefixOf(g);
  buildTree(g, prefix);
  resolveMimic(g, prefix);
  checkHand(g);
}

int findLink(const Gripper& g, std::string_view name) {
  for (size_t i = 0; i < g.links.size(); ++i)
    if (g.links[i].name == name) return static_cast<int>(i);
  return -1;
}

int findJoint(const Gripper& g, std::string_view name) {
  for (size_t i = 0; i < g.joints.size(); ++i)
    if (g.joints[i].name == name) return static_cast<int>(i);
  return -1;
}

int linkIndex(const Gripper& g, std::string_view name) {
  const int i = findLink(g, name);
  if (i < 0) throw Error(prefixOf(g) + ": no link named " + quoted(std::string(name)));
  return i;
}

int jointIndex(const Gripper& g, std::string_view name) {
  const int i = findJoint(g, name);
  if (i < 0) throw Error(prefixOf(g) + ": no joint named " + quoted(std::string(name)));
  return i;
}

JointValues jointValues(const Gripper& g, const std::map<std::string, double>& named, JointValues start) {
  if (start.empty()) start = zeroValues(g);
  checkSize(g, start);
  for (const auto& [name, value] : named) setJoint(g, start, jointIndex(g, name), value);
  return start;
}

std::map<std::string, double> namedValues(const Gripper& g, const JointValues& values) {
  checkSize(g, values);
  std::map<std::string, double> out;
  for (size_t i = 0; i < g.joints.size(); ++i)
    if (g.joints[i].moves()) out[g.joints[i].name] = values[i];
  return out;
}

JointValues zeroValues(const Gripper& g) {
  JointValues values(g.joints.size(), 0.0);
  for (size_t i = 0; i < g.joints.size(); ++i)
    if (g.joints[i].master == static_cast<int>(i)) setJoint(g, values, static_cast<int>(i), 0.0);
  return values;
}

JointValues openValues(const Gripper& g, std::string_view preset) {
  JointValues values = zeroValues(g);
  if (!preset.empty()) {
    const auto it = std::find_if(g.hand.presets.begin(), g.hand.presets.end(),
                                 [&](const HandPreset& p) { return p.name == preset; });
    if (it == g.hand.presets.end()) throw Error(prefixOf(g) + ": no hand preset named " + quoted(std::string(preset)));
    for (const auto& [name, value] : it->joints) setJoint(g, values, jointIndex(g, name), value);
  }
  for (const Finger& f : g.hand.fingers)
    for (size_t k = 0; k < f.closing_joints.size(); ++k) {
      const auto it = g.hand.opening.find(f.closing[k]);
      const int j = f.closing_joints[k];
      const auto [lo, hi] = jointRange(g, j);
      const bool down = k < f.closing_sign.size() && f.closing_sign[k] < 0;  // closes towards lower values
      setJoint(g, values, j, it != g.hand.opening.end() ? it->second : down ? hi : lo);
    }
  return values;
}

std::pair<double, double> jointRange(const Gripper& g, int joint) {
  const GripperJoint& j = g.joints.at(static_cast<size_t>(joint));
  if (!j.moves()) return {0.0, 0.0};
  const GripperJoint& m = g.joints[static_cast<size_t>(j.master)];
  double lo = j.multiplier * m.range_lower + j.offset, hi = j.multiplier * m.range_upper + j.offset;
  if (j.multiplier == 0.0) lo = hi = j.offset;  // 0 * inf
  if (lo > hi) std::swap(lo, hi);
  return {lo, hi};
}

double setJoint(const Gripper& g, JointValues& values, int joint, double value) {
  checkSize(g, values);
  const GripperJoint& j = g.joints.at(static_cast<size_t>(joint));
  if (!j.moves()) return values[static_cast<size_t>(joint)] = 0.0;
  if (!std::isfinite(value)) throw Error(prefixOf(g) + ": joint " + quoted(j.name) + ": value is not finite");
  const auto mi = static_cast<size_t>(j.master);
  const GripperJoint& m = g.joints[mi];
  if (j.multiplier != 0.0) {
    const double mv = (value - j.offset) / j.multiplier;
    values[mi] = std::clamp(mv, m.range_lower, m.range_upper);
  }
  for (int f : m.followers) {
    const GripperJoint& fj = g.joints[static_cast<size_t>(f)];
    values[static_cast<size_t>(f)] = fj.multiplier * values[mi] + fj.offset;
  }
  return values[static_cast<size_t>(joint)];
}

double setJoint(const Gripper& g, JointValues& values, std::string_view joint, double value) {
  return setJoint(g, values, jointIndex(g, joint), value);
}

void applyMimic(const Gripper& g, JointValues& values) {
  checkSize(g, values);
  for (size_t i = 0; i < g.joints.size(); ++i) {
    const GripperJoint& j = g.joints[i];
    if (!j.moves())
      values[i] = 0.0;
    else if (j.master != static_cast<int>(i))
      values[i] = j.multiplier * values[static_cast<size_t>(j.master)] + j.offset;
  }
}

void clampToLimits(const Gripper& g, JointValues& values) {
  checkSize(g, values);
  for (size_t i = 0; i < g.joints.size(); ++i)
    if (g.joints[i].moves() && g.joints[i].master == static_cast<int>(i))
      values[i] = std::clamp(values[i], g.joints[i].range_lower, g.joints[i].range_upper);
  applyMimic(g, values);
}

std::vector<Pose> linkPoses(const Gripper& g, const JointValues& values, const Pose& base) {
  checkSize(g, values);
  std::vector<Pose> poses(g.links.size(), base);
  for (int ji : g.joint_order) {
    const GripperJoint& j = g.joints[static_cast<size_t>(ji)];
    const double q = j.moves() ? j.multiplier * values[static_cast<size_t>(j.master)] + j.offset : 0.0;
    poses[static_cast<size_t>(j.child_link)] = poses[static_cast<size_t>(j.parent_link)] * j.origin * jointMotion(j, q);
  }
  return poses;
}

const std::vector<int>& movedLinks(const Gripper& g, int joint) {
  return g.joints.at(static_cast<size_t>(joint)).moved_links;
}

JointAxis jointAxis(const Gripper& g, int joint, std::span<const Pose> link_poses) {
  const GripperJoint& j = g.joints.at(static_cast<size_t>(joint));
  if (link_poses.size() != g.links.size())
    throw Error(prefixOf(g) + ": " + std::to_string(link_poses.size()) + " link poses for " +
                std::to_string(g.links.size()) + " links");
  const Pose frame = link_poses[static_cast<size_t>(j.parent_link)] * j.origin;
  return {frame.translation(), (frame.linear() * j.axis).normalized()};
}

Pose rigidPose(const Gripper& g, int link) {
  Pose pose = Pose::Identity();
  for (int l = link; g.links.at(static_cast<size_t>(l)).parent_joint >= 0;) {
    const GripperJoint& j = g.joints[static_cast<size_t>(g.links[static_cast<size_t>(l)].parent_joint)];
    if (j.moves())
      throw Error(prefixOf(g) + ": link " + quoted(g.links[static_cast<size_t>(link)].name) +
                  " is not rigidly attached to the root: joint " + quoted(j.name) + " moves it");
    pose = j.origin * pose;
    l = j.parent_link;
  }
  return pose;
}

Mesh posedMesh(const Gripper& g, std::span<const Pose> link_poses, std::span<const int> links) {
  if (link_poses.size() != g.links.size())
    throw Error(prefixOf(g) + ": " + std::to_string(link_poses.size()) + " link poses for " +
                std::to_string(g.links.size()) + " links");
  std::vector<int> all;
  if (links.empty()) {
    for (size_t i = 0; i < g.links.size(); ++i) all.push_back(static_cast<int>(i));
    links = all;
  }
  Mesh out;
  out.name = g.name;
  for (int li : links) {
    const Mesh& m = g.links.at(static_cast<size_t>(li)).mesh;
    const auto base = static_cast<uint32_t>(out.vertices.size());
    for (const Vec3& v : m.vertices) out.vertices.push_back(link_poses[static_cast<size_t>(li)] * v);
    for (const auto& t : m.triangles) out.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
  if (out.triangles.empty()) throw Error(prefixOf(g) + ": no geometry on the links asked for");
  finalizeMesh(out);
  return out;
}

}  // namespace settle
