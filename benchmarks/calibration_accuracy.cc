#include "benchmarks/calibration_accuracy.h"

#include <cmath>
#include <iostream>
#include <sstream>

#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/core/rng.h"
#include "algorithms/handeye/handeye.h"
#include "generators/calibration_session.h"

namespace castbench::bench {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

void IntrinsicsErrors(const calibration::Intrinsics& est, const calibration::Intrinsics& truth,
                      Record* rec) {
  rec->metrics["fx_err"] = est.fx() - truth.fx();
  rec->metrics["fy_err"] = est.fy() - truth.fy();
  rec->metrics["cx_err"] = est.cx() - truth.cx();
  rec->metrics["cy_err"] = est.cy() - truth.cy();
  rec->metrics["k1_err"] = est.p[calibration::kK1] - truth.p[calibration::kK1];
  rec->metrics["k2_err"] = est.p[calibration::kK2] - truth.p[calibration::kK2];
}

}  // namespace

std::vector<Record> RunCalibrationSuite(const CalibrationSuiteOptions& o, std::ostream* progress) {
  std::vector<std::string> methods = o.methods;
  if (methods.empty()) methods = handeye::Solvers().Names();
  for (const auto& m : methods) handeye::Solvers().Get(m);  // unknown names fail first
  std::vector<Record> recs;
  for (const auto& t : o.targets)
    if (t != "chessboard" && t != "circles")
      throw std::invalid_argument("calibration targets: chessboard or circles, found '" + t + "'");
  long long cases = 0;
  for (const auto& target : o.targets)
    for (int views : o.views) {
      for (double px : o.pixel_sigmas) {
        for (double robot : o.robot_sigmas) {
          std::ostringstream name;
          name << "calibration/v" << views << "_px" << px << "_r" << robot
               << (target == "circles" ? "_circles" : "");
          const std::string dataset = name.str();
          for (int inst = 0; inst < o.sessions; ++inst) {
            const long long case_index = cases++;
            if (!o.shard.Take(case_index)) continue;
            generators::CalibrationSessionSpec spec;
            spec.views = views;
            if (target == "circles") spec.target = generators::CalibrationTarget::kCircleGrid;
            spec.pixel_sigma = px;
            spec.repeatability_mm = robot;
            spec.repeatability_deg = robot * kRobotDegPerMm;
            spec.accuracy_mm = o.accuracy_mm;
            spec.accuracy_deg = o.accuracy_mm * 0.1;  // the generator's default ratio
            const std::uint64_t sseed = DeriveSeed(o.seed, dataset, std::uint64_t(inst));
            const generators::CalibrationSessionData s =
                generators::GenerateCalibrationSession(spec, sseed);
            const calibration::Intrinsics& Kt = spec.intrinsics;
            auto base_record = [&](const std::string& family, const std::string& method) {
              Record rec;
              rec.family = family;
              rec.method = method;
              rec.dataset = dataset;
              rec.seed = o.seed;
              rec.instance = inst;
              rec.case_index = case_index;
              rec.labels["target"] = target;
              rec.metrics["views"] = views;
              rec.metrics["pixel_sigma"] = px;
              rec.metrics["robot_sigma_mm"] = robot;
              rec.metrics["accuracy_mm"] = o.accuracy_mm;
              return rec;
            };
            // The camera baseline: Zhang (ours) and cv::calibrateCamera on the same corners.
            const calibration::CameraProblem cp = generators::CameraProblemOf(s);
            calibration::CameraOptions co;
            co.covariance = false;
            calibration::CameraCalibration zhang;
            for (const char* cm : {"zhang", "opencv_calibrate_camera"}) {
              const calibration::CameraCalibration c =
                  calibration::CameraCalibrators().Get(cm).Calibrate(cp, Kt.model, co);
              Record rec = base_record("camera", cm);
              rec.termination = std::string(ToString(c.termination));
              rec.seconds = c.seconds;
              if (IsUsable(c.termination)) {
                IntrinsicsErrors(c.intrinsics, Kt, &rec);
                rec.metrics["rms_px"] = c.rms_px;
              } else {
                rec.labels["message"] = c.message;
              }
              if (std::string(cm) == "zhang") zhang = c;
              recs.push_back(rec);
            }
            // The session as the hand-eye methods see it: corners, reported flange poses, and
            // the PnP pose pairs from Zhang's intrinsics (computed once for every method).
            handeye::Input in = generators::HandEyeInputOf(s, static_cast<std::size_t>(views));
            if (IsUsable(zhang.termination))
              for (auto& v : in.views) {
                const auto p = calibration::SolvePlanarPnP(zhang.intrinsics, s.model, v.image);
                if (IsUsable(p.termination)) v.T_camera_target = p.T_camera_target;
              }
            handeye::Options ho;
            ho.pixel_sigma = px;
            // ml's prior on each reported flange pose: the repeatability and, where the robot
            // has one, its absolute-accuracy error, both as independent per pose (the
            // accuracy field is smooth, so this overstates how much the poses' errors differ).
            ho.robot_sigma_mm = std::hypot(robot, spec.accuracy_mm);
            ho.robot_sigma_deg = std::hypot(robot * kRobotDegPerMm, spec.accuracy_deg);
            ho.model = Kt.model;
            if (IsUsable(zhang.termination)) ho.intrinsics = zhang.intrinsics;
            // The session's bound: ml's covariance (run even when ml is not among the methods).
            double crb_rot = std::nan(""), crb_t = std::nan(""), crb_fx = std::nan(""),
                   crb_cx = std::nan("");
            handeye::Result ml;
            bool have_ml = false;
            auto take_bound = [&](const handeye::Result& r) {
              if (!r.has_covariance) return;
              crb_rot = std::sqrt(r.covariance.topLeftCorner<3, 3>().trace()) * kRadToDeg;
              crb_t = std::sqrt(r.covariance.bottomRightCorner<3, 3>().trace());
              crb_fx = std::sqrt(r.covariance_intrinsics(calibration::kFx, calibration::kFx));
              crb_cx = std::sqrt(r.covariance_intrinsics(calibration::kCx, calibration::kCx));
            };
            {
              ml = handeye::Solvers().Get("ml").Solve(in, ho);
              have_ml = true;
              take_bound(ml);
            }
            for (const auto& m : methods) {
              const handeye::Result r =
                  (m == "ml" && have_ml) ? ml : handeye::Solvers().Get(m).Solve(in, ho);
              Record rec = base_record("handeye", m);
              rec.termination = std::string(ToString(r.summary.termination));
              rec.seconds = r.summary.seconds;
              rec.metrics["crb_rot_deg"] = crb_rot;
              rec.metrics["crb_trans_mm"] = crb_t;
              rec.metrics["crb_fx"] = crb_fx;
              rec.metrics["crb_cx"] = crb_cx;
              if (IsUsable(r.summary.termination)) {
                rec.metrics["rot_err_deg"] =
                    handeye::RotationErrorDeg(r.T_flange_camera, spec.T_flange_camera);
                rec.metrics["trans_err_mm"] =
                    handeye::TranslationErrorMm(r.T_flange_camera, spec.T_flange_camera);
                rec.metrics["z_rot_err_deg"] =
                    handeye::RotationErrorDeg(r.T_base_target, s.T_base_target);
                rec.metrics["z_trans_err_mm"] =
                    handeye::TranslationErrorMm(r.T_base_target, s.T_base_target);
                rec.metrics["rms_px"] = r.summary.rms_px;
                rec.metrics["residual_deg"] = r.summary.residual_deg;
                rec.metrics["residual_mm"] = r.summary.residual_mm;
                if (r.intrinsics) IntrinsicsErrors(*r.intrinsics, Kt, &rec);
              } else {
                for (const char* k :
                     {"rot_err_deg", "trans_err_mm", "z_rot_err_deg", "z_trans_err_mm"}) {
                  rec.metrics[k] = std::nan("");
                }
                rec.labels["message"] = r.summary.message;
              }
              recs.push_back(rec);
            }
          }
          if (progress) *progress << dataset << ": " << o.sessions << " sessions\n";
        }
      }
    }
  SetCases(&recs, cases);
  return recs;
}

}  // namespace castbench::bench
