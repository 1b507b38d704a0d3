#include <iostream>
#include <memory>

#include "algorithms/circle/fit3d.h"
#include "algorithms/circle/fitter.h"
#include "algorithms/core/timer.h"
#include "apps/cli.h"
#include "datasets/point_cloud.h"
#include "datasets/point_file.h"

namespace castbench::cli {

namespace {

struct FitCircleArgs {
  std::string input, method = "geometric";
  bool json = false;
  std::uint64_t seed = 0;
  double threshold = 0.1;
  int max_iterations = 100;
};

void RunFitCircle(const FitCircleArgs& a) {
  const circle::Fitter& fitter = circle::Fitters().Get(a.method);  // unknown name: exit 2
  const auto pf = datasets::ReadPointCloud(a.input);
  circle::Options opt;
  opt.seed = a.seed;
  opt.ransac_threshold = a.threshold;
  opt.max_iterations = a.max_iterations;
  std::string why;
  if (!opt.IsValid(&why)) throw UsageError(why);
  const bool planar = pf.dims == 2;
  const Stopwatch watch;
  circle::Result3 r;
  if (planar) {
    Points2 pts;
    for (const auto& p : pf.points) pts.emplace_back(p.x(), p.y());
    const circle::Result r2 = fitter.Fit(pts, opt);
    r.summary = r2.summary;
    r.circle.center = Vec3(r2.circle.center.x(), r2.circle.center.y(), 0);
    r.circle.radius = r2.circle.radius;
  } else {
    r = circle::Fit3D(a.method, pf.points, opt);
  }
  const double seconds = watch.Seconds();
  if (!IsUsable(r.summary.termination)) {
    throw UsageError(a.input + ": " + a.method + ": " +
                     std::string(ToString(r.summary.termination)) + ": " + r.summary.message);
  }
  const Vec3& c = r.circle.center;
  if (a.json) {
    Json j;
    j["method"] = a.method;
    j["dims"] = pf.dims;
    j["center"] = planar ? Json::array({c.x(), c.y()}) : ToJson(c);
    j["radius"] = r.circle.radius;
    if (!planar) j["normal"] = ToJson(r.circle.normal);
    j["rms"] = r.summary.rms;
    j["points"] = pf.points.size();
    j["inliers"] = r.summary.inliers;
    j["iterations"] = r.summary.iterations;
    j["termination"] = std::string(ToString(r.summary.termination));
    j["seconds"] = seconds;
    if (!r.summary.message.empty()) j["message"] = r.summary.message;
    PrintJson(j);
    return;
  }
  std::cout << "method:  " << a.method << "\ncenter:  " << c.x() << ' ' << c.y();
  if (!planar) std::cout << ' ' << c.z();
  std::cout << "\nradius:  " << r.circle.radius;
  if (!planar) {
    const Vec3& n = r.circle.normal;
    std::cout << "\nnormal:  " << n.x() << ' ' << n.y() << ' ' << n.z();
  }
  std::cout << "\nrms:     " << r.summary.rms << "\ninliers: " << r.summary.inliers << " of "
            << pf.points.size() << "\nseconds: " << seconds << "\n";
}

}  // namespace

void AddFitCircleVerb(CLI::App& app) {
  auto a = std::make_shared<FitCircleArgs>();
  auto* cmd = app.add_subcommand(
      "fit-circle", "Fit a circle to 2D points, or to 3D points (plane, then circle in it)");
  cmd->add_option("--input", a->input, "Point file (.xyz .txt .csv .ds), 2 or 3 coordinates")
      ->required();
  cmd->add_option("--method", a->method, "Circle method (castbench list)")
      ->default_val("geometric");
  cmd->add_option("--seed", a->seed, "Seed for randomised methods")->default_val(0);
  cmd->add_option("--threshold", a->threshold, "ransac inlier distance (mm)")->default_val(0.1);
  cmd->add_option("--max-iterations", a->max_iterations, "geometric: iteration limit")
      ->default_val(100);
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->callback([a] { RunFitCircle(*a); });
}

}  // namespace castbench::cli
