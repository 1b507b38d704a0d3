#include "algorithms/cylinder/least_squares.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "algorithms/circle/kasa.h"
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

void RefineCircle(const std::vector<Vec2>& q, const std::vector<char>& keep, Vec2* center,
                  double* radius, int max_iterations = 30);

// Kasa fit, residuals, refit without points beyond 3 median residuals. Returns the median
// geometric residual of the refit (infinity if degenerate).
// Circle through three points; false if (nearly) collinear.
bool Circumcircle(const Vec2& a, const Vec2& b, const Vec2& c, Vec2* center, double* radius) {
  const Vec2 u = b - a, v = c - a;
  const double d = 2 * (u.x() * v.y() - u.y() * v.x());
  const double scale = u.squaredNorm() * v.squaredNorm();
  if (!(d * d > 1e-20 * scale) || !(scale > 0)) return false;
  const Vec2 o((v.y() * u.squaredNorm() - u.y() * v.squaredNorm()) / d,
               (u.x() * v.squaredNorm() - v.x() * u.squaredNorm()) / d);
  *center = a + o;
  *radius = o.norm();
  return std::isfinite(*radius);
}

// Least median of squares over fixed random triples of the first kLmedsPoints points: the
// initial circle of the trimmed fit, so that outliers cannot poison the algebraic fit.
constexpr int kLmedsPoints = 64, kTriples = 16;
bool LmedsCircle(const std::vector<Vec2>& q, Vec2* center, double* radius) {
  static const std::vector<std::array<int, 3>> triples = [] {
    std::vector<std::array<int, 3>> t;
    Rng rng(0x5eed);
    while (static_cast<int>(t.size()) < kTriples) {
      const int i = static_cast<int>(rng.Below(kLmedsPoints));
      const int j = static_cast<int>(rng.Below(kLmedsPoints));
      const int k = static_cast<int>(rng.Below(kLmedsPoints));
      if (i != j && j != k && i != k) t.push_back({i, j, k});
    }
    return t;
  }();
  const int m = static_cast<int>(std::min<std::size_t>(q.size(), kLmedsPoints));
  if (m < kLmedsPoints) return FitCircleKasa(q, center, radius);
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> res(static_cast<std::size_t>(m));
  for (const auto& t : triples) {
    Vec2 c;
    double r;
    if (!Circumcircle(q[t[0]], q[t[1]], q[t[2]], &c, &r)) continue;
    // The median (the (m/2)-th smallest) is below the best so far only if more than m/2
    // residuals are: a count, where the selection would cost several passes.
    int below = 0;
    for (int j = 0; j < m; ++j) {
      res[j] = std::fabs((q[j] - c).norm() - r);
      below += res[j] < best;
    }
    if (below <= m / 2) continue;
    const double med = Median(res);
    if (med < best) {
      best = med;
      *center = c;
      *radius = r;
    }
  }
  return std::isfinite(best) || FitCircleKasa(q, center, radius);
}

double TrimmedCircle(const std::vector<Vec2>& q, Vec2* center, double* radius,
                     std::vector<double>* scratch, bool geometric) {
  if (!LmedsCircle(q, center, radius)) return std::numeric_limits<double>::infinity();
  auto& res = *scratch;
  res.resize(q.size());
  auto residuals = [&] {
    for (std::size_t j = 0; j < q.size(); ++j)
      res[j] = std::fabs((q[j] - *center).norm() - *radius);
  };
  residuals();
  std::vector<double> tmp = res;
  double med = Median(tmp);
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
  residuals();
  if (geometric) {
    // The algebraic fit's pull toward far points and small radii, removed by a few
    // geometric iterations on the points within 3 median residuals.
    tmp = res;
    med = Median(tmp);
    std::vector<char> keep(q.size());
    for (std::size_t j = 0; j < q.size(); ++j) keep[j] = res[j] <= 3 * med;
    RefineCircle(q, keep, center, radius, 4);
    residuals();
  }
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

// Geometric circle fit (Gauss-Newton on |q - c| - r) of the points with `keep` set, from
// (*center, *radius). The Kasa fit is biased toward small radii on short noisy arcs; this
// removes the bias before the 3-D refinement starts.
void RefineCircle(const std::vector<Vec2>& q, const std::vector<char>& keep, Vec2* center,
                  double* radius, int max_iterations) {
  Eigen::Vector3d x(center->x(), center->y(), *radius);
  auto cost = [&](const Eigen::Vector3d& y) {
    double s = 0;
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (!keep[j]) continue;
      const double r = (q[j] - y.head<2>()).norm() - y(2);
      s += r * r;
    }
    return s;
  };
  double c0 = cost(x);
  for (int it = 0; it < max_iterations; ++it) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (!keep[j]) continue;
      const Vec2 d = q[j] - x.head<2>();
      const double rho = d.norm();
      if (!(rho > 0)) continue;
      const Eigen::Vector3d J(-d.x() / rho, -d.y() / rho, -1.0);
      A += J * J.transpose();
      b -= J * (rho - x(2));
    }
    const Eigen::Vector3d step = A.ldlt().solve(b);
    if (!step.allFinite()) break;
    const Eigen::Vector3d y = x + step;
    const double c1 = cost(y);
    if (!(c1 < c0) || !(y(2) > 0)) break;
    x = y;
    c0 = c1;
    if (step.norm() <= 1e-10 * (1 + x(2))) break;
  }
  *center = x.head<2>();
  *radius = x(2);
}

}  // namespace

bool FitCircleKasa(const std::vector<Vec2>& q, Vec2* center, double* radius) {
  if (q.size() < 3) return false;
  const circle::Result r = circle::Kasa().Fit(q, circle::Options{});
  if (!IsUsable(r.summary.termination) || !(r.circle.radius > 0) ||
      !std::isfinite(r.circle.radius) || !r.circle.center.allFinite())
    return false;
  *center = r.circle.center;
  *radius = r.circle.radius;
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

namespace {

// The centred seeded subsample of the start.
Points3 StartSample(const Points3& P, std::uint64_t seed, Vec3* centroid) {
  const std::size_t n = P.size();
  constexpr std::size_t kSample = 1024;
  const Vec3 c0 = Centroid(P);
  *centroid = c0;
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
  return Q;
}

}  // namespace

double StartScore(const Points3& P, const Vec3& axis, std::uint64_t seed, bool coarse) {
  Vec3 c0;
  const Points3 Q = StartSample(P, seed, &c0);
  Projector proj{Q, coarse ? std::min<std::size_t>(Q.size(), 192) : Q.size(), !coarse, {}, {}};
  return proj.Score(axis.normalized());
}

bool RobustStart(const Points3& P, std::uint64_t seed, Cylinder* out) {
  Vec3 c0;
  const Points3 Q = StartSample(P, seed, &c0);
  // Coarse: a Fibonacci grid over the upper hemisphere (about 8 degrees apart), scored on
  // the first 192 points of the (random) subsample with one circle fit each.
  Projector coarse{Q, std::min<std::size_t>(Q.size(), 192), false, {}, {}};
  constexpr int kGrid = 300;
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
  // Fine: the best five, each turned into a cylinder (the circle refined geometrically) and
  // refined by least squares on the subsample points within three median residuals, twice;
  // the winner has the smallest median residual over the subsample.
  Projector proj{Q, Q.size(), true, {}, {}};
  const std::size_t keep = std::min<std::size_t>(5, scored.size());
  std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(keep),
                    scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Options lm;
  lm.max_iterations = 25;
  lm.tolerance = 1e-9;
  double best = std::numeric_limits<double>::infinity();
  Cylinder best_c;
  std::vector<double> res(Q.size());
  std::vector<int> idx;
  for (std::size_t k = 0; k < keep; ++k) {
    if (!std::isfinite(scored[k].first)) continue;
    const Vec3 d = scored[k].second;
    Vec2 c;
    double r;
    if (!std::isfinite(proj.Score(d, &c, &r))) continue;
    Vec3 e1, e2;
    Basis(d, &e1, &e2);
    Cylinder cyl{c.x() * e1 + c.y() * e2, d, r};
    double med = 0;
    for (int round = 0; round < 3; ++round) {
      for (std::size_t j = 0; j < Q.size(); ++j) res[j] = std::fabs(Residual(cyl, Q[j]));
      std::vector<double> tmp = res;
      med = Median(tmp);
      if (round == 2) break;
      idx.clear();
      for (std::size_t j = 0; j < Q.size(); ++j)
        if (res[j] <= 3 * med) idx.push_back(static_cast<int>(j));
      if (idx.size() < 6) break;
      Cylinder trial = cyl;
      RefineLeastSquares(Q, &idx, lm, &trial);
      if (!(trial.radius > 0) || !trial.point.allFinite() || !trial.axis.allFinite()) break;
      cyl = trial;
    }
    if (med < best) {
      best = med;
      best_c = cyl;
    }
  }
  if (!std::isfinite(best)) return false;
  out->point = best_c.point + c0;
  out->axis = best_c.axis.normalized();
  out->radius = best_c.radius;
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
      // The lower triangle of J J^T, as Eigen's rankUpdate forms it (the same products and
      // sums), written out: the generic call is not inlined and cost half of this loop.
      for (int a = 0; a < 5; ++a)
        for (int b = a; b < 5; ++b) JtJ(b, a) += J(a) * J(b);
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
        const double step =
            (std::fabs(delta(0)) + std::fabs(delta(1)) + std::fabs(delta(4))) / (1 + std::fabs(R)) +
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
