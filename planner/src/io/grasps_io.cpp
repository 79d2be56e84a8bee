// settle.grasps/1 in and out.
#include "settle/io/grasps_io.h"

#include "json_support.h"

namespace settle {
namespace {

using nlohmann::json;
using namespace io_json;

json qualityJson(const GraspQuality& q, const std::string& key) {
  return {{"epsilon", finite(q.epsilon, key + ".epsilon")},
          {"volume", finite(q.volume, key + ".volume")},
          {"weight", finite(q.weight, key + ".weight")},
          {"score", finite(q.score, key + ".score")},
          {"force_closure", q.force_closure}};
}

}  // namespace

json toJson(const GraspResult& r) {
  json grasps = json::array();
  for (size_t i = 0; i < r.grasps.size(); ++i) {
    const Grasp& g = r.grasps[i];
    const std::string k = "grasps[" + std::to_string(i) + "]";
    json joints = json::object();
    for (const auto& [name, angle] : g.joints) joints[name] = finite(angle, k + ".joints." + name);
    json contacts = json::array();
    for (size_t c = 0; c < g.contacts.size(); ++c) {
      const std::string ck = k + ".contacts[" + std::to_string(c) + "]";
      contacts.push_back({{"point", vec(g.contacts[c].point, ck + ".point")},
                          {"normal", vec(g.contacts[c].normal, ck + ".normal")},
                          {"link", g.contacts[c].link}});
    }
    grasps.push_back({{"rank", g.rank},
                      {"quality", qualityJson(g.quality, k + ".quality")},
                      {"candidate", g.candidate},
                      {"approach_patch", g.approach_patch},
                      {"preset", g.preset},
                      {"trace_node", g.trace_node},
                      {"base_pose", pose(g.base_pose, k + ".base_pose")},
                      {"joints", std::move(joints)},
                      {"contacts", std::move(contacts)}});
  }
  const GraspTiming& t = r.timing;
  json out = {{"schema", kGraspsSchema},
              {"backend", r.backend},
              {"device", r.device},
              {"object", r.object},
              {"gripper", r.gripper},
              {"candidates", r.candidates},
              {"base_reached", r.base_reached},
              {"force_closure", r.force_closure},
              {"weak", r.weak},
              {"behind", r.behind},
              {"turns", r.turns},
              {"passes", r.passes},
              {"timing_ms",
               {{"total", finite(t.total_ms, "timing_ms.total")},
                {"translations", finite(t.translations_ms, "timing_ms.translations")},
                {"rotations", finite(t.rotations_ms, "timing_ms.rotations")},
                {"contacts", finite(t.contacts_ms, "timing_ms.contacts")},
                {"quality", finite(t.quality_ms, "timing_ms.quality")}}},
              {"counts",
               {{"nodes", t.nodes},
                {"hand_translations", t.hand_translations},
                {"hand_rotations", t.hand_rotations},
                {"translation_queries", t.translations},
                {"rotation_queries", t.rotations},
                {"contact_queries", t.contact_queries}}},
              {"grasps", std::move(grasps)}};
  if (!r.hand.empty()) out["hand"] = r.hand;
  return out;
}

GraspResult graspsFromJson(const json& j, const std::string& file) {
  const Reader r{file};
  r.schema(j, kGraspsSchema);
  GraspResult out;
  out.backend = r.string(r.at(j, "", "backend"), "backend");
  out.device = r.string(r.at(j, "", "device"), "device");
  out.object = r.string(r.at(j, "", "object"), "object");
  out.gripper = r.string(r.at(j, "", "gripper"), "gripper");
  if (j.contains("hand")) out.hand = r.string(j["hand"], "hand");  // later than the first files
  out.candidates = r.integer(r.at(j, "", "candidates"), "candidates");
  out.base_reached = r.integer(r.at(j, "", "base_reached"), "base_reached");
  out.force_closure = r.integer(r.at(j, "", "force_closure"), "force_closure");
  // weight and weak came after the first files: absent, none counted
  if (j.contains("weak")) out.weak = r.integer(j["weak"], "weak");
  if (j.contains("behind")) out.behind = r.integer(j["behind"], "behind");  // later still
  // so did turns and passes: absent, one pass of one turn
  if (j.contains("turns")) out.turns = r.integer(j["turns"], "turns");
  if (j.contains("passes")) out.passes = r.integer(j["passes"], "passes");
  const json& t = r.at(j, "", "timing_ms");
  out.timing.total_ms = r.number(r.at(t, "timing_ms", "total"), "timing_ms.total");
  out.timing.translations_ms = r.number(r.at(t, "timing_ms", "translations"), "timing_ms.translations");
  out.timing.rotations_ms = r.number(r.at(t, "timing_ms", "rotations"), "timing_ms.rotations");
  out.timing.contacts_ms = r.number(r.at(t, "timing_ms", "contacts"), "timing_ms.contacts");
  out.timing.quality_ms = r.number(r.at(t, "timing_ms", "quality"), "timing_ms.quality");
  const json& c = r.at(j, "", "counts");
  out.timing.nodes = r.count(r.at(c, "counts", "nodes"), "counts.nodes");
  out.timing.hand_translations = r.count(r.at(c, "counts", "hand_translations"), "counts.hand_translations");
  out.timing.hand_rotations = r.count(r.at(c, "counts", "hand_rotations"), "counts.hand_rotations");
  out.timing.translations = r.count(r.at(c, "counts", "translation_queries"), "counts.translation_queries");
  out.timing.rotations = r.count(r.at(c, "counts", "rotation_queries"), "counts.rotation_queries");
  out.timing.contact_queries = r.count(r.at(c, "counts", "contact_queries"), "counts.contact_queries");
  const json& gs = r.array(r.at(j, "", "grasps"), "grasps");
  for (size_t i = 0; i < gs.size(); ++i) {
    const std::string k = "grasps[" + std::to_string(i) + "]";
    const json& gj = gs[i];
    Grasp g;
    g.rank = r.integer(r.at(gj, k, "rank"), k + ".rank");
    const json& q = r.at(gj, k, "quality");
    g.quality.epsilon = r.number(r.at(q, k + ".quality", "epsilon"), k + ".quality.epsilon");
    g.quality.volume = r.number(r.at(q, k + ".quality", "volume"), k + ".quality.volume");
    if (q.contains("weight")) g.quality.weight = r.number(q["weight"], k + ".quality.weight");
    g.quality.score = r.number(r.at(q, k + ".quality", "score"), k + ".quality.score");
    g.quality.force_closure = r.boolean(r.at(q, k + ".quality", "force_closure"), k + ".quality.force_closure");
    g.candidate = r.integer(r.at(gj, k, "candidate"), k + ".candidate");
    g.approach_patch = r.integer(r.at(gj, k, "approach_patch"), k + ".approach_patch");
    g.preset = r.string(r.at(gj, k, "preset"), k + ".preset");
    g.trace_node = r.integer(r.at(gj, k, "trace_node"), k + ".trace_node");
    g.base_pose = r.pose(r.at(gj, k, "base_pose"), k + ".base_pose");
    const json& joints = r.at(gj, k, "joints");
    if (!joints.is_object()) r.fail(k + ".joints", "expected an object (name -> angle)");
    for (const auto& [name, angle] : joints.items()) g.joints[name] = r.number(angle, k + ".joints." + name);
    const json& cs = r.array(r.at(gj, k, "contacts"), k + ".contacts");
    for (size_t n = 0; n < cs.size(); ++n) {
      const std::string ck = k + ".contacts[" + std::to_string(n) + "]";
      g.contacts.push_back({r.vec(r.at(cs[n], ck, "point"), ck + ".point"),
                            r.vec(r.at(cs[n], ck, "normal"), ck + ".normal"),
                            r.string(r.at(cs[n], ck, "link"), ck + ".link")});
    }
    out.grasps.push_back(std::move(g));
  }
  return out;
}

void writeGrasps(const GraspResult& result, const std::string& path) {
  json j;
  try {
    j = toJson(result);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  writeFile(j.dump(1) + "\n", path);
}

GraspResult readGrasps(const std::string& path) { return graspsFromJson(parseFile(path, "grasps"), path); }

}  // namespace settle
