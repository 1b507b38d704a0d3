// castbench calibrate camera --input F [--model zhang|brown] [--method M] --json
//   F: a session JSON or a folder in Zhang's format. Prints K (3 rows), distortion (zhang:
//   k1 k2; brown: k1 k2 p1 p2 k3), rms_px, per-view T_camera_target (16 numbers, row-major)
//   and the intrinsics' standard deviations from the Jacobian.
// castbench calibrate tcp --input F --json
//   F: {"views": [{"T_base_flange": [16]}]}. Prints t_flange_tcp, pivot_base, rms.
#include <iostream>
#include <memory>

#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/calibration/tcp.h"
#include "apps/cli.h"
#include "datasets/calibration_session.h"
#include "datasets/format_error.h"

namespace castbench::cli {

namespace {

struct CameraArgs {
  std::string input, model = "zhang", method = calibration::kDefaultCameraMethod;
  double pixel_sigma = -1;
  bool json = false;
};

struct TcpArgs {
  std::string input;
  bool json = false;
};

Json TransformJson(const Isometry3& T) {
  Json a = Json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) a.push_back(T.matrix()(r, c));
  }
  return a;
}

// Failures that are the input's fault exit 2, the others 1.
[[noreturn]] void Fail(Termination t, const std::string& what) {
  const std::string msg = what + ": " + std::string(ToString(t));
  if (t == Termination::kFailed) throw std::runtime_error(msg);
  throw UsageError(msg);
}

void RunCamera(const CameraArgs& a) {
  calibration::DistortionModel model;
  if (!calibration::ParseDistortionModel(a.model, &model))
    throw UsageError("--model expects zhang or brown, found '" + a.model + "'");
  const auto& calibrator = calibration::CameraCalibrators().Get(a.method);
  const datasets::CalibrationSession s = datasets::ReadCalibrationInput(a.input);
  calibration::CameraProblem p;
  p.model = s.model;
  p.width = s.width;
  p.height = s.height;
  for (std::size_t v = 0; v < s.views.size(); ++v) {
    if (s.views[v].image.empty())
      throw datasets::FormatError(
          a.input, 0,
          "views[" + std::to_string(v) + "]: no \"image\" points (camera calibration needs them)");
    p.views.push_back(s.views[v].image);
  }
  calibration::CameraOptions opt;
  opt.pixel_sigma = a.pixel_sigma;
  const calibration::CameraCalibration c = calibrator.Calibrate(p, model, opt);
  if (!IsUsable(c.termination)) Fail(c.termination, a.input + ": " + a.method + ": " + c.message);
  const auto& q = c.intrinsics.p;
  using namespace calibration;
  Json dist = model == DistortionModel::kZhang ? Json{q[kK1], q[kK2]}
                                               : Json{q[kK1], q[kK2], q[kP1], q[kP2], q[kK3]};
  const Eigen::Matrix3d K = c.intrinsics.K();
  if (a.json) {
    Json j;
    j["method"] = a.method;
    j["model"] = a.model;
    j["K"] = Json::array();
    for (int r = 0; r < 3; ++r) j["K"].push_back({K(r, 0), K(r, 1), K(r, 2)});
    j["distortion"] = dist;
    j["rms_px"] = c.rms_px;
    j["termination"] = std::string(ToString(c.termination));
    j["iterations"] = c.iterations;
    j["seconds"] = c.seconds;
    if (c.has_covariance) {
      static const char* names[kIntrinsicsSize] = {"fx", "fy", "skew", "cx", "cy",
                                                   "k1", "k2", "p1",   "p2", "k3"};
      Json sd = Json::object();
      for (int k = 0; k < kIntrinsicsSize; ++k) {
        if (IsFree(model, k) && c.stddev[k] > 0) sd[names[k]] = c.stddev[k];
      }
      j["stddev"] = sd;
    }
    j["T_camera_target"] = Json::array();
    for (const auto& T : c.T_camera_target) j["T_camera_target"].push_back(TransformJson(T));
    j["view_rms_px"] = c.view_rms_px;
    if (!c.message.empty()) j["message"] = c.message;
    PrintJson(j);
  } else {
    std::cout << "method:     " << a.method << " (model " << a.model << ")\nK:          " << K(0, 0)
              << " " << K(0, 1) << " " << K(0, 2) << "\n            " << K(1, 0) << " " << K(1, 1)
              << " " << K(1, 2) << "\n            0 0 1\ndistortion: " << dist.dump()
              << "\nrms_px:     " << c.rms_px << "\nviews:      " << c.T_camera_target.size()
              << "\n";
    if (!c.message.empty()) std::cout << "note:       " << c.message << "\n";
  }
}

void RunTcp(const TcpArgs& a) {
  const std::vector<Isometry3> poses = datasets::ReadFlangePoses(a.input);
  const calibration::TcpCalibration t = calibration::CalibrateTcp(poses);
  if (!IsUsable(t.termination)) Fail(t.termination, a.input + ": tcp: " + t.message);
  if (a.json) {
    PrintJson({{"t_flange_tcp", ToJson(t.t_flange_tcp)},
               {"pivot_base", ToJson(t.pivot_base)},
               {"rms", t.rms},
               {"residuals", t.residuals},
               {"conditioning", t.conditioning},
               {"poses", poses.size()},
               {"termination", std::string(ToString(t.termination))}});
  } else {
    std::cout << "t_flange_tcp: " << t.t_flange_tcp.transpose()
              << "\npivot_base:   " << t.pivot_base.transpose() << "\nrms:          " << t.rms
              << " mm\n";
  }
}

}  // namespace

void AddCalibrateCameraVerbs(CLI::App& app) {
  CLI::App& cal = CalibrateVerb(app);
  {
    auto a = std::make_shared<CameraArgs>();
    auto* cmd = cal.add_subcommand("camera", "Camera intrinsics from views of a planar target");
    cmd->add_option("--input", a->input, "Session JSON, or a folder in Zhang's format")->required();
    cmd->add_option("--model", a->model,
                    "Distortion model: zhang (skew, k1 k2) or brown "
                    "(k1 k2 p1 p2 k3)")
        ->default_val("zhang");
    cmd->add_option("--method", a->method, "Camera calibrator (castbench list)")
        ->default_val(calibration::kDefaultCameraMethod);
    cmd->add_option("--pixel-sigma", a->pixel_sigma,
                    "Known pixel noise for the standard deviations (default: from residuals)");
    cmd->add_flag("--json", a->json, "Print one JSON object");
    cmd->callback([a] { RunCamera(*a); });
  }
  {
    auto a = std::make_shared<TcpArgs>();
    auto* cmd = cal.add_subcommand("tcp", "Tool-centre point from flange poses touching a point");
    cmd->add_option("--input", a->input, "JSON {\"views\": [{\"T_base_flange\": [16]}]}")
        ->required();
    cmd->add_flag("--json", a->json, "Print one JSON object");
    cmd->callback([a] { RunTcp(*a); });
  }
}

}  // namespace castbench::cli
