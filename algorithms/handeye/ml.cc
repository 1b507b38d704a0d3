#include "algorithms/handeye/ml.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <chrono>
#include <cmath>

#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/handeye/circle_grid.h"
#include "algorithms/handeye/methods.h"

namespace castbench::handeye {

namespace {

constexpr double kPi = 3.14159265358979323846;

// One corner of one view. Parameters: intrinsics[10], q_fc[4] (Eigen x y z w), t_fc[3],
// q_bt[4], t_bt[3] and, with a robot prior, the flange correction (w, u)[6].
// A circle grid's point (circle_radius > 0) is the centre of its imaged ellipse
// (circle_grid.h).
struct CornerError {
  CornerError(const Vec3& P, const Vec2& uv, const Isometry3& F, double inv_sigma,
              double circle_radius = 0)
      : P_(P), uv_(uv), inv_sigma_(inv_sigma), rho_(circle_radius) {
    const Eigen::Matrix3d Rt = F.linear().transpose();
    for (int i = 0; i < 9; ++i) RT_[i] = Rt(i / 3, i % 3);  // row-major R^T
    for (int i = 0; i < 3; ++i) t_[i] = F.translation()(i);
  }

  template <typename T>
  bool Compute(const T* intr, const T* q_fc, const T* t_fc, const T* q_bt, const T* t_bt,
               const T* corr, T* residual) const {
    using Q = Eigen::Quaternion<T>;
    using V3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Q> qx(q_fc), qz(q_bt);
    // A target point to camera coordinates.
    auto to_camera = [&](const V3& P) {
      // Base coordinates, then flange: R_f^T (p - t_f), R_f = R_rep exp(w), t_f = t_rep + u.
      V3 pb = qz * P + Eigen::Map<const V3>(t_bt);
      V3 d(pb(0) - T(t_[0]), pb(1) - T(t_[1]), pb(2) - T(t_[2]));
      if (corr) d -= Eigen::Map<const V3>(corr + 3);
      V3 r;
      for (int i = 0; i < 3; ++i)
        r(i) = T(RT_[3 * i]) * d(0) + T(RT_[3 * i + 1]) * d(1) + T(RT_[3 * i + 2]) * d(2);
      V3 pf = r;
      if (corr) {
        const T mw[3] = {-corr[0], -corr[1], -corr[2]};
        ceres::AngleAxisRotatePoint(mw, r.data(), pf.data());
      }
      // Camera: R_x^T (p_f - t_x).
      return V3(qx.conjugate() * (pf - Eigen::Map<const V3>(t_fc)));
    };
    const V3 P = P_.cast<T>();
    V3 pc = to_camera(P);
    if (!(pc(2) > T(0))) return false;
    if (rho_ > 0) {  // the imaged ellipse's centre
      const V3 r1 = to_camera(V3(P(0) + T(1), P(1), P(2))) - pc;
      const V3 r2 = to_camera(V3(P(0), P(1) + T(1), P(2))) - pc;
      pc = EllipseCentreRay(pc, r1, r2, T(rho_));
      if (!(pc(2) > T(0))) return false;
    }
    T uv[2];
    calibration::Project(intr, pc.data(), uv);
    residual[0] = (uv[0] - T(uv_(0))) * T(inv_sigma_);
    residual[1] = (uv[1] - T(uv_(1))) * T(inv_sigma_);
    return true;
  }

  Vec3 P_;
  Vec2 uv_;
  double inv_sigma_;
  double rho_ = 0;
  double RT_[9];
  double t_[3];
};

struct CornerWithPrior {
  CornerError e;
  template <typename T>
  bool operator()(const T* intr, const T* q_fc, const T* t_fc, const T* q_bt, const T* t_bt,
                  const T* corr, T* residual) const {
    return e.Compute(intr, q_fc, t_fc, q_bt, t_bt, corr, residual);
  }
};
struct CornerExact {
  CornerError e;
  template <typename T>
  bool operator()(const T* intr, const T* q_fc, const T* t_fc, const T* q_bt, const T* t_bt,
                  T* residual) const {
    return e.Compute(intr, q_fc, t_fc, q_bt, t_bt, static_cast<const T*>(nullptr), residual);
  }
};

// Whitened prior on one flange correction: (w / sigma_rad, u / sigma_mm). Linear.
class PriorCost final : public ceres::SizedCostFunction<6, 6> {
 public:
  PriorCost(double inv_rad, double inv_mm) : inv_rad_(inv_rad), inv_mm_(inv_mm) {}
  bool Evaluate(double const* const* p, double* residuals, double** jac) const override {
    for (int i = 0; i < 6; ++i) residuals[i] = p[0][i] * (i < 3 ? inv_rad_ : inv_mm_);
    if (jac && jac[0]) {
      for (int i = 0; i < 36; ++i) jac[0][i] = 0;
      for (int i = 0; i < 6; ++i) jac[0][7 * i] = i < 3 ? inv_rad_ : inv_mm_;
    }
    return true;
  }

 private:
  double inv_rad_, inv_mm_;
};

}  // namespace

Result MaximumLikelihood::Solve(const Input& input, const Options& options) const {
  const auto start = std::chrono::steady_clock::now();
  Result r;
  auto finish = [&](Termination t, const std::string& msg) {
    r.summary.termination = t;
    r.summary.message = msg;
    if (!IsUsable(t)) {
      r.T_flange_camera = Isometry3::Identity();
      r.T_base_target = Isometry3::Identity();
      r.T_base_flange.clear();
      r.has_covariance = false;
    }
    r.summary.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  std::string why;
  if (!options.IsValid(&why)) return finish(Termination::kInvalidInput, why);
  if (input.model.size() < 4) {
    return finish(Termination::kInvalidInput, "ml needs at least 4 model points");
  }
  if (!AllFinite(input.model)) return finish(Termination::kInvalidInput, "non-finite model");
  if (!(std::isfinite(input.circle_radius) && input.circle_radius >= 0))
    return finish(Termination::kInvalidInput, "circle_radius must be finite and >= 0");
  for (std::size_t i = 0; i < input.views.size(); ++i) {
    if (input.views[i].image.size() != input.model.size()) {
      return finish(Termination::kInvalidInput,
                    "ml needs image points in every view (view " + std::to_string(i) + " has " +
                        std::to_string(input.views[i].image.size()) + " for " +
                        std::to_string(input.model.size()) +
                        " model points); pose pairs alone suit only the closed forms");
    }
    if (!AllFinite(input.views[i].image)) {
      return finish(Termination::kInvalidInput,
                    "view " + std::to_string(i) + ": non-finite image point");
    }
  }
  // Start: PnP pose pairs from the image points (ignoring any given T_camera_target), shah.
  Input images = input;
  for (View& v : images.views) v.T_camera_target.reset();
  std::vector<Isometry3> F, C;
  std::optional<calibration::Intrinsics> K0;
  const Termination tp = PosePairs(images, options, &F, &C, &K0, &why);
  if (!IsUsable(tp)) return finish(tp, why);
  const Termination tc = CheckPosePairs(F, C, &why);
  if (!IsUsable(tc)) return finish(tc, why);
  Isometry3 X0 = Isometry3::Identity(), Z0 = Isometry3::Identity();
  bool has_z = false;
  if (!Shah().SolvePairs(F, C, &X0, &Z0, &has_z, &why)) {
    return finish(Termination::kFailed, "start: " + why);
  }

  // Parameter blocks.
  calibration::Intrinsics K = *K0;
  K.model = options.model;
  std::array<double, calibration::kIntrinsicsSize> intr = K.p;
  for (int i = 0; i < calibration::kIntrinsicsSize; ++i) {
    if (!calibration::IsFree(options.model, i)) intr[i] = 0;
  }
  Eigen::Quaterniond qx(X0.linear()), qz(Z0.linear());
  Vec3 tx = X0.translation(), tz = Z0.translation();
  const bool prior = options.robot_sigma_mm > 0;
  std::vector<std::array<double, 6>> corr(input.views.size(), std::array<double, 6>{});

  ceres::Problem::Options po;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  ceres::EigenQuaternionManifold quat_manifold;
  std::vector<int> fixed;
  for (int i = 0; i < calibration::kIntrinsicsSize; ++i) {
    if (!calibration::IsFree(options.model, i)) fixed.push_back(i);
  }
  ceres::SubsetManifold intr_manifold(calibration::kIntrinsicsSize, fixed);
  const double inv_px = 1.0 / options.pixel_sigma;
  for (std::size_t i = 0; i < input.views.size(); ++i) {
    for (std::size_t k = 0; k < input.model.size(); ++k) {
      CornerError e(input.model[k], input.views[i].image[k], input.views[i].T_base_flange, inv_px,
                    input.circle_radius);
      if (prior) {
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<CornerWithPrior, 2, 10, 4, 3, 4, 3, 6>(
                new CornerWithPrior{e}),
            nullptr, intr.data(), qx.coeffs().data(), tx.data(), qz.coeffs().data(), tz.data(),
            corr[i].data());
      } else {
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<CornerExact, 2, 10, 4, 3, 4, 3>(new CornerExact{e}),
            nullptr, intr.data(), qx.coeffs().data(), tx.data(), qz.coeffs().data(), tz.data());
      }
    }
    if (prior) {
      problem.AddResidualBlock(
          new PriorCost(180.0 / kPi / options.robot_sigma_deg, 1.0 / options.robot_sigma_mm),
          nullptr, corr[i].data());
    }
  }
  problem.SetManifold(intr.data(), &intr_manifold);
  problem.SetManifold(qx.coeffs().data(), &quat_manifold);
  problem.SetManifold(qz.coeffs().data(), &quat_manifold);

  ceres::Solver::Options so;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.num_threads = 1;
  if (prior) {
    // Eliminate the per-view corrections (Schur complement on the shared blocks).
    so.linear_solver_type = ceres::DENSE_SCHUR;
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    for (auto& c : corr) ordering->AddElementToGroup(c.data(), 0);
    ordering->AddElementToGroup(intr.data(), 1);
    ordering->AddElementToGroup(qx.coeffs().data(), 1);
    ordering->AddElementToGroup(tx.data(), 1);
    ordering->AddElementToGroup(qz.coeffs().data(), 1);
    ordering->AddElementToGroup(tz.data(), 1);
    so.linear_solver_ordering = ordering;
  } else {
    so.linear_solver_type = ceres::DENSE_QR;
  }
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  r.summary.iterations = int(summary.iterations.size()) - 1;
  if (!summary.IsSolutionUsable()) {
    return finish(Termination::kFailed, "ceres: " + summary.message);
  }

  K.p = intr;
  r.intrinsics = K;
  r.T_flange_camera.linear() = qx.normalized().toRotationMatrix();
  r.T_flange_camera.translation() = tx;
  r.T_base_target.linear() = qz.normalized().toRotationMatrix();
  r.T_base_target.translation() = tz;
  for (std::size_t i = 0; i < input.views.size(); ++i) {
    Isometry3 Fi = input.views[i].T_base_flange;
    if (prior) {
      const Vec3 w(corr[i][0], corr[i][1], corr[i][2]);
      const Vec3 u(corr[i][3], corr[i][4], corr[i][5]);
      const double a = w.norm();
      const Eigen::Matrix3d E =
          a > 0 ? Eigen::AngleAxisd(a, w / a).toRotationMatrix() : Eigen::Matrix3d::Identity();
      Fi.linear() = NearestRotation(Fi.linear() * E);
      Fi.translation() += u;
    }
    r.T_base_flange.push_back(Fi);
  }
  if (!r.T_flange_camera.matrix().allFinite() || !r.T_base_target.matrix().allFinite()) {
    return finish(Termination::kFailed, "non-finite solution");
  }
  r.summary.rms_px =
      ReprojectionRms(input, K, r.T_flange_camera, r.T_base_target, &r.T_base_flange);
  r.summary.motions = int(input.views.size());
  MotionResiduals(F, C, r.T_flange_camera, &r.summary.residual_deg, &r.summary.residual_mm);

  if (options.compute_covariance) {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.num_threads = 1;
    ceres::Covariance cov(co);
    std::vector<std::pair<const double*, const double*>> blocks = {
        {qx.coeffs().data(), qx.coeffs().data()},
        {qx.coeffs().data(), tx.data()},
        {tx.data(), tx.data()},
        {intr.data(), intr.data()}};
    if (cov.Compute(blocks, &problem)) {
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> qq, tt;
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> qt;
      Eigen::Matrix<double, 10, 10, Eigen::RowMajor> ii;
      cov.GetCovarianceBlockInTangentSpace(qx.coeffs().data(), qx.coeffs().data(), qq.data());
      cov.GetCovarianceBlockInTangentSpace(qx.coeffs().data(), tx.data(), qt.data());
      cov.GetCovarianceBlock(tx.data(), tx.data(), tt.data());
      cov.GetCovarianceBlock(intr.data(), intr.data(), ii.data());
      // Ceres' quaternion tangent delta rotates by 2 |delta|: w = 2 delta.
      r.covariance.topLeftCorner<3, 3>() = 4.0 * qq;
      r.covariance.topRightCorner<3, 3>() = 2.0 * qt;
      r.covariance.bottomLeftCorner<3, 3>() = 2.0 * qt.transpose();
      r.covariance.bottomRightCorner<3, 3>() = tt;
      r.covariance_intrinsics = ii;
      r.has_covariance = r.covariance.allFinite() && r.covariance_intrinsics.allFinite();
    }
  }
  const bool converged = summary.termination_type == ceres::CONVERGENCE;
  return finish(converged ? Termination::kConverged : Termination::kMaxIterations,
                converged ? "converged" : "ceres: " + summary.message);
}

}  // namespace castbench::handeye
