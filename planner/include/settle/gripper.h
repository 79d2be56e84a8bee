#pragma once
// A multi-finger gripper in memory: a tree of links joined by joints (what a URDF says) and the hand description
// that a URDF cannot say (palm frame, fingers, presets). Forward kinematics, joint limits and mimic couplings, and
// the subtree a joint moves, for the grasp planner's rotate-until-contact steps. No file I/O here: settle_io's
// loadGripper() reads URDF and hand files (settle/io/gripper_io.h).
//
// Frames: every link has its own frame; a link's mesh is in it. A joint's frame is `origin` in its parent link's
// frame; the child link's frame is the joint frame moved by the joint value (a rotation by q about `axis`, right
// hand, or a translation by q along it). The root link's frame is the gripper's base frame.
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "settle/mesh.h"
#include "settle/types.h"

namespace settle {

enum class JointType { Fixed, Revolute, Continuous, Prismatic };

/// "fixed", "revolute", "continuous", "prismatic".
const char* jointTypeName(JointType type);

/// A URDF <mimic>: this joint's value is multiplier * (the value of `joint`) + offset.
struct Mimic {
  std::string joint;
  double multiplier = 1.0;
  double offset = 0.0;
};

struct GripperLink {
  std::string name;
  /// Collision geometry in the link frame, all of the link's collision elements merged with their origins applied
  /// and finalized. Empty (no vertices) for a link without geometry.
  Mesh mesh;
  // Derived by finalizeGripper():
  int parent_joint = -1;  // -1 for the root
  std::vector<int> child_joints;
};

struct GripperJoint {
  std::string name;
  JointType type = JointType::Fixed;
  std::string parent, child;       // link names
  Pose origin = Pose::Identity();  // the joint frame in the parent link's frame
  Vec3 axis = Vec3::UnitZ();       // in the joint frame; made unit by finalizeGripper()
  /// Limits in radians (metres for prismatic). Continuous joints have -inf, +inf; fixed joints 0, 0.
  double lower = 0.0, upper = 0.0;
  std::optional<Mimic> mimic;
  // Derived by finalizeGripper():
  int parent_link = -1, child_link = -1;
  /// The joint whose value drives this one: itself, or the end of its mimic chain. value = multiplier * master's
  /// value + offset, composed along the chain.
  int master = -1;
  double multiplier = 1.0, offset = 0.0;
  std::vector<int> followers;    // joints whose master this is (not itself)
  std::vector<int> moved_links;  // the child link and all its descendants, parents before children
  /// The range of the master's value that keeps this joint and every follower of it within their own limits
  /// (only meaningful where master == own index).
  double range_lower = 0.0, range_upper = 0.0;

  bool moves() const { return type != JointType::Fixed; }
};

/// One finger of the hand. Joints are named; finalizeGripper() resolves the names.
struct Finger {
  std::string name;
  /// Joints that place the finger relative to the palm without closing it (the SDH's knuckle). May be empty.
  std::vector<std::string> positioning;
  /// Joints that close the finger, in closing order from the palm outwards; each moves the next.
  std::vector<std::string> closing;
  /// Per closing joint, +1 where a growing value closes the finger and -1 where a shrinking one does. Empty means
  /// all +1; finalizeGripper() fills it in.
  std::vector<int> closing_sign;
  /// A finger whose base does not move relative to the palm (no positioning joints). The grasp planner aligns the
  /// axis of its first closing joint with the object's main axis.
  bool fixed = false;
  // Derived by finalizeGripper():
  std::vector<int> positioning_joints, closing_joints;
};

/// Values for positioning joints, by joint name (a mimic follower's name sets its master).
struct HandPreset {
  std::string name;
  std::map<std::string, double> joints;
};

/// What a URDF cannot say about a hand (the hand file, settle.hand/1).
struct Hand {
  /// The palm frame in the root link's frame, NSA convention: x = normal, y = sliding, z = approach (the direction
  /// in which the hand moves towards an object), origin on the palm surface between the fingers.
  Pose palm = Pose::Identity();
  std::vector<Finger> fingers;
  std::vector<HandPreset> presets;
  /// Values of closing joints with the hand open, by joint name; a closing joint not named opens to the end of its
  /// range away from closing (the lower limit where closing_sign is +1).
  std::map<std::string, double> opening;
  std::string source;  // the hand file, for messages (may be empty)

  bool empty() const { return fingers.empty(); }
};

/// Builds the palm frame from NSA vectors in the root link's frame. Give `approach` and at least one of `normal`
/// and `sliding` (a zero vector means "not given"); the third follows from normal = sliding x approach. Throws
/// settle::Error when a vector is not finite, approach is zero, or the given vectors are not orthogonal and
/// right-handed (within 1e-6 after normalising).
Pose palmFromNsa(const Vec3& origin, const Vec3& normal, const Vec3& sliding, const Vec3& approach);

struct Gripper {
  std::string name;
  std::string source;  // the file it came from, for messages (may be empty)
  std::vector<GripperLink> links;
  std::vector<GripperJoint> joints;
  Hand hand;
  // Derived by finalizeGripper():
  int root = -1;
  std::vector<int> joint_order;  // depth first: every joint after the joint above it
};

/// Checks the model and derives the tree. Throws settle::Error naming the gripper (its source, else its name) for
/// duplicate names, a joint naming an unknown link, a link with two parents, no root or two roots, a loop, a link
/// not connected to the root, an unknown or looping mimic target, a mimic of a fixed joint, limits with
/// lower > upper or non-finite revolute/prismatic limits, a zero axis, and mimic couplings that leave no value
/// within every follower's limits. Then checks the hand (unless it is empty): every finger, preset and opening
/// entry names a known joint; closing joints are revolute or continuous and each moves the next; closing_sign holds
/// one +1 or -1 per closing joint (or nothing); positioning joints move and move the first closing joint; a fixed
/// finger has no moving joint between the root and its first closing joint; no joint belongs to two fingers;
/// presets name positioning joints (or their masters) and stay within limits; openings name closing joints and stay
/// within limits.
void finalizeGripper(Gripper& gripper);

/// The link or joint with this name, or -1.
int findLink(const Gripper& gripper, std::string_view name);
int findJoint(const Gripper& gripper, std::string_view name);
/// As above, but throws settle::Error naming the gripper when there is none.
int linkIndex(const Gripper& gripper, std::string_view name);
int jointIndex(const Gripper& gripper, std::string_view name);

/// Joint values, one per joint, by joint index (fixed joints' entries are ignored and kept at 0).
using JointValues = std::vector<double>;

/// Values from names through setJoint() (clamped, couplings applied); joints not named keep their value in `start`
/// (zeroValues() when empty). A mimic follower's name sets its master. Throws settle::Error for an unknown name.
JointValues jointValues(const Gripper& gripper, const std::map<std::string, double>& named, JointValues start = {});
/// The moving joints' values by name (followers included).
std::map<std::string, double> namedValues(const Gripper& gripper, const JointValues& values);

/// Every joint at 0, or the nearest value within its range, mimic couplings applied.
JointValues zeroValues(const Gripper& gripper);
/// The hand open: zeroValues(), positioning joints from `preset` (none when empty), closing joints at their opening
/// values. Throws settle::Error for an unknown preset name.
JointValues openValues(const Gripper& gripper, std::string_view preset = {});

/// The range of values joint j can take with every coupled joint within its own limits: for a master, its limits
/// cut down by its followers' limits; for a follower, that range mapped through its coupling.
std::pair<double, double> jointRange(const Gripper& gripper, int joint);

/// Sets joint j to `value` clamped to jointRange() and moves every joint coupled to it by mimic. Setting a
/// follower sets its master to (value - offset) / multiplier. Returns the value joint j now has. A fixed joint
/// stays at 0.
double setJoint(const Gripper& gripper, JointValues& values, int joint, double value);
double setJoint(const Gripper& gripper, JointValues& values, std::string_view joint, double value);

/// Recomputes every follower from its master.
void applyMimic(const Gripper& gripper, JointValues& values);
/// Clamps every master to its range and recomputes the followers.
void clampToLimits(const Gripper& gripper, JointValues& values);

/// Forward kinematics: each link's pose in the world, by link index, with the root link at `base`. A follower's
/// value is always its master's mapped through the coupling (its own entry is not read); values are used as given,
/// not clamped (clampToLimits() does that). Throws settle::Error when values.size() != joints.size().
std::vector<Pose> linkPoses(const Gripper& gripper, const JointValues& values, const Pose& base = Pose::Identity());

/// The links that joint j moves (its child link and every descendant), parents first. Moving a master also moves
/// its followers' subtrees (GripperJoint::followers), each about its own axis.
const std::vector<int>& movedLinks(const Gripper& gripper, int joint);

/// A joint's line in the world: the joint frame's origin and its axis. Turning joint j by +t turns movedLinks(j)
/// by t about this line, right hand (the sense of RotationQuery in backend.h).
struct JointAxis {
  Vec3 point;
  Vec3 direction;  // unit
};
/// From link poses as linkPoses() returns them.
JointAxis jointAxis(const Gripper& gripper, int joint, std::span<const Pose> link_poses);

/// The pose of `link` in the root link's frame where only fixed joints lie between them. Throws settle::Error
/// naming the moving joint otherwise.
Pose rigidPose(const Gripper& gripper, int link);

/// The meshes of `links` (every link when empty) at `link_poses`, merged and finalized. Links without geometry
/// add nothing; throws settle::Error when none of them has any.
Mesh posedMesh(const Gripper& gripper, std::span<const Pose> link_poses, std::span<const int> links = {});

}  // namespace settle
