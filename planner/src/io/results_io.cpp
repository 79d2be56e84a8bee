// settle.placements/1 and settle.trace/1 in and out.
#include "settle/io/results_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "json_support.h"
#include "settle/error.h"

namespace settle {
namespace {

using nlohmann::json;
using namespace io_json;
namespace fs = std::filesystem;

// ---- writing ----

json motionJson(const std::optional<TraceMotion>& m, const std::string& key) {
  if (!m) return nullptr;
  if (m->rotation)
    return {{"type", "rotate"},
            {"axis_point", vec(m->axis_point, key + ".axis_point")},
            {"axis", vec(m->axis, key + ".axis")},
            {"angle", finite(m->angle, key + ".angle")},
            {"hit", m->hit}};
  return {{"type", "translate"},
          {"direction", vec(m->direction, key + ".direction")},
          {"distance", finite(m->distance, key + ".distance")},
          {"hit", m->hit}};
}

json stabilityJson(const std::optional<Stability>& s, const std::string& key) {
  if (!s) return nullptr;
  return {
      {"stable", s->stable},
      {"com", vec(s->com, key + ".com")},
      {"com_projection", vec(s->com_projection, key + ".com_projection")},
      {"plane",
       {{"point", vec(s->plane_point, key + ".plane.point")}, {"normal", vec(s->plane_normal, key + ".plane.normal")}}},
      {"hull", points(s->hull, key + ".hull")},
      {"failure_direction", vec(s->failure_direction, key + ".failure_direction")},
      {"gravity", vec(s->gravity, key + ".gravity")},
      {"leaning", s->leaning},
      {"sliding", s->sliding},
      {"cradled", s->cradled},
      {"reason", s->reason}};
}

std::optional<TraceMotion> readMotion(const Reader& r, const json& j, const std::string& key) {
  if (j.is_null()) return std::nullopt;
  if (!j.is_object()) r.fail(key, "expected null or an object, got " + std::string(j.type_name()));
  TraceMotion m;
  const std::string type = r.string(r.at(j, key, "type"), key + ".type");
  if (type == "translate") {
    m.direction = r.vec(r.at(j, key, "direction"), key + ".direction");
    m.distance = r.number(r.at(j, key, "distance"), key + ".distance");
  } else if (type == "rotate") {
    m.rotation = true;
    m.axis_point = r.vec(r.at(j, key, "axis_point"), key + ".axis_point");
    m.axis = r.vec(r.at(j, key, "axis"), key + ".axis");
    m.angle = r.number(r.at(j, key, "angle"), key + ".angle");
  } else {
    r.fail(key + ".type", "is \"" + type + "\", expected \"translate\" or \"rotate\"");
  }
  m.hit = r.boolean(r.at(j, key, "hit"), key + ".hit");
  return m;
}

std::optional<Stability> readStability(const Reader& r, const json& j, const std::string& key) {
  if (j.is_null()) return std::nullopt;
  if (!j.is_object()) r.fail(key, "expected null or an object, got " + std::string(j.type_name()));
  Stability s;
  s.stable = r.boolean(r.at(j, key, "stable"), key + ".stable");
  s.com = r.vec(r.at(j, key, "com"), key + ".com");
  s.com_projection = r.vec(r.at(j, key, "com_projection"), key + ".com_projection");
  const json& plane = r.at(j, key, "plane");
  s.plane_point = r.vec(r.at(plane, key + ".plane", "point"), key + ".plane.point");
  s.plane_normal = r.vec(r.at(plane, key + ".plane", "normal"), key + ".plane.normal");
  s.hull = r.points(r.at(j, key, "hull"), key + ".hull");
  s.failure_direction = r.vec(r.at(j, key, "failure_direction"), key + ".failure_direction");
  s.gravity = r.vec(r.at(j, key, "gravity"), key + ".gravity");
  s.leaning = r.boolean(r.at(j, key, "leaning"), key + ".leaning");
  s.sliding = r.boolean(r.at(j, key, "sliding"), key + ".sliding");
  if (j.contains("cradled")) s.cradled = r.boolean(j["cradled"], key + ".cradled");  // absent in older traces
  s.reason = r.string(r.at(j, key, "reason"), key + ".reason");
  return s;
}

}  // namespace

json toJson(const PlacementResult& result) {
  const PlacementTiming& t = result.timing;
  json j = {{"schema", kPlacementsSchema},
            {"backend", result.backend},
            {"device", result.device},
            {"object", result.object},
            {"area", result.area},
            {"gravity", vec(result.gravity, "gravity")},
            {"initial_positions", result.initial_positions},
            {"stable_count", result.stable_count}};
  j["timing_ms"] = {{"total", finite(t.total_ms, "timing_ms.total")},
                    {"first_stable",
                     t.first_stable_ms < 0 ? json(nullptr) : json(finite(t.first_stable_ms, "timing_ms.first_stable"))},
                    {"translations", finite(t.translations_ms, "timing_ms.translations")},
                    {"rotations", finite(t.rotations_ms, "timing_ms.rotations")},
                    {"contacts", finite(t.contacts_ms, "timing_ms.contacts")}};
  j["counts"] = {{"translations", t.translations},
                 {"rotations", t.rotations},
                 {"contacts", t.contact_queries},
                 {"nodes", t.nodes}};
  json placements = json::array();
  for (size_t i = 0; i < result.placements.size(); ++i) {
    const Placement& p = result.placements[i];
    const std::string k = "placements[" + std::to_string(i) + "]";
    placements.push_back({{"rank", p.rank},
                          {"quality", finite(p.quality, k + ".quality")},
                          {"stable", p.stable},
                          {"initial_position", p.initial_position},
                          {"orientation", p.orientation},
                          {"trace_node", p.trace_node},
                          {"pose", pose(p.pose, k + ".pose")},
                          {"contacts", contacts(p.contacts, k + ".contacts")},
                          {"com", vec(p.com, k + ".com")},
                          {"support_hull", points(p.support_hull, k + ".support_hull")},
                          {"tipping_margin", finite(p.margin, k + ".tipping_margin")},
                          {"level_margin", finite(p.level_margin, k + ".level_margin")},
                          {"leaning", p.leaning}});
  }
  j["placements"] = std::move(placements);
  return j;
}

json toJson(const Trace& trace) {
  json nodes = json::array();
  for (size_t i = 0; i < trace.nodes.size(); ++i) {
    const TraceNode& n = trace.nodes[i];
    const std::string k = "nodes[" + std::to_string(i) + "]";
    json node = {{"id", n.id},
                 {"parent", n.parent},
                 {"root", n.root},
                 {"depth", n.depth},
                 {"step", std::string(traceStepName(n.step))},
                 {"pose", pose(n.pose, k + ".pose")}};
    if (!n.joints.empty()) {
      json joints = json::object();
      for (const auto& [name, angle] : n.joints) joints[name] = finite(angle, k + ".joints." + name);
      node["joints"] = std::move(joints);
    }
    node["motion"] = motionJson(n.motion, k + ".motion");
    node["contacts"] = contacts(n.contacts, k + ".contacts");
    node["stability"] = stabilityJson(n.stability, k + ".stability");
    node["quality"] = finite(n.quality, k + ".quality");
    node["outcome"] = std::string(traceOutcomeName(n.outcome));
    node["note"] = n.note;
    nodes.push_back(std::move(node));
  }
  json j = {{"schema", kTraceSchema}, {"planner", trace.planner}};
  if (!trace.gripper.empty()) j["gripper"] = trace.gripper;
  if (!trace.hand.empty()) j["hand"] = trace.hand;
  j["nodes"] = std::move(nodes);
  return j;
}

PlacementResult placementsFromJson(const json& j, const std::string& file) {
  const Reader r{file};
  r.schema(j, kPlacementsSchema);
  PlacementResult out;
  out.backend = r.string(r.at(j, "", "backend"), "backend");
  out.device = r.string(r.at(j, "", "device"), "device");
  out.object = r.string(r.at(j, "", "object"), "object");
  out.area = r.string(r.at(j, "", "area"), "area");
  out.gravity = r.vec(r.at(j, "", "gravity"), "gravity");
  out.initial_positions = r.integer(r.at(j, "", "initial_positions"), "initial_positions");
  out.stable_count = r.integer(r.at(j, "", "stable_count"), "stable_count");
  const json& t = r.at(j, "", "timing_ms");
  PlacementTiming& timing = out.timing;
  timing.total_ms = r.number(r.at(t, "timing_ms", "total"), "timing_ms.total");
  const json& first = r.at(t, "timing_ms", "first_stable");
  timing.first_stable_ms = first.is_null() ? -1 : r.number(first, "timing_ms.first_stable");
  timing.translations_ms = r.number(r.at(t, "timing_ms", "translations"), "timing_ms.translations");
  timing.rotations_ms = r.number(r.at(t, "timing_ms", "rotations"), "timing_ms.rotations");
  timing.contacts_ms = r.number(r.at(t, "timing_ms", "contacts"), "timing_ms.contacts");
  const json& c = r.at(j, "", "counts");
  timing.translations = r.count(r.at(c, "counts", "translations"), "counts.translations");
  timing.rotations = r.count(r.at(c, "counts", "rotations"), "counts.rotations");
  timing.contact_queries = r.count(r.at(c, "counts", "contacts"), "counts.contacts");
  timing.nodes = r.count(r.at(c, "counts", "nodes"), "counts.nodes");
  const json& ps = r.array(r.at(j, "", "placements"), "placements");
  for (size_t i = 0; i < ps.size(); ++i) {
    const std::string k = "placements[" + std::to_string(i) + "]";
    const json& pj = ps[i];
    Placement p;
    p.rank = r.integer(r.at(pj, k, "rank"), k + ".rank");
    p.quality = r.number(r.at(pj, k, "quality"), k + ".quality");
    p.stable = r.boolean(r.at(pj, k, "stable"), k + ".stable");
    p.initial_position = r.integer(r.at(pj, k, "initial_position"), k + ".initial_position");
    p.orientation = r.integer(r.at(pj, k, "orientation"), k + ".orientation");
    p.trace_node = r.integer(r.at(pj, k, "trace_node"), k + ".trace_node");
    p.pose = r.pose(r.at(pj, k, "pose"), k + ".pose");
    p.contacts = r.contacts(r.at(pj, k, "contacts"), k + ".contacts");
    p.com = r.vec(r.at(pj, k, "com"), k + ".com");
    p.support_hull = r.points(r.at(pj, k, "support_hull"), k + ".support_hull");
    // margins and leaning came after the first files: absent, they keep their defaults
    if (pj.contains("tipping_margin")) p.margin = r.number(pj["tipping_margin"], k + ".tipping_margin");
    if (pj.contains("level_margin")) p.level_margin = r.number(pj["level_margin"], k + ".level_margin");
    if (pj.contains("leaning")) p.leaning = r.boolean(pj["leaning"], k + ".leaning");
    out.placements.push_back(std::move(p));
  }
  return out;
}

Trace traceFromJson(const json& j, const std::string& file) {
  const Reader r{file};
  r.schema(j, kTraceSchema);
  Trace out;
  out.planner = r.string(r.at(j, "", "planner"), "planner");
  if (j.contains("gripper")) out.gripper = r.string(j["gripper"], "gripper");
  if (j.contains("hand")) out.hand = r.string(j["hand"], "hand");
  const json& nodes = r.array(r.at(j, "", "nodes"), "nodes");
  out.nodes.reserve(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    const std::string k = "nodes[" + std::to_string(i) + "]";
    const json& nj = nodes[i];
    TraceNode n;
    n.id = r.integer(r.at(nj, k, "id"), k + ".id");
    n.parent = r.integer(r.at(nj, k, "parent"), k + ".parent");
    // readers walk from a node to its root by parent: ids in order and parents before children keep that finite
    if (n.id != static_cast<int>(i))
      r.fail(k + ".id", "expected " + std::to_string(i) + " (nodes in id order), got " + std::to_string(n.id));
    if (n.parent < -1 || n.parent >= n.id)
      r.fail(k + ".parent", "expected -1 or an earlier node's id, got " + std::to_string(n.parent));
    n.root = r.integer(r.at(nj, k, "root"), k + ".root");
    n.depth = r.integer(r.at(nj, k, "depth"), k + ".depth");
    const std::string step = r.string(r.at(nj, k, "step"), k + ".step");
    try {
      n.step = parseTraceStep(step);
    } catch (const Error& e) {
      r.fail(k + ".step", e.what());
    }
    n.pose = r.pose(r.at(nj, k, "pose"), k + ".pose");
    if (nj.contains("joints")) {
      const json& joints = nj["joints"];
      if (!joints.is_object())
        r.fail(k + ".joints", "expected an object (name -> angle), got " + std::string(joints.type_name()));
      for (const auto& [name, angle] : joints.items()) n.joints[name] = r.number(angle, k + ".joints." + name);
    }
    n.motion = readMotion(r, r.at(nj, k, "motion"), k + ".motion");
    n.contacts = r.contacts(r.at(nj, k, "contacts"), k + ".contacts");
    n.stability = readStability(r, r.at(nj, k, "stability"), k + ".stability");
    n.quality = r.number(r.at(nj, k, "quality"), k + ".quality");
    const std::string outcome = r.string(r.at(nj, k, "outcome"), k + ".outcome");
    try {
      n.outcome = parseTraceOutcome(outcome);
    } catch (const Error& e) {
      r.fail(k + ".outcome", e.what());
    }
    if (nj.contains("note")) n.note = r.string(nj["note"], k + ".note");
    out.nodes.push_back(std::move(n));
  }
  return out;
}

void writePlacements(const PlacementResult& result, const std::string& path) {
  json j;
  try {
    j = toJson(result);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  writeFile(j.dump(1) + "\n", path);
}

PlacementResult readPlacements(const std::string& path) {
  return placementsFromJson(parseFile(path, "placements"), path);
}

void writeTrace(const Trace& trace, const std::string& path) {
  json j;
  try {
    j = toJson(trace);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  // one node a line: traces run to many thousands of nodes, and this keeps them small and greppable
  std::string text = "{\"schema\": " + j["schema"].dump() + ", \"planner\": " + j["planner"].dump() +
                     (j.contains("gripper") ? ", \"gripper\": " + j["gripper"].dump() : "") +
                     (j.contains("hand") ? ", \"hand\": " + j["hand"].dump() : "") + ", \"nodes\": [";
  const json& nodes = j["nodes"];
  for (size_t i = 0; i < nodes.size(); ++i) text += (i ? ",\n  " : "\n  ") + nodes[i].dump();
  text += nodes.empty() ? "]}\n" : "\n]}\n";
  writeFile(text, path);
}

Trace readTrace(const std::string& path) { return traceFromJson(parseFile(path, "trace"), path); }

}  // namespace settle
