#include "viewer/viewer_parameters.h"

#include <imgui.h>

#include <algorithm>
#include <string>

#include "viewer/widget_map.h"

namespace settle::viewer {
namespace {

constexpr float kFieldWidth = 140;

// An integer or a real within [lo, hi], a tooltip saying which option of the command line it is; a click in the
// field selects its text, so what is typed replaces it. Noted by `name` (default: the label) for scripted clicks.
void integer(const char* label, int& v, int lo, int hi, const char* option, const char* name = nullptr) {
  ImGui::SetNextItemWidth(kFieldWidth);
  noteNumberField(name ? name : label, kFieldWidth);
  if (ImGui::InputInt(label, &v, 1, 100, ImGuiInputTextFlags_AutoSelectAll)) v = std::clamp(v, lo, hi);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%d to %d)", option, lo, hi);
}

void real(const char* label, double& v, double lo, double hi, double step, const char* format, const char* option,
          double scale = 1, const char* name = nullptr) {
  double shown = v * scale;
  ImGui::SetNextItemWidth(kFieldWidth);
  noteNumberField(name ? name : label, kFieldWidth);
  if (ImGui::InputDouble(label, &shown, step, step * 10, format, ImGuiInputTextFlags_AutoSelectAll))
    v = std::clamp(shown / scale, lo, hi);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", option);
}

}  // namespace

void placementParameters(PlacementParams& p, const PlacementParams& defaults) {
  ImGui::PushID("placement");
  real("spacing, cm", p.spacing, 0.001, 1.0, 0.5, "%.1f", "--spacing: between initial positions", 100);
  integer("depth", p.depth, 1, 30, "--depth: the trees' largest depth");
  integer("orientations", p.orientations, 0, 128, "--orientations: initial orientations beyond the object's own");
  int com = int(p.com);
  ImGui::SetNextItemWidth(140);
  if (ImGui::Combo("centre of mass", &com, "vertex mean\0surface\0volume\0")) p.com = CentreOfMass(com);
  real("friction", p.friction, 0, 5, 0.05, "%.2f", "--friction: a support plane steeper than atan(friction) slides", 1,
       "placement friction");
  real("tipping angle, deg", p.tipping_angle, 0, 59, 0.5, "%.1f",
       "--tipping-angle: stable only if it must tilt this much to tip");
  real("support", p.support, 0, 0.099, 0.0005, "%.4f",
       "--support: contacts within this share of the object's size count for the support");
  notedCheckbox("balance", &p.balance);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("--balance: ask stable poses for static equilibrium with friction");
  ImGui::SameLine();
  notedCheckbox("smooth support", &p.smooth_support);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("a curved part of the object on a wire supports it at a point");
  ImGui::Text("gravity %.2f %.2f %.2f", p.gravity.x(), p.gravity.y(), p.gravity.z());
  ImGui::SameLine();
  if (notedSmallButton("Defaults", "placement Defaults")) p = defaults;
  ImGui::PopID();
}

void graspParameters(GraspParams& p, const Hand& hand) {
  ImGui::PushID("grasp");
  integer("turns", p.turns, 1, 32, "--turns: approaches per surface patch, turned about the approach axis");
  integer("base steps", p.base_steps, 0, 16, "--base-steps: base rotations after the approach, at most");
  integer("candidates", p.max_candidates, 0, 100000,
          "--max-candidates: approaches taken, largest patches first (0: all)");
  real("friction", p.friction, 0.01, 5, 0.05, "%.2f", "--friction: Coulomb, for the quality", 1, "grasp friction");
  integer("cone edges", p.cone_edges, 3, 64, "the friction cones' edges, for the quality (8: the paper's)");
  integer("contacts per link", p.contacts_per_link, 1, 16,
          "contact points kept per link for the quality (farthest apart)");
  real("min weight", p.min_weight, 0, 1, 0.01, "%.3f", "--min-weight: grasps that carry the weight only weakly drop");
  if (!hand.presets.empty()) {
    ImGui::TextUnformatted("presets (none ticked: all):");
    for (const HandPreset& preset : hand.presets) {
      const auto at = std::find(p.presets.begin(), p.presets.end(), preset.name);
      bool on = at != p.presets.end();
      if (&preset != &hand.presets.front()) ImGui::SameLine();
      if (notedCheckbox(preset.name.c_str(), &on, ("preset " + preset.name).c_str()))
        on ? p.presets.push_back(preset.name) : (void)p.presets.erase(at);
    }
  }
  if (notedSmallButton("Defaults", "grasp Defaults")) p = GraspParams{};
  ImGui::PopID();
}

void triangleCount(int& triangles) {
  integer("triangles", triangles, 0, 1000000,
          "--triangles: the object simplified to this many before planning (0: as it is)");
}

}  // namespace settle::viewer
