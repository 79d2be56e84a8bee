#include "commands/demo_report.h"

#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

namespace settle::app {
namespace {

namespace fs = std::filesystem;

std::string format(const char* f, auto... values) {
  char text[512];
  std::snprintf(text, sizeof text, f, values...);
  return text;
}

std::string name(const std::string& path) { return fs::path(path).filename().string(); }

// The picture's link where the file is there, else nothing.
std::string picture(const std::string& out_dir, const std::string& file, const std::string& alt) {
  return fs::is_regular_file(fs::path(out_dir) / file) ? "![" + alt + "](" + file + ")\n" : "";
}

std::string placementsPart(const PlacementResult& r, const std::string& out_dir) {
  std::string s = "## Placements\n\n";
  s += format(
      "%d initial positions, %zu tree nodes (%zu translations, %zu rotations, %zu contact computations), "
      "%d stable poses, %zu distinct placements kept; %.0f ms on %s.\n\n",
      r.initial_positions, r.timing.nodes, r.timing.translations, r.timing.rotations, r.timing.contact_queries,
      r.stable_count, r.placements.size(), r.timing.total_ms, r.device.c_str());
  if (r.placements.empty()) return s + "No stable placement.\n\n";
  s += "| rank | quality | tips at (deg) | contacts | object at (m) | trace node |\n|---|---|---|---|---|---|\n";
  for (const Placement& p : r.placements)
    s += format("| %d | %.3f | %.1f | %zu | %.3f %.3f %.3f | %d |\n", p.rank, p.quality,
                p.margin * 180 / std::numbers::pi, p.contacts.size(), p.pose.translation().x(),
                p.pose.translation().y(), p.pose.translation().z(), p.trace_node);
  s += "\n";
  for (const Placement& p : r.placements)
    s += picture(out_dir, "pictures/placement_" + std::to_string(p.rank) + ".png",
                 "placement " + std::to_string(p.rank));
  return s + "\n";
}

std::string graspsPart(const GraspResult& r, const std::string& out_dir) {
  std::string s = "## Grasps\n\n";
  s += format(
      "With `%s`: %d approach candidates, %d bases on the object, %d force-closure grasps (%d rejected as "
      "weak); %.0f ms on %s.\n\n",
      name(r.gripper).c_str(), r.candidates, r.base_reached, r.force_closure, r.weak, r.timing.total_ms,
      r.device.c_str());
  if (r.grasps.empty()) return s + "No force-closure grasp.\n\n";
  s += "| rank | epsilon | volume | contacts | preset | trace node |\n|---|---|---|---|---|---|\n";
  for (const Grasp& g : r.grasps)
    s += format("| %d | %.4f | %.3g | %zu | %s | %d |\n", g.rank, g.quality.epsilon, g.quality.volume,
                g.contacts.size(), g.preset.empty() ? "-" : g.preset.c_str(), g.trace_node);
  s += "\n";
  for (const Grasp& g : r.grasps)
    s += picture(out_dir, "grasp_pictures/grasp_" + std::to_string(g.rank) + ".png", "grasp " + std::to_string(g.rank));
  return s + "\n";
}

}  // namespace

std::string demoReport(const Scene& scene, const PlacementResult& placed, const GraspResult& grasped,
                       const std::string& out_dir) {
  std::string s = "# settle demo: " + name(scene.file) + "\n\n";
  s += "Object `" + name(scene.object.resolved) + "`" +
       (scene.area ? " placed on `" + name(scene.area->resolved) + "`" : std::string()) +
       format(" (gravity %g %g %g), and grasped on its own with the hand below.\n\n", scene.gravity.x(),
              scene.gravity.y(), scene.gravity.z());
  s += placementsPart(placed, out_dir);
  s += graspsPart(grasped, out_dir);
  s += "## Looking further\n\nEvery step of both planners is in the traces:\n\n```sh\n";
  s += "settle view " + scene.file + " --trace " + (fs::path(out_dir) / "trace.json").string() + " --placements " +
       (fs::path(out_dir) / "placements.json").string() + "\n";
  s += "settle view " + scene.object.resolved + " --trace " + (fs::path(out_dir) / "grasp_trace.json").string() +
       " --grasps " + (fs::path(out_dir) / "grasps.json").string() + "\n";
  s += "settle trace info " + (fs::path(out_dir) / "trace.json").string() + " --node N\n";
  s += "settle validate --scene " + scene.file + " --result " + (fs::path(out_dir) / "placements.json").string() +
       "   # each placement released in Bullet\n```\n";
  return s;
}

}  // namespace settle::app
