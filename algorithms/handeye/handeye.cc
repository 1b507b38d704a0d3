#include "algorithms/handeye/handeye.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "algorithms/handeye/circle_grid.h"
#include "algorithms/handeye/methods.h"

namespace castbench::handeye {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
}  // namespace

bool Options::IsValid(std::string* why) const {
  auto bad = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!std::isfinite(pixel_sigma) || pixel_sigma <= 0) return bad("pixel_sigma must be > 0");
  if (!std::isfinite(robot_sigma_mm) || robot_sigma_mm < 0) {
    return bad("robot_sigma_mm must be >= 0");
  }
  if (!std::isfinite(robot_sigma_deg) || robot_sigma_deg < 0) {
    return bad("robot_sigma_deg must be >= 0");
  }
  if ((robot_sigma_mm == 0) != (robot_sigma_deg == 0)) {
    return bad("robot sigmas must be both zero or both positive");
  }
  if (max_iterations < 1) return bad("max_iterations must be >= 1");
  if (intrinsics) {
    for (double v : intrinsics->p) {
      if (!std::isfinite(v)) return bad("intrinsics are not finite");
    }
    if (intrinsics->fx() <= 0 || intrinsics->fy() <= 0) {
      return bad("intrinsics need fx, fy > 0");
    }
  }
  return true;
}

Mat3 NearestRotation(const Mat3& M) {
  Eigen::JacobiSVD<Mat3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 D = Mat3::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

double AngleDeg(const Mat3& R) {
  const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  // acos is ill-conditioned near 0: use atan2 of |vee(R - R^T)| / 2 and c.
  const Vec3 w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * w.norm(), c) / kDeg;
}

double RotationErrorDeg(const Isometry3& a, const Isometry3& b) {
  return AngleDeg(a.linear().transpose() * b.linear());
}

double TranslationErrorMm(const Isometry3& a, const Isometry3& b) {
  return (a.translation() - b.translation()).norm();
}

bool IsRigid(const Isometry3& T, double tol) {
  const Eigen::Matrix4d& M = T.matrix();
  if (!M.allFinite()) return false;
  if (std::abs(M(3, 0)) > tol || std::abs(M(3, 1)) > tol || std::abs(M(3, 2)) > tol ||
      std::abs(M(3, 3) - 1) > tol) {
    return false;
  }
  const Mat3 R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() > tol) return false;
  return R.determinant() > 0;
}

std::vector<Motion> Motions(const std::vector<Isometry3>& T_base_flange,
                            const std::vector<Isometry3>& T_camera_target) {
  std::vector<Motion> m;
  const std::size_t n = std::min(T_base_flange.size(), T_camera_target.size());
  m.reserve(n * (n - 1) / 2);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      Motion mo;
      mo.A = T_base_flange[j].inverse(Eigen::Isometry) * T_base_flange[i];
      mo.B = T_camera_target[j] * T_camera_target[i].inverse(Eigen::Isometry);
      m.push_back(mo);
    }
  }
  return m;
}

Termination CheckPosePairs(const std::vector<Isometry3>& T_base_flange,
                           const std::vector<Isometry3>& T_camera_target, std::string* why) {
  auto fail = [&](Termination t, const std::string& m) {
    if (why) *why = m;
    return t;
  };
  if (T_base_flange.size() != T_camera_target.size()) {
    return fail(Termination::kInvalidInput, "counts of flange poses and target poses differ");
  }
  for (std::size_t i = 0; i < T_base_flange.size(); ++i) {
    if (!IsRigid(T_base_flange[i], 1e-5)) {
      return fail(Termination::kInvalidInput,
                  "view " + std::to_string(i) + ": T_base_flange is not a finite rigid transform");
    }
    if (!IsRigid(T_camera_target[i], 1e-5)) {
      return fail(Termination::kInvalidInput, "view " + std::to_string(i) +
                                                  ": T_camera_target is not a finite rigid "
                                                  "transform");
    }
  }
  if (T_base_flange.size() < 3) {
    return fail(Termination::kDegenerate, "hand-eye calibration needs at least 3 views (got " +
                                              std::to_string(T_base_flange.size()) + ")");
  }
  // Rotation axes of the flange motions relative to the first view, weighted by sin(angle):
  // the scatter matrix of parallel axes has rank one.
  Mat3 S = Mat3::Zero();
  double max_angle = 0;
  for (std::size_t i = 0; i < T_base_flange.size(); ++i) {
    for (std::size_t j = i + 1; j < T_base_flange.size(); ++j) {
      const Mat3 R = T_base_flange[j].linear().transpose() * T_base_flange[i].linear();
      const Eigen::AngleAxisd aa(R);
      max_angle = std::max(max_angle, aa.angle());
      if (aa.angle() < 0.5 * kDeg) continue;
      const Vec3 w = aa.axis() * std::sin(std::min(aa.angle(), kPi / 2));
      S += w * w.transpose();
    }
  }
  if (max_angle < 0.5 * kDeg) {
    return fail(Termination::kDegenerate,
                "degenerate motions: no flange rotation of more than 0.5 degree between views");
  }
  Eigen::SelfAdjointEigenSolver<Mat3> es(S);
  const Vec3 ev = es.eigenvalues();  // ascending
  // Second largest against largest: axes spread by less than ~0.5 degree.
  if (ev(1) <= std::pow(std::sin(0.5 * kDeg), 2) * ev(2)) {
    return fail(Termination::kDegenerate,
                "degenerate motions: all flange rotations are about parallel axes");
  }
  return Termination::kConverged;
}

void MotionResiduals(const std::vector<Isometry3>& T_base_flange,
                     const std::vector<Isometry3>& T_camera_target, const Isometry3& X,
                     double* rms_deg, double* rms_mm) {
  double sr = 0, st = 0;
  std::size_t n = 0;
  for (const Motion& m : Motions(T_base_flange, T_camera_target)) {
    const Isometry3 L = m.A * X, R = X * m.B;
    sr += std::pow(RotationErrorDeg(L, R), 2);
    st += (L.translation() - R.translation()).squaredNorm();
    ++n;
  }
  *rms_deg = n ? std::sqrt(sr / double(n)) : 0;
  *rms_mm = n ? std::sqrt(st / double(n)) : 0;
}

Isometry3 AverageBaseTarget(const std::vector<Isometry3>& T_base_flange,
                            const std::vector<Isometry3>& T_camera_target, const Isometry3& X) {
  Mat3 S = Mat3::Zero();
  Vec3 t = Vec3::Zero();
  for (std::size_t i = 0; i < T_base_flange.size(); ++i) {
    const Isometry3 Z = T_base_flange[i] * X * T_camera_target[i];
    S += Z.linear();
    t += Z.translation();
  }
  Isometry3 Z = Isometry3::Identity();
  Z.linear() = NearestRotation(S);
  Z.translation() = t / double(std::max<std::size_t>(1, T_base_flange.size()));
  return Z;
}

double ReprojectionRms(const Input& input, const calibration::Intrinsics& K, const Isometry3& X,
                       const Isometry3& Z, const std::vector<Isometry3>* T_base_flange) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < input.views.size(); ++i) {
    const View& v = input.views[i];
    if (v.image.size() != input.model.size()) continue;
    const Isometry3& F = T_base_flange ? (*T_base_flange)[i] : v.T_base_flange;
    const Isometry3 T_ct = (F * X).inverse(Eigen::Isometry) * Z;
    for (std::size_t k = 0; k < input.model.size(); ++k) {
      Vec3 Xc = T_ct * input.model[k];
      if (input.circle_radius > 0) {  // the ellipse's centre (circle_grid.h)
        const Vec3 r1 = T_ct.linear().col(0), r2 = T_ct.linear().col(1);
        Xc = EllipseCentreRay(Xc, r1, r2, input.circle_radius);
      }
      s += (calibration::Project(K, Xc) - v.image[k]).squaredNorm();
      ++n;
    }
  }
  return n ? std::sqrt(s / double(n)) : -1;
}

Vec3 SolveTranslationAXXB(const std::vector<Motion>& motions, const Mat3& R_X) {
  Mat3 AtA = Mat3::Zero();
  Vec3 Atb = Vec3::Zero();
  for (const Motion& m : motions) {
    const Mat3 C = m.A.linear() - Mat3::Identity();
    const Vec3 d = R_X * m.B.translation() - m.A.translation();
    AtA += C.transpose() * C;
    Atb += C.transpose() * d;
  }
  return AtA.ldlt().solve(Atb);
}

Result PairSolver::Solve(const Input& input, const Options& options) const {
  const auto start = std::chrono::steady_clock::now();
  Result r;
  auto finish = [&](Termination t, const std::string& msg) {
    r.summary.termination = t;
    r.summary.message = msg;
    if (!IsUsable(t)) {
      r.T_flange_camera = Isometry3::Identity();
      r.T_base_target = Isometry3::Identity();
    }
    r.summary.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  std::string why;
  if (!options.IsValid(&why)) return finish(Termination::kInvalidInput, why);
  std::vector<Isometry3> F, C;
  const Termination tp = PosePairs(input, options, &F, &C, &r.intrinsics, &why);
  if (!IsUsable(tp)) return finish(tp, why);
  const Termination tc = CheckPosePairs(F, C, &why);
  if (!IsUsable(tc)) return finish(tc, why);

  Isometry3 X = Isometry3::Identity(), Z = Isometry3::Identity();
  bool has_z = false;
  if (!SolvePairs(F, C, &X, &Z, &has_z, &why)) return finish(Termination::kFailed, why);
  if (!has_z) Z = AverageBaseTarget(F, C, X);
  if (!X.matrix().allFinite() || !Z.matrix().allFinite() || !IsRigid(X, 1e-6) ||
      !IsRigid(Z, 1e-6)) {
    return finish(Termination::kFailed, "the solution is not a finite rigid transform");
  }
  r.T_flange_camera = X;
  r.T_base_target = Z;
  r.summary.motions = int(has_z ? F.size() : F.size() * (F.size() - 1) / 2);
  r.summary.iterations = 0;
  MotionResiduals(F, C, X, &r.summary.residual_deg, &r.summary.residual_mm);
  if (r.intrinsics) r.summary.rms_px = ReprojectionRms(input, *r.intrinsics, X, Z);
  return finish(Termination::kConverged, "closed form");
}

}  // namespace castbench::handeye
