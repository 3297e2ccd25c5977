#pragma once
/// \file dmp_json.h
/// DMP models as JSON: formulation, gains, kernels, weights, tau, dt, y0, g, DoF names and the
/// optional orientation block. Numbers are written in their shortest round-trip form, so a saved
/// and reloaded model rolls out bit-identically.

#include <nlohmann/json.hpp>
#include <string>

#include "furrow/planner/dmp.h"

namespace furrow::io {

nlohmann::json dmp_to_json(const dmp::DmpParams& params);
/// Throws furrow::Error naming `source` (a file name), the field and the bad value.
dmp::DmpParams dmp_from_json(const nlohmann::json& json, const std::string& source);

/// Writes the model atomically.
void save_dmp(const std::string& path, const dmp::DmpParams& params);
/// Reads and validates a model file; errors name the file, field and value.
dmp::DmpParams load_dmp(const std::string& path);

}  // namespace furrow::io
