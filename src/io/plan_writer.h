// Purpose: the planner's output contract: DIR/plan.json, DIR/ccr.wkt, DIR/ccr.geojson and
// DIR/envelope.wkt (docs/OUTPUT.md describes every field). Other tools read these files.
#pragma once

#include "planner/plan/planner.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace surecover::io {

inline constexpr const char* kPlanFormat = "surecover-plan/1";

// A commanded heading (radians) in degrees in [0, 360), as plan.json's `u_deg` gives it.
double heading_degrees(double radians);

// plan.json content, keys in the documented order.
nlohmann::ordered_json plan_to_json(const std::string& map_name, const Environment& environment,
                                    const PlannerOptions& options, const PlanResult& result);

// GeoJSON FeatureCollection with the CCR as one MultiPolygon feature.
nlohmann::ordered_json region_to_geojson(const MultiPolygon& region, const std::string& map_name,
                                         double theta_max_deg);

// Writes the four files into `dir` (created if missing), each atomically.
void write_plan_outputs(const std::filesystem::path& dir, const std::string& map_name,
                        const Environment& environment, const PlannerOptions& options,
                        const PlanResult& result);

}  // namespace surecover::io
