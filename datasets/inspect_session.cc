#include "datasets/inspect_session.h"

#include <fstream>

#include "datasets/format_error.h"
#include "datasets/json_fields.h"

namespace castbench::datasets {

using json_fields::Array;
using json_fields::Json;
using json_fields::Number;
using json_fields::Transform;
using json_fields::TransformJson;

std::vector<InspectionPose> ReadInspectionPoses(const std::string& path) {
  const Json j = json_fields::ParseFile(path);
  if (!j.is_object() || !j.contains("scans"))
    throw FormatError(path, 0, "expected an object with a \"scans\" array");
  const Json& scans = Array(j["scans"], path, "scans");
  if (scans.empty()) throw FormatError(path, 0, "scans: empty (at least one scan expected)");
  std::vector<InspectionPose> out;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const std::string f = "scans[" + std::to_string(i) + "]";
    const Json& s = scans[i];
    if (!s.is_object()) throw FormatError(path, 0, f + ": expected an object");
    if (!s.contains("file") || !s["file"].is_string() || s["file"].get<std::string>().empty())
      throw FormatError(path, 0, f + ".file: expected a file name");
    if (!s.contains("T_base_flange")) throw FormatError(path, 0, f + ".T_base_flange: missing");
    InspectionPose p;
    p.file = s["file"].get<std::string>();
    p.T_base_flange = Transform(s["T_base_flange"], path, f + ".T_base_flange");
    out.push_back(p);
  }
  return out;
}

void WriteInspectionPoses(const std::vector<InspectionPose>& poses, const std::string& path) {
  Json scans = Json::array();
  for (const auto& p : poses)
    scans.push_back({{"file", p.file}, {"T_base_flange", TransformJson(p.T_base_flange)}});
  std::ofstream out(path);
  out << Json{{"scans", scans}}.dump(2) << "\n";
  if (!out) throw FormatError(path, 0, "cannot write file");
}

InspectionCalibration ReadInspectionCalibration(const std::string& path) {
  const Json j = json_fields::ParseFile(path);
  if (!j.is_object()) throw FormatError(path, 0, "expected a JSON object");
  if (!j.contains("T_flange_camera") || j["T_flange_camera"].is_null())
    throw FormatError(path, 0,
                      "T_flange_camera: missing (the hand-eye transform, 16 numbers; "
                      "`castbench calibrate hand-eye --json` prints it)");
  InspectionCalibration c;
  c.T_flange_camera = Transform(j["T_flange_camera"], path, "T_flange_camera");
  if (j.contains("t_flange_tcp") && !j["t_flange_tcp"].is_null()) {
    const Json& t = Array(j["t_flange_tcp"], path, "t_flange_tcp");
    if (t.size() != 3)
      throw FormatError(path, 0,
                        "t_flange_tcp: expected 3 numbers, found " + std::to_string(t.size()));
    c.t_flange_tcp =
        Vec3(Number(t[0], path, "t_flange_tcp[0]"), Number(t[1], path, "t_flange_tcp[1]"),
             Number(t[2], path, "t_flange_tcp[2]"));
  }
  if (j.contains("covariance_T_flange_camera") && !j["covariance_T_flange_camera"].is_null()) {
    const Json& a = Array(j["covariance_T_flange_camera"], path, "covariance_T_flange_camera");
    if (a.size() != 36)
      throw FormatError(path, 0,
                        "covariance_T_flange_camera: expected 36 numbers (6x6), found " +
                            std::to_string(a.size()));
    Eigen::Matrix<double, 6, 6> C;
    for (int k = 0; k < 36; ++k)
      C(k / 6, k % 6) = Number(a[k], path, "covariance_T_flange_camera[" + std::to_string(k) + "]");
    if ((C - C.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1 + C.cwiseAbs().maxCoeff()))
      throw FormatError(path, 0, "covariance_T_flange_camera: not symmetric");
    for (int i = 0; i < 6; ++i)
      if (C(i, i) < 0) throw FormatError(path, 0, "covariance_T_flange_camera: negative variance");
    c.covariance = C;
  }
  return c;
}

void WriteInspectionCalibration(const InspectionCalibration& c, const std::string& path) {
  Json j;
  j["T_flange_camera"] = TransformJson(c.T_flange_camera);
  if (c.t_flange_tcp)
    j["t_flange_tcp"] =
        Json::array({c.t_flange_tcp->x(), c.t_flange_tcp->y(), c.t_flange_tcp->z()});
  if (c.covariance) {
    Json a = Json::array();
    for (int k = 0; k < 36; ++k) a.push_back((*c.covariance)(k / 6, k % 6));
    j["covariance_T_flange_camera"] = a;
  }
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw FormatError(path, 0, "cannot write file");
}

}  // namespace castbench::datasets
