// Tool-centre-point (pivot) calibration: the robot touches one fixed point with the tool tip
// from several flange orientations. For every pose i (R_i, t_i) = T_base_flange_i:
//   R_i t_flange_tcp + t_i = pivot_base   ->   [R_i  -I] [t_flange_tcp; pivot_base] = -t_i
// stacked over the poses and solved by linear least squares (SVD), then refined by Ceres LM
// over the same residuals R_i t + t_i - p (optionally under a Cauchy loss against a bad touch;
// without a loss the LS solution is already the optimum and LM confirms it). The paper's M_t
// is this translation (no rotation between probe and flange).
// Rotations all about one axis a leave t + s a, p + s a undetermined: kDegenerate when the
// smallest singular value of the stacked matrix is below min_conditioning times the largest.
#pragma once

#include <string>
#include <vector>

#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"

namespace castbench::calibration {

struct TcpOptions {
  double min_conditioning = 1e-4;  // sigma_min / sigma_max of [R_i -I] below this: degenerate
  double cauchy_scale = 0;         // > 0: Cauchy loss with this scale (mm) in the refinement
  int max_iterations = 50;
  bool IsValid(std::string* why) const;
};

struct TcpCalibration {
  Vec3 t_flange_tcp = Vec3::Zero();  // tool tip in flange coordinates, mm
  Vec3 pivot_base = Vec3::Zero();    // the touched point in base coordinates, mm
  double rms = -1;                   // sqrt(mean |R_i t + t_i - p|^2), mm
  double conditioning = 0;           // sigma_min / sigma_max of the stacked system
  std::vector<double> residuals;     // |R_i t + t_i - p| per pose, mm
  Termination termination = Termination::kNotRun;
  std::string message;
};

// At least 3 poses; non-rigid or non-finite poses are kInvalidInput.
TcpCalibration CalibrateTcp(const std::vector<Isometry3>& T_base_flange,
                            const TcpOptions& options = {});

}  // namespace castbench::calibration
