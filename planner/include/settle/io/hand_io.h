#pragma once
// Hand files (settle.hand/1): what a gripper's URDF cannot say. The format is described in README.md.
#include <filesystem>
#include <string>

#include "settle/gripper.h"
#include "settle/io/gripper_io.h"

namespace settle {

inline constexpr const char* kHandSchema = "settle.hand/1";

/// Reads a hand file and sets it as `gripper`'s hand (the gripper finalized, its links and joints loaded), then
/// checks it against the gripper (finalizeGripper()). Throws settle::Error naming the file for a missing or
/// unreadable file, invalid JSON, a wrong schema, unknown keys, values of the wrong type, a palm link that is not
/// rigidly attached to the root, and everything finalizeGripper() rejects in a hand (an unknown joint, say). A
/// "robot" other than the gripper's name is a warning. On error the gripper is unchanged.
void loadHand(Gripper& gripper, const std::filesystem::path& path, const WarningHandler& warn = warnOnStderr);

/// The hand file in `folder` written for `robot` (its "robot" is the URDF's robot name), for a URDF with no hand file
/// beside it; empty when there is none. Files that cannot be read as hand files are passed over.
std::filesystem::path handFileFor(const std::string& robot, const std::filesystem::path& folder);

/// The hand as settle.hand/1 JSON text (the palm in the root link's frame).
std::string handJson(const Gripper& gripper);

/// Writes handJson() to `path` (through a temporary file). Throws settle::Error naming the file on failure.
void saveHand(const Gripper& gripper, const std::filesystem::path& path);

}  // namespace settle
