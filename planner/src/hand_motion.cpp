#include "hand_motion.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "settle/grouped_queries.h"

namespace settle::detail {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

HandBodies::HandBodies(const Gripper& gripper, const Mesh& object, const Mesh* obstacle, QueryBackend& backend)
    : backend_(backend), link_ids_(gripper.links.size(), -1), spheres_(gripper.links.size()) {
  for (size_t i = 0; i < gripper.links.size(); ++i)
    if (!gripper.links[i].mesh.triangles.empty()) {
      const Mesh& m = gripper.links[i].mesh;
      link_ids_[i] = backend.addMesh(m);
      links_.push_back(static_cast<int>(i));
      double r = 0;
      for (const Vec3& v : m.vertices) r = std::max(r, (v - m.bounds.center()).norm());
      spheres_[i] = {m.bounds.center(), r};
    }
  object_ = backend.addMesh(object);
  if (obstacle) obstacle_ = backend.addMesh(*obstacle);
}

bool HandBodies::sweepMayReach(const MovingLink& l, const StillLink& s) const {
  // the moving link's sphere turns on a circle about the axis: the still link's sphere must come within reach of it
  const Vec3 centre = l.pose * spheres_[l.link].first, other = s.pose * spheres_[s.link].first;
  const Vec3 a = l.axis.normalized();
  const Vec3 r = centre - l.axis_point, q = other - l.axis_point;
  const double radius = (r - r.dot(a) * a).norm();
  const double height = (q - r).dot(a), off_axis = (q - q.dot(a) * a).norm() - radius;
  const double reach = spheres_[l.link].second + spheres_[s.link].second;
  return height * height + off_axis * off_axis <= reach * reach * (1 + 1e-9) + 1e-18;
}

std::vector<HandMotionResult> HandBodies::run(const std::vector<HandMotion>& motions, size_t& queries, double& ms) {
  const auto t0 = std::chrono::steady_clock::now();
  struct Slot {
    size_t motion;
    double scale;
    bool obstacle;
    int link;  // a still link of the hand, or -1
  };
  std::vector<Slot> slots;
  std::vector<TranslationQuery> tq;
  std::vector<RotationQuery> rq;
  // one query of a moving link against a fixed mesh, seen from the fixed mesh's frame (to_fixed: object -> it)
  auto add = [&](size_t m, const MovingLink& l, MeshId fixed, const Pose& to_fixed, bool obstacle, int still) {
    const HandMotion& h = motions[m];
    if (h.rotation) {
      RotationQuery q;
      q.moving = static_cast<MeshId>(link_ids_[l.link]);
      q.fixed = fixed;
      q.moving_pose = to_fixed * l.pose;
      q.axis_point = to_fixed * l.axis_point;
      q.axis = to_fixed.linear() * (l.scale >= 0 ? l.axis : Vec3(-l.axis));
      q.max_angle = std::abs(l.scale) * h.limit;
      if (!(q.max_angle > 0)) return;
      rq.push_back(q);
    } else {
      TranslationQuery q;
      q.moving = static_cast<MeshId>(link_ids_[l.link]);
      q.fixed = fixed;
      q.moving_pose = to_fixed * l.pose;
      q.direction = to_fixed.linear() * h.direction;
      q.max_distance = h.limit;
      tq.push_back(q);
    }
    slots.push_back({m, std::abs(l.scale), obstacle, still});
  };
  for (size_t m = 0; m < motions.size(); ++m) {
    const HandMotion& h = motions[m];
    for (const MovingLink& l : h.links) {
      if (link_ids_[l.link] < 0) continue;
      add(m, l, object_, Pose::Identity(), false, -1);
      if (obstacle_ >= 0) add(m, l, static_cast<MeshId>(obstacle_), Pose::Identity(), true, -1);
    }
    // the still links of the hand as fixed meshes, each in its own frame
    for (const StillLink& s : h.still) {
      const MovingLink& l = h.links[s.mover];
      if (link_ids_[l.link] < 0 || link_ids_[s.link] < 0) continue;
      if (h.rotation && !sweepMayReach(l, s)) continue;
      add(m, l, static_cast<MeshId>(link_ids_[s.link]), s.pose.inverse(), false, s.link);
    }
  }
  std::vector<Motion> out(tq.size() + rq.size());
  // only each motion's first contact counts: its links move together (but with an obstacle the approach needs the
  // object's first contact as well, past the obstacle's: HandMotionResult::object_amount)
  std::vector<size_t> motion_of(slots.size());
  for (size_t i = 0; i < slots.size(); ++i) motion_of[i] = slots[i].motion;
  const std::span<Motion> t_out(out.data(), tq.size()), r_out(out.data() + tq.size(), rq.size());
  if (obstacle_ < 0) {
    queries += translateTogether(backend_, tq, std::span<const size_t>(motion_of.data(), tq.size()), motions.size(),
                                 t_out);
  } else if (!tq.empty()) {
    backend_.translate(tq, t_out);
    queries += tq.size();
  }
  queries += rotateTogether(backend_, rq, std::span<const size_t>(motion_of.data() + tq.size(), rq.size()),
                            motions.size(), r_out);

  std::vector<HandMotionResult> result(motions.size());
  for (size_t m = 0; m < motions.size(); ++m) result[m].amount = result[m].object_amount = motions[m].limit;
  for (size_t s = 0; s < slots.size(); ++s) {
    const Motion& mo = out[s];
    if (!mo.hit) continue;
    HandMotionResult& r = result[slots[s].motion];
    const double amount = motions[slots[s].motion].rotation ? mo.amount / slots[s].scale : mo.amount;
    if (!r.hit || amount < r.amount)
      r.amount = amount, r.hit = true, r.by_obstacle = slots[s].obstacle, r.by_link = slots[s].link;
    if (!slots[s].obstacle && slots[s].link < 0 && (!r.object_hit || amount < r.object_amount))
      r.object_amount = amount, r.object_hit = true;
  }
  ms += msSince(t0);
  return result;
}

std::vector<std::vector<LinkContact>> HandBodies::contacts(const std::vector<std::vector<MovingLink>>& sets,
                                                           bool obstacle, size_t& queries, double& ms) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::vector<LinkContact>> result(sets.size());
  if (obstacle && obstacle_ < 0) return result;
  std::vector<ContactQuery> cq;
  std::vector<std::pair<size_t, int>> owner;
  for (size_t s = 0; s < sets.size(); ++s)
    for (const MovingLink& l : sets[s]) {
      if (link_ids_[l.link] < 0) continue;
      ContactQuery q;
      q.moving = static_cast<MeshId>(link_ids_[l.link]);
      q.fixed = obstacle ? static_cast<MeshId>(obstacle_) : object_;
      q.moving_pose = l.pose;
      cq.push_back(q);
      owner.emplace_back(s, l.link);
    }
  std::vector<Contacts> out(cq.size());
  if (!cq.empty()) backend_.contacts(cq, out);
  queries += cq.size();
  for (size_t i = 0; i < cq.size(); ++i)
    for (const Contact& c : out[i]) result[owner[i].first].push_back({c, owner[i].second});
  ms += msSince(t0);
  return result;
}

}  // namespace settle::detail
