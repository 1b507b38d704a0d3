#include "algorithms/cylinder/least_squares.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"

namespace castbench::cylinder {

namespace {

// An orthonormal pair perpendicular to the unit vector d.
void Basis(const Vec3& d, Vec3* e1, Vec3* e2) {
  const Vec3 helper = std::fabs(d.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  *e1 = d.cross(helper).normalized();
  *e2 = d.cross(*e1);
}

double Median(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Kasa fit, residuals, refit without points beyond 3 median residuals. Returns the median
// geometric residual of the refit (infinity if degenerate).
double TrimmedCircle(const std::vector<Vec2>& q, Vec2* center, double* radius,
                     std::vector<double>* scratch, bool trim) {
  if (!FitCircleKasa(q, center, radius)) return std::numeric_limits<double>::infinity();
  auto& res = *scratch;
  res.resize(q.size());
  for (std::size_t j = 0; j < q.size(); ++j) res[j] = std::fabs((q[j] - *center).norm() - *radius);
  if (!trim) return Median(res);
  std::vector<double> tmp = res;
  const double med = Median(tmp);
  std::vector<Vec2> kept;
  kept.reserve(q.size());
  for (std::size_t j = 0; j < q.size(); ++j)
    if (res[j] <= 3 * med) kept.push_back(q[j]);
  if (kept.size() >= 3 && kept.size() < q.size()) {
    Vec2 c2;
    double r2;
    if (FitCircleKasa(kept, &c2, &r2)) {
      *center = c2;
      *radius = r2;
    }
  }
  for (std::size_t j = 0; j < q.size(); ++j) res[j] = std::fabs((q[j] - *center).norm() - *radius);
  return Median(res);
}

struct Projector {
  const Points3& Q;  // centred subsample
  std::size_t use;   // score on the first `use` points of Q
  bool trim;
  std::vector<Vec2> q;
  std::vector<double> scratch;
  double Score(const Vec3& d, Vec2* center = nullptr, double* radius = nullptr) {
    Vec3 e1, e2;
    Basis(d, &e1, &e2);
    q.resize(use);
    for (std::size_t j = 0; j < use; ++j) q[j] = Vec2(Q[j].dot(e1), Q[j].dot(e2));
    Vec2 c;
    double r;
    const double s = TrimmedCircle(q, &c, &r, &scratch, trim);
    if (center) *center = c;
    if (radius) *radius = r;
    return s;
  }
};

}  // namespace

bool FitCircleKasa(const std::vector<Vec2>& q, Vec2* center, double* radius) {
  if (q.size() < 3) return false;
  Vec2 m = Vec2::Zero();
  for (const auto& p : q) m += p;
  m /= static_cast<double>(q.size());
  // Minimise sum (u^2 + v^2 + D u + E v + F)^2 over (D, E, F), centred coordinates.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& p : q) {
    const Vec2 u = p - m;
    const Eigen::Vector3d row(u.x(), u.y(), 1.0);
    const double z = u.squaredNorm();
    A += row * row.transpose();
    b -= row * z;
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().cwiseAbs().minCoeff() > 0)) return false;
  const Eigen::Vector3d s = ldlt.solve(b);
  if (!s.allFinite()) return false;
  const Vec2 c(-s(0) / 2, -s(1) / 2);
  const double r2 = c.squaredNorm() - s(2);
  if (!(r2 > 0) || !std::isfinite(r2)) return false;
  *center = c + m;
  *radius = std::sqrt(r2);
  return true;
}

bool CircleAlongAxis(const Points3& P, const Vec3& axis, Cylinder* out) {
  const Vec3 d = axis.normalized();
  const Vec3 c0 = Centroid(P);
  Vec3 e1, e2;
  Basis(d, &e1, &e2);
  std::vector<Vec2> q(P.size());
  for (std::size_t j = 0; j < P.size(); ++j) {
    const Vec3 w = P[j] - c0;
    q[j] = Vec2(w.dot(e1), w.dot(e2));
  }
  Vec2 c;
  double r;
  if (!FitCircleKasa(q, &c, &r)) return false;
  out->point = c0 + c.x() * e1 + c.y() * e2;
  out->axis = d;
  out->radius = r;
  return true;
}

bool RobustStart(const Points3& P, std::uint64_t seed, Cylinder* out) {
  const std::size_t n = P.size();
  constexpr std::size_t kSample = 1024;
  const Vec3 c0 = Centroid(P);
  Points3 Q;
  if (n <= kSample) {
    for (const auto& x : P) Q.push_back(x - c0);
  } else {
    std::vector<int> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    Rng rng(DeriveSeed(seed, "cylinder_robust_start"));
    for (std::size_t k = 0; k < kSample; ++k) {
      const std::size_t j = k + static_cast<std::size_t>(rng.Below(n - k));
      std::swap(idx[k], idx[j]);
      Q.push_back(P[idx[k]] - c0);
    }
  }
  // Coarse: a Fibonacci grid over the upper hemisphere (about 6.4 degrees apart), scored on
  // the first 256 points of the (random) subsample with one circle fit each.
  Projector coarse{Q, std::min<std::size_t>(Q.size(), 256), false, {}, {}};
  constexpr int kGrid = 500;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<std::pair<double, Vec3>> scored;
  scored.reserve(kGrid);
  for (int i = 0; i < kGrid; ++i) {
    const double z = (i + 0.5) / kGrid;
    const double rr = std::sqrt(std::max(0.0, 1 - z * z));
    const double phi = golden * i;
    const Vec3 d(rr * std::cos(phi), rr * std::sin(phi), z);
    scored.emplace_back(coarse.Score(d), d);
  }
  // Fine: the best three, each refined by a pattern search on the whole subsample with the
  // trimmed circle fit, down to 0.05 degrees (the least-squares refinement does the rest).
  Projector proj{Q, Q.size(), true, {}, {}};
  const std::size_t keep = std::min<std::size_t>(3, scored.size());
  std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(keep),
                    scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  double best = std::numeric_limits<double>::infinity();
  Vec3 best_d = Vec3::UnitZ();
  for (std::size_t k = 0; k < keep; ++k) {
    Vec3 d = scored[k].second;
    double s = proj.Score(d);
    if (!std::isfinite(s)) continue;
    // Shrinking pattern search over tilts about two perpendicular directions.
    for (double step = 0.06; step > 1e-3;) {
      Vec3 e1, e2;
      Basis(d, &e1, &e2);
      bool moved = false;
      for (const Vec3& e : {e1, Vec3(-e1), e2, Vec3(-e2)}) {
        const Vec3 cand = (d + step * e).normalized();
        const double sc = proj.Score(cand);
        if (sc < s) {
          s = sc;
          d = cand;
          moved = true;
          break;
        }
      }
      if (!moved) step *= 0.5;
    }
    if (s < best) {
      best = s;
      best_d = d;
    }
  }
  if (!std::isfinite(best)) return false;
  Vec2 c;
  double r;
  proj.Score(best_d, &c, &r);
  Vec3 e1, e2;
  Basis(best_d, &e1, &e2);
  out->point = c0 + c.x() * e1 + c.y() * e2;
  out->axis = best_d;
  out->radius = r;
  return true;
}

RefineReport RefineLeastSquares(const Points3& P, const std::vector<int>* idx,
                                const Options& options, Cylinder* c) {
  RefineReport rep;
  const std::size_t m = idx ? idx->size() : P.size();
  auto at = [&](std::size_t j) -> const Vec3& { return idx ? P[(*idx)[j]] : P[j]; };
  Vec3 cu = Vec3::Zero();
  for (std::size_t j = 0; j < m; ++j) cu += at(j);
  cu /= static_cast<double>(m);
  Vec3 d = c->axis.normalized();
  Vec3 p = c->point - cu;
  p -= d * d.dot(p);
  double R = c->radius;
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  using Mat5 = Eigen::Matrix<double, 5, 5>;
  auto cost_of = [&](const Vec3& pp, const Vec3& dd, double RR) {
    double s = 0;
    for (std::size_t j = 0; j < m; ++j) {
      const Vec3 w = at(j) - cu - pp;
      const double res = (w - w.dot(dd) * dd).norm() - RR;
      s += res * res;
    }
    return s;
  };
  double lambda = 1e-4;
  rep.termination = Termination::kMaxIterations;
  double cost = 0;
  for (rep.iterations = 0; rep.iterations < options.max_iterations; ++rep.iterations) {
    Vec3 e1, e2;
    Basis(d, &e1, &e2);
    Mat5 JtJ = Mat5::Zero();
    Vec5 Jtr = Vec5::Zero();
    cost = 0;
    for (std::size_t j = 0; j < m; ++j) {
      const Vec3 w = at(j) - cu - p;
      const double t = w.dot(d);
      const Vec3 q = w - t * d;
      const double rho = q.norm();
      const double res = rho - R;
      double n1 = 0, n2 = 0;
      if (rho > 0) {
        n1 = q.dot(e1) / rho;
        n2 = q.dot(e2) / rho;
      }
      Vec5 J;
      J << -n1, -n2, -t * n1, -t * n2, -1.0;
      JtJ.selfadjointView<Eigen::Lower>().rankUpdate(J);
      Jtr += J * res;
      cost += res * res;
    }
    JtJ = JtJ.selfadjointView<Eigen::Lower>();
    if (cost <= 1e-30 * static_cast<double>(m) * (1 + R * R)) {
      rep.termination = Termination::kConverged;
      break;
    }
    bool accepted = false;
    while (!accepted) {
      Mat5 A = JtJ;
      for (int k = 0; k < 5; ++k) A(k, k) += lambda * std::max(JtJ(k, k), 1e-30);
      const Vec5 delta = A.ldlt().solve(-Jtr);
      if (!delta.allFinite()) {
        lambda *= 10;
        if (lambda > 1e16) break;
        continue;
      }
      Vec3 p2 = p + delta(0) * e1 + delta(1) * e2;
      const Vec3 d2 = (d + delta(2) * e1 + delta(3) * e2).normalized();
      const double R2 = R + delta(4);
      p2 -= d2 * d2.dot(p2);
      const double cost2 = cost_of(p2, d2, R2);
      if (cost2 <= cost) {
        p = p2;
        d = d2;
        R = R2;
        accepted = true;
        lambda = std::max(lambda * 0.1, 1e-12);
        const double step = (std::fabs(delta(0)) + std::fabs(delta(1)) + std::fabs(delta(4))) /
                                (1 + std::fabs(R)) +
                            std::fabs(delta(2)) + std::fabs(delta(3));
        if (step <= options.tolerance) {
          rep.termination = Termination::kConverged;
          cost = cost2;
        }
      } else {
        lambda *= 10;
        if (lambda > 1e16) break;
      }
    }
    if (!accepted) {  // no decrease possible any more: at the minimum to rounding
      rep.termination = Termination::kConverged;
      break;
    }
    if (rep.termination == Termination::kConverged) {
      ++rep.iterations;
      break;
    }
  }
  rep.cost = cost;
  c->point = p + cu;
  c->axis = d;
  c->radius = R;
  return rep;
}

Result LeastSquares::Fit(const Points3& P, const Normals3* N, const Options& options) const {
  Result r;
  Stopwatch watch;
  if (!CheckInput(P, N, options, 6, &r)) return r;
  Cylinder c;
  if (!RobustStart(P, options.seed, &c)) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "no projection direction gives a circle";
    return r;
  }
  const RefineReport rep = RefineLeastSquares(P, nullptr, options, &c);
  r.cylinder = c;
  r.summary.termination = rep.termination;
  r.summary.iterations = rep.iterations;
  Finish(P, P, options, &r);
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::cylinder
