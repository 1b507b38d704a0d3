// castbench inspect --scans DIR --calibration F [--start x,y,z] [--standoff MM]
// [--robot-sigma MM,DEG] [--method M] [--out DIR] [--json]: the end-to-end chain
// (algorithms/inspect): register the scans, find the holes in each, merge them, take them to
// the robot base with their uncertainty, plan the probe's path and give one flange pose per
// hole. DIR holds the scans (camera coordinates) and poses.json; F the calibration
// (datasets/inspect_session.h).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "algorithms/core/timer.h"
#include "algorithms/inspect/inspect.h"
#include "apps/cli.h"
#include "datasets/format_error.h"
#include "datasets/inspect_session.h"
#include "datasets/point_cloud.h"
#include "reports/inspect_report.h"

namespace castbench::cli {

namespace {

struct InspectArgs {
  std::string scans, calibration, start, out, robot_sigma = "0.06,0.005";
  std::string method = inspect::Options{}.registration, pipeline = "castbench", tour = "auto",
              cylinders = inspect::Options{}.cylinders;
  double standoff = 0, robot_correlation = 0,
         registration_voxel = inspect::Options{}.registration_voxel;
  int threads = 0;
  bool json = false;
};

Json Covariance9(const Eigen::Matrix3d& C) {
  Json a = Json::array();
  for (int i = 0; i < 9; ++i) a.push_back(C(i / 3, i % 3));
  return a;
}

void RunInspect(const InspectArgs& a) {
  namespace fs = std::filesystem;
  inspect::Options opt;
  opt.registration = a.method;
  opt.holes_pipeline = a.pipeline;
  opt.tour = a.tour;
  opt.cylinders = a.cylinders == "none" ? std::string() : a.cylinders;
  opt.standoff = a.standoff;
  opt.threads = a.threads;
  opt.robot_correlation = a.robot_correlation;
  opt.registration_voxel = a.registration_voxel;
  ParseRobotSigma(a.robot_sigma, &opt.robot_sigma_mm, &opt.robot_sigma_deg);
  if (!a.start.empty()) opt.start = ParseVec3(a.start, "--start");
  std::string why;
  if (!opt.IsValid(&why)) throw UsageError(why);
  // Unknown method names: exit 2 before reading anything.
  registration::Registrars().Get(opt.registration);
  holes::Pipelines().Get(opt.holes_pipeline);
  tour::Solvers().Get(opt.tour);
  if (!opt.cylinders.empty()) segment::Segmenters().Get(opt.cylinders);
  if (!fs::is_directory(a.scans)) throw UsageError("--scans: '" + a.scans + "' is not a directory");
  const fs::path poses_path = fs::path(a.scans) / "poses.json";
  if (!fs::exists(poses_path))
    throw UsageError("--scans: " + poses_path.string() +
                     " is missing (the robot's flange pose "
                     "per scan: {\"scans\": [{\"file\": ..., \"T_base_flange\": [16]}]})");
  const Stopwatch watch;
  std::vector<datasets::InspectionPose> poses;
  datasets::InspectionCalibration cal;
  try {
    poses = datasets::ReadInspectionPoses(poses_path.string());
    cal = datasets::ReadInspectionCalibration(a.calibration);
  } catch (const datasets::FormatError& e) {
    throw UsageError(e.what());
  }
  std::vector<inspect::Scan> scans;
  std::vector<std::string> files;
  for (const auto& p : poses) {
    const fs::path f =
        fs::path(p.file).is_absolute() ? fs::path(p.file) : fs::path(a.scans) / p.file;
    if (!fs::is_regular_file(f))
      throw UsageError(poses_path.string() + ": scan file '" + f.string() + "' is missing");
    inspect::Scan s;
    s.name = p.file;
    s.T_base_flange = p.T_base_flange;
    const datasets::PointCloud cloud = datasets::ReadPointCloud(f.string());
    if (cloud.dims != 3) throw UsageError(f.string() + ": 3D points expected");
    if (cloud.points.empty()) throw UsageError(f.string() + ": no finite points");
    s.points = cloud.points;
    scans.push_back(std::move(s));
    files.push_back(p.file);
  }
  const double read_seconds = watch.Seconds();
  inspect::Calibration c;
  c.T_flange_camera = cal.T_flange_camera;
  c.t_flange_tcp = cal.t_flange_tcp;
  c.covariance = cal.covariance;
  const inspect::Result r = inspect::Inspect(scans, c, opt);
  if (!IsUsable(r.summary.termination)) {
    const std::string m =
        "inspect: " + std::string(ToString(r.summary.termination)) + ": " + r.summary.message;
    if (r.summary.termination == Termination::kFailed) throw std::runtime_error(m);
    throw UsageError(m);
  }
  const double seconds = watch.Seconds();
  if (!a.out.empty()) {
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec || !fs::is_directory(a.out))
      throw UsageError("--out: cannot create directory '" + a.out + "'");
    std::ofstream md(fs::path(a.out) / "inspect.md");
    md << reports::InspectMarkdown(r, files, "plan.svg");
    std::ofstream svg(fs::path(a.out) / "plan.svg");
    svg << reports::PlanSvg(r);
    if (!md || !svg) throw std::runtime_error("cannot write the report in " + a.out);
  }
  if (a.json) {
    Json holes = Json::array();
    for (const auto& h : r.holes) {
      Json o;
      o["center"] = ToJson(h.center);
      o["axis"] = ToJson(h.axis);
      o["diameter"] = h.diameter;
      o["kind"] = holes::ToString(h.kind);
      o["depth"] = h.depth >= 0 ? Json(h.depth) : Json(nullptr);
      o["covariance"] = Covariance9(h.covariance);
      o["covariance_parts"] = {{"recognition", Covariance9(h.covariance_recognition)},
                               {"robot", Covariance9(h.covariance_robot)},
                               {"hand_eye", Covariance9(h.covariance_hand_eye)}};
      o["axis_sd_deg"] = h.axis_sd_deg;
      o["views"] = h.views;
      holes.push_back(o);
    }
    Json cyl = Json::array();
    for (const auto& cy : r.cylinders) {
      cyl.push_back({{"point", ToJson(cy.point)},
                     {"axis", ToJson(cy.axis)},
                     {"radius", cy.radius},
                     {"kind", cy.inner ? "inner" : "outer"},
                     {"points", cy.points},
                     {"rms", cy.rms},
                     {"arc_deg", cy.arc_deg},
                     {"views", cy.views},
                     {"covariance", Covariance9(cy.covariance)},
                     {"covariance_parts",
                      {{"recognition", Covariance9(cy.covariance_recognition)},
                       {"robot", Covariance9(cy.covariance_robot)},
                       {"hand_eye", Covariance9(cy.covariance_hand_eye)}}},
                     {"axis_sd_deg", cy.axis_sd_deg},
                     {"radius_sd", cy.radius_sd}});
    }
    Json reg = Json::array();
    for (std::size_t i = 0; i < r.registration.size(); ++i) {
      const auto& s = r.registration[i];
      reg.push_back({{"file", files[i]},
                     {"T_base_camera", Matrix16(s.T_base_camera)},
                     {"T_base_camera_prior", Matrix16(s.T_base_camera_prior)},
                     {"rms", s.rms >= 0 ? Json(s.rms) : Json(nullptr)},
                     {"iterations", s.iterations},
                     {"holes", s.holes}});
    }
    Json plan_poses = Json::array();
    for (const auto& p : r.plan.poses) {
      plan_poses.push_back({{"feature", p.feature},
                            {"T_base_flange", Matrix16(p.T_base_flange)},
                            {"tool_point", ToJson(p.tool_point)}});
    }
    Json j;
    j["features"] = {{"holes", holes}, {"cylinders", cyl}};
    j["registration"] = reg;
    j["registration_method"] = opt.registration;
    j["registration_termination"] = r.summary.registration_termination;
    j["plan"] = {
        {"method", r.plan.method},
        {"order", r.plan.order},
        {"length", r.plan.length},
        {"optimal", r.plan.optimal},
        {"lower_bound", r.plan.lower_bound >= 0 ? Json(r.plan.lower_bound) : Json(nullptr)},
        {"start", ToJson(r.plan.start)},
        {"standoff", opt.standoff},
        {"poses", plan_poses}};
    j["t_flange_tcp"] = c.t_flange_tcp ? ToJson(*c.t_flange_tcp) : Json(nullptr);
    j["detections"] = r.summary.detections;
    if (!r.summary.message.empty()) j["message"] = r.summary.message;
    j["seconds"] = seconds;
    j["stage_seconds"] = {{"read", read_seconds},
                          {"registration", r.summary.seconds_registration},
                          {"holes", r.summary.seconds_holes},
                          {"cylinders", r.summary.seconds_cylinders},
                          {"plan", r.summary.seconds_plan}};
    PrintJson(j);
    return;
  }
  std::cout << reports::InspectMarkdown(r, files, "");
}

}  // namespace

void AddInspectVerb(CLI::App& app) {
  auto a = std::make_shared<InspectArgs>();
  auto* cmd = app.add_subcommand(
      "inspect",
      "End to end: register the scans, find and merge the holes, base frame, plan the probe");
  cmd->add_option("--scans", a->scans,
                  "Folder of scan_NNN.ply/.pcd (camera coordinates) and "
                  "poses.json")
      ->required();
  cmd->add_option("--calibration", a->calibration,
                  "Calibration JSON: T_flange_camera [16], optional t_flange_tcp [3] and "
                  "covariance_T_flange_camera [36] (calibrate hand-eye --json output)")
      ->required();
  cmd->add_option("--start", a->start, "Start point x,y,z (default: the first pose's tool point)");
  cmd->add_option("--standoff", a->standoff, "Tool point above each hole along its axis, mm")
      ->default_val(0);
  cmd->add_option("--robot-sigma", a->robot_sigma,
                  "Flange pose error per axis MM,DEG (default: the paper's robot, 0.06 mm)")
      ->default_val("0.06,0.005");
  cmd->add_option("--robot-correlation", a->robot_correlation,
                  "Correlation of the pose errors between scans, 0 (repeatability) to 1 "
                  "(absolute accuracy of nearby poses)")
      ->default_val(0);
  cmd->add_option("--registration-voxel", a->registration_voxel,
                  "Voxel leaf (mm) of the points the registration sees; 0: 2 x the spacing, "
                  "negative: every point")
      ->default_val(inspect::Options{}.registration_voxel);
  cmd->add_option("--method", a->method, "Registration method (castbench list)")
      ->default_val(inspect::Options{}.registration);
  cmd->add_option("--pipeline", a->pipeline, "Hole pipeline: castbench or pcl_peer")
      ->default_val("castbench");
  cmd->add_option("--cylinders", a->cylinders,
                  "Segmentation method for the cylinders of the splice, or none")
      ->default_val(inspect::Options{}.cylinders);
  cmd->add_option("--tour", a->tour, "Tour method for the plan (castbench list)")
      ->default_val("auto");
  cmd->add_option("--out", a->out, "Also write DIR/inspect.md and DIR/plan.svg");
  cmd->add_option("--threads", a->threads, "Threads (0: all cores)")->default_val(0);
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->callback([a] { RunInspect(*a); });
}

}  // namespace castbench::cli
