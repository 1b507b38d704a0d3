#include "datasets/calibration_session.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "datasets/format_error.h"
#include "datasets/json_fields.h"

namespace castbench::datasets {

namespace {

using Json = nlohmann::ordered_json;
using json_fields::Array;
using json_fields::Number;
using json_fields::ParseFile;
using json_fields::Transform;
using json_fields::TransformJson;

// All whitespace-separated numbers of a text file, with the line of each.
std::vector<double> ReadNumbers(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FormatError(path, 0, "cannot open file");
  std::vector<double> v;
  std::string line;
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream ls(line);
    std::string tok;
    while (ls >> tok) {
      errno = 0;
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(x))
        throw FormatError(path, n, "expected a finite number, found '" + tok + "'");
      v.push_back(x);
    }
  }
  return v;
}

Points2 ReadZhangPoints(const std::string& path) {
  const std::vector<double> v = ReadNumbers(path);
  if (v.size() % 2 != 0)
    throw FormatError(
        path, 0, "odd count of numbers (" + std::to_string(v.size()) + "): expected x y pairs");
  Points2 p;
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) p.emplace_back(v[i], v[i + 1]);
  return p;
}

}  // namespace

CalibrationSession ReadCalibrationSession(const std::string& path) {
  const Json j = ParseFile(path);
  if (!j.is_object()) throw FormatError(path, 0, "expected a JSON object");
  CalibrationSession s;
  if (j.contains("image_size")) {
    const Json& sz = Array(j["image_size"], path, "image_size");
    if (sz.size() != 2) throw FormatError(path, 0, "image_size: expected [width, height]");
    for (int k = 0; k < 2; ++k) {
      const double v = Number(sz[k], path, "image_size[" + std::to_string(k) + "]");
      if (v != std::floor(v) || v < 1 || v > 1e6)
        throw FormatError(path, 0, "image_size: expected two positive integers");
      (k == 0 ? s.width : s.height) = static_cast<int>(v);
    }
  }
  if (j.contains("circle_diameter")) {
    s.circle_diameter = Number(j["circle_diameter"], path, "circle_diameter");
    if (!(s.circle_diameter > 0 && s.circle_diameter < 1e6))
      throw FormatError(path, 0, "circle_diameter: expected a positive number of mm");
  }
  if (!j.contains("model")) throw FormatError(path, 0, "missing field \"model\"");
  const Json& model = Array(j["model"], path, "model");
  for (std::size_t i = 0; i < model.size(); ++i) {
    const std::string f = "model[" + std::to_string(i) + "]";
    const Json& m = Array(model[i], path, f);
    if (m.size() != 2 && m.size() != 3) throw FormatError(path, 0, f + ": expected [X, Y, Z]");
    s.model.emplace_back(Number(m[0], path, f + "[0]"), Number(m[1], path, f + "[1]"),
                         m.size() == 3 ? Number(m[2], path, f + "[2]") : 0.0);
  }
  if (s.model.size() < 4)
    throw FormatError(path, 0,
                      "model: " + std::to_string(s.model.size()) + " points (at least 4 needed)");
  if (!j.contains("views")) throw FormatError(path, 0, "missing field \"views\"");
  const Json& views = Array(j["views"], path, "views");
  if (views.size() < 3)
    throw FormatError(path, 0,
                      "views: " + std::to_string(views.size()) + " views (at least 3 needed)");
  for (std::size_t v = 0; v < views.size(); ++v) {
    const std::string f = "views[" + std::to_string(v) + "]";
    const Json& jv = views[v];
    if (!jv.is_object()) throw FormatError(path, 0, f + ": expected an object");
    CalibrationView view;
    if (jv.contains("T_base_flange"))
      view.T_base_flange = Transform(jv["T_base_flange"], path, f + ".T_base_flange");
    if (jv.contains("T_camera_target"))
      view.T_camera_target = Transform(jv["T_camera_target"], path, f + ".T_camera_target");
    if (jv.contains("image")) {
      const Json& im = Array(jv["image"], path, f + ".image");
      for (std::size_t i = 0; i < im.size(); ++i) {
        const std::string g = f + ".image[" + std::to_string(i) + "]";
        const Json& uv = Array(im[i], path, g);
        if (uv.size() != 2) throw FormatError(path, 0, g + ": expected [u, v]");
        view.image.emplace_back(Number(uv[0], path, g + "[0]"), Number(uv[1], path, g + "[1]"));
      }
      if (view.image.size() < 4)
        throw FormatError(
            path, 0,
            f + ".image: " + std::to_string(view.image.size()) + " points (at least 4 needed)");
      if (view.image.size() != s.model.size())
        throw FormatError(path, 0,
                          f + ".image: " + std::to_string(view.image.size()) + " points for " +
                              std::to_string(s.model.size()) +
                              " model points (one per model point, same order)");
    }
    if (view.image.empty() && !view.T_camera_target)
      throw FormatError(path, 0, f + ": neither \"image\" nor \"T_camera_target\"");
    s.views.push_back(std::move(view));
  }
  return s;
}

std::string CalibrationSessionJson(const CalibrationSession& s) {
  Json j;
  if (s.width > 0 && s.height > 0) j["image_size"] = {s.width, s.height};
  if (s.circle_diameter > 0) j["circle_diameter"] = s.circle_diameter;
  Json model = Json::array();
  for (const auto& X : s.model) model.push_back({X.x(), X.y(), X.z()});
  j["model"] = model;
  Json views = Json::array();
  for (const auto& v : s.views) {
    Json jv = Json::object();
    if (v.T_base_flange) jv["T_base_flange"] = TransformJson(*v.T_base_flange);
    if (v.T_camera_target) jv["T_camera_target"] = TransformJson(*v.T_camera_target);
    if (!v.image.empty()) {
      Json im = Json::array();
      for (const auto& uv : v.image) im.push_back({uv.x(), uv.y()});
      jv["image"] = im;
    }
    views.push_back(jv);
  }
  j["views"] = views;
  return j.dump(1) + "\n";
}

void WriteCalibrationSession(const CalibrationSession& s, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw FormatError(path, 0, "cannot open file for writing");
  out << CalibrationSessionJson(s);
  if (!out) throw FormatError(path, 0, "write failed");
}

CalibrationSession ReadZhangFolder(const std::string& dir) {
  namespace fs = std::filesystem;
  const std::string model_path = (fs::path(dir) / "Model.txt").string();
  if (!fs::is_regular_file(model_path))
    throw FormatError(dir, 0, "not a Zhang folder: no Model.txt");
  CalibrationSession s;
  for (const auto& xy : ReadZhangPoints(model_path)) s.model.emplace_back(xy.x(), xy.y(), 0.0);
  if (s.model.size() < 4)
    throw FormatError(model_path, 0,
                      std::to_string(s.model.size()) + " model points (at least 4 needed)");
  for (int k = 1;; ++k) {
    const std::string p = (fs::path(dir) / ("data" + std::to_string(k) + ".txt")).string();
    if (!fs::is_regular_file(p)) break;
    CalibrationView v;
    v.image = ReadZhangPoints(p);
    if (v.image.size() != s.model.size())
      throw FormatError(p, 0,
                        std::to_string(v.image.size()) + " image points for " +
                            std::to_string(s.model.size()) + " model points in Model.txt");
    s.views.push_back(std::move(v));
  }
  if (s.views.size() < 3)
    throw FormatError(
        dir, 0,
        std::to_string(s.views.size()) + " views (data1.txt ... dataN.txt; at least 3 needed)");
  return s;
}

std::vector<Isometry3> ReadFlangePoses(const std::string& path) {
  const Json j = ParseFile(path);
  if (!j.is_object()) throw FormatError(path, 0, "expected a JSON object");
  if (!j.contains("views")) throw FormatError(path, 0, "missing field \"views\"");
  const Json& views = Array(j["views"], path, "views");
  std::vector<Isometry3> poses;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const std::string f = "views[" + std::to_string(v) + "]";
    if (!views[v].is_object() || !views[v].contains("T_base_flange"))
      throw FormatError(path, 0, f + ": expected an object with \"T_base_flange\"");
    poses.push_back(Transform(views[v]["T_base_flange"], path, f + ".T_base_flange"));
  }
  if (poses.size() < 3)
    throw FormatError(path, 0,
                      "views: " + std::to_string(poses.size()) + " poses (at least 3 needed)");
  return poses;
}

CalibrationSession ReadCalibrationInput(const std::string& path) {
  if (std::filesystem::is_directory(path)) return ReadZhangFolder(path);
  return ReadCalibrationSession(path);
}

}  // namespace castbench::datasets
