#include <iostream>
#include <memory>

#include "algorithms/core/timer.h"
#include "algorithms/cylinder/fitter.h"
#include "apps/cli.h"
#include "datasets/point_cloud.h"
#include "datasets/point_file.h"

namespace castbench::cli {

namespace {

struct FitCylinderArgs {
  std::string input, method = cylinder::kDefaultMethod;
  bool json = false;
  std::uint64_t seed = 0;
  double threshold = 0.25;
  int normals_k = 16;
};

void RunFitCylinder(const FitCylinderArgs& a) {
  const auto& fitter = cylinder::Fitters().Get(a.method);  // UnknownNameError -> exit 2
  const auto pf = datasets::ReadPointCloud(a.input);
  cylinder::Options opt;
  opt.seed = a.seed;
  opt.inlier_threshold = a.threshold;
  opt.normals_k = a.normals_k;
  std::string why;
  if (!opt.IsValid(&why)) throw UsageError(why);
  Stopwatch watch;
  const cylinder::Result r = fitter.Fit(pf.points, nullptr, opt);
  const double seconds = watch.Seconds();
  const bool usable = IsUsable(r.summary.termination);
  const std::string term(ToString(r.summary.termination));
  if (a.json) {
    Json j;
    j["method"] = a.method;
    j["point"] = usable ? ToJson(r.cylinder.point) : Json(nullptr);
    j["axis"] = usable ? ToJson(r.cylinder.axis) : Json(nullptr);
    j["radius"] = usable ? Json(r.cylinder.radius) : Json(nullptr);
    j["rms"] = usable ? Json(r.summary.rms) : Json(nullptr);
    j["termination"] = term;
    j["seconds"] = seconds;
    j["points"] = pf.points.size();
    j["inliers"] = usable ? Json(r.summary.inliers) : Json(nullptr);
    j["iterations"] = r.summary.iterations;
    if (!r.summary.message.empty()) j["message"] = r.summary.message;
    PrintJson(j);
  } else if (usable) {
    const auto& c = r.cylinder;
    std::cout << "method:      " << a.method << "\npoint:       " << c.point.x() << ", "
              << c.point.y() << ", " << c.point.z() << "\naxis:        " << c.axis.x() << ", "
              << c.axis.y() << ", " << c.axis.z() << "\nradius:      " << c.radius
              << "\nrms:         " << r.summary.rms << "\ninliers:     " << r.summary.inliers
              << " of " << pf.points.size() << "\ntermination: " << term
              << "\nseconds:     " << seconds << "\n";
  }
  // A fit that gives no cylinder is bad input for that method (degenerate, invalid) or an
  // internal failure: the contract's exit codes, with the reason on stderr.
  if (!usable) {
    const std::string msg = a.input + ": " + a.method + ": " + term + ": " + r.summary.message;
    if (r.summary.termination == Termination::kFailed) throw std::runtime_error(msg);
    throw UsageError(msg);
  }
}

}  // namespace

void AddFitCylinderVerb(CLI::App& app) {
  auto a = std::make_shared<FitCylinderArgs>();
  auto* cmd = app.add_subcommand("fit-cylinder", "Fit a cylinder to the points of one surface");
  cmd->add_option("--input", a->input, "Point file (.xyz .txt .csv, NIST .ds)")->required();
  cmd->add_option("--method", a->method, "Cylinder method (castbench list)")
      ->default_val(cylinder::kDefaultMethod);
  cmd->add_option("--seed", a->seed, "Seed for randomised steps")->default_val(0);
  cmd->add_option("--threshold", a->threshold, "RANSAC inlier band half-width (mm)")
      ->default_val(0.25);
  cmd->add_option("--normals-k", a->normals_k, "Neighbours for PCA normals")->default_val(16);
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->callback([a] { RunFitCylinder(*a); });
}

}  // namespace castbench::cli
