#include "algorithms/circle/geometric.h"

#include <ceres/ceres.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "algorithms/circle/hyper.h"

namespace castbench::circle {

namespace {

// Residuals d_i = |p_i - (a, b)| - r over every point, one parameter block (a, b, r).
class OrthogonalDistances : public ceres::CostFunction {
 public:
  explicit OrthogonalDistances(const Points2* points) : points_(points) {
    set_num_residuals(static_cast<int>(points->size()));
    mutable_parameter_block_sizes()->push_back(3);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double a = parameters[0][0], b = parameters[0][1], r = parameters[0][2];
    for (std::size_t i = 0; i < points_->size(); ++i) {
      const double dx = (*points_)[i].x() - a, dy = (*points_)[i].y() - b;
      const double d = std::hypot(dx, dy);
      residuals[i] = d - r;
      if (jacobians != nullptr && jacobians[0] != nullptr) {
        double* row = jacobians[0] + 3 * i;
        // At the centre itself the distance has no gradient; any unit direction is a
        // subgradient, and zero keeps the step well defined.
        row[0] = d > 0 ? -dx / d : 0.0;
        row[1] = d > 0 ? -dy / d : 0.0;
        row[2] = -1.0;
      }
    }
    return true;
  }

 private:
  const Points2* points_;
};

// Gradient of the half sum of squared residuals, and the Gauss-Newton step, at x.
void GradientAndStep(const Points2& pts, const double* x, Eigen::Vector3d* gradient,
                     Eigen::Vector3d* step) {
  const Eigen::Index n = static_cast<Eigen::Index>(pts.size());
  Eigen::MatrixXd j(n, 3);
  Eigen::VectorXd r(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec2 d = pts[static_cast<std::size_t>(i)] - Vec2(x[0], x[1]);
    const double len = d.norm();
    r[i] = len - x[2];
    j.row(i) << (len > 0 ? -d.x() / len : 0.0), (len > 0 ? -d.y() / len : 0.0), -1.0;
  }
  *gradient = j.transpose() * r;
  *step = j.colPivHouseholderQr().solve(-r);
}

// Ceres stops once the cost no longer changes in double precision, which can leave the
// parameters about sqrt(eps) (relative) short of the minimum; Gauss-Newton steps accepted
// while they shrink the gradient bring them to the rounding floor. Returns the steps taken.
int Polish(const Points2& pts, double* x) {
  Eigen::Vector3d g, step;
  GradientAndStep(pts, x, &g, &step);
  int steps = 0;
  for (; steps < 20; ++steps) {
    double y[3] = {x[0] + step[0], x[1] + step[1], x[2] + step[2]};
    Eigen::Vector3d gy, step_y;
    GradientAndStep(pts, y, &gy, &step_y);
    if (!(gy.norm() < g.norm()) || !step_y.allFinite()) break;
    std::copy(y, y + 3, x);
    g = gy;
    step = step_y;
  }
  return steps;
}

}  // namespace

Result GeometricFrom(const Points2& points, const Circle2& start, const Options& options) {
  Normalized f;
  Result failed;
  if (!CheckInput(points, options, &f, &failed)) return failed;
  double x[3] = {(start.center.x() - f.centroid.x()) / f.scale,
                 (start.center.y() - f.centroid.y()) / f.scale, start.radius / f.scale};
  ceres::Problem::Options popt;
  popt.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(popt);
  problem.AddResidualBlock(new OrthogonalDistances(&f.points), nullptr, x);
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  // In the normalised frame (unit rms radius) the parameters are O(1): the step tolerance is
  // relative and the cost and gradient tests are kept near machine precision, so that
  // large-residual problems (slow, linear convergence) are not stopped early.
  so.parameter_tolerance = options.tolerance;
  so.function_tolerance = 1e-16;
  so.gradient_tolerance = 1e-16;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  const bool finished = summary.termination_type == ceres::CONVERGENCE ||
                        summary.termination_type == ceres::USER_SUCCESS;
  const int polish = finished && std::isfinite(x[0] + x[1] + x[2]) ? Polish(f.points, x) : 0;
  Result r;
  r.summary.iterations = static_cast<int>(summary.iterations.size()) - 1 + polish;
  r.circle = f.ToOriginal(Circle2{Vec2(x[0], x[1]), std::abs(x[2])});
  if (!r.circle.center.allFinite() || !std::isfinite(r.circle.radius) || x[2] == 0) {
    return Failure(Termination::kFailed, "Levenberg-Marquardt left the finite circles");
  }
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      r.summary.termination = Termination::kConverged;
      break;
    case ceres::NO_CONVERGENCE:
      r.summary.termination = Termination::kMaxIterations;
      r.summary.message = "iteration limit reached";
      break;
    default:
      return Failure(Termination::kFailed, "Ceres: " + summary.message);
  }
  // A radius beyond 1e10 point spreads is a line to working precision.
  if (std::abs(x[2]) > 1e10) {
    return Failure(Termination::kDegenerate,
                   "the fit runs off to a line: points are collinear to working precision");
  }
  r.summary.inliers = static_cast<int>(points.size());
  r.summary.rms = RmsDistance(points, r.circle);
  return r;
}

Result Geometric::Fit(const Points2& points, const Options& options) const {
  const Result start = HyperFit(points, options);
  if (!IsUsable(start.summary.termination)) return start;
  return GeometricFrom(points, start.circle, options);
}

}  // namespace castbench::circle
