// Hand files (settle.hand/1) in and out.
#include "settle/io/hand_io.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "json_support.h"
#include "settle/error.h"
#include "settle/io/atomic_write.h"

namespace settle {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct Context {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw Error(file + ": " + key + ": " + problem);
  }
};

void checkKeys(const Context& ctx, const json& obj, const std::string& where, const std::set<std::string>& known) {
  if (!obj.is_object()) ctx.fail(where, std::string("expected an object, got ") + obj.type_name());
  for (const auto& [key, value] : obj.items()) {
    if (known.count(key)) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    ctx.fail(where.empty() ? key : where + "." + key, "unknown key (expected one of: " + list + ")");
  }
}

double number(const Context& ctx, const json& j, const std::string& key) {
  if (!j.is_number()) ctx.fail(key, std::string("expected a number, got ") + j.type_name());
  const double v = j.get<double>();
  if (!std::isfinite(v)) ctx.fail(key, "not a finite number");
  return v;
}

Vec3 vec3(const Context& ctx, const json& obj, const std::string& where, const char* key) {
  const std::string name = where + "." + key;
  if (!obj.contains(key)) return Vec3::Zero();
  const json& j = obj[key];
  if (!j.is_array() || j.size() != 3) ctx.fail(name, "expected an array of 3 numbers");
  return {number(ctx, j[0], name + "[0]"), number(ctx, j[1], name + "[1]"), number(ctx, j[2], name + "[2]")};
}

std::string text(const Context& ctx, const json& j, const std::string& key) {
  if (!j.is_string()) ctx.fail(key, std::string("expected a string, got ") + j.type_name());
  return j.get<std::string>();
}

std::vector<std::string> names(const Context& ctx, const json& obj, const std::string& where, const char* key) {
  std::vector<std::string> out;
  if (!obj.contains(key)) return out;
  const json& j = obj[key];
  const std::string name = where + "." + key;
  if (!j.is_array()) ctx.fail(name, "expected an array of joint names");
  for (size_t i = 0; i < j.size(); ++i) out.push_back(text(ctx, j[i], name + "[" + std::to_string(i) + "]"));
  return out;
}

std::map<std::string, double> values(const Context& ctx, const json& j, const std::string& key) {
  if (!j.is_object()) ctx.fail(key, "expected an object of joint name: value (radians)");
  std::map<std::string, double> out;
  for (const auto& [name, v] : j.items()) out[name] = number(ctx, v, key + "." + name);
  return out;
}

Hand parseHand(const Context& ctx, const json& doc, const Gripper& g, const WarningHandler& warn) {
  checkKeys(ctx, doc, "", {"schema", "robot", "comment", "palm", "fingers", "opening", "presets"});
  if (!doc.contains("schema")) ctx.fail("schema", std::string("missing; expected \"") + kHandSchema + "\"");
  if (doc["schema"] != kHandSchema)
    ctx.fail("schema", "expected \"" + std::string(kHandSchema) + "\", got " + doc["schema"].dump());
  if (doc.contains("robot")) {
    const std::string robot = text(ctx, doc["robot"], "robot");
    if (robot != g.name && warn) warn(ctx.file + ": written for robot " + robot + ", used with " + g.name);
  }
  Hand h;
  h.source = ctx.file;
  if (!doc.contains("palm")) ctx.fail("palm", "missing (origin, normal, sliding, approach)");
  const json& palm = doc["palm"];
  checkKeys(ctx, palm, "palm", {"link", "origin", "normal", "sliding", "approach"});
  if (!palm.contains("approach")) ctx.fail("palm.approach", "missing");
  // read before the try: their own errors name the file already
  const Vec3 origin = vec3(ctx, palm, "palm", "origin"), normal = vec3(ctx, palm, "palm", "normal"),
             sliding = vec3(ctx, palm, "palm", "sliding"), approach = vec3(ctx, palm, "palm", "approach");
  try {
    h.palm = palmFromNsa(origin, normal, sliding, approach);
  } catch (const Error& e) {
    throw Error(ctx.file + ": " + e.what());
  }
  if (palm.contains("link")) {
    const std::string link = text(ctx, palm["link"], "palm.link");
    const int l = findLink(g, link);
    if (l < 0) ctx.fail("palm.link", "unknown link '" + link + "'");
    try {
      h.palm = rigidPose(g, l) * h.palm;
    } catch (const Error& e) {
      ctx.fail("palm.link", e.what());
    }
  }
  if (!doc.contains("fingers") || !doc["fingers"].is_array() || doc["fingers"].empty())
    ctx.fail("fingers", "expected a non-empty array of fingers");
  for (size_t i = 0; i < doc["fingers"].size(); ++i) {
    const json& f = doc["fingers"][i];
    const std::string where = "fingers[" + std::to_string(i) + "]";
    checkKeys(ctx, f, where, {"name", "fixed", "positioning", "closing", "closing_sign"});
    Finger finger;
    if (!f.contains("name")) ctx.fail(where + ".name", "missing");
    finger.name = text(ctx, f["name"], where + ".name");
    if (f.contains("fixed")) {
      if (!f["fixed"].is_boolean()) ctx.fail(where + ".fixed", "expected true or false");
      finger.fixed = f["fixed"].get<bool>();
    }
    finger.positioning = names(ctx, f, where, "positioning");
    finger.closing = names(ctx, f, where, "closing");
    if (f.contains("closing_sign")) {
      const json& s = f["closing_sign"];
      const std::string key = where + ".closing_sign";
      if (!s.is_array()) ctx.fail(key, "expected an array of 1 or -1, one per closing joint");
      for (size_t k = 0; k < s.size(); ++k) {
        const double v = number(ctx, s[k], key + "[" + std::to_string(k) + "]");
        if (v != 1.0 && v != -1.0) ctx.fail(key + "[" + std::to_string(k) + "]", "expected 1 or -1");
        finger.closing_sign.push_back(static_cast<int>(v));
      }
    }
    h.fingers.push_back(std::move(finger));
  }
  if (doc.contains("opening")) h.opening = values(ctx, doc["opening"], "opening");
  if (doc.contains("presets")) {
    const json& presets = doc["presets"];
    if (!presets.is_array()) ctx.fail("presets", "expected an array of {name, joints}");
    for (size_t i = 0; i < presets.size(); ++i) {
      const std::string where = "presets[" + std::to_string(i) + "]";
      checkKeys(ctx, presets[i], where, {"name", "joints"});
      if (!presets[i].contains("name")) ctx.fail(where + ".name", "missing");
      if (!presets[i].contains("joints")) ctx.fail(where + ".joints", "missing");
      h.presets.push_back(
          {text(ctx, presets[i]["name"], where + ".name"), values(ctx, presets[i]["joints"], where + ".joints")});
    }
  }
  return h;
}

json triple(const Vec3& v) {
  auto clean = [](double x) { return std::abs(x) < 1e-15 ? 0.0 : x; };
  return json::array({clean(v.x()), clean(v.y()), clean(v.z())});
}

/// One line with spaces after separators: {"name": "thumb", "closing": ["a", "b"]}.
std::string compact(const json& j) {
  std::string out;
  if (j.is_object()) {
    for (const auto& [key, value] : j.items())
      out += (out.empty() ? "{" : ", ") + json(key).dump() + ": " + compact(value);
    return out.empty() ? "{}" : out + "}";
  }
  if (j.is_array()) {
    for (const json& value : j) out += (out.empty() ? "[" : ", ") + compact(value);
    return out.empty() ? "[]" : out + "]";
  }
  return j.dump();
}

/// Lines of `entries` inside brackets, one entry a line.
std::string block(const std::vector<std::string>& entries, const char* open, const char* close) {
  std::string out = open;
  for (size_t i = 0; i < entries.size(); ++i) out += std::string(i ? ",\n    " : "\n    ") + entries[i];
  return out + (entries.empty() ? "" : "\n  ") + close;
}

}  // namespace

void loadHand(Gripper& gripper, const fs::path& path, const WarningHandler& warn) {
  const Context ctx{path.string()};
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(ctx.file + ": no such file");
  const json doc = io_json::parseFile(ctx.file, "hand");
  Gripper g = gripper;  // changed only when the hand checks out
  g.hand = parseHand(ctx, doc, g, warn);
  finalizeGripper(g);
  gripper = std::move(g);
}

fs::path handFileFor(const std::string& robot, const fs::path& folder) {
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.path().string().ends_with(".hand.json")) files.push_back(entry.path());
  std::sort(files.begin(), files.end());  // the first match, whatever order the folder lists them in
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const json doc = json::parse(in, nullptr, false);
    auto is = [&](const char* key, const std::string& want) {
      return doc.contains(key) && doc[key].is_string() && doc[key].get<std::string>() == want;
    };
    if (doc.is_object() && is("schema", kHandSchema) && is("robot", robot)) return f;
  }
  return {};
}

std::string handJson(const Gripper& g) {
  const Hand& h = g.hand;
  const Mat3 r = h.palm.linear();
  // by hand rather than through nlohmann: short lists on one line, the palm in NSA order
  const std::string palm_text =
      "{\"origin\": " + compact(triple(h.palm.translation())) + ", \"normal\": " + compact(triple(r.col(0))) +
      ", \"sliding\": " + compact(triple(r.col(1))) + ", \"approach\": " + compact(triple(r.col(2))) + "}";
  std::vector<std::string> fingers, opening, presets;
  std::set<std::string> written;
  for (const Finger& f : h.fingers) {
    fingers.push_back("{\"name\": " + json(f.name).dump() + ", \"fixed\": " + (f.fixed ? "true" : "false") +
                      ", \"positioning\": " + compact(json(f.positioning)) +
                      ", \"closing\": " + compact(json(f.closing)) +
                      (std::count(f.closing_sign.begin(), f.closing_sign.end(), -1) > 0
                           ? ", \"closing_sign\": " + compact(json(f.closing_sign))
                           : std::string()) +
                      "}");
    for (const std::string& c : f.closing)  // in finger order, closing order
      if (const auto it = h.opening.find(c); it != h.opening.end() && written.insert(c).second)
        opening.push_back(json(c).dump() + ": " + json(it->second).dump());
  }
  for (const auto& [name, value] : h.opening)
    if (written.insert(name).second) opening.push_back(json(name).dump() + ": " + json(value).dump());
  for (const HandPreset& p : h.presets)
    presets.push_back("{\"name\": " + json(p.name).dump() + ", \"joints\": " + compact(json(p.joints)) + "}");
  return "{\n  \"schema\": " + json(kHandSchema).dump() + ",\n  \"robot\": " + json(g.name).dump() +
         ",\n  \"palm\": " + palm_text + ",\n  \"fingers\": " + block(fingers, "[", "]") +
         ",\n  \"opening\": " + block(opening, "{", "}") + ",\n  \"presets\": " + block(presets, "[", "]") + "\n}\n";
}

void saveHand(const Gripper& gripper, const fs::path& path) {
  const std::string body = handJson(gripper);
  const std::string tmp = temporaryPath(path.string());
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out << body;
  out.close();
  commitWrite(path.string(), static_cast<bool>(out));
}

}  // namespace settle
