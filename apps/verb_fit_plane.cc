#include <iostream>
#include <memory>

#include "algorithms/core/timer.h"
#include "algorithms/plane/fitter.h"
#include "apps/cli.h"
#include "datasets/point_cloud.h"
#include "datasets/point_file.h"

namespace castbench::cli {

namespace {

struct FitPlaneArgs {
  std::string input, method = "least_squares";
  bool json = false;
  std::uint64_t seed = 0;
  double threshold = 0.1;
};

void RunFitPlane(const FitPlaneArgs& a) {
  const plane::Fitter& fitter = plane::Fitters().Get(a.method);  // unknown name: exit 2
  const auto pf = datasets::ReadPointCloud(a.input);
  plane::Options opt;
  opt.seed = a.seed;
  opt.ransac_threshold = a.threshold;
  std::string why;
  if (!opt.IsValid(&why)) throw UsageError(why);
  const Stopwatch watch;
  const plane::Result r = fitter.Fit(pf.points, opt);
  const double seconds = watch.Seconds();
  if (!IsUsable(r.summary.termination)) {
    throw UsageError(a.input + ": " + a.method + ": " +
                     std::string(ToString(r.summary.termination)) + ": " + r.summary.message);
  }
  if (a.json) {
    Json j;
    j["method"] = a.method;
    j["point"] = ToJson(r.plane.point);
    j["normal"] = ToJson(r.plane.normal);
    j["rms"] = r.summary.rms;
    j["points"] = pf.points.size();
    j["inliers"] = r.summary.inliers;
    j["termination"] = std::string(ToString(r.summary.termination));
    j["seconds"] = seconds;
    PrintJson(j);
    return;
  }
  const auto& p = r.plane.point;
  const auto& n = r.plane.normal;
  std::cout << "method:  " << a.method << "\npoint:   " << p.x() << ' ' << p.y() << ' ' << p.z()
            << "\nnormal:  " << n.x() << ' ' << n.y() << ' ' << n.z()
            << "\nrms:     " << r.summary.rms << "\ninliers: " << r.summary.inliers << " of "
            << pf.points.size() << "\nseconds: " << seconds << "\n";
}

}  // namespace

void AddFitPlaneVerb(CLI::App& app) {
  auto a = std::make_shared<FitPlaneArgs>();
  auto* cmd = app.add_subcommand("fit-plane", "Fit a plane to a point file");
  cmd->add_option("--input", a->input, "Point file (.xyz .txt .csv .ds)")->required();
  cmd->add_option("--method", a->method, "Plane method (castbench list)")
      ->default_val("least_squares");
  cmd->add_option("--seed", a->seed, "Seed for randomised methods")->default_val(0);
  cmd->add_option("--threshold", a->threshold, "ransac inlier distance (mm)")->default_val(0.1);
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->callback([a] { RunFitPlane(*a); });
}

}  // namespace castbench::cli
