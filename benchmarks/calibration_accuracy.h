// Accuracy runs of the hand-eye family (suite `calibration`): every registered hand-eye method
// on generated eye-in-hand sessions (generators/calibration_session.h: chessboard 11 x 8,
// brown camera, azimuth-stratified views), over views x pixel noise x robot repeatability.
// Each session is generated once and every method runs on the same data: the closed forms on
// the session's pose pairs (Zhang intrinsics by the camera family's CalibrateCamera, then PnP
// per view), ml on the corners. One record per (method, cell, session); two camera rows
// (`zhang`, `opencv_calibrate_camera`) per session give the intrinsics baseline.
//
// Metrics (degrees, mm, pixels):
//   rot_err_deg, trans_err_mm     error of T_flange_camera against the truth
//   z_rot_err_deg, z_trans_err_mm error of T_base_target
//   fx_err, fy_err, cx_err, cy_err, k1_err, k2_err   intrinsics minus truth (methods that
//                                 estimate or use intrinsics)
//   rms_px, residual_deg, residual_mm   the method's summary
//   crb_rot_deg, crb_trans_mm     Cramer-Rao bound of the session (ml's covariance of
//                                 T_flange_camera at its optimum, (J^T J)^-1 of the whitened
//                                 problem): sqrt(trace) of the rotation (deg) and translation
//                                 (mm) blocks, i.e. the bound on the RMS of the error norms.
//   crb_fx, crb_cx                the bound's standard deviations of fx and cx
// The robot noise axis is the repeatability: per-axis sigma repeat_mm on the translation and
// repeat_mm * (0.005 / 0.06) degrees on the rotation (the paper's 0.06 mm robot, the
// generator's default ratio); ml is told these sigmas. The absolute-accuracy error (a smooth
// systematic error that no per-pose prior models) is a separate option, 0 by default.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "benchmarks/records.h"

namespace castbench::bench {

struct CalibrationSuiteOptions {
  std::vector<std::string> methods;  // empty: every registered hand-eye method
  std::vector<int> views = {5, 15, 40};
  std::vector<double> pixel_sigmas = {0.05, 0.2, 1.0};
  std::vector<double> robot_sigmas = {0, 0.06, 0.3};  // repeatability, mm
  // "chessboard" (corners) and "circles" (a circle grid: the centres of the imaged ellipses,
  // off the projected circle centres by the perspective; datasets named ..._circles).
  std::vector<std::string> targets = {"chessboard"};
  double accuracy_mm = 0;                             // absolute-accuracy error, mm (RMS)
  int sessions = 2;                                   // per cell (the issue: >= 100)
  std::uint64_t seed = 1;
  Shard shard;  // cases: the sessions (views, pixel sigma, robot sigma, session)
};

// Degrees of flange rotation noise per mm of translation noise (0.005 deg at 0.06 mm).
inline constexpr double kRobotDegPerMm = 0.005 / 0.06;

std::vector<Record> RunCalibrationSuite(const CalibrationSuiteOptions& options,
                                        std::ostream* progress);

}  // namespace castbench::bench
