#include "algorithms/calibration/tcp.h"

#include <ceres/ceres.h>

#include <Eigen/SVD>
#include <cmath>

namespace castbench::calibration {

namespace {

struct PivotCost {
  explicit PivotCost(const Isometry3& T) : R_(T.linear()), t_(T.translation()) {}
  template <typename T>
  bool operator()(const T* tcp, const T* pivot, T* res) const {
    for (int a = 0; a < 3; ++a) {
      res[a] =
          T(R_(a, 0)) * tcp[0] + T(R_(a, 1)) * tcp[1] + T(R_(a, 2)) * tcp[2] + T(t_[a]) - pivot[a];
    }
    return true;
  }
  Eigen::Matrix3d R_;
  Vec3 t_;
};

}  // namespace

bool TcpOptions::IsValid(std::string* why) const {
  if (!(min_conditioning >= 0 && min_conditioning < 1)) {
    *why = "min_conditioning must be in [0, 1)";
    return false;
  }
  if (!(cauchy_scale >= 0) || !std::isfinite(cauchy_scale)) {
    *why = "cauchy_scale must be finite and >= 0";
    return false;
  }
  if (max_iterations < 0) {
    *why = "max_iterations must be >= 0";
    return false;
  }
  return true;
}

TcpCalibration CalibrateTcp(const std::vector<Isometry3>& poses, const TcpOptions& options) {
  TcpCalibration r;
  auto fail = [&](Termination t, const std::string& m) {
    r.termination = t;
    r.message = m;
    return r;
  };
  std::string why;
  if (!options.IsValid(&why)) return fail(Termination::kInvalidInput, why);
  const std::size_t n = poses.size();
  if (n < 3)
    return fail(Termination::kInvalidInput,
                std::to_string(n) + " poses (pivot calibration needs at least 3)");
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix3d R = poses[i].linear();
    if (!poses[i].matrix().allFinite())
      return fail(Termination::kInvalidInput, "pose " + std::to_string(i) + " is not finite");
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
        std::abs(R.determinant() - 1) > 1e-6)
      return fail(Termination::kInvalidInput, "pose " + std::to_string(i) + " is not rigid");
  }
  // Centre the translations (conditioning; the pivot is shifted back after).
  Vec3 c = Vec3::Zero();
  for (const auto& T : poses) c += T.translation();
  c /= static_cast<double>(n);
  Eigen::MatrixXd A(3 * n, 6);
  Eigen::VectorXd b(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    A.block<3, 3>(3 * i, 0) = poses[i].linear();
    A.block<3, 3>(3 * i, 3) = -Eigen::Matrix3d::Identity();
    b.segment<3>(3 * i) = -(poses[i].translation() - c);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  r.conditioning = s[0] > 0 ? s[5] / s[0] : 0;
  if (!(r.conditioning > options.min_conditioning)) {
    return fail(Termination::kDegenerate,
                "the flange rotations are (nearly) about one axis: sigma_min / sigma_max = " +
                    std::to_string(r.conditioning) +
                    " (the tool point along that axis is "
                    "undetermined)");
  }
  const Eigen::VectorXd x = svd.solve(b);
  double tcp[3] = {x[0], x[1], x[2]};
  double pivot[3] = {x[3], x[4], x[5]};
  ceres::Problem problem;
  for (std::size_t i = 0; i < n; ++i) {
    Isometry3 Ti = poses[i];
    Ti.translation() -= c;
    ceres::LossFunction* loss =
        options.cauchy_scale > 0 ? new ceres::CauchyLoss(options.cauchy_scale) : nullptr;
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PivotCost, 3, 3, 3>(new PivotCost(Ti)),
                             loss, tcp, pivot);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-16;
  so.parameter_tolerance = 1e-16;
  so.gradient_tolerance = 1e-20;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (!summary.IsSolutionUsable()) return fail(Termination::kFailed, summary.message);
  r.t_flange_tcp = Vec3(tcp[0], tcp[1], tcp[2]);
  r.pivot_base = Vec3(pivot[0], pivot[1], pivot[2]) + c;
  double ss = 0;
  for (const auto& T : poses) {
    const double e = (T * r.t_flange_tcp - r.pivot_base).norm();
    r.residuals.push_back(e);
    ss += e * e;
  }
  r.rms = std::sqrt(ss / static_cast<double>(n));
  if (!std::isfinite(r.rms) || !r.t_flange_tcp.allFinite() || !r.pivot_base.allFinite())
    return fail(Termination::kFailed, "non-finite result");
  r.termination = summary.termination_type == ceres::NO_CONVERGENCE ? Termination::kMaxIterations
                                                                    : Termination::kConverged;
  return r;
}

}  // namespace castbench::calibration
