// settle gripper info: what the URDF and hand loaders see in a gripper (links, joints, limits, mimic, fingers).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "commands/commands.h"
#include "commands/common.h"
#include "settle/gripper.h"
#include "settle/io/gripper_io.h"

namespace settle::app {
namespace {

struct GripperInfoOptions {
  std::string urdf;
  std::string hand;
};

std::string v3(const Vec3& v) {
  char text[96];
  auto clean = [](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; };
  std::snprintf(text, sizeof text, "%.6g %.6g %.6g", clean(v.x()), clean(v.y()), clean(v.z()));
  return text;
}

/// Radians as degrees for revolute joints, metres as they are for prismatic ones.
std::string amount(const GripperJoint& j, double x) {
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  char text[48];
  if (j.type == JointType::Prismatic)
    std::snprintf(text, sizeof text, "%.6g m", x);
  else
    std::snprintf(text, sizeof text, "%.4g deg", x * 180.0 / std::numbers::pi);
  return text;
}

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "-" : out;
}

void runGripperInfo(const GripperInfoOptions& o) {
  const Gripper g = openGripper(o.urdf, o.hand);
  size_t moving = 0;
  for (const GripperJoint& j : g.joints) moving += j.moves();
  std::printf("gripper  %s (%s)\n", g.name.c_str(), g.source.c_str());
  std::printf("root     %s\n", g.links[static_cast<size_t>(g.root)].name.c_str());
  std::printf("links    %zu\n", g.links.size());
  for (const GripperLink& l : g.links) {
    const Mesh& m = l.mesh;
    if (m.triangles.empty()) {
      std::printf("  %-28s no geometry\n", l.name.c_str());
      continue;
    }
    std::printf("  %-28s %5zu triangles, %.3f x %.3f x %.3f m%s\n", l.name.c_str(), m.triangles.size(),
                m.bounds.sizes().x(), m.bounds.sizes().y(), m.bounds.sizes().z(),
                m.stats.watertight ? ", watertight" : "");
  }
  std::printf("joints   %zu (%zu moving)\n", g.joints.size(), moving);
  for (const GripperJoint& j : g.joints) {
    std::printf("  %-28s %-10s %s -> %s", j.name.c_str(), jointTypeName(j.type), j.parent.c_str(), j.child.c_str());
    if (j.moves())
      std::printf("  axis %s  limits %s .. %s", v3(j.axis).c_str(), amount(j, j.lower).c_str(),
                  amount(j, j.upper).c_str());
    if (j.moves() && j.mimic)
      std::printf("  mimic %s * %.6g %+.6g", j.mimic->joint.c_str(), j.mimic->multiplier, j.mimic->offset);
    std::printf("\n");
  }
  const Hand& h = g.hand;
  if (h.empty()) {
    std::printf("hand     none (no hand file; see README.md, \"Grippers\")\n");
    return;
  }
  std::printf("hand     %s\n", h.source.empty() ? "(built in)" : h.source.c_str());
  const Mat3 r = h.palm.linear();
  std::printf("  palm origin %s  normal %s  sliding %s  approach %s\n", v3(h.palm.translation()).c_str(),
              v3(r.col(0)).c_str(), v3(r.col(1)).c_str(), v3(r.col(2)).c_str());
  for (const Finger& f : h.fingers)
    std::printf("  finger %-16s %s positioning %s; closing %s\n", f.name.c_str(), f.fixed ? "fixed " : "moving",
                list(f.positioning).c_str(), list(f.closing).c_str());
  const JointValues open = openValues(g);
  std::printf("  opening");
  for (const Finger& f : h.fingers)
    for (size_t k = 0; k < f.closing.size(); ++k) {
      const int j = f.closing_joints[k];
      std::printf(" %s %s;", f.closing[k].c_str(),
                  amount(g.joints[static_cast<size_t>(j)], open[static_cast<size_t>(j)]).c_str());
    }
  std::printf("\n");
  for (const HandPreset& p : h.presets) {
    std::printf("  preset %-16s", p.name.c_str());
    for (const auto& [name, value] : p.joints)
      std::printf(" %s %s;", name.c_str(), amount(g.joints[static_cast<size_t>(jointIndex(g, name))], value).c_str());
    std::printf("\n");
  }
}

}  // namespace

void addGripperCommand(CLI::App& root) {
  CLI::App* gripper = root.add_subcommand("gripper", "Grippers: what the URDF and hand-file loaders see");
  gripper->require_subcommand(1);
  auto opts = std::make_shared<GripperInfoOptions>();
  CLI::App* info = gripper->add_subcommand("info", "Load a gripper and list its links, joints, limits and fingers");
  info->add_option("urdf", opts->urdf, "The gripper's URDF")->required();
  info->add_option(
      "--hand", opts->hand,
      "Hand file (settle.hand/1); default: URDF's stem + .hand.json beside it, else the bundled one for its robot");
  info->callback([opts] { runGripperInfo(*opts); });
}

}  // namespace settle::app
