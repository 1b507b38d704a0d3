// The hand-eye methods (one .cc each); see handeye.h for the conventions.
#pragma once

#include <string>
#include <vector>

#include "algorithms/handeye/handeye.h"

namespace castbench::handeye {

// Base of the closed forms: derives the pose pairs (PosePairs), checks them (CheckPosePairs),
// calls SolvePairs, and fills the rest: T_base_target by averaging for the AX = XB methods, the
// motion residuals, and the reprojection RMS when image points and intrinsics are at hand.
class PairSolver : public Solver {
 public:
  Result Solve(const Input& input, const Options& options) const final;
  // X = T_flange_camera; an AX = ZB method also sets *Z and *has_z. Returns false with *why on
  // a numerical failure (reported as kFailed).
  virtual bool SolvePairs(const std::vector<Isometry3>& T_base_flange,
                          const std::vector<Isometry3>& T_camera_target, Isometry3* X, Isometry3* Z,
                          bool* has_z, std::string* why) const = 0;
};

// Tsai & Lenz, "A new technique for fully autonomous and efficient 3D robotics hand/eye
// calibration", IEEE T-RA 5(3), 1989. Modified Rodrigues vectors P = 2 sin(theta/2) n of both
// motions: [P_A + P_B]x P' = P_B - P_A by least squares, P_X = 2 P' / sqrt(1 + |P'|^2); then
// (R_A - I) t_X = R_X t_B - t_A. Fails for a hand-eye rotation of 180 degrees (P' infinite).
class Tsai final : public PairSolver {
 public:
  bool SolvePairs(const std::vector<Isometry3>& T_base_flange,
                  const std::vector<Isometry3>& T_camera_target, Isometry3* X, Isometry3* Z,
                  bool* has_z, std::string* why) const override;
};

// Park & Martin, "Robot sensor calibration: solving AX = XB on the Euclidean group", IEEE
// T-RA 10(5), 1994. alpha = log R_A, beta = log R_B, M = sum beta alpha^T,
// R_X = (M^T M)^(-1/2) M^T; translation by least squares as Tsai.
class Park final : public PairSolver {
 public:
  bool SolvePairs(const std::vector<Isometry3>& T_base_flange,
                  const std::vector<Isometry3>& T_camera_target, Isometry3* X, Isometry3* Z,
                  bool* has_z, std::string* why) const override;
};

// Horaud & Dornaika, "Hand-eye calibration", IJRR 14(3), 1995, the linear two-step form:
// unit quaternions q_A q_X = q_X q_B, i.e. (L(q_A) - R(q_B)) q_X = 0, q_X the eigenvector of
// the smallest eigenvalue of sum (L - R)^T (L - R); translation by least squares.
class Horaud final : public PairSolver {
 public:
  bool SolvePairs(const std::vector<Isometry3>& T_base_flange,
                  const std::vector<Isometry3>& T_camera_target, Isometry3* X, Isometry3* Z,
                  bool* has_z, std::string* why) const override;
};

// Andreff, Horaud & Espiau, "On-line hand-eye calibration", 3DIM 1999: the linear Kronecker
// system [I (x) R_A - R_B^T (x) I, 0; -(t_B^T (x) I), R_A - I] [vec R_X; t_X] = [0; -t_A]
// (column-major vec) in one least-squares solve; R_X scaled to det 1 and orthonormalised,
// t_X the solve's own.
class Andreff final : public PairSolver {
 public:
  bool SolvePairs(const std::vector<Isometry3>& T_base_flange,
                  const std::vector<Isometry3>& T_camera_target, Isometry3* X, Isometry3* Z,
                  bool* has_z, std::string* why) const override;
};

// Daniilidis, "Hand-eye calibration using dual quaternions", IJRR 18(3), 1999: per motion the
// 6x8 block [a - b, [a + b]x, 0, 0; a' - b', [a' + b']x, a - b, [a + b]x] of the dual
// quaternions' vector parts; the 2-d null space of the stack, and the two unit-dual-quaternion
// constraints solved as his quadratic for the combination. Ours: translations are first
// divided by their RMS length (undone at the end), so that the dual-part rows (mm) do not
// swamp the rotation rows in the SVD: on Tabb DS1 (translations ~2 m) the unscaled solve, as
// OpenCV's, is 27 degrees off.
class Daniilidis final : public PairSolver {
 public:
  bool SolvePairs(const std::vector<Isometry3>& T_base_flange,
                  const std::vector<Isometry3>& T_camera_target, Isometry3* X, Isometry3* Z,
                  bool* has_z, std::string* why) const override;
};

// Shah, "Solving the robot-world/hand-eye calibration problem using the Kronecker product",
// ASME J. Mechanisms Robotics 5(3), 2013. R_A R_X R_B^T = R_Z: K = sum R_B (x) R_A has
// vec R_X and vec R_Z as its top right and left singular vectors; each scaled to det 1 and
// orthonormalised; then [R_A, -I] [t_X; t_Z] = R_Z t_B - t_A by least squares.
class Shah final : public PairSolver {
 public:
  bool SolvePairs(const std::vector<Isometry3>& T_base_flange,
                  const std::vector<Isometry3>& T_camera_target, Isometry3* X, Isometry3* Z,
                  bool* has_z, std::string* why) const override;
};

// Li, Wang & Wu, "Simultaneous robot-world and hand-eye calibration using dual-quaternions
// and Kronecker product", Int. J. Phys. Sci. 5(10), 2010, the Kronecker form: one linear
// least-squares solve for [vec R_X; vec R_Z; t_X; t_Z] from (I (x) R_A) vec R_X -
// (R_B^T (x) I) vec R_Z = 0 and R_A t_X - (t_B^T (x) I) vec R_Z - t_Z = -t_A; rotations
// scaled to det 1 and orthonormalised, translations the solve's own.
class Li final : public PairSolver {
 public:
  bool SolvePairs(const std::vector<Isometry3>& T_base_flange,
                  const std::vector<Isometry3>& T_camera_target, Isometry3* X, Isometry3* Z,
                  bool* has_z, std::string* why) const override;
};

}  // namespace castbench::handeye
