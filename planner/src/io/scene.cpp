#include "settle/io/scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "settle/error.h"
#include "settle/io/atomic_write.h"

namespace settle {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct Context {
  std::string file;
  fs::path folder;
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw Error(file + ": " + key + ": " + problem);
  }
};

std::string typeName(const json& j) { return j.type_name(); }

void checkKeys(const Context& ctx, const json& obj, const std::string& where, const std::set<std::string>& known) {
  for (const auto& [key, value] : obj.items()) {
    if (known.count(key)) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    ctx.fail(where.empty() ? key : where + "." + key, "unknown key (expected one of: " + list + ")");
  }
}

double number(const Context& ctx, const json& j, const std::string& key) {
  if (!j.is_number()) ctx.fail(key, "expected a number, got " + typeName(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) ctx.fail(key, "not a finite number");
  return v;
}

Vec3 vec3(const Context& ctx, const json& j, const std::string& key) {
  if (!j.is_array() || j.size() != 3) ctx.fail(key, "expected an array of 3 numbers");
  return {number(ctx, j[0], key + "[0]"), number(ctx, j[1], key + "[1]"), number(ctx, j[2], key + "[2]")};
}

Pose pose(const Context& ctx, const json& j, const std::string& key) {
  Eigen::Matrix4d m;
  if (j.is_array() && j.size() == 4 && j[0].is_array()) {
    for (int r = 0; r < 4; ++r) {
      const std::string row = key + "[" + std::to_string(r) + "]";
      if (!j[r].is_array() || j[r].size() != 4) ctx.fail(row, "expected a row of 4 numbers");
      for (int c = 0; c < 4; ++c) m(r, c) = number(ctx, j[r][c], row + "[" + std::to_string(c) + "]");
    }
  } else if (j.is_array() && j.size() == 16) {
    for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = number(ctx, j[i], key + "[" + std::to_string(i) + "]");
  } else {
    ctx.fail(key, "expected a 4x4 row-major matrix: 4 rows of 4 numbers, or 16 numbers");
  }
  const Mat3 r = m.topLeftCorner<3, 3>();
  if ((r * r.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-6 || r.determinant() < 0)
    ctx.fail(key, "not a rigid transform (the rotation part must be orthonormal with determinant +1)");
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    ctx.fail(key, "the last row must be 0 0 0 1");
  Pose p = Pose::Identity();
  p.linear() = r;
  p.translation() = m.topRightCorner<3, 1>();
  return p;
}

SceneMesh sceneMesh(const Context& ctx, const json& j, const std::string& key) {
  if (!j.is_object()) ctx.fail(key, "expected an object with \"mesh\", got " + typeName(j));
  checkKeys(ctx, j, key, {"mesh", "pose", "scale", "up"});
  SceneMesh m;
  if (!j.contains("mesh")) ctx.fail(key + ".mesh", "missing (the path of the mesh file)");
  if (!j["mesh"].is_string()) ctx.fail(key + ".mesh", "expected a string, got " + typeName(j["mesh"]));
  m.path = j["mesh"].get<std::string>();
  if (m.path.empty()) ctx.fail(key + ".mesh", "empty path");
  const fs::path p(m.path);
  m.resolved = (p.is_absolute() ? p : ctx.folder / p).lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(m.resolved, ec)) ctx.fail(key + ".mesh", "file '" + m.resolved + "' does not exist");
  if (j.contains("pose")) m.pose = pose(ctx, j["pose"], key + ".pose");
  if (j.contains("scale")) {
    m.load.scale = number(ctx, j["scale"], key + ".scale");
    if (!(m.load.scale > 0)) ctx.fail(key + ".scale", "must be positive (0.01 for centimetres)");
  }
  if (j.contains("up")) {
    const json& up = j["up"];
    if (!up.is_string() || (up != "x" && up != "y" && up != "z")) ctx.fail(key + ".up", "expected \"x\", \"y\" or \"z\"");
    m.load.up = up.get<std::string>()[0];
  }
  return m;
}

// The "planner" object: placement parameters under settle place's option names, each checked as the option is.
ScenePlacement placement(const Context& ctx, const json& j) {
  checkKeys(ctx, j, "planner",
            {"spacing", "depth", "orientations", "top", "friction", "tipping_angle", "support", "balance", "com"});
  ScenePlacement p;
  auto real = [&](const char* key, std::optional<double>& to, bool zero_allowed) {
    if (!j.contains(key)) return;
    const std::string where = std::string("planner.") + key;
    to = number(ctx, j[key], where);
    if (*to < 0 || (*to == 0 && !zero_allowed))
      ctx.fail(where, zero_allowed ? "must be zero or positive" : "must be positive");
  };
  auto whole = [&](const char* key, std::optional<int>& to, int least) {
    if (!j.contains(key)) return;
    const std::string where = std::string("planner.") + key;
    const double v = number(ctx, j[key], where);
    if (v != std::floor(v) || v < least || v > 1e6)
      ctx.fail(where, "expected a whole number of at least " + std::to_string(least));
    to = int(v);
  };
  real("spacing", p.spacing, false);
  real("friction", p.friction, true);
  real("tipping_angle", p.tipping_angle, true);
  real("support", p.support, false);
  whole("depth", p.depth, 1);
  whole("orientations", p.orientations, 0);
  whole("top", p.top, 1);
  if (j.contains("balance")) {
    if (!j["balance"].is_boolean()) ctx.fail("planner.balance", "expected true or false");
    p.balance = j["balance"].get<bool>();
  }
  if (j.contains("com")) {
    const json& c = j["com"];
    if (c == "vertex") p.com = CentreOfMass::VertexMean;
    else if (c == "surface") p.com = CentreOfMass::SurfaceCentroid;
    else if (c == "volume") p.com = CentreOfMass::VolumeCentroid;
    else ctx.fail("planner.com", "expected \"vertex\", \"surface\" or \"volume\", got " + c.dump());
  }
  return p;
}

// JSON text with each array of numbers alone (a pose's row, a vector) on one line.
std::string numbersOnOneLine(const std::string& dumped) {
  std::string text;
  bool in_string = false;
  for (size_t i = 0; i < dumped.size(); ++i) {
    if (in_string && dumped[i] == '\\') {  // an escaped character, the next one, is copied as it is
      text += dumped.substr(i++, 2);
      continue;
    }
    if (dumped[i] == '"') in_string = !in_string;
    const size_t close = !in_string && dumped[i] == '[' ? dumped.find_first_of("[]{}\"", i + 1) : std::string::npos;
    if (close == std::string::npos || dumped[close] != ']') {
      text += dumped[i];
      continue;
    }
    std::string inner;
    for (size_t k = i + 1; k < close; ++k)
      if (dumped[k] != ' ' && dumped[k] != '\n') inner += dumped[k] == ',' ? ", " : std::string(1, dumped[k]);
    text += "[" + inner + "]";
    i = close;
  }
  return text;
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& file) {
  Context ctx{file, fs::path(file).parent_path()};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(file + ": malformed JSON: " + std::string(e.what()).substr(std::string(e.what()).find(']') + 2));
  }
  if (!j.is_object()) ctx.fail("(top level)", "expected a JSON object, got " + typeName(j));
  checkKeys(ctx, j, "", {"schema", "object", "area", "gravity", "gripper", "planner"});
  if (!j.contains("schema")) ctx.fail("schema", std::string("missing (expected \"") + kSceneSchema + "\")");
  if (j["schema"] != kSceneSchema)
    ctx.fail("schema", "is " + j["schema"].dump() + ", expected \"" + kSceneSchema + "\"");
  Scene scene;
  scene.file = file;
  if (!j.contains("object")) ctx.fail("object", "missing (the object to place and grasp)");
  scene.object = sceneMesh(ctx, j["object"], "object");
  if (j.contains("area")) scene.area = sceneMesh(ctx, j["area"], "area");
  if (j.contains("gravity")) {
    const Vec3 g = vec3(ctx, j["gravity"], "gravity");
    if (!(g.norm() > 1e-12)) ctx.fail("gravity", "must not be zero");
    scene.gravity = g.normalized();
  }
  for (const char* key : {"gripper", "planner"}) {
    if (!j.contains(key)) continue;
    if (!j[key].is_object()) ctx.fail(key, "expected an object, got " + typeName(j[key]));
    (std::string(key) == "gripper" ? scene.gripper_json : scene.planner_json) = j[key].dump();
  }
  if (j.contains("planner")) scene.placement = placement(ctx, j["planner"]);
  return scene;
}

PlacementParams ScenePlacement::over(PlacementParams p, const std::set<std::string>& keep) const {
  auto set = [&](const char* key, const auto& value, auto& to) {
    if (value && !keep.count(key)) to = *value;
  };
  set("spacing", spacing, p.spacing);
  set("depth", depth, p.depth);
  set("orientations", orientations, p.orientations);
  set("top", top, p.top);
  set("friction", friction, p.friction);
  set("tipping_angle", tipping_angle, p.tipping_angle);
  set("support", support, p.support);
  set("balance", balance, p.balance);
  set("com", com, p.com);
  return p;
}

Scene loadScene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the scene file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Error(path + ": cannot read the scene file");
  return parseScene(buffer.str(), path);
}

void writeScene(const Scene& scene, const std::string& path) {
  auto meshJson = [&](const SceneMesh& m) {
    const Eigen::Matrix4d& p = m.pose.matrix();
    json rows = json::array();
    for (int r = 0; r < 4; ++r) rows.push_back(json::array({p(r, 0), p(r, 1), p(r, 2), p(r, 3)}));
    if (!m.pose.matrix().allFinite()) throw Error(path + ": a pose is not finite");
    return json{{"mesh", fs::absolute(m.resolved).lexically_normal().string()},
                {"scale", m.load.scale},
                {"up", std::string(1, m.load.up)},
                {"pose", std::move(rows)}};
  };
  json j = {{"schema", kSceneSchema}, {"object", meshJson(scene.object)}};
  if (scene.area) j["area"] = meshJson(*scene.area);
  j["gravity"] = json::array({scene.gravity.x(), scene.gravity.y(), scene.gravity.z()});
  if (!scene.gripper_json.empty()) j["gripper"] = json::parse(scene.gripper_json);
  if (!scene.planner_json.empty()) j["planner"] = json::parse(scene.planner_json);
  writeFileAtomically(numbersOnOneLine(j.dump(2)) + "\n", path);
}

Mesh loadSceneMesh(const Scene& scene, const SceneMesh& mesh, const std::string& key) {
  try {
    return loadMesh(mesh.resolved, mesh.load);
  } catch (const Error& e) {
    throw Error(scene.file + ": " + key + ".mesh: " + e.what());
  }
}

}  // namespace settle
