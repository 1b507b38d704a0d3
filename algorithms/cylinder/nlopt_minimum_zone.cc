#include "algorithms/cylinder/nlopt_minimum_zone.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <numeric>
#include <string>

#include "algorithms/core/timer.h"
#include "algorithms/cylinder/axis_distance.h"
#include "algorithms/cylinder/least_squares.h"

namespace castbench::cylinder {

namespace {

struct ZoneData {
  const Points3* X;         // points in the frame
  std::vector<int> active;  // indices into X
  double scale;             // a and b are optimised as a * scale, b * scale (mm)
};

// Parameters u = (x0, y0, a*L, b*L, r, t). Constraints, two per active point:
//   rho_i - r - t <= 0   and   r - rho_i - t <= 0.
void Constraints(unsigned m, double* result, unsigned nu, const double* u, double* grad,
                 void* data) {
  const auto* z = static_cast<const ZoneData*>(data);
  const double th[4] = {u[0], u[1], u[2] / z->scale, u[3] / z->scale};
  for (std::size_t k = 0; k < z->active.size(); ++k) {
    double g[4];
    const double rho = AxisDistance((*z->X)[z->active[k]], th, grad ? g : nullptr);
    result[2 * k] = rho - u[4] - u[5];
    result[2 * k + 1] = u[4] - rho - u[5];
    if (grad) {
      double* g1 = grad + (2 * k) * nu;
      double* g2 = grad + (2 * k + 1) * nu;
      const double gs[6] = {g[0], g[1], g[2] / z->scale, g[3] / z->scale, -1.0, -1.0};
      for (int j = 0; j < 6; ++j) g1[j] = gs[j];
      const double gm[6] = {-g[0], -g[1], -g[2] / z->scale, -g[3] / z->scale, 1.0, -1.0};
      for (int j = 0; j < 6; ++j) g2[j] = gm[j];
    }
  }
  (void)m;
}

double Objective(unsigned /*n*/, const double* u, double* grad, void* /*data*/) {
  if (grad) {
    for (int j = 0; j < 5; ++j) grad[j] = 0;
    grad[5] = 1;
  }
  return u[5];
}

}  // namespace

double ZoneWidth(const Cylinder& c, const Points3& P) {
  double lo = 1e300, hi = -1e300;
  const Vec3 a = c.axis.normalized();
  for (const auto& x : P) {
    const double rho = (x - c.point).cross(a).norm();
    lo = std::min(lo, rho);
    hi = std::max(hi, rho);
  }
  return hi - lo;
}

Result NloptMinimumZone::Fit(const Points3& P, const Normals3* N, const Options& options) const {
  Result r;
  Stopwatch watch;
  if (!CheckInput(P, N, options, 6, &r)) return r;
  const Result ls = LeastSquares().Fit(P, nullptr, options);
  if (!IsUsable(ls.summary.termination)) {
    r.summary = ls.summary;
    r.summary.message = "least-squares start: " + ls.summary.message;
    return r;
  }
  const Cylinder start = ls.cylinder;
  const Eigen::Matrix3d Rm =
      Eigen::Quaterniond::FromTwoVectors(start.axis, Vec3::UnitZ()).toRotationMatrix();
  Points3 X(P.size());
  double L = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    X[i] = Rm * (P[i] - start.point);
    L = std::max(L, std::fabs(X[i].z()));
  }
  ZoneData zd{&X, {}, std::max(L, 1e-9)};
  double th[4] = {0, 0, 0, 0};
  std::vector<double> rho(P.size());
  auto eval_all = [&](double* lo, double* hi) {
    *lo = 1e300;
    *hi = -1e300;
    for (std::size_t i = 0; i < X.size(); ++i) {
      rho[i] = AxisDistance(X[i], th, nullptr);
      *lo = std::min(*lo, rho[i]);
      *hi = std::max(*hi, rho[i]);
    }
  };
  // Adds up to k points with the largest rho - mid and the k with the smallest.
  std::vector<char> in(P.size(), 0);
  auto add_extremes = [&](double mid, double t, int k, bool only_violators) {
    std::vector<int> order(P.size());
    std::iota(order.begin(), order.end(), 0);
    auto by_dev = [&](int a, int b) { return rho[a] > rho[b]; };
    const std::size_t kk = std::min<std::size_t>(static_cast<std::size_t>(k), order.size());
    int added = 0;
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(kk), order.end(),
                      by_dev);
    for (std::size_t j = 0; j < kk; ++j) {
      const int i = order[j];
      if (in[i] || (only_violators && rho[i] - mid <= t)) continue;
      in[i] = 1;
      zd.active.push_back(i);
      ++added;
    }
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(kk), order.end(),
                      [&](int a, int b) { return rho[a] < rho[b]; });
    for (std::size_t j = 0; j < kk; ++j) {
      const int i = order[j];
      if (in[i] || (only_violators && mid - rho[i] <= t)) continue;
      in[i] = 1;
      zd.active.push_back(i);
      ++added;
    }
    return added;
  };
  double lo, hi;
  eval_all(&lo, &hi);
  add_extremes(0.5 * (lo + hi), 0, 32, false);
  double u[6] = {0, 0, 0, 0, 0.5 * (lo + hi), 0.5 * (hi - lo)};
  r.summary.termination = Termination::kMaxIterations;
  int evaluations = 0;
  for (int round = 0; round < 40; ++round) {
    nlopt::opt opt(nlopt::LD_SLSQP, 6);
    opt.set_min_objective(Objective, nullptr);
    const std::vector<double> tol(2 * zd.active.size(), 1e-12);
    opt.add_inequality_mconstraint(Constraints, &zd, tol);
    opt.set_xtol_rel(1e-14);
    opt.set_ftol_rel(1e-15);
    opt.set_maxeval(500);
    std::vector<double> x(u, u + 6);
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
      // x holds the last iterate; the exchange test below decides.
    } catch (const std::exception& e) {
      r.summary.termination = Termination::kFailed;
      r.summary.message = std::string("NLopt: ") + e.what();
      return r;
    }
    evaluations += opt.get_numevals();
    bool finite = true;
    for (double v : x) finite = finite && std::isfinite(v);
    if (!finite) {
      r.summary.termination = Termination::kFailed;
      r.summary.message = "NLopt returned non-finite parameters";
      return r;
    }
    std::copy(x.begin(), x.end(), u);
    th[0] = u[0];
    th[1] = u[1];
    th[2] = u[2] / zd.scale;
    th[3] = u[3] / zd.scale;
    eval_all(&lo, &hi);
    const double mid = 0.5 * (lo + hi), t = 0.5 * (hi - lo);
    u[4] = mid;
    if (t <= u[5] * (1 + 1e-9) + 1e-12) {
      u[5] = t;
      r.summary.termination = Termination::kConverged;
      break;
    }
    u[5] = t;                                       // a feasible start for the next round
    if (add_extremes(x[4], x[5], 32, true) == 0) {  // violators of the solved band
      r.summary.termination = Termination::kConverged;
      break;
    }
  }
  r.summary.iterations = evaluations;
  const Vec3 dir = Vec3(th[2], th[3], 1.0).normalized();
  r.cylinder.point = Rm.transpose() * Vec3(th[0], th[1], 0.0) + start.point;
  r.cylinder.axis = Rm.transpose() * dir;
  r.cylinder.radius = u[4];
  Finish(P, P, options, &r);
  if (IsUsable(r.summary.termination))
    r.summary.message = "zone width " + std::to_string(2 * u[5]) + " mm";
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::cylinder
