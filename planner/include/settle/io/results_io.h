#pragma once
// Planner results and traces as JSON files: settle.placements/1 and settle.trace/1 (DESIGN.md, section 2).
// Poses are written as 4x4 row-major nested arrays; numbers with round-trip precision, so a file read back compares
// equal to what was written. Reads check the schema, every key and every type, and throw settle::Error
// "FILE: KEY: problem"; writes go to "PATH.tmp" and are renamed into place, so a failure leaves nothing half-written.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "settle/placement.h"
#include "settle/trace.h"

namespace settle {

inline constexpr const char* kPlacementsSchema = "settle.placements/1";
inline constexpr const char* kTraceSchema = "settle.trace/1";

/// The settle.placements/1 document. timing.first_stable_ms < 0 (none found) is written as null. Throws settle::Error
/// "KEY: not a finite number" for NaN or infinite values (JSON has none).
nlohmann::json toJson(const PlacementResult& result);
/// The settle.trace/1 document (same rules as above).
nlohmann::json toJson(const Trace& trace);

/// Parses a settle.placements/1 document; `file` names it in messages. Unknown keys are ignored (newer writers).
PlacementResult placementsFromJson(const nlohmann::json& j, const std::string& file);
/// Parses a settle.trace/1 document; `file` names it in messages.
Trace traceFromJson(const nlohmann::json& j, const std::string& file);

void writePlacements(const PlacementResult& result, const std::string& path);
PlacementResult readPlacements(const std::string& path);
void writeTrace(const Trace& trace, const std::string& path);
Trace readTrace(const std::string& path);

}  // namespace settle
