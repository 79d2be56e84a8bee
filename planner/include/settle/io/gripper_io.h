#pragma once
// Grippers from URDF (through urdfdom) and back. Every error names the file and the problem on one line.
#include <filesystem>
#include <functional>
#include <string>

#include "settle/gripper.h"

namespace settle {

/// Receives one-line warnings: problems a load survives, such as a missing visual mesh.
using WarningHandler = std::function<void(const std::string&)>;

/// Prints "settle: warning: TEXT" on stderr (the default handler).
void warnOnStderr(const std::string& text);

/// Loads a gripper: links, revolute, continuous, prismatic and fixed joints with their limits, <mimic> couplings,
/// and each link's collision geometry (GripperLink::mesh): meshes through loadMesh() with their scale, boxes,
/// cylinders (24 sides) and spheres (8 rings, 16 sides) tessellated, every element's origin applied, all of a link's
/// elements merged. A link without collision elements uses its visual ones. Mesh file names resolve as
/// resolveMeshUri() says. Then the hand file: `hand` when given; otherwise the file next to the URDF with the same
/// stem and the extension .hand.json (robot.urdf -> robot.hand.json) when it exists, else the hand stays empty.
///
/// Throws settle::Error naming the file for an unreadable or invalid URDF (urdfdom's reason included), a loop or a
/// link with two parents, floating or planar joints, an unknown mimic target, a collision (or, without collision,
/// visual) mesh that is missing or unreadable (naming the link and the path), and any problem of the hand file
/// (loadHand()). A visual mesh that is missing while the link's collision geometry is there is a warning: one line
/// for the whole file, through `warn`.
Gripper loadGripper(const std::filesystem::path& urdf, const std::filesystem::path& hand = {},
                    const WarningHandler& warn = warnOnStderr);

/// Where a URDF mesh file name points: "package://NAME/REST" is looked for as DIR/NAME/REST for each DIR of
/// ROS_PACKAGE_PATH (colon-separated; DIR/REST when DIR itself is named NAME), then in the folders above the URDF
/// (one named NAME, or one with a sub-folder NAME), nearest first; "file:///abs" is that path; anything else is a
/// path, relative ones to the URDF's folder. Throws settle::Error naming the URDF, the name and the places looked
/// in when no file is there.
std::filesystem::path resolveMeshUri(const std::string& uri, const std::filesystem::path& urdf);

/// Writes `gripper` as a URDF at `urdf`, each distinct link mesh as an OBJ in meshes/ beside it (named after the
/// mesh's name, referenced by relative paths, as visual and collision geometry), and, when the hand is not empty,
/// the hand file beside it (saveHand(), same stem, .hand.json). Limits' effort and velocity are placeholders
/// (settle does not use them). Throws settle::Error naming the file that cannot be written.
void saveGripper(const Gripper& gripper, const std::filesystem::path& urdf);

/// The hand file's path beside a URDF: robot.urdf -> robot.hand.json.
std::filesystem::path defaultHandPath(const std::filesystem::path& urdf);

}  // namespace settle
