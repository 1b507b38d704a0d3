// JSON field readers shared by the datasets' JSON formats (calibration sessions, inspection
// poses and calibrations): each throws FormatError naming the file and the field.
// Internal to castbench_datasets (nlohmann/json is a private dependency).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/core/types.h"

namespace castbench::datasets::json_fields {

using Json = nlohmann::ordered_json;

// The whole file parsed; FormatError if it cannot be opened or is not JSON.
Json ParseFile(const std::string& path);
// A finite number.
double Number(const Json& j, const std::string& path, const std::string& field);
// `j` itself, checked to be an array.
const Json& Array(const Json& j, const std::string& path, const std::string& field);
// 16 numbers, a 4x4 row-major rigid transform (|R^T R - I| <= 1e-6, det +1, last row 0 0 0 1).
Isometry3 Transform(const Json& j, const std::string& path, const std::string& field);
Json TransformJson(const Isometry3& T);

}  // namespace castbench::datasets::json_fields
