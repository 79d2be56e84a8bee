#pragma once
// Grasp results as JSON files: settle.grasps/1 (DESIGN.md, section 2). Same rules as results_io.h: every key and type
// checked on reading ("FILE: KEY: problem"), numbers with round-trip precision, writes atomic.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "settle/grasp.h"

namespace settle {

inline constexpr const char* kGraspsSchema = "settle.grasps/1";

nlohmann::json toJson(const GraspResult& result);
/// Parses a settle.grasps/1 document; `file` names it in messages. Unknown keys are ignored.
GraspResult graspsFromJson(const nlohmann::json& j, const std::string& file);

void writeGrasps(const GraspResult& result, const std::string& path);
GraspResult readGrasps(const std::string& path);

}  // namespace settle
