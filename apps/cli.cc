#include "apps/cli.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

namespace castbench::cli {

void PrintJson(const Json& j) { std::cout << j.dump(2) << std::endl; }

Json ToJson(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json Matrix16(const Isometry3& T) {
  Json a = Json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) a.push_back(T.matrix()(r, c));
  }
  return a;
}

void ParseRobotSigma(const std::string& text, double* mm, double* deg) {
  std::stringstream ss(text);
  std::string part;
  std::vector<double> v;
  while (std::getline(ss, part, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != part.size() || !std::isfinite(x) || x < 0) {
      throw UsageError("--robot-sigma expects MM,DEG with non-negative numbers, found '" + text +
                       "'");
    }
    v.push_back(x);
  }
  if (v.size() != 2) throw UsageError("--robot-sigma expects MM,DEG, found '" + text + "'");
  if ((v[0] == 0) != (v[1] == 0)) {
    throw UsageError("--robot-sigma: both zero (exact robot) or both positive, found '" + text +
                     "'");
  }
  *mm = v[0];
  *deg = v[1];
}

Vec3 ParseVec3(const std::string& text, const std::string& flag) {
  std::vector<double> vals;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(part, &used);
      if (used != part.size() || !std::isfinite(v)) throw std::invalid_argument("bad");
      vals.push_back(v);
    } catch (const std::exception&) {
      throw UsageError(flag + " expects x,y,z with finite numbers, found '" + text + "'");
    }
  }
  if (vals.size() != 2 && vals.size() != 3) {
    throw UsageError(flag + " expects x,y,z (or x,y), found '" + text + "'");
  }
  return Vec3(vals[0], vals[1], vals.size() == 3 ? vals[2] : 0.0);
}

std::string SharedDataDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("CASTBENCH_DATA")) {
    if (fs::is_directory(env)) return env;
    throw UsageError(std::string("CASTBENCH_DATA=") + env + " is not a directory");
  }
  std::vector<fs::path> roots = {fs::current_path()};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) roots.push_back(exe.parent_path());
  for (fs::path p : roots) {
    for (int up = 0; up < 8 && !p.empty(); ++up) {
      for (const fs::path& c : {p / "shared" / "data", p.parent_path() / "shared" / "data"}) {
        if (fs::is_directory(c / "tsplib")) return c.string();
      }
      if (p == p.parent_path()) break;
      p = p.parent_path();
    }
  }
  throw UsageError("cannot find shared/data (set CASTBENCH_DATA to its path)");
}

CLI::App& CalibrateVerb(CLI::App& app) {
  try {
    return *app.get_subcommand("calibrate");
  } catch (const CLI::OptionNotFound&) {
  }
  CLI::App* c = app.add_subcommand("calibrate", "Camera intrinsics, hand-eye and tool-point calibration");
  c->require_subcommand(1);
  return *c;
}

}  // namespace castbench::cli
