#pragma once
// The power-grasp planner for under-actuated multi-finger grippers (paper, Section 4, "Grasp Planner"): from each
// approach candidate the open hand is translated along the approach to first contact and turned about its contacts
// until the base rests on the object (three or more contacts not on a line), the placement planner's steps with the
// hand as the moving body; then, for each preset of the positioning joints, every finger's closing joints turn one by
// one from the palm outwards until they touch, and the grasp is rated by its wrench space.
//
// Frames: the object's mesh frame is the world. Poses are the gripper base's (root link's) frame in it. An obstacle
// (the placement area the object stands on) is given in the object's frame too.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "settle/backend.h"
#include "settle/contact.h"
#include "settle/grasp_quality.h"
#include "settle/gripper.h"
#include "settle/placement.h"
#include "settle/trace.h"

namespace settle {

struct GraspParams {
  double patch_angle = 0.35;   // radians (20 degrees): triangles this close in normal form one surface patch
  int turns = 1;               // approaches per patch, turned evenly about the approach axis (1: aligned only)
  // Where fewer than `top` grasps are kept, plan again with twice the turns (the first pass's approaches among them),
  // up to this many turns (at most `turns`: one pass). With one turn the project's hand keeps 3 grasps on the Banana
  // and 4 on the CrackerBox; 21 with four turns and 16 with two. Not the default: the grasps it adds hold less often
  // in the shake test (SDH: 4 of 13; the top-10 share fell from 91% to 81%, the project's hand's from 97% to 94%).
  int max_turns = 1;
  int base_steps = 4;          // base rotations after the approach translation, at most
  std::vector<std::string> presets;  // positioning presets to try (empty: all the hand's, or none if it has none)
  CentreOfMass com = CentreOfMass::VolumeCentroid;  // the torque origin of the quality
  double friction = 0.2;       // Coulomb, the paper's
  int cone_edges = 8;
  int contacts_per_link = 3;   // contact points kept per link for the quality (farthest apart)
  int max_candidates = 0;      // approach candidates taken, largest patches first (0: all)
  int top = 10;                // grasps kept in the result
  // Force-closure grasps whose quality.weight is below this are rejected: they carry the object's weight, in its
  // worst direction, only with a total squeeze above 1 / min_weight times it (20 at 0.05, at `friction`).
  double min_weight = 0.05;
};

struct GraspContactPoint {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  // unit, from the object toward the link
  std::string link;
};

struct Grasp {
  int rank = 0;
  GraspQuality quality;
  int candidate = 0;       // approach candidate (trace root)
  int approach_patch = 0;
  std::string preset;      // positioning preset ("" for none)
  int trace_node = -1;
  Pose base_pose = Pose::Identity();  // root link frame -> object frame
  std::map<std::string, double> joints;
  std::vector<GraspContactPoint> contacts;
};

struct GraspTiming {
  double total_ms = 0, translations_ms = 0, rotations_ms = 0, contacts_ms = 0, quality_ms = 0;
  size_t translations = 0, rotations = 0, contact_queries = 0, nodes = 0;  // queries are per link and mesh pair
  size_t hand_translations = 0, hand_rotations = 0;  // motions of the hand or of a finger joint
  GraspTiming& operator+=(const GraspTiming& o) {
    total_ms += o.total_ms, translations_ms += o.translations_ms, rotations_ms += o.rotations_ms;
    contacts_ms += o.contacts_ms, quality_ms += o.quality_ms;
    translations += o.translations, rotations += o.rotations, contact_queries += o.contact_queries;
    nodes += o.nodes, hand_translations += o.hand_translations, hand_rotations += o.hand_rotations;
    return *this;
  }
};

struct GraspResult {
  std::string backend, device, object, gripper;
  std::string hand;  // the hand file the gripper was planned with (empty when unknown)
  int candidates = 0;        // approach candidates tried (times presets)
  int base_reached = 0;      // of them, with the base resting on the object
  int force_closure = 0;     // grasps with epsilon > 0
  int weak = 0;              // of them, rejected for a weight below GraspParams::min_weight
  int behind = 0;            // of them, rejected for a link touching the surface from behind (an open mesh's hole)
  int turns = 1;             // approaches per patch of the pass that gave the grasps (see GraspParams::max_turns)
  int passes = 1;            // planning passes (the timing and counts are of all of them)
  GraspTiming timing;
  std::vector<Grasp> grasps;  // best first (by quality.score), force-closure ones of weight >= min_weight only
};

/// An obstacle the hand must not enter: the area the object stands on, in the object's frame.
struct GraspObstacle {
  const Mesh* mesh = nullptr;
};

/// Progress: (steps done, steps in all).
using GraspProgress = std::function<void(int, int)>;

/// Plans power grasps of `object` with `gripper` (its hand description must name fingers). Throws settle::Error for
/// bad parameters, a gripper without a hand description or geometry, or an unknown preset.
GraspResult planGrasps(const Mesh& object, const Gripper& gripper, const GraspParams& params, QueryBackend& backend,
                       Trace* trace = nullptr, const GraspObstacle& obstacle = {}, const GraspProgress& progress = {});

}  // namespace settle
