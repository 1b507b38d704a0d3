#include "algorithms/holes/geometry.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

#include "algorithms/circle/fit3d.h"
#include "algorithms/cylinder/fitter.h"
#include "algorithms/cylinder/least_squares.h"
#include "algorithms/plane/fitter.h"
#include "algorithms/spatial/grid.h"

namespace castbench::holes::internal {

namespace {

Vec3 AxisFoot(const cylinder::Cylinder& c, const Vec3& x) {
  return c.point + c.axis * c.axis.dot(x - c.point);
}

// An orthonormal pair perpendicular to a.
void Perp(const Vec3& a, Vec3* u, Vec3* v) { circle::PlaneBasis(a, u, v); }

}  // namespace

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  const std::size_t k = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

double SecondHarmonic(const std::vector<double>& phi, const std::vector<double>& v) {
  const std::size_t n = std::min(phi.size(), v.size());
  if (n < 6) return 0;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x(1, std::cos(2 * phi[i]), std::sin(2 * phi[i]));
    M += x * x.transpose();
    y += x * v[i];
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(M);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-9)) return 0;
  const Eigen::Vector3d c = ldlt.solve(y);
  double rss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = v[i] - c(0) - c(1) * std::cos(2 * phi[i]) - c(2) * std::sin(2 * phi[i]);
    rss += e * e;
  }
  const Eigen::Matrix2d C = rss / static_cast<double>(n - 3) *
                            ldlt.solve(Eigen::Matrix3d::Identity()).bottomRightCorner<2, 2>();
  const Eigen::Vector2d ab = c.tail<2>();
  const double amp = ab.norm();
  // The amplitude's standard error along (a, b); with no amplitude, the mean of the two.
  const double var = amp > 0 ? ab.dot(C * ab) / (amp * amp) : 0.5 * C.trace();
  if (!std::isfinite(amp) || !std::isfinite(var)) return 0;
  return amp + std::sqrt(std::max(var, 0.0));
}

double Coverage(const Points3& pts, const Vec3& c, const Vec3& axis, int nbins) {
  constexpr double kPi = 3.14159265358979323846;
  Vec3 u, v;
  circle::PlaneBasis(axis, &u, &v);
  std::vector<char> bins(static_cast<std::size_t>(nbins), 0);
  for (const auto& p : pts) {
    const Vec3 d = p - c;
    const double ang = std::atan2(v.dot(d), u.dot(d)) + kPi;
    const int b = static_cast<int>(ang / (2 * kPi) * nbins);
    bins[static_cast<std::size_t>(std::clamp(b, 0, nbins - 1))] = 1;
  }
  return static_cast<double>(std::count(bins.begin(), bins.end(), 1)) / nbins;
}

std::vector<std::pair<double, double>> OpenGaps(const Points3& pts, const Vec3& c, const Vec3& axis,
                                                double link) {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<std::pair<double, double>> gaps;
  if (pts.empty()) {
    gaps.emplace_back(-kPi, kPi);
    return gaps;
  }
  Vec3 u, v;
  circle::PlaneBasis(axis, &u, &v);
  std::vector<std::pair<double, Vec3>> a;
  a.reserve(pts.size());
  for (const auto& p : pts) {
    const Vec3 d = p - c;
    a.emplace_back(std::atan2(v.dot(d), u.dot(d)), p);
  }
  std::sort(a.begin(), a.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (std::size_t k = 0; k < a.size(); ++k) {
    const bool wrap = k + 1 == a.size();
    const auto& next = a[wrap ? 0 : k + 1];
    if ((next.second - a[k].second).norm() > link || a.size() == 1)
      gaps.emplace_back(a[k].first, next.first + (wrap ? 2 * kPi : 0));
  }
  return gaps;
}

double WidestGap(std::vector<double> angles) {
  constexpr double kPi = 3.14159265358979323846;
  if (angles.size() < 2) return 2 * kPi;
  for (double& a : angles) a = std::remainder(a, 2 * kPi);
  std::sort(angles.begin(), angles.end());
  double widest = angles.front() + 2 * kPi - angles.back();
  for (std::size_t k = 1; k < angles.size(); ++k)
    widest = std::max(widest, angles[k] - angles[k - 1]);
  return widest;
}

Vec3 Face::NormalAt(const Vec3& x) const {
  if (type == FaceType::kPlane) return normal;
  Vec3 d = x - AxisFoot(body, x);
  const double n = d.norm();
  if (!(n > 0)) return normal;
  return sign * d / n;
}

double Face::Offset(const Vec3& x) const {
  if (type == FaceType::kPlane) return normal.dot(x - point);
  return sign * ((x - AxisFoot(body, x)).norm() - body.radius);
}

Vec3 Face::Project(const Vec3& x) const { return x - Offset(x) * NormalAt(x); }

bool Face::Pierce(const Vec3& o, const Vec3& d, Vec3* x) const {
  if (type == FaceType::kPlane) {
    const double den = normal.dot(d);
    if (std::abs(den) < 1e-12) return false;
    *x = o + d * (normal.dot(point - o) / den);
    return true;
  }
  // |((o + t d) - p) x a|^2 = R^2, the root nearest t = 0.
  const Vec3 a = body.axis;
  const Vec3 w = (o - body.point) - a * a.dot(o - body.point);
  const Vec3 e = d - a * a.dot(d);
  const double A = e.squaredNorm(), B = 2 * w.dot(e),
               C = w.squaredNorm() - body.radius * body.radius;
  if (A < 1e-18) return false;
  const double disc = B * B - 4 * A * C;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  const double t1 = (-B - s) / (2 * A), t2 = (-B + s) / (2 * A);
  *x = o + d * (std::abs(t1) < std::abs(t2) ? t1 : t2);
  return true;
}

bool FitFace(const Points3& pts, const Vec3& reference, double min_radius, double max_radius,
             Face* face, double cylinder_gain) {
  if (pts.size() < 10) return false;
  const plane::Result pl = plane::Fitters().Get("least_squares").Fit(pts, plane::Options{});
  if (!IsUsable(pl.summary.termination)) return false;
  Face f;
  f.type = FaceType::kPlane;
  f.point = pl.plane.point;
  f.normal = pl.plane.normal.dot(reference) < 0 ? -pl.plane.normal : pl.plane.normal;
  f.rms = pl.summary.rms;
  f.points = pts.size();
  *face = f;
  if (pts.size() < 30 || !(pl.summary.rms > 0)) return true;
  // The cylinder only where curvature shows: the quadric height field over the plane,
  // w = a u^2 + b uv + c v^2 + d u + e v + f (linear least squares, the plane's frame about the
  // centroid), must fit below cylinder_gain times the plane's RMS, as the cylinder must (a
  // cylinder of radius over the annulus's is a quadric to second order). The robust cylinder
  // fit costs far more, and most faces about holes are flat.
  // The quadric's start for the cylinder, kept for the refit below: the axis along its
  // principal direction of least curvature, through the centre of its greatest curvature
  // above the surface point over the centroid.
  std::optional<cylinder::Cylinder> quad_start;
  double quad_rms = 0;
  {
    Vec3 u, v;
    circle::PlaneBasis(pl.plane.normal, &u, &v);
    Vec3 m = Vec3::Zero();
    for (const auto& p : pts) m += p;
    m /= static_cast<double>(pts.size());
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    double ww = 0;
    for (const auto& p : pts) {
      const Vec3 d = p - m;
      const double x = d.dot(u), y = d.dot(v), w = d.dot(pl.plane.normal);
      Eigen::Matrix<double, 6, 1> row;
      row << x * x, x * y, y * y, x, y, 1;
      A.selfadjointView<Eigen::Lower>().rankUpdate(row);
      b += row * w;
      ww += w * w;
    }
    const Eigen::Matrix<double, 6, 6> full = A.selfadjointView<Eigen::Lower>();
    const Eigen::Matrix<double, 6, 1> coef = full.ldlt().solve(b);
    // Residual sum of squares of the normal equations' solution: w.w - 2 c.b + c.A c.
    const double sse = ww - 2 * coef.dot(b) + coef.dot(full * coef);
    quad_rms = std::sqrt(std::max(0.0, sse) / static_cast<double>(pts.size()));
    if (coef.allFinite() && !(quad_rms < cylinder_gain * pl.summary.rms)) return true;
    if (coef.allFinite()) {
      Eigen::Matrix2d H;
      H << 2 * coef(0), coef(1), coef(1), 2 * coef(2);
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(H);
      const int big = std::abs(es.eigenvalues()(1)) >= std::abs(es.eigenvalues()(0)) ? 1 : 0;
      const double k = es.eigenvalues()(big);
      const Eigen::Vector2d e = es.eigenvectors().col(1 - big);
      const Vec3 ns = (pl.plane.normal - coef(3) * u - coef(4) * v).normalized();
      Vec3 a = e.x() * u + e.y() * v;
      a -= ns * ns.dot(a);
      if (std::abs(k) * max_radius > 1 && a.norm() > 0.5) {
        cylinder::Cylinder q;
        q.point = m + coef(5) * pl.plane.normal + ns / k;
        q.axis = a.normalized();
        q.radius = 1 / std::abs(k);
        quad_start = q;
      }
    }
  }
  cylinder::Options co;
  co.max_radius = max_radius;
  const cylinder::Result cr = cylinder::Fitters().Get("robust_least_squares").Fit(pts, nullptr, co);
  cylinder::Cylinder body = cr.cylinder;
  double body_rms = cr.summary.rms;
  // The robust start searches directions for a circle, and on a shallow patch (an annulus of
  // 8 mm on a body of 61 mm, seen at 65 degrees) it can settle in a wrong minimum: R 86.5 mm
  // at an RMS of 0.082 mm where the quadric fits to 0.015 mm, the face 0.28 mm off at the
  // hole's centre. A cylinder of the body's radius is a quadric to second order, so its RMS
  // is near the quadric's; where it is over twice that, the cylinder is refitted by least
  // squares from the quadric's start and taken if its RMS over the points is lower.
  if (IsUsable(cr.summary.termination) && quad_start && cr.summary.rms > 2 * quad_rms) {
    cylinder::Cylinder q = *quad_start;
    const cylinder::RefineReport rep = cylinder::RefineLeastSquares(pts, nullptr, co, &q);
    const double q_rms = cylinder::Rms(q, pts);
    if (IsUsable(rep.termination) && q.axis.allFinite() && q_rms < cylinder::Rms(body, pts)) {
      body = q;
      body_rms = q_rms;
    }
  }
  if (!IsUsable(cr.summary.termination) || !(body.radius > min_radius) ||
      !(body.radius < max_radius) || !(body_rms < cylinder_gain * pl.summary.rms))
    return true;
  Face c;
  c.type = FaceType::kCylinder;
  c.body = body;
  c.rms = body_rms;
  c.points = pts.size();
  // Orient: the normal at the points' centroid agrees with the reference.
  Vec3 m = Vec3::Zero();
  for (const auto& p : pts) m += p;
  m /= static_cast<double>(pts.size());
  const Vec3 radial = (m - AxisFoot(c.body, m)).normalized();
  c.sign = radial.dot(reference) >= 0 ? 1 : -1;
  c.normal = c.sign * radial;
  c.point = c.Project(m);
  *face = c;
  return true;
}

int LevenbergMarquardt(const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd*)>& fn,
                       int m, Eigen::VectorXd* x, int max_iterations) {
  const int n = static_cast<int>(x->size());
  Eigen::VectorXd r(m), r2(m);
  fn(*x, &r);
  if (!r.allFinite()) return -1;
  double cost = r.squaredNorm(), lambda = 1e-3;
  Eigen::MatrixXd J(m, n);
  int it = 0;
  for (; it < max_iterations; ++it) {
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd xp = *x;
      const double step = 1e-7 * std::max(1.0, std::abs((*x)(j)));
      xp(j) += step;
      fn(xp, &r2);
      J.col(j) = (r2 - r) / step;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd dx = A.ldlt().solve(-g);
      if (!dx.allFinite()) return -1;
      Eigen::VectorXd xn = *x + dx;
      fn(xn, &r2);
      const double c2 = r2.allFinite() ? r2.squaredNorm() : INFINITY;
      if (c2 < cost) {
        const bool small = dx.norm() <= 1e-12 * (1 + x->norm()) || cost - c2 <= 1e-15 * cost;
        *x = xn;
        r = r2;
        cost = c2;
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        if (small) return it + 1;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;  // no descent: at a minimum within precision
  }
  return it;
}

Cutter FitCutter(const Face& face, const Points3& rim, const Vec3& c0, double r0) {
  Cutter out;
  if (rim.size() < 5) return out;
  // Parameters: the pierce point as a 2D offset in the tangent plane at the start (then
  // projected onto the face), and the radius.
  const Vec3 s0 = face.Project(c0);
  const Vec3 n0 = face.NormalAt(s0);
  Vec3 u, v;
  Perp(n0, &u, &v);
  auto pierce = [&](const Eigen::VectorXd& x, Vec3* c, Vec3* n) {
    *c = face.Project(s0 + x(0) * u + x(1) * v);
    *n = face.NormalAt(*c);
  };
  auto fn = [&](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
    Vec3 c, n;
    pierce(x, &c, &n);
    for (std::size_t i = 0; i < rim.size(); ++i)
      (*r)(static_cast<long>(i)) = (rim[i] - c).cross(n).norm() - x(2);
  };
  Eigen::VectorXd x(3);
  x << 0, 0, r0;
  if (LevenbergMarquardt(fn, static_cast<int>(rim.size()), &x) < 0) return out;
  Eigen::VectorXd r(rim.size());
  fn(x, &r);
  if (!x.allFinite() || !(x(2) > 0)) return out;
  pierce(x, &out.center, &out.axis);
  out.radius = x(2);
  out.rms = std::sqrt(r.squaredNorm() / static_cast<double>(rim.size()));
  out.ok = true;
  return out;
}

Wall FitWall(const Points3& all, const Vec3& p0, const Vec3& a0, double r0, double cutoff) {
  Wall w;
  Points3 pts = all;
  Vec3 p = p0, a = a0.normalized();
  double rad = r0;
  for (int round = 0; round < 4; ++round) {
    if (pts.size() < 12) return w;
    Vec3 u, v;
    Perp(a, &u, &v);
    const Vec3 pc = p, ac = a;
    auto model = [&](const Eigen::VectorXd& x, Vec3* pp, Vec3* aa) {
      *aa = (ac + x(0) * u + x(1) * v).normalized();
      *pp = pc + x(2) * u + x(3) * v;
    };
    auto fn = [&](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
      Vec3 pp, aa;
      model(x, &pp, &aa);
      for (std::size_t i = 0; i < pts.size(); ++i)
        (*r)(static_cast<long>(i)) = (pts[i] - pp).cross(aa).norm() - x(4);
    };
    Eigen::VectorXd x(5);
    x << 0, 0, 0, 0, rad;
    if (LevenbergMarquardt(fn, static_cast<int>(pts.size()), &x) < 0 || !x.allFinite()) return w;
    model(x, &p, &a);
    rad = x(4);
    if (!(rad > 0)) return w;
    // Robust scale over every candidate; keep those within cutoff scales.
    std::vector<double> res(all.size()), absdev(all.size());
    for (std::size_t i = 0; i < all.size(); ++i) res[i] = (all[i] - p).cross(a).norm() - rad;
    const double med = Median(res);
    for (std::size_t i = 0; i < all.size(); ++i) absdev[i] = std::abs(res[i] - med);
    const double scale = std::max(1.4826 * Median(absdev), 1e-6);
    Points3 next;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (std::abs(res[i] - med) <= cutoff * scale) next.push_back(all[i]);
    const bool same = next.size() == pts.size();
    pts.swap(next);
    if (same) break;
  }
  double ss = 0;
  for (const auto& q : pts) {
    const double e = (q - p).cross(a).norm() - rad;
    ss += e * e;
  }
  w.point = p;
  w.axis = a.dot(a0) < 0 ? -a : a;
  w.radius = rad;
  w.used = pts.size();
  w.inliers = pts;
  w.rms = pts.empty() ? 0 : std::sqrt(ss / static_cast<double>(pts.size()));
  w.ok = std::isfinite(w.rms) && pts.size() >= 12;
  return w;
}

Ellipse FitEllipse(const Points2& q) {
  Ellipse e;
  const std::size_t n = q.size();
  if (n < 6) return e;
  Vec2 c = Vec2::Zero();
  for (const auto& p : q) c += p;
  c /= static_cast<double>(n);
  double scale = 0;
  for (const auto& p : q) scale += (p - c).norm();
  scale /= static_cast<double>(n);
  if (!(scale > 0) || !std::isfinite(scale)) return e;
  // Scatter blocks of the quadratic [x^2, xy, y^2] and linear [x, y, 1] parts.
  Eigen::Matrix3d S1 = Eigen::Matrix3d::Zero(), S2 = Eigen::Matrix3d::Zero(),
                  S3 = Eigen::Matrix3d::Zero();
  for (const auto& p : q) {
    const Vec2 u = (p - c) / scale;
    const Eigen::Vector3d d1(u.x() * u.x(), u.x() * u.y(), u.y() * u.y()), d2(u.x(), u.y(), 1);
    S1 += d1 * d1.transpose();
    S2 += d1 * d2.transpose();
    S3 += d2 * d2.transpose();
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(S3);
  if (!lu.isInvertible()) return e;
  const Eigen::Matrix3d T = -lu.solve(S2.transpose());
  const Eigen::Matrix3d M = S1 + S2 * T;
  // C1^-1 M, with C1 the constraint 4ac - b^2 = 1.
  Eigen::Matrix3d R;
  R.row(0) = M.row(2) / 2;
  R.row(1) = -M.row(1);
  R.row(2) = M.row(0) / 2;
  const Eigen::EigenSolver<Eigen::Matrix3d> es(R);
  if (es.info() != Eigen::Success) return e;
  Eigen::Vector3d a1 = Eigen::Vector3d::Zero();
  bool found = false;
  double best = 0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d v = es.eigenvectors().col(k).real();
    const double cond = 4 * v(0) * v(2) - v(1) * v(1);
    if (cond > best) {
      best = cond;
      a1 = v;
      found = true;
    }
  }
  if (!found) return e;
  const Eigen::Vector3d a2 = T * a1;
  const double A = a1(0), B = a1(1), C = a1(2), D = a2(0), E = a2(1), F = a2(2);
  Eigen::Matrix2d Q;
  Q << A, B / 2, B / 2, C;
  const Eigen::Vector2d o = Q.ldlt().solve(Eigen::Vector2d(-D / 2, -E / 2));
  if (!o.allFinite()) return e;
  const double k =
      -(A * o.x() * o.x() + B * o.x() * o.y() + C * o.y() * o.y() + D * o.x() + E * o.y() + F);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> qs(Q);  // ascending
  const double l0 = qs.eigenvalues()(0), l1 = qs.eigenvalues()(1);
  if (!(l0 * k > 0 && l1 * k > 0)) return e;
  // The semi-axis along eigenvector i is sqrt(k / l_i): the major one has the smaller |l|.
  const int mj = std::abs(l0) <= std::abs(l1) ? 0 : 1;
  e.center = c + scale * o;
  e.major = scale * std::sqrt(k / qs.eigenvalues()(mj));
  e.minor = scale * std::sqrt(k / qs.eigenvalues()(1 - mj));
  e.direction = qs.eigenvectors().col(mj).normalized();
  e.ok = std::isfinite(e.major) && std::isfinite(e.minor) && e.minor > 0;
  if (!e.ok) return e;
  // Geometric refinement as the section of a cutter of radius r leaning along tau (axis
  // (tau, 1) / |(tau, 1)|): residual the distance from the axis less r, in the cutter's cross
  // section. The algebraic fit is biased on noisy samples (by a few hundredths of a mm on a
  // jittered 0.2 mm rim), the geometric one is not, to first order.
  const double tan_t = std::sqrt(std::max(0.0, e.major * e.major / (e.minor * e.minor) - 1));
  Eigen::VectorXd x(5);
  x << e.center.x(), e.center.y(), tan_t * e.direction.x(), tan_t * e.direction.y(), e.minor;
  auto fn = [&](const Eigen::VectorXd& y, Eigen::VectorXd* r) {
    const Vec2 tau(y(2), y(3));
    const double n2 = 1 + tau.squaredNorm();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 w = q[i] - Vec2(y(0), y(1));
      const double along = w.dot(tau);
      (*r)(static_cast<Eigen::Index>(i)) =
          std::sqrt(std::max(0.0, w.squaredNorm() - along * along / n2)) - y(4);
    }
  };
  if (LevenbergMarquardt(fn, static_cast<int>(n), &x) >= 0 && x.allFinite() && x(4) > 0) {
    const Vec2 tau(x(2), x(3));
    e.center = Vec2(x(0), x(1));
    e.minor = x(4);
    e.major = x(4) * std::sqrt(1 + tau.squaredNorm());
    if (tau.norm() > 0) e.direction = tau.normalized();
  }
  return e;
}

double SectionResidual(const Ellipse& e, const Vec2& x) {
  const Vec2 d = x - e.center;
  const double along_major = e.direction.dot(d) * e.minor / e.major;
  const double across = e.direction.x() * d.y() - e.direction.y() * d.x();
  return std::hypot(along_major, across) - e.minor;
}

bool PlaneExtendsBeyond(const spatial::Grid& grid, const std::vector<Vec3>& N, const Vec3& point,
                        const Vec3& normal, double tol, double away, double link, double min_points,
                        double min_extent, const std::function<bool(const Vec3&)>& skip) {
  const Points3& P = grid.points();
  if (!(link > 0) || N.size() < P.size()) return false;
  // -1 not tested yet, else whether P[i] is a candidate (each point is tested once).
  std::vector<std::int8_t> cand(P.size(), -1);
  auto candidate = [&](std::size_t i) {
    if (cand[i] >= 0) return cand[i] == 1;
    const Vec3 d = P[i] - point;
    const double z = normal.dot(d);
    bool ok = !(std::abs(z) > tol || (d - z * normal).squaredNorm() <= away * away);
    ok = ok && std::abs(N[i].dot(normal)) >= 0.9;  // not for a zero normal either
    ok = ok && !(skip && skip(P[i]));
    cand[i] = ok ? 1 : 0;
    return ok;
  };
  Vec3 u, v;
  Perp(normal, &u, &v);
  // The patch's in-plane moments, for its narrower extent.
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  double count = 0, next_check = 1024;
  auto add = [&](std::size_t i) {
    const Vec3 d = P[i] - point;
    const Eigen::Vector2d x(u.dot(d), v.dot(d));
    m += x;
    S += x * x.transpose();
    count += 1;
  };
  auto wide = [&]() {
    if (count <= min_points) return false;
    const Eigen::Vector2d mean = m / count;
    const Eigen::Matrix2d C = S / count - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
    return std::sqrt(std::max(es.eigenvalues()(0), 0.0)) >= min_extent;
  };
  auto start = [&]() {
    m.setZero();
    S.setZero();
    count = 0;
    next_check = 1024;
  };
  // Every 1024 points, and at the patch's end.
  auto check = [&](bool end) {
    if (!end && count < next_check) return false;
    while (next_check <= count) next_check += 1024;
    return wide();
  };
  // The patch grows by cells of edge `link` (the hole pipeline passes such a grid; any other
  // gets one): a cell's candidates all join it when one cell next to it holds a candidate
  // within `link` of one of them (within a cell they lie at most sqrt 3 link apart). The cost
  // is a few distance tests per cell, not a neighbour search per point: a patch is hundreds
  // of thousands of points at a fine spacing.
  std::optional<spatial::Grid> own;
  if (!(grid.cell() == link && grid.column_cell() == link)) own.emplace(P, link);
  const spatial::Grid& g = own ? *own : grid;
  const auto& order = g.order();
  const auto& runs = g.runs();
  std::vector<int> queue;
  std::vector<std::uint8_t> reached(runs.size(), 0);
  auto has_candidate = [&](const spatial::Grid::Run& run) {
    for (std::uint32_t t = run.begin; t < run.end; ++t)
      if (candidate(static_cast<std::size_t>(order[t]))) return true;
    return false;
  };
  auto touches = [&](const spatial::Grid::Run& a, const spatial::Grid::Run& b) {
    for (std::uint32_t s = a.begin; s < a.end; ++s) {
      const auto i = static_cast<std::size_t>(order[s]);
      if (cand[i] != 1) continue;
      for (std::uint32_t t = b.begin; t < b.end; ++t) {
        const auto j = static_cast<std::size_t>(order[t]);
        if (candidate(j) && (P[j] - P[i]).squaredNorm() <= link * link) return true;
      }
    }
    return false;
  };
  auto flood = [&](std::size_t seed) {
    start();
    queue.clear();
    queue.push_back(static_cast<int>(seed));
    reached[seed] = 1;
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const spatial::Grid::Run& run = runs[static_cast<std::size_t>(queue[k])];
      for (std::uint32_t t = run.begin; t < run.end; ++t)
        if (cand[static_cast<std::size_t>(order[t])] == 1) add(static_cast<std::size_t>(order[t]));
      g.ForEachRunInBlock(static_cast<std::size_t>(queue[k]), [&](const spatial::Grid::Run& next) {
        const auto j = static_cast<std::size_t>(&next - runs.data());
        if (reached[j] || !has_candidate(next) || !touches(run, next)) return;
        reached[j] = 1;
        queue.push_back(static_cast<int>(j));
      });
      if (check(false)) return true;
    }
    return check(true);
  };
  // Seeds from the cells the slab crosses only (no candidate lies elsewhere): the cost is that
  // of the slab, not of the cloud.
  return !g.ForEachRunInSlab(point, normal, tol, [&](const spatial::Grid::Run& run) {
    const auto k = static_cast<std::size_t>(&run - runs.data());
    return reached[k] || !has_candidate(run) || !flood(k);
  });
}

WallBound WallCenterBound(const Points3& wall, const Vec3& center, const Vec3& axis, const Vec3& u,
                          const Vec3& v) {
  WallBound b;
  // Residual r = |(p - c) x a| - R with c = center + x0 u + x1 v, a = axis + x2 u + x3 v,
  // R = R0 + x4; at x = 0, with d = p - center, t = d.a and n the unit radial direction of
  // d - t a: dr/dx = -(n.u, n.v, t n.u, t n.v, 1).
  Eigen::Matrix<double, 5, 5> JtJ = Eigen::Matrix<double, 5, 5>::Zero();
  for (const auto& p : wall) {
    const Vec3 d = p - center;
    const double t = d.dot(axis);
    const Vec3 w = d - t * axis;
    const double rho = w.norm();
    if (!(rho > 0)) continue;
    const Vec3 n = w / rho;
    Eigen::Matrix<double, 5, 1> j;
    j << n.dot(u), n.dot(v), t * n.dot(u), t * n.dot(v), 1;
    JtJ += j * j.transpose();
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 5, 5>> lu(JtJ);
  if (!lu.isInvertible()) return b;
  const Eigen::Matrix<double, 5, 5> C = lu.inverse();
  if (!C.allFinite()) return b;
  b.across = C.topLeftCorner<2, 2>();
  b.tilt = C.block<2, 2>(2, 2);
  b.valid = b.across.trace() > 0 && b.tilt.trace() > 0;
  return b;
}

bool FuseAxis(const Vec3& axis, const Vec3& u, const Vec3& v, const Eigen::Matrix2d& Cw,
              const Vec3& nf, double var_f, Vec3* fused, double* sd) {
  const double na = nf.dot(axis);
  if (!(na > 0) || !Cw.allFinite() || !(var_f >= 0)) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 * (Cw + Cw.transpose()));
  if (es.info() != Eigen::Success) return false;
  const double mean = std::max(0.5 * es.eigenvalues().sum(), 0.0);
  const Eigen::Vector2d lam = es.eigenvalues().cwiseMax(mean);
  const Eigen::Matrix2d C = es.eigenvectors() * lam.asDiagonal() * es.eigenvectors().transpose();
  const Eigen::Matrix2d Cf = var_f * Eigen::Matrix2d::Identity();
  const Eigen::LLT<Eigen::Matrix2d> sum(C + Cf);
  if (sum.info() != Eigen::Success) return false;
  const Eigen::Vector2d xf(nf.dot(u) / na, nf.dot(v) / na);
  if (!(xf.dot(sum.solve(xf)) <= 9.21)) return false;
  // The mean of 0 (covariance C) and xf (covariance Cf): C (C + Cf)^-1 xf, with covariance
  // C (C + Cf)^-1 Cf.
  const Eigen::Vector2d x = C * sum.solve(xf);
  const Eigen::Matrix2d Cx = C * sum.solve(Cf);
  *fused = (axis + x(0) * u + x(1) * v).normalized();
  *sd = std::sqrt(std::max(0.5 * Cx.trace(), 0.0));
  return true;
}

}  // namespace castbench::holes::internal
