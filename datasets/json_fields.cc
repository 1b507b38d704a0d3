#include "datasets/json_fields.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "datasets/format_error.h"

namespace castbench::datasets::json_fields {

Json ParseFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  try {
    return Json::parse(ss.str());
  } catch (const Json::exception& e) {
    // parse_error, and out_of_range for a number beyond double ("1e5240093039": found by
    // fuzz_inspect_poses; it ended the process).
    throw FormatError(path, 0, std::string("not valid JSON: ") + e.what());
  }
}

double Number(const Json& j, const std::string& path, const std::string& field) {
  if (!j.is_number()) throw FormatError(path, 0, field + ": expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw FormatError(path, 0, field + ": not finite");
  return v;
}

const Json& Array(const Json& j, const std::string& path, const std::string& field) {
  if (!j.is_array()) throw FormatError(path, 0, field + ": expected an array");
  return j;
}

Isometry3 Transform(const Json& j, const std::string& path, const std::string& field) {
  Array(j, path, field);
  if (j.size() != 16)
    throw FormatError(
        path, 0,
        field + ": expected 16 numbers (4x4 row-major), found " + std::to_string(j.size()));
  Eigen::Matrix4d M;
  for (int k = 0; k < 16; ++k) {
    M(k / 4, k % 4) = Number(j[k], path, field + "[" + std::to_string(k) + "]");
  }
  if ((M.row(3).transpose() - Eigen::Vector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    throw FormatError(path, 0, field + ": last row is not 0 0 0 1");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const double orth = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-6)
    throw FormatError(path, 0,
                      field + ": not rigid (|R^T R - I| = " + std::to_string(orth) + " > 1e-6)");
  const double det = R.determinant();
  if (std::abs(det - 1) > 1e-6)
    throw FormatError(
        path, 0, field + ": not a rotation (det R = " + std::to_string(det) + ", expected +1)");
  Isometry3 T = Isometry3::Identity();
  T.linear() = R;
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

Json TransformJson(const Isometry3& T) {
  Json a = Json::array();
  const Eigen::Matrix4d M = T.matrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) a.push_back(M(r, c));
  }
  return a;
}

}  // namespace castbench::datasets::json_fields
