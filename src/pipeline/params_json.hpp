// Params as the report's "parameters" object (param_table.hpp's keys, nested by stage).
#pragma once

#include "sharplines/params.hpp"

#include <nlohmann/json.hpp>

namespace sharplines::detail {

nlohmann::ordered_json params_to_json(const Params& params);

}  // namespace sharplines::detail
