#include "algorithms/registration/joint_ceres.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>

#include "algorithms/registration/internal.h"

namespace castbench::registration {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMinPairMatches = 20;  // fewer: the pair is not treated as overlapping
constexpr double kHuber = 1.345;             // in noise sigmas
constexpr int kInnerIterations = 5;  // the outer loop re-linearises anyway

// The perturbation of a view's pose: A(x) = R(w) (x - c) + c + tau, parameters (w, tau),
// T = T0 * A (camera frame, about the samples' centroid c).
Isometry3 Perturbation(const double* d, const Vec3& c) {
  const Vec3 w(d[0], d[1], d[2]);
  const double angle = w.norm();
  Isometry3 A = Isometry3::Identity();
  if (angle > 0) A.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  A.translation() = c - A.linear() * c + Vec3(d[3], d[4], d[5]);
  return A;
}

// n_j . (A_j^-1 T0_j_i A_i x - y) / sigma, linearised in the perturbations (the outer loop
// re-linearises; at its fixed point the steps vanish, so the answer is the exact optimum):
// with p = x - c_i, z0 = T0_j_i x, R0 = its rotation,
//   r = w n . (z0 - y) + w (p x R0^T n) . w_i + w (R0^T n) . tau_i
//       - w ((z0 - c_j) x n) . w_j - w n . tau_j.
class PlaneCost final : public ceres::SizedCostFunction<1, 6, 6> {
 public:
  PlaneCost(const Vec3& x, const Vec3& y, const Vec3& n, const Vec3& ci, const Vec3& cj,
            const Isometry3& T0, double w) {
    const Vec3 z0 = T0 * x, m = T0.linear().transpose() * n;
    r0_ = w * n.dot(z0 - y);
    ji_ << w * (x - ci).cross(m), w * m;
    jj_ << -w * (z0 - cj).cross(n), -w * n;
  }
  bool Evaluate(double const* const* d, double* res, double** jac) const override {
    double r = r0_;
    for (int k = 0; k < 6; ++k) r += ji_(k) * d[0][k] + jj_(k) * d[1][k];
    res[0] = r;
    if (jac) {
      if (jac[0])
        for (int k = 0; k < 6; ++k) jac[0][k] = ji_(k);
      if (jac[1])
        for (int k = 0; k < 6; ++k) jac[1][k] = jj_(k);
    }
    return true;
  }

 private:
  double r0_ = 0;
  Eigen::Matrix<double, 6, 1> ji_, jj_;
};

// The prior: with M = R_P^T R0 and b = R_P^T (t0 - t_P), the rotation vector of M R(w) over
// sigma_r and M (c - R(w) c + tau) + b over sigma_t.
struct PriorCost {
  Eigen::Matrix3d M;
  Vec3 b, c;
  double inv_r, inv_t;
  template <typename T>
  bool operator()(const T* d, T* res) const {
    T Rw[9];  // column-major
    ceres::AngleAxisToRotationMatrix(d, Rw);
    T MR[9];
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row)
        MR[col * 3 + row] = T(M(row, 0)) * Rw[col * 3 + 0] + T(M(row, 1)) * Rw[col * 3 + 1] +
                            T(M(row, 2)) * Rw[col * 3 + 2];
    T aa[3];
    ceres::RotationMatrixToAngleAxis(MR, aa);
    T cc[3] = {T(c(0)), T(c(1)), T(c(2))}, rc[3];
    ceres::AngleAxisRotatePoint(d, cc, rc);
    T s[3];
    for (int k = 0; k < 3; ++k) s[k] = cc[k] - rc[k] + d[3 + k];
    for (int k = 0; k < 3; ++k) {
      res[k] = T(inv_r) * aa[k];
      res[3 + k] = T(inv_t) * (T(M(k, 0)) * s[0] + T(M(k, 1)) * s[1] + T(M(k, 2)) * s[2] + T(b(k)));
    }
    return true;
  }
};

// A landmark: W (T0 A(d) x - X), W the whitening of the landmark's covariance in the base
// frame (R0 C R0^T = L L^T, W = L^-1), X its free base point.
struct LandmarkCost {
  Eigen::Matrix3d R0, W;
  Vec3 t0, x, c;
  template <typename T>
  bool operator()(const T* d, const T* X, T* res) const {
    T p[3] = {T(x(0) - c(0)), T(x(1) - c(1)), T(x(2) - c(2))}, q[3];
    ceres::AngleAxisRotatePoint(d, p, q);
    T a[3];
    for (int k = 0; k < 3; ++k) a[k] = q[k] + T(c(k)) + d[3 + k];
    T e[3];
    for (int k = 0; k < 3; ++k)
      e[k] = T(R0(k, 0)) * a[0] + T(R0(k, 1)) * a[1] + T(R0(k, 2)) * a[2] + T(t0(k)) - X[k];
    for (int k = 0; k < 3; ++k)
      res[k] = T(W(k, 0)) * e[0] + T(W(k, 1)) * e[1] + T(W(k, 2)) * e[2];
    return true;
  }
};

struct Pair {
  int i, j;
  std::vector<Match> matches;
};

}  // namespace

Termination JointCeres::Compute(const Prepared& in, const Options& options, Result* r) const {
  const int n = static_cast<int>(in.views.size());
  std::vector<Isometry3> T(n);
  for (int i = 0; i < n; ++i) T[i] = in.views[i].prior;
  const double inv_r = 1.0 / (options.prior_sigma_deg * kPi / 180.0);
  const double inv_t = 1.0 / options.prior_sigma_mm;
  double d = in.max_correspondence_mm;
  std::vector<Pair> previous;
  Termination result = Termination::kMaxIterations;
  int it = 0;
  while (it < options.max_iterations) {
    ++it;
    std::vector<Pair> pairs;
    std::vector<double> all;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const Isometry3 T_j_i = T[j].inverse() * T[i];
        Pair p{i, j, FindMatches(in, i, j, T_j_i, d)};
        if (p.matches.size() < kMinPairMatches) continue;
        const std::vector<double> res = PlaneResiduals(in, i, j, T_j_i, p.matches);
        all.insert(all.end(), res.begin(), res.end());
        pairs.push_back(std::move(p));
      }
    if (pairs.empty()) {
      r->summary.message = "no two views overlap within " + std::to_string(d) + " mm";
      return Termination::kDegenerate;
    }
    const bool at_final = d <= in.final_correspondence_mm;
    bool same = at_final && previous.size() == pairs.size();
    for (std::size_t k = 0; same && k < pairs.size(); ++k) {
      same = pairs[k].i == previous[k].i && pairs[k].j == previous[k].j &&
             pairs[k].matches.size() == previous[k].matches.size();
      for (std::size_t q = 0; same && q < pairs[k].matches.size(); ++q)
        same = pairs[k].matches[q].src == previous[k].matches[q].src &&
               pairs[k].matches[q].tgt == previous[k].matches[q].tgt;
    }
    if (same) {
      result = Termination::kConverged;
      break;
    }
    const double sigma = std::max(1e-4, RobustSigma(all));

    std::vector<std::array<double, 6>> delta(n, std::array<double, 6>{0, 0, 0, 0, 0, 0});
    ceres::HuberLoss huber(kHuber);
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    for (const Pair& p : pairs) {
      const Isometry3 T_j_i = T[p.j].inverse() * T[p.i];
      const PreparedView& vi = in.views[p.i];
      const PreparedView& vj = in.views[p.j];
      for (const Match& m : p.matches) {
        auto* cost = new PlaneCost(vi.points[m.src], vj.points[m.tgt], vj.normals[m.tgt],
                                   vi.sample_centroid, vj.sample_centroid, T_j_i, 1.0 / sigma);
        problem.AddResidualBlock(cost, &huber, delta[p.i].data(), delta[p.j].data());
      }
    }
    for (int i = 0; i < n; ++i) {
      const Isometry3& P = in.views[i].prior;
      auto* cost = new ceres::AutoDiffCostFunction<PriorCost, 6, 6>(new PriorCost{
          P.linear().transpose() * T[i].linear(),
          P.linear().transpose() * (T[i].translation() - P.translation()),
          in.views[i].sample_centroid, inv_r, inv_t});
      problem.AddResidualBlock(cost, nullptr, delta[i].data());
    }
    // Landmarks seen by two views or more: a free base point each, started at the views' mean.
    std::map<int, std::vector<std::pair<int, const Landmark*>>> marks;
    for (int i = 0; i < n; ++i)
      for (const auto& l : in.views[i].landmarks) marks[l.id].emplace_back(i, &l);
    std::vector<std::array<double, 3>> X;
    X.reserve(marks.size());
    for (const auto& [id, seen] : marks) {
      if (seen.size() < 2) continue;
      Vec3 m = Vec3::Zero();
      for (const auto& [i, l] : seen) m += T[i] * l->point / static_cast<double>(seen.size());
      X.push_back({m.x(), m.y(), m.z()});
      for (const auto& [i, l] : seen) {
        const Eigen::Matrix3d R0 = T[i].linear();
        const Eigen::Matrix3d C = R0 * l->covariance * R0.transpose();
        const Eigen::Matrix3d L = Eigen::LLT<Eigen::Matrix3d>(C).matrixL();
        auto* cost = new ceres::AutoDiffCostFunction<LandmarkCost, 3, 6, 3>(new LandmarkCost{
            R0, L.inverse(), T[i].translation(), l->point, in.views[i].sample_centroid});
        problem.AddResidualBlock(cost, nullptr, delta[i].data(), X.back().data());
      }
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    so.max_num_iterations = kInnerIterations;
    so.function_tolerance = 1e-12;
    so.gradient_tolerance = 1e-14;
    so.parameter_tolerance = 1e-12;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    ceres::Solver::Summary sum;
    ceres::Solve(so, &problem, &sum);
    if (!sum.IsSolutionUsable()) {
      r->summary.message = "Ceres: " + sum.message;
      return Termination::kFailed;
    }
    double change = 0;
    for (int i = 0; i < n; ++i) {
      const double* x = delta[i].data();
      change = std::max({change, Vec3(x[0], x[1], x[2]).norm(),
                         Vec3(x[3], x[4], x[5]).norm() / in.views[i].sample_radius});
      T[i] = T[i] * Perturbation(x, in.views[i].sample_centroid);
      // Keep the rotation orthonormal to rounding over many updates.
      Eigen::Quaterniond q(Eigen::Matrix3d(T[i].linear()));
      q.normalize();
      T[i].linear() = q.toRotationMatrix();
    }
    previous = std::move(pairs);
    if (at_final && change < options.tolerance) {
      result = Termination::kConverged;
      break;
    }
    d = std::max(in.final_correspondence_mm, d / 2);
  }
  for (int i = 0; i < n; ++i) {
    r->T_base_camera[i] = T[i];
    r->summary.views[i].iterations = it;
  }
  r->summary.iterations = it;
  return result;
}

}  // namespace castbench::registration
