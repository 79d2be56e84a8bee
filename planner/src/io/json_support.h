#pragma once
// JSON helpers shared by the result and trace files (results_io.cpp, grasps_io.cpp): writers that refuse NaN and name
// the key, a reader that checks every key and type and throws "FILE: KEY: problem", and atomic file writes.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "settle/contact.h"
#include "settle/error.h"
#include "settle/io/atomic_write.h"
#include "settle/types.h"

namespace settle::io_json {

using nlohmann::json;

inline double finite(double v, const std::string& key) {
  if (!std::isfinite(v)) throw Error(key + ": not a finite number");
  return v;
}

inline json vec(const Vec3& v, const std::string& key) {
  return json::array({finite(v.x(), key), finite(v.y(), key), finite(v.z(), key)});
}

inline json points(const std::vector<Vec3>& ps, const std::string& key) {
  json out = json::array();
  for (size_t i = 0; i < ps.size(); ++i) out.push_back(vec(ps[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

inline json pose(const Pose& p, const std::string& key) {
  const Eigen::Matrix4d m = p.matrix();
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    json row = json::array();
    for (int c = 0; c < 4; ++c) row.push_back(finite(m(r, c), key));
    rows.push_back(row);
  }
  return rows;
}

inline json contacts(const Contacts& cs, const std::string& key) {
  json out = json::array();
  for (size_t i = 0; i < cs.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    json c = {{"point", vec(cs[i].point, k + ".point")},
              {"normal", vec(cs[i].normal, k + ".normal")},
              {"kind", std::string(contactKindName(cs[i].kind))}};
    // feature indices help debugging; optional, beyond the contract's point, normal and kind
    if (cs[i].moving_feature >= 0) c["moving_feature"] = cs[i].moving_feature;
    if (cs[i].fixed_feature >= 0) c["fixed_feature"] = cs[i].fixed_feature;
    out.push_back(std::move(c));
  }
  return out;
}

inline void writeFile(const std::string& text, const std::string& path) { writeFileAtomically(text, path); }

// ---- reading ----

struct Reader {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw Error(file + ": " + key + ": " + problem);
  }
  const json& at(const json& obj, const std::string& where, const char* key) const {
    const std::string k = where.empty() ? key : where + "." + key;
    if (!obj.is_object()) fail(where.empty() ? "(top level)" : where, "expected an object, got " + std::string(obj.type_name()));
    const auto it = obj.find(key);
    if (it == obj.end()) fail(k, "missing");
    return *it;
  }
  double number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, "expected a number, got " + std::string(j.type_name()));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(key, "not a finite number");
    return v;
  }
  int integer(const json& j, const std::string& key) const {
    if (!j.is_number_integer()) fail(key, "expected an integer, got " + std::string(j.type_name()));
    const auto v = j.get<int64_t>();
    if (v < INT32_MIN || v > INT32_MAX) fail(key, "out of range");
    return static_cast<int>(v);
  }
  size_t count(const json& j, const std::string& key) const {
    if (!j.is_number_integer() || j.get<int64_t>() < 0)
      fail(key, "expected a non-negative integer, got " + (j.is_number() ? j.dump() : std::string(j.type_name())));
    return j.get<size_t>();
  }
  bool boolean(const json& j, const std::string& key) const {
    if (!j.is_boolean()) fail(key, "expected true or false, got " + std::string(j.type_name()));
    return j.get<bool>();
  }
  std::string string(const json& j, const std::string& key) const {
    if (!j.is_string()) fail(key, "expected a string, got " + std::string(j.type_name()));
    return j.get<std::string>();
  }
  const json& array(const json& j, const std::string& key) const {
    if (!j.is_array()) fail(key, "expected an array, got " + std::string(j.type_name()));
    return j;
  }
  Vec3 vec(const json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 3) fail(key, "expected an array of 3 numbers");
    return {number(j[0], key + "[0]"), number(j[1], key + "[1]"), number(j[2], key + "[2]")};
  }
  std::vector<Vec3> points(const json& j, const std::string& key) const {
    std::vector<Vec3> out;
    for (size_t i = 0; i < array(j, key).size(); ++i) out.push_back(vec(j[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }
  Pose pose(const json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 4) fail(key, "expected a 4x4 row-major matrix (4 rows of 4 numbers)");
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r) {
      const std::string row = key + "[" + std::to_string(r) + "]";
      if (!j[r].is_array() || j[r].size() != 4) fail(row, "expected a row of 4 numbers");
      for (int c = 0; c < 4; ++c) m(r, c) = number(j[r][c], row + "[" + std::to_string(c) + "]");
    }
    const Mat3 rot = m.topLeftCorner<3, 3>();
    if ((rot * rot.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-6 || rot.determinant() < 0)
      fail(key, "not a rigid transform (the rotation part must be orthonormal with determinant +1)");
    if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) fail(key, "the last row must be 0 0 0 1");
    Pose p = Pose::Identity();
    p.matrix() = m;  // kept as written, so a file read back compares equal
    p.matrix().row(3) << 0, 0, 0, 1;
    return p;
  }
  Contacts contacts(const json& j, const std::string& key) const {
    Contacts out;
    for (size_t i = 0; i < array(j, key).size(); ++i) {
      const std::string k = key + "[" + std::to_string(i) + "]";
      const json& c = j[i];
      Contact contact;
      contact.point = vec(at(c, k, "point"), k + ".point");
      contact.normal = vec(at(c, k, "normal"), k + ".normal");
      const std::string kind = string(at(c, k, "kind"), k + ".kind");
      try {
        contact.kind = parseContactKind(kind);
      } catch (const Error& e) {
        fail(k + ".kind", e.what());
      }
      if (c.contains("moving_feature")) contact.moving_feature = integer(c["moving_feature"], k + ".moving_feature");
      if (c.contains("fixed_feature")) contact.fixed_feature = integer(c["fixed_feature"], k + ".fixed_feature");
      out.push_back(contact);
    }
    return out;
  }
  void schema(const json& j, const char* expected) const {
    if (!j.is_object()) fail("(top level)", "expected a JSON object, got " + std::string(j.type_name()));
    if (!j.contains("schema")) fail("schema", std::string("missing (expected \"") + expected + "\")");
    if (j["schema"] != expected) fail("schema", "is " + j["schema"].dump() + ", expected \"" + expected + "\"");
  }
};

inline json parseFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the " + what + " file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Error(path + ": cannot read the " + what + " file");
  try {
    return json::parse(buffer.str());
  } catch (const json::parse_error& e) {
    const std::string m = e.what();
    const size_t bracket = m.find(']');
    throw Error(path + ": malformed JSON: " + (bracket == std::string::npos ? m : m.substr(bracket + 2)));
  }
}

}  // namespace settle::io_json
