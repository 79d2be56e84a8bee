#include "commands/common.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "settle/error.h"
#include "settle/io/atomic_write.h"
#include "settle/io/gripper_io.h"
#include "settle/io/hand_io.h"

namespace settle::app {
namespace {

std::vector<double> parseNumbers(const std::string& text, const std::string& option, size_t count) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw Error(option + ": '" + item + "' is not a finite number");
    values.push_back(v);
  }
  if (values.size() != count)
    throw Error(option + ": expected " + std::to_string(count) + " comma-separated numbers, got " +
                std::to_string(values.size()));
  return values;
}

}  // namespace

Vec3 parseVec3(const std::string& text, const std::string& option) {
  const auto v = parseNumbers(text, option, 3);
  return {v[0], v[1], v[2]};
}

Pose parsePose(const std::string& text, const std::string& option) {
  const auto v = parseNumbers(text, option, 16);
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = v[i];
  const Mat3 r = m.topLeftCorner<3, 3>();
  if ((r.transpose() * r - Mat3::Identity()).norm() > 1e-6 || r.determinant() < 0)
    throw Error(option + ": the 3x3 block is not a rotation");
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) throw Error(option + ": the last row must be 0,0,0,1");
  Pose pose = Pose::Identity();
  // Re-orthonormalise so small rounding in the text does not make an improper rotation.
  Eigen::JacobiSVD<Mat3> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  pose.linear() = svd.matrixU() * svd.matrixV().transpose();
  pose.translation() = m.topRightCorner<3, 1>();
  return pose;
}

std::string defaultGripper() { return std::string(SETTLE_ASSETS_DIR) + "/grippers/settle_hand/settle_hand.urdf"; }

void requireJoints(const std::string& key, const std::map<std::string, double>& joints, const Gripper& gripper,
                   const std::string& gripper_name, const std::string& planned) {
  // the gripper the file names lacking it means a broken file; another gripper, a missing --gripper
  const bool planned_with = !planned.empty() && std::filesystem::path(gripper.source) == std::filesystem::path(planned);
  for (const auto& [name, value] : joints)
    if (findJoint(gripper, name) < 0)
      throw Error(key + ": " + name + " is not a joint of " + gripper_name +
                  (planned_with ? std::string(", the gripper the file names")
                                : " (planned with " + (planned.empty() ? std::string("another gripper") : planned) +
                                      "; give it with --gripper)"));
}

JointValues graspJointValues(const std::string& file, const GraspResult& result, size_t index, const Gripper& gripper,
                             const std::string& gripper_name) {
  const Grasp& g = result.grasps.at(index);
  const std::string key = file + ": grasps[" + std::to_string(index) + "]";
  if (!g.base_pose.matrix().allFinite()) throw Error(key + ".base_pose: not finite");
  requireJoints(key + ".joints", g.joints, gripper, gripper_name, result.gripper);
  return jointValues(gripper, g.joints);
}

nlohmann::json toJson(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json toJson(const Contact& c) {
  return {{"point", toJson(c.point)}, {"normal", toJson(c.normal)}, {"kind", std::string(contactKindName(c.kind))}};
}

nlohmann::json toJson(const Contacts& contacts) {
  nlohmann::json out = nlohmann::json::array();
  for (const Contact& c : contacts) out.push_back(toJson(c));
  return out;
}

void requireNotInput(const std::string& output, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (output.empty() || !fs::exists(output, ec)) return;
  for (const std::string& input : inputs)
    if (!input.empty() && fs::equivalent(output, input, ec))
      throw Error(output + ": is an input of this run (" + input + "); not overwritten");
}

void requireOutputs(const std::string& out, const std::string& trace, const std::string& snapshot_dir,
                    const std::vector<std::string>& inputs) {
  for (const std::string& file : {out, trace})
    if (!file.empty()) requireWritable(file), requireNotInput(file, inputs);
  if (!snapshot_dir.empty()) requireCreatableFolder(snapshot_dir);
}

std::set<std::string> givenOptions(const CLI::App& command) {
  std::set<std::string> given;
  for (const CLI::Option* option : command.get_options()) {
    if (option->count() == 0) continue;
    std::string name = option->get_name();
    name.erase(0, name.find_first_not_of('-'));
    for (char& c : name) c = c == '-' ? '_' : c;
    given.insert(name);
  }
  return given;
}

CentreOfMass parseCentreOfMass(const std::string& s) {
  if (s == "vertex") return CentreOfMass::VertexMean;
  if (s == "surface") return CentreOfMass::SurfaceCentroid;
  if (s == "volume") return CentreOfMass::VolumeCentroid;
  throw Error("--com: expected vertex, surface or volume, got '" + s + "'");
}

void progressBar(const char* label, const char* unit, int done, int all) {
  if (!isatty(STDERR_FILENO) || all <= 0) return;
  const int width = 40, filled = width * done / all;
  std::fprintf(stderr, "\r  %s [%s%s] %d/%d %s", label, std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, all, unit);
  if (done == all) std::fprintf(stderr, "\n");
}

Gripper openGripper(const std::string& urdf, const std::string& hand) {
  Gripper g = loadGripper(urdf, hand);
  if (!hand.empty() || !g.hand.empty()) return g;
  const std::filesystem::path bundled = handFileFor(g.name, std::string(SETTLE_ASSETS_DIR) + "/grippers/hands");
  if (bundled.empty()) return g;
  loadHand(g, bundled);
  std::fprintf(stderr, "settle: %s: no hand file beside it; using the bundled %s (robot %s)\n", urdf.c_str(),
               bundled.string().c_str(), g.name.c_str());
  return g;
}

Gripper chooseGripper(std::string urdf, std::string hand, const std::string& file_gripper, const std::string& file_hand,
                      const Scene* scene, std::string* chosen) {
  if (urdf.empty() && !file_gripper.empty()) {
    urdf = file_gripper;
    std::error_code ec;
    if (hand.empty() && std::filesystem::is_regular_file(file_hand, ec)) hand = file_hand;
  }
  if (scene) gripperFromScene(*scene, urdf, hand);
  if (urdf.empty()) urdf = defaultGripper();
  if (chosen) *chosen = urdf;
  return openGripper(urdf, hand);
}

void gripperFromScene(const Scene& scene, std::string& urdf, std::string& hand) {
  namespace fs = std::filesystem;
  if (scene.gripper_json.empty()) return;
  const nlohmann::json j = nlohmann::json::parse(scene.gripper_json);
  const fs::path dir = fs::path(scene.file).parent_path();
  auto path = [&](const char* key) -> std::string {
    if (!j.contains(key)) return "";
    if (!j[key].is_string()) throw Error(scene.file + ": gripper." + key + ": expected a path");
    const fs::path p = j[key].get<std::string>();
    const std::string resolved = (p.is_absolute() ? p : dir / p).lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec))
      throw Error(scene.file + ": gripper." + key + ": file '" + resolved + "' does not exist");
    return resolved;
  };
  if (urdf.empty()) urdf = path("urdf");
  if (hand.empty()) hand = path("hand");
}

}  // namespace settle::app
