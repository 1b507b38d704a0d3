// castbench calibrate hand-eye --input F [--method M] [--pixel-sigma PX]
//   [--robot-sigma MM,DEG] [--model zhang|brown] --json
// F is a session JSON (datasets/calibration_session.h); views with image points or with
// T_camera_target (pose pairs, the closed forms only). Prints K, distortion, T_flange_camera,
// T_base_target, rms_px and method.
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/handeye/handeye.h"
#include "apps/cli.h"
#include "datasets/calibration_session.h"

namespace castbench::cli {

namespace {

struct HandEyeArgs {
  std::string input, method = handeye::kDefaultMethod, robot_sigma = "0.06,0.006", model = "brown";
  double pixel_sigma = 0.2;
  bool json = false;
};

void RunHandEye(const HandEyeArgs& a) {
  const handeye::Solver& solver = handeye::Solvers().Get(a.method);  // unknown -> exit 2
  handeye::Options o;
  if (!(std::isfinite(a.pixel_sigma) && a.pixel_sigma > 0)) {
    throw UsageError("--pixel-sigma must be a positive number of pixels");
  }
  o.pixel_sigma = a.pixel_sigma;
  ParseRobotSigma(a.robot_sigma, &o.robot_sigma_mm, &o.robot_sigma_deg);
  if (!calibration::ParseDistortionModel(a.model, &o.model)) {
    throw UsageError("--model must be zhang or brown, found '" + a.model + "'");
  }
  const datasets::CalibrationSession s = datasets::ReadCalibrationSession(a.input);
  handeye::Input in;
  in.width = s.width;
  in.height = s.height;
  in.model = s.model;
  in.circle_radius = s.circle_diameter / 2;
  bool all_images = true;
  for (std::size_t i = 0; i < s.views.size(); ++i) {
    const auto& v = s.views[i];
    if (!v.T_base_flange) {
      throw UsageError(a.input + ": views[" + std::to_string(i) +
                       "] has no T_base_flange (needed for hand-eye calibration)");
    }
    if (v.image.empty() && !v.T_camera_target) {
      throw UsageError(a.input + ": views[" + std::to_string(i) +
                       "] has neither image points nor T_camera_target");
    }
    all_images = all_images && !v.image.empty();
    handeye::View hv;
    hv.T_base_flange = *v.T_base_flange;
    hv.T_camera_target = v.T_camera_target;
    hv.image = v.image;
    in.views.push_back(hv);
  }
  if (solver.NeedsImages() && !all_images) {
    throw UsageError(a.input + ": method " + a.method +
                     " needs image points in every view; views with only T_camera_target "
                     "(pose pairs) suit the closed forms (--method park, shah, ...)");
  }
  const handeye::Result r = solver.Solve(in, o);
  const std::string term(ToString(r.summary.termination));
  if (!IsUsable(r.summary.termination)) {
    const std::string msg = a.input + ": " + a.method + ": " + term + ": " + r.summary.message;
    if (r.summary.termination == Termination::kFailed) throw std::runtime_error(msg);
    throw UsageError(msg);
  }
  Json j;
  j["method"] = a.method;
  if (r.intrinsics) {
    const Eigen::Matrix3d K = r.intrinsics->K();
    j["K"] = Json::array({Json::array({K(0, 0), K(0, 1), K(0, 2)}),
                          Json::array({K(1, 0), K(1, 1), K(1, 2)}),
                          Json::array({K(2, 0), K(2, 1), K(2, 2)})});
    const auto& p = r.intrinsics->p;
    j["distortion"] = Json::array({p[calibration::kK1], p[calibration::kK2], p[calibration::kP1],
                                   p[calibration::kP2], p[calibration::kK3]});
  } else {
    j["K"] = nullptr;
    j["distortion"] = nullptr;
  }
  j["T_flange_camera"] = Matrix16(r.T_flange_camera);
  j["T_base_target"] = Matrix16(r.T_base_target);
  j["rms_px"] = r.summary.rms_px >= 0 ? Json(r.summary.rms_px) : Json(nullptr);
  j["residual_deg"] = r.summary.residual_deg;
  j["residual_mm"] = r.summary.residual_mm;
  if (r.has_covariance) {
    // Standard deviations of T_flange_camera: rotation (deg, about the base axes of a left
    // perturbation) and translation (mm).
    Json sd = Json::array();
    for (int i = 0; i < 6; ++i) {
      sd.push_back(std::sqrt(r.covariance(i, i)) * (i < 3 ? 180.0 / 3.14159265358979323846 : 1));
    }
    j["stddev_T_flange_camera"] = sd;
    Json c = Json::array();
    for (int i = 0; i < 6; ++i) {
      for (int k = 0; k < 6; ++k) c.push_back(r.covariance(i, k));
    }
    j["covariance_T_flange_camera"] = c;
  }
  j["termination"] = term;
  j["iterations"] = r.summary.iterations;
  j["seconds"] = r.summary.seconds;
  j["views"] = in.views.size();
  if (a.json) {
    PrintJson(j);
  } else {
    std::cout << "method:          " << a.method << "\nT_flange_camera:\n"
              << r.T_flange_camera.matrix() << "\nT_base_target:\n"
              << r.T_base_target.matrix() << "\nrms_px:          " << r.summary.rms_px
              << "\nresidual:        " << r.summary.residual_deg << " deg, "
              << r.summary.residual_mm << " mm\ntermination:     " << term << "\n";
  }
}

}  // namespace

void AddCalibrateHandEyeVerb(CLI::App& app) {
  auto a = std::make_shared<HandEyeArgs>();
  auto* cmd = CalibrateVerb(app).add_subcommand(
      "hand-eye", "Eye-in-hand calibration: T_flange_camera and T_base_target");
  cmd->add_option("--input", a->input, "Session JSON")->required();
  cmd->add_option("--method", a->method, "Hand-eye method (castbench list)")
      ->default_val(handeye::kDefaultMethod);
  cmd->add_option("--pixel-sigma", a->pixel_sigma, "ml: corner noise (px)")->default_val(0.2);
  cmd->add_option("--robot-sigma", a->robot_sigma,
                  "ml: flange repeatability MM,DEG (0,0 = exact robot)")
      ->default_val("0.06,0.006");
  cmd->add_option("--model", a->model, "Distortion model: zhang | brown")->default_val("brown");
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->callback([a] { RunHandEye(*a); });
}

}  // namespace castbench::cli
