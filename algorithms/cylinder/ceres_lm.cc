#include "algorithms/cylinder/ceres_lm.h"

#include <ceres/ceres.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "algorithms/core/timer.h"
#include "algorithms/cylinder/axis_distance.h"
#include "algorithms/cylinder/least_squares.h"

namespace castbench::cylinder {

namespace {

// Residual and gradient of one point x (start frame) at parameters th = (x0, y0, a, b, r).
inline double PointResidual(const Vec3& x, const double* th, double* grad) {
  const double rho = AxisDistance(x, th, grad);
  if (grad) grad[4] = -1.0;
  return rho - th[4];
}

// All points in one cost function: n residuals, one 5-parameter block.
class AllPointsCost : public ceres::CostFunction {
 public:
  explicit AllPointsCost(const Points3* X) : X_(X) {
    set_num_residuals(static_cast<int>(X->size()));
    mutable_parameter_block_sizes()->push_back(5);
  }
  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    const double* th = params[0];
    double* J = (jacobians && jacobians[0]) ? jacobians[0] : nullptr;
    const std::size_t n = X_->size();
    for (std::size_t i = 0; i < n; ++i)
      residuals[i] = PointResidual((*X_)[i], th, J ? J + 5 * i : nullptr);
    return true;
  }

 private:
  const Points3* X_;
};

class OnePointCost : public ceres::SizedCostFunction<1, 5> {
 public:
  explicit OnePointCost(const Vec3& x) : x_(x) {}
  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    double* J = (jacobians && jacobians[0]) ? jacobians[0] : nullptr;
    residuals[0] = PointResidual(x_, params[0], J);
    return true;
  }

 private:
  Vec3 x_;
};

}  // namespace

Result CeresLm::Fit(const Points3& P, const Normals3* N, const Options& options) const {
  Result r;
  Stopwatch watch;
  if (!CheckInput(P, N, options, 6, &r)) return r;
  Cylinder start;
  if (!RobustStart(P, options.seed, &start)) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "no projection direction gives a circle";
    return r;
  }
  start = Canonical(start, Centroid(P));
  // The start frame: rotation taking the start axis to Z, origin at the start point.
  const Eigen::Quaterniond rot = Eigen::Quaterniond::FromTwoVectors(start.axis, Vec3::UnitZ());
  const Eigen::Matrix3d Rm = rot.toRotationMatrix();
  Points3 X(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) X[i] = Rm * (P[i] - start.point);
  double th[5] = {0, 0, 0, 0, start.radius};
  const Loss loss = override_loss_ ? fixed_loss_ : options.loss;
  ceres::Problem::Options po;
  ceres::Problem problem(po);
  if (loss == Loss::kNone) {
    problem.AddResidualBlock(new AllPointsCost(&X), nullptr, th);
  } else {
    for (const auto& x : X) {
      ceres::LossFunction* lf =
          loss == Loss::kHuber
              ? static_cast<ceres::LossFunction*>(new ceres::HuberLoss(options.loss_scale))
              : new ceres::CauchyLoss(options.loss_scale);
      problem.AddResidualBlock(new OnePointCost(x), lf, th);
    }
  }
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-16;
  so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = options.tolerance;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  r.summary.iterations = static_cast<int>(sum.iterations.size());
  if (!sum.IsSolutionUsable()) {
    r.summary.termination = Termination::kFailed;
    r.summary.message = sum.message;
    return r;
  }
  r.summary.termination = sum.termination_type == ceres::CONVERGENCE ? Termination::kConverged
                                                                     : Termination::kMaxIterations;
  if (sum.termination_type != ceres::CONVERGENCE) r.summary.message = sum.message;
  const Vec3 u = Vec3(th[2], th[3], 1.0).normalized();
  r.cylinder.point = Rm.transpose() * Vec3(th[0], th[1], 0.0) + start.point;
  r.cylinder.axis = Rm.transpose() * u;
  r.cylinder.radius = th[4];
  Finish(P, P, options, &r);
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::cylinder
