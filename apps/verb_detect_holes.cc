// castbench detect-holes --input F [--filter M] [--method M] [--json]: every hole in a scanned
// cloud (PLY, PCD, XYZ/TXT/CSV), with centre, axis and diameter. --method names the boundary
// method (the stage the methods differ most in); the defaults are the best methods.
#include <cmath>
#include <iostream>
#include <memory>

#include "algorithms/core/timer.h"
#include "algorithms/holes/holes.h"
#include "apps/cli.h"
#include "apps/holes_json.h"
#include "datasets/point_cloud.h"

namespace castbench::cli {

namespace {

struct DetectHolesArgs {
  std::string input, method = holes::Options{}.boundary, filter = "grid_radius", viewpoint,
                     normals = holes::Options{}.normals;
  std::string pipeline = "castbench", rim_bias = "auto";
  double alpha = 1.0;
  int threads = 0;
  bool json = false, no_bias = false, measured_bias = false;
};

void RunDetectHoles(const DetectHolesArgs& a) {
  holes::Options opt;
  opt.boundary = a.method;
  opt.filter = a.filter;
  opt.normals = a.normals;
  opt.threads = a.threads;
  opt.boundary_options.alpha = a.alpha;
  opt.correct_bias = !a.no_bias;
  const auto mode = holes::ParseRimBiasMode(a.measured_bias ? "measured" : a.rim_bias);
  if (!mode)
    throw UsageError("--rim-bias: unknown mode '" + a.rim_bias +
                     "' (auto, calibrated or measured)");
  opt.rim_bias = *mode;
  if (!a.viewpoint.empty()) opt.viewpoint = ParseVec3(a.viewpoint, "--viewpoint");
  std::string why;
  if (!opt.IsValid(&why)) throw UsageError(why);
  const holes::Pipeline& pipeline = holes::Pipelines().Get(a.pipeline);
  boundary::Detectors().Get(a.method);  // unknown names: exit 2 before reading
  filter::Filters().Get(a.filter);
  normals::Estimators().Get(a.normals);
  const Stopwatch watch;
  const datasets::PointCloud cloud = datasets::ReadPointCloud(a.input);
  const double read_seconds = watch.Seconds();
  if (cloud.points.empty()) throw UsageError(a.input + ": no finite points");
  if (cloud.dims != 3) throw UsageError(a.input + ": 3D points expected, found 2 columns");
  const holes::Result r = pipeline.Detect(cloud.points, opt);
  const double seconds = watch.Seconds();
  if (!IsUsable(r.summary.termination)) {
    throw UsageError(a.input + ": " + std::string(ToString(r.summary.termination)) + ": " +
                     r.summary.message);
  }
  if (a.json) {
    Json j;
    j["pipeline"] = a.pipeline;
    j["method"] = a.method;
    j["filter"] = a.filter;
    j["normals"] = a.normals;
    j["holes"] = HolesJson(r.holes);
    j["boundary_points"] = r.summary.boundary_points;
    j["points"] = cloud.points.size();
    j["kept_points"] = r.summary.kept_points;
    j["spacing"] = r.summary.spacing;
    j["noise"] = r.summary.noise;
    j["coarse_points"] = r.summary.coarse_points;
    j["coarse_passes"] = r.summary.coarse_passes;
    if (r.holes.empty()) j["reason"] = r.summary.message;
    if (!r.summary.warning.empty()) j["warning"] = r.summary.warning;
    j["rims"] = r.summary.rims;
    auto finite = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
    j["rim_bias"] = {{"mode", holes::ToString(opt.rim_bias)},
                     {"holes_measured", r.summary.rim_bias_holes},
                     {"departure", finite(r.summary.rim_bias_departure)},
                     {"se", finite(r.summary.rim_bias_se)},
                     {"weight", r.summary.rim_bias_weight}};
    j["rejected"] = {{"small", r.summary.rejected_small},
                     {"not_circular", r.summary.rejected_fit},
                     {"open", r.summary.rejected_open},
                     {"without_material", r.summary.rejected_material}};
    j["seconds"] = seconds;
    j["stage_seconds"] = {{"read", read_seconds},
                          {"filter", r.summary.seconds_filter},
                          {"normals", r.summary.seconds_normals},
                          {"boundary", r.summary.seconds_boundary},
                          {"holes", r.summary.seconds_holes}};
    PrintJson(j);
    return;
  }
  std::cout << "holes: " << r.holes.size() << "  boundary points: " << r.summary.boundary_points
            << " of " << cloud.points.size() << "  seconds: " << seconds << "\n";
  if (r.holes.empty())
    std::cout << "reason: " << r.summary.message << "\n";
  else if (!r.summary.warning.empty())
    std::cerr << "castbench: warning: " << r.summary.warning << "\n";
  for (const auto& h : r.holes)
    std::cout << "center " << h.center.transpose() << "  axis " << h.axis.transpose()
              << "  diameter " << h.diameter << "  " << holes::ToString(h.kind) << "  axis from "
              << h.axis_source << "\n";
}

}  // namespace

void AddDetectHolesVerb(CLI::App& app) {
  auto a = std::make_shared<DetectHolesArgs>();
  auto* cmd = app.add_subcommand("detect-holes", "Find the holes in a scanned point cloud");
  cmd->add_option("--input", a->input, "Point file (.ply .pcd .xyz .txt .csv)")->required();
  cmd->add_option("--pipeline", a->pipeline,
                  "Hole pipeline: castbench (ours) or pcl_peer (PCL alone; ignores --method, "
                  "--filter)")
      ->default_val("castbench");
  cmd->add_option("--method", a->method, "Boundary method (castbench list)")
      ->default_val(holes::Options{}.boundary);
  cmd->add_option("--filter", a->filter, "Filter method (castbench list)")
      ->default_val("grid_radius");
  cmd->add_option("--normals", a->normals, "Normals method (castbench list)")
      ->default_val(holes::Options{}.normals);
  cmd->add_option("--alpha", a->alpha, "Rolling-circle radius, mm")->default_val(1.0);
  cmd->add_option("--viewpoint", a->viewpoint, "Camera position x,y,z (orients the axes)");
  cmd->add_option("--threads", a->threads, "Threads (0: all cores)")->default_val(0);
  cmd->add_flag("--no-bias-correction", a->no_bias, "Report the plain rim fit diameter");
  auto* rim_bias = cmd->add_option(
      "--rim-bias", a->rim_bias,
      "Rim bias correction: auto (the calibrated f(h) x spacing unless virtual holes cut into "
      "the holes' own face samples measure the cloud's sampling to depart from it), calibrated "
      "or measured");
  rim_bias->default_val("auto");
  cmd->add_flag("--measured-bias", a->measured_bias, "Same as --rim-bias measured")
      ->excludes(rim_bias);
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->callback([a] { RunDetectHoles(*a); });
}

}  // namespace castbench::cli
