#include "algorithms/segment/segment.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>

#include "algorithms/core/rng.h"
#include "algorithms/cylinder/robust_least_squares.h"
#include "algorithms/normals/normals.h"
#include "algorithms/plane/least_squares.h"
#include "algorithms/spatial/grid.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::segment {

namespace {

constexpr double kPi = 3.14159265358979323846;

// k nearest neighbours (itself excluded) of every working point, by fixed-radius boxes on
// the spatial grid, widened until k are found within the box's inscribed sphere.
void BuildNeighbours(WorkingSet* w, int k, int threads) {
  const std::size_t n = w->points.size();
  w->k = k;
  w->nbr.assign(n * static_cast<std::size_t>(k), -1);
  const double r0 = 2.5 * std::max(w->spacing, 1e-9);
  const spatial::Grid grid(w->points, r0);
  spatial::ParallelFor(n, threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<std::pair<double, int>> buf;
    for (std::size_t i = lo; i < hi; ++i) {
      const Vec3& q = w->points[i];
      for (double r = r0;; r *= 2) {
        buf.clear();
        const double r2 = r * r;
        grid.ForEachInBox(q, r, [&](int j) {
          const double d2 = (w->points[j] - q).squaredNorm();
          if (j != static_cast<int>(i) && d2 <= r2) buf.emplace_back(d2, j);
          return true;
        });
        if (static_cast<int>(buf.size()) >= k || r > 64 * r0 || buf.size() + 1 >= n) break;
      }
      const int m = std::min(k, static_cast<int>(buf.size()));
      std::partial_sort(buf.begin(), buf.begin() + m, buf.end());
      for (int j = 0; j < m; ++j) w->nbr[i * k + j] = buf[j].second;
    }
  });
}

// Local PCA over each point and its neighbours: curvature (surface variation) and, over a
// strided sample, the noise sigma from the smallest eigenvalue (corrected for the 3 degrees
// of freedom the local plane absorbs).
void LocalPca(WorkingSet* w, bool need_curvature, int threads) {
  const std::size_t n = w->points.size();
  const int k = w->k;
  if (need_curvature) w->curvature.assign(n, 0.0);
  const std::size_t stride = std::max<std::size_t>(1, n / 4000);
  std::vector<double> sigma((n + stride - 1) / stride, -1.0);
  spatial::ParallelFor(n, threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      const bool sampled = i % stride == 0;
      if (!need_curvature && !sampled) continue;
      Vec3 m = w->points[i];
      int cnt = 1;
      for (int j = 0; j < k; ++j) {
        const int q = w->nbr[i * k + j];
        if (q < 0) break;
        m += w->points[q];
        ++cnt;
      }
      if (cnt < 4) continue;
      m /= cnt;
      Eigen::Matrix3d C = (w->points[i] - m) * (w->points[i] - m).transpose();
      for (int j = 0; j < k; ++j) {
        const int q = w->nbr[i * k + j];
        if (q < 0) break;
        C += (w->points[q] - m) * (w->points[q] - m).transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      es.computeDirect(C, Eigen::EigenvaluesOnly);
      const Vec3 ev = es.eigenvalues().cwiseMax(0.0);
      if (!(ev.sum() > 0)) continue;
      if (need_curvature) w->curvature[i] = ev(0) / ev.sum();
      if (sampled) sigma[i / stride] = std::sqrt(ev(0) / (cnt - 3));
    }
  });
  std::vector<double> s;
  for (double v : sigma)
    if (v >= 0) s.push_back(v);
  if (s.empty()) {
    w->noise = 0;
    return;
  }
  std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(s.size() / 2), s.end());
  w->noise = s[s.size() / 2];
}

double RegionRms(const Region& r, const Points3& P, const std::vector<int>& idx) {
  if (idx.empty()) return 0;
  double s = 0;
  for (int i : idx) {
    const double d = Distance(r, P[i]);
    s += d * d;
  }
  return std::sqrt(s / static_cast<double>(idx.size()));
}

bool InnerFromNormals(const cylinder::Cylinder& c, const Points3& P, const Normals3& N,
                      const std::vector<int>& idx) {
  long long toward = 0, away = 0;
  for (int i : idx) {
    const Vec3 d = P[i] - c.point;
    const Vec3 radial = d - d.dot(c.axis) * c.axis;
    const double s = N[i].dot(radial);
    if (s < 0) ++toward;
    if (s > 0) ++away;
  }
  return toward > away;
}

// The alternatives that nest a region's primitive, for model selection after the refit.
// Points: at most kAlternativePoints of the region's, by a fixed stride.
constexpr std::size_t kAlternativePoints = 2000;

std::vector<int> Strided(const std::vector<int>& idx) {
  const std::size_t stride = std::max<std::size_t>(1, idx.size() / kAlternativePoints);
  std::vector<int> out;
  out.reserve(idx.size() / stride + 1);
  for (std::size_t t = 0; t < idx.size(); t += stride) out.push_back(idx[t]);
  return out;
}

// Whether two plane regions may be strips of one cylinder (a narrow bore's wall seen in
// pieces, each flat within the tolerance). Each strip's plane is about tangent to the cylinder
// at its centroid, so with the axis along n1 x n2 the centroids' offset across the axis is
// R (n1 - n2) for one radius R (either sign of n2: the planes' signs are arbitrary). And a strip
// of half-width s across the axis lies off its plane by an RMS of about 0.149 s^2 / R (a
// circular arc against its least-squares chord), so its width is bounded by its RMS: a flat face
// wider than that is not a strip of that cylinder. Cheap, before any cylinder fit.
bool PlanesOnOneCylinder(const Points3& P, const Region& a, const Region& b, double spacing,
                         const Options& options) {
  const Vec3 n1 = a.plane.normal;
  Vec3 axis = n1.cross(b.plane.normal);
  if (axis.norm() < std::sin(5 * kPi / 180)) return false;  // parallel: SamePrimitive's case
  axis.normalize();
  const Vec3 c1 = a.plane.point, c2 = b.plane.point;
  Vec3 d = c1 - c2;
  d -= axis.dot(d) * axis;
  for (const double sign : {1.0, -1.0}) {
    const Vec3 dn = n1 - sign * b.plane.normal;
    const double R = d.dot(dn) / dn.squaredNorm();
    if (!(std::abs(R) >= options.min_radius && std::abs(R) <= options.max_radius)) continue;
    if ((d - R * dn).norm() > 0.1 * std::abs(R)) continue;
    bool narrow = true;
    for (const Region* r : {&a, &b}) {
      const Vec3 across = axis.cross(r->plane.normal).normalized();
      double ss = 0;
      const std::vector<int> sub = Strided(r->indices);
      for (int i : sub) ss += std::pow(across.dot(P[i] - r->plane.point), 2);
      const double half = std::sqrt(3 * ss / static_cast<double>(sub.size()));  // uniform
      narrow = narrow && half <= 1.5 * std::sqrt(r->rms * std::abs(R) / 0.149) + spacing;
    }
    if (narrow) return true;
  }
  return false;
}

// The cone that nests a cylinder: radius R + s h at height h along the axis from the axis
// point p (s = tan of the half-angle; s = 0 is the cylinder), fitted by Levenberg-Marquardt
// (numeric Jacobian; 6 parameters: p and the axis each tilt in the two directions normal to
// the start axis, R, s). Returns the orthogonal RMS, (rho - R - s h) / sqrt(1 + s^2).
struct ConeStart {
  Vec3 axis, point;
  double radius, slope;
};

double FitConeFrom(const Points3& P, const std::vector<int>& idx, const ConeStart& start) {
  const Vec3 a0 = start.axis.normalized(), u = a0.unitOrthogonal(), v = a0.cross(u);
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  auto residuals = [&](const Vec6& q, Eigen::VectorXd* r) {
    const Vec3 a = (a0 + q(0) * u + q(1) * v).normalized();
    const Vec3 p = start.point + q(2) * u + q(3) * v;
    const double R = q(4), sl = q(5), scale = 1 / std::sqrt(1 + sl * sl);
    for (std::size_t t = 0; t < idx.size(); ++t) {
      const Vec3 d = P[idx[t]] - p;
      const double h = d.dot(a);
      (*r)(static_cast<Eigen::Index>(t)) = ((d - h * a).norm() - R - sl * h) * scale;
    }
  };
  const auto n = static_cast<Eigen::Index>(idx.size());
  Eigen::VectorXd r(n), rt(n);
  Eigen::MatrixXd J(n, 6);
  Vec6 q = Vec6::Zero();
  q(4) = start.radius;
  q(5) = start.slope;
  residuals(q, &r);
  double cost = r.squaredNorm(), lambda = 1e-3;
  for (int it = 0; it < 100; ++it) {
    for (int c = 0; c < 6; ++c) {
      const double step = 1e-7 * std::max(1.0, std::fabs(q(c)));
      Vec6 qp = q, qm = q;
      qp(c) += step;
      qm(c) -= step;
      residuals(qp, &rt);
      J.col(c) = rt;
      residuals(qm, &rt);
      J.col(c) = (J.col(c) - rt) / (2 * step);
    }
    const Eigen::Matrix<double, 6, 6> H = J.transpose() * J;
    const Vec6 g = J.transpose() * r;
    bool improved = false;
    double gain = 0;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::Matrix<double, 6, 6> A = H;
      A.diagonal() += lambda * H.diagonal().cwiseMax(1e-12);
      const Vec6 dq = A.ldlt().solve(-g);
      if (!dq.allFinite()) break;
      residuals(q + dq, &rt);
      const double c2 = rt.squaredNorm();
      if (std::isfinite(c2) && c2 < cost) {
        gain = cost - c2;
        q += dq;
        r = rt;
        cost = c2;
        lambda = std::max(1e-9, lambda / 10);
        improved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!improved || gain <= 1e-12 * cost) break;
  }
  return std::sqrt(cost / static_cast<double>(n));
}

// The best cone over a few starts: the cylinder with half-angles of either sign, and the cone
// of the normals (a cone's normals all make the same angle with its axis, n . a = sin(theta):
// the axis is the direction of least variance of the normals; every tangent plane passes
// through the apex, n . (apex - x) = 0, linear in the apex).
double ConeRms(const Points3& P, const Normals3& N, const std::vector<int>& idx,
               const cylinder::Cylinder& cyl) {
  std::vector<ConeStart> starts;
  for (double s0 : {0.0, 0.2, -0.2, 1.0, -1.0})
    starts.push_back({cyl.axis, cyl.point, cyl.radius, s0});
  {
    Vec3 mean_n = Vec3::Zero(), centroid = Vec3::Zero();
    for (int i : idx) {
      mean_n += N[i];
      centroid += P[i];
    }
    mean_n /= static_cast<double>(idx.size());
    centroid /= static_cast<double>(idx.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero(), A = Eigen::Matrix3d::Zero();
    Vec3 b = Vec3::Zero();
    for (int i : idx) {
      C += (N[i] - mean_n) * (N[i] - mean_n).transpose();
      A += N[i] * N[i].transpose();
      b += N[i] * N[i].dot(P[i]);
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    const Vec3 a = es.eigenvectors().col(0);
    const Vec3 apex = A.ldlt().solve(b);
    const double sin_t = std::clamp(std::fabs(mean_n.dot(a)), 0.0, 0.99);
    const double h = (centroid - apex).dot(a);
    const double slope = std::copysign(sin_t / std::sqrt(1 - sin_t * sin_t), h);
    const Vec3 p = apex + h * a;
    if (apex.allFinite() && a.allFinite() && std::isfinite(slope))
      starts.push_back({a, p, std::fabs(h * slope), slope});
  }
  double best = std::numeric_limits<double>::infinity();
  for (const ConeStart& s : starts) best = std::min(best, FitConeFrom(P, idx, s));
  return best;
}

// A nesting alternative must cut the RMS by half to win. An extra parameter fitted to noise
// cuts it by a fraction of order (parameters / points), never by half; a wrong primitive's
// systematic residual (a cone's strip within the tolerance of a cylinder) is removed by the
// right one. Tested on at least kAlternativeMin points (fewer leave the cone's six
// parameters too little to be held to).
constexpr double kAlternativeGain = 0.5;
constexpr std::size_t kAlternativeMin = 30;

}  // namespace

std::string_view ToString(PrimitiveType t) {
  return t == PrimitiveType::kPlane ? "plane" : "cylinder";
}

bool Options::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (max_working_points < 100) return fail("max_working_points must be >= 100");
  if (normals_k < 3 || normals_k > 128) return fail("normals_k must be in [3, 128]");
  if (viewpoint && !viewpoint->allFinite()) return fail("viewpoint must be finite");
  if (!std::isfinite(epsilon) || epsilon < 0) return fail("epsilon must be finite and >= 0");
  if (!(normal_angle_deg > 0 && normal_angle_deg < 90))
    return fail("normal_angle_deg must be in (0, 90)");
  if (min_points < 6) return fail("min_points must be >= 6");
  if (!(min_radius > 0 && max_radius > min_radius && std::isfinite(max_radius)))
    return fail("need 0 < min_radius < max_radius (finite)");
  if (threads < 0) return fail("threads must be >= 0");
  return true;
}

bool SamePrimitive(const Region& a, const Region& b) {
  const double cos2 = std::cos(2.0 * kPi / 180);
  if (a.type != b.type) return false;
  if (a.type == PrimitiveType::kPlane) return std::fabs(a.plane.normal.dot(b.plane.normal)) >= cos2;
  const double ra = a.cylinder.radius, rb = b.cylinder.radius;
  return std::fabs(a.cylinder.axis.dot(b.cylinder.axis)) >= cos2 &&
         std::fabs(ra - rb) <= 0.05 * std::max(ra, rb) &&
         cylinder::DistanceToAxis(a.cylinder, b.cylinder.point) <= 0.05 * std::max(ra, rb);
}

double Distance(const Region& r, const Vec3& x) {
  if (r.type == PrimitiveType::kPlane) return std::fabs(r.plane.SignedDistance(x));
  return std::fabs(cylinder::Residual(r.cylinder, x));
}

Vec3 SurfaceNormal(const Region& r, const Vec3& x) {
  if (r.type == PrimitiveType::kPlane) return r.plane.normal;
  const Vec3 d = x - r.cylinder.point;
  const Vec3 radial = d - d.dot(r.cylinder.axis) * r.cylinder.axis;
  const double n = radial.norm();
  return n > 0 ? Vec3(radial / n) : Vec3(r.cylinder.axis.unitOrthogonal());
}

double ArcDegrees(const cylinder::Cylinder& c, const Points3& points, const std::vector<int>& idx) {
  if (idx.empty()) return 0;
  const Vec3 u = c.axis.unitOrthogonal(), v = c.axis.cross(u);
  std::vector<char> bin(360, 0);
  for (int i : idx) {
    const Vec3 d = points[i] - c.point;
    double a = std::atan2(d.dot(v), d.dot(u)) * 180 / kPi;
    if (a < 0) a += 360;
    bin[std::min(359, static_cast<int>(a))] = 1;
  }
  int gap = 0, run = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (int b = 0; b < 360; ++b) {
      run = bin[b] ? 0 : run + 1;
      gap = std::max(gap, std::min(run, 360));
    }
  return 360.0 - gap;
}

bool FitPrimitive(const Points3& points, const Normals3* normals, const std::vector<int>& idx,
                  PrimitiveType type, const Options& options, Region* out) {
  if (idx.size() < 6) return false;
  Region r;
  r.type = type;
  if (type == PrimitiveType::kPlane) {
    const plane::Result p = plane::FitLeastSquaresPlane(points, &idx);
    if (!IsUsable(p.summary.termination)) return false;
    r.plane = p.plane;
  } else {
    Points3 sub;
    sub.reserve(idx.size());
    for (int i : idx) sub.push_back(points[i]);
    cylinder::Options co;
    co.seed = DeriveSeed(options.seed, "segment_cylinder", idx.front());
    co.min_radius = options.min_radius;
    co.max_radius = options.max_radius;
    const cylinder::Result c = cylinder::RobustLeastSquares().Fit(sub, nullptr, co);
    if (!IsUsable(c.summary.termination)) return false;
    if (!(c.cylinder.radius >= options.min_radius && c.cylinder.radius <= options.max_radius))
      return false;
    r.cylinder = c.cylinder;
    if (normals != nullptr) r.inner = InnerFromNormals(r.cylinder, points, *normals, idx);
    r.arc_deg = ArcDegrees(r.cylinder, points, idx);
  }
  r.rms = RegionRms(r, points, idx);
  if (!std::isfinite(r.rms)) return false;
  *out = std::move(r);
  return true;
}

bool FitBest(const Points3& points, const Normals3* normals, const std::vector<int>& idx,
             double noise, const Options& options, Region* out) {
  Region p, c;
  const bool has_p = FitPrimitive(points, normals, idx, PrimitiveType::kPlane, options, &p);
  const double tol = 1.5 * noise;
  if (has_p && p.rms <= tol) {
    *out = std::move(p);
    return true;
  }
  const bool has_c = FitPrimitive(points, normals, idx, PrimitiveType::kCylinder, options, &c);
  // A cylinder fits any plane's noise slightly better (two more parameters): it must cut the
  // plane's RMS by a tenth, which a real curvature does by far (the sagitta dominates).
  if (has_c && (!has_p || c.rms < 0.9 * p.rms)) {
    *out = std::move(c);
    return true;
  }
  if (has_p) {
    *out = std::move(p);
    return true;
  }
  return false;
}

// The working subsample's cells, in spacings of a uniform draw of the same size: a few
// working points across, so a cell is smaller than a narrow bore's wall. On the segmentation
// suite (lattice, jittered and line-scanner casting views and splices, 80 records) 3 recovered
// all 516 surfaces, 4 left 3 of them; 3 was also the faster.
constexpr double kEvenCellSpacings = 3;

namespace {

// The even subsample of P (Prepare's step 1): `src` holds a uniform draw of `budget` input
// indices on entry; their median spacing s sets cells of edge kEvenCellSpacings s, and src
// becomes at most K indices of each cell (K the largest count within the budget, one more in
// cells chosen at random among the fuller ones, to fill it), drawn at random within the
// cell, unsorted. stands_for[i] becomes the input points that a taken point i stands for (its
// cell's count over those taken). Unchanged when no grid of few enough cells is found.
void EvenSubsample(const Points3& P, std::size_t budget, Rng& rng, std::vector<int>* src_out,
                   std::vector<float>* stands_for_out) {
  std::vector<int>& src = *src_out;
  std::vector<float>& stands_for = *stands_for_out;
  Points3 pilot;
  pilot.reserve(budget);
  for (int i : src) pilot.push_back(P[i]);
  double cell = kEvenCellSpacings * spatial::EstimateSpacing(pilot);
  std::optional<spatial::Grid> even;
  // Fewer cells than the budget (a grid's cells may halve a face that lies on their
  // boundary): else wider ones, up to three times.
  for (int attempt = 0; attempt < 4 && cell > 0 && std::isfinite(cell); ++attempt) {
    even.emplace(P, cell);
    const double cells = static_cast<double>(even->runs().size());
    if (cells <= static_cast<double>(budget)) break;
    even.reset();
    cell *= 1.25 * std::sqrt(cells / static_cast<double>(budget));
  }
  if (even) {
    const spatial::Grid& g = *even;
    const auto& runs = g.runs();
    auto size = [&](std::size_t k) {
      return static_cast<std::size_t>(runs[k].end - runs[k].begin);
    };
    auto total = [&](std::size_t K) {
      std::size_t t = 0;
      for (std::size_t k = 0; k < runs.size(); ++k) t += std::min(K, size(k));
      return t;
    };
    std::size_t lo = 1, hi = 1;
    for (std::size_t k = 0; k < runs.size(); ++k) hi = std::max(hi, size(k));
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo + 1) / 2;
      if (total(mid) <= budget)
        lo = mid;
      else
        hi = mid - 1;
    }
    const std::size_t K = lo;
    std::vector<std::size_t> fuller;
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (size(k) > K) fuller.push_back(k);
    const std::size_t used = total(K);
    const std::size_t extra = std::min(fuller.size(), budget > used ? budget - used : 0);
    std::vector<std::uint8_t> plus(runs.size(), 0);
    for (std::size_t i = 0; i < extra; ++i) {
      const std::size_t j = i + static_cast<std::size_t>(rng.Below(fuller.size() - i));
      std::swap(fuller[i], fuller[j]);
      plus[fuller[i]] = 1;
    }
    src.clear();
    std::vector<int> in_cell;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      in_cell.assign(g.order().begin() + runs[k].begin, g.order().begin() + runs[k].end);
      const std::size_t m = in_cell.size(), take = std::min(K + plus[k], m);
      for (std::size_t i = 0; i < take; ++i) {
        const std::size_t j = i + static_cast<std::size_t>(rng.Below(m - i));
        std::swap(in_cell[i], in_cell[j]);
        stands_for[in_cell[i]] = static_cast<float>(m) / static_cast<float>(take);
      }
      src.insert(src.end(), in_cell.begin(), in_cell.begin() + static_cast<std::ptrdiff_t>(take));
    }
  }
}

}  // namespace

bool Prepare(const Points3& P, const Normals3* N, const Options& options, WorkingSet* w,
             Result* failed) {
  std::string why;
  failed->summary.input_points = P.size();
  if (!options.IsValid(&why)) {
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = "options: " + why;
    return false;
  }
  if (N != nullptr && N->size() != P.size()) {
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = "normals: one per point expected";
    return false;
  }
  if (!AllFinite(P) || (N != nullptr && !AllFinite(*N))) {
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = "non-finite point or normal";
    return false;
  }
  failed->labels.assign(P.size(), -1);
  if (P.size() < options.min_points) {
    failed->summary.termination = Termination::kDegenerate;
    failed->summary.message =
        "fewer points than min_points (" + std::to_string(options.min_points) + ")";
    return false;
  }
  // Subsample, evenly over the surface (see Options::max_working_points): a seeded partial
  // Fisher-Yates draw first, then EvenSubsample; sorted (input order kept).
  const std::size_t n = P.size();
  std::vector<int> src(n);
  std::iota(src.begin(), src.end(), 0);
  std::vector<float> stands_for;  // input points per working point, by input index
  if (n > options.max_working_points) {
    const std::size_t budget = options.max_working_points;
    stands_for.assign(n, static_cast<float>(n) / static_cast<float>(budget));
    Rng rng(DeriveSeed(options.seed, "segment_subsample"));
    for (std::size_t i = 0; i < budget; ++i) {
      const std::size_t j = i + static_cast<std::size_t>(rng.Below(n - i));
      std::swap(src[i], src[j]);
    }
    src.resize(budget);
    EvenSubsample(P, budget, rng, &src, &stands_for);
    std::sort(src.begin(), src.end());
  }
  w->source = src;
  w->weight.clear();
  w->weight.reserve(src.size());
  for (int i : src) w->weight.push_back(stands_for.empty() ? 1.0f : stands_for[i]);
  w->points.clear();
  w->points.reserve(src.size());
  for (int i : src) w->points.push_back(P[i]);
  w->spacing = spatial::EstimateSpacing(w->points);
  // A line or a point has no surface to segment: the spread across the principal axis.
  {
    Vec3 m = Vec3::Zero();
    for (const auto& p : w->points) m += p;
    m /= static_cast<double>(w->points.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const auto& p : w->points) C += (p - m) * (p - m).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(C, Eigen::EigenvaluesOnly);
    const Vec3 ev = es.eigenvalues().cwiseMax(0.0);
    if (!(w->spacing > 0) || !(ev(1) > 1e-12 * ev(2)) ||
        std::sqrt(ev(1) / static_cast<double>(w->points.size())) < w->spacing) {
      failed->summary.termination = Termination::kDegenerate;
      failed->summary.message = "the points span no surface (a point or a line)";
      return false;
    }
  }
  const int k = std::min<int>(options.normals_k, static_cast<int>(w->points.size()) - 1);
  BuildNeighbours(w, k, options.threads);
  if (N != nullptr) {
    w->normals.clear();
    w->normals.reserve(src.size());
    for (int i : src) w->normals.push_back((*N)[i]);
    LocalPca(w, true, options.threads);
  } else {
    normals::Options no;
    no.k = std::min(options.normals_k, w->k + 1);
    no.viewpoint = options.viewpoint;
    no.threads = options.threads;
    // The working graph's lists hold the neighbours pca_knn would find (k - 1 of them, the
    // point itself the k-th): no second search.
    normals::Estimate e = normals::EstimateNormalsFromNeighbours(w->points, w->nbr, w->k, no);
    w->normals = std::move(e.normals);
    w->curvature = std::move(e.curvature);
    LocalPca(w, false, options.threads);
  }
  // A floor for noise-free data: the fitters' own precision, far below any real noise.
  w->noise = std::max(w->noise, 1e-4 * w->spacing);
  // A given tolerance stands for 4 sigmas of the noise (it replaces the estimate, which thin
  // walls sampled more coarsely than their thickness inflate).
  if (options.epsilon > 0) w->noise = options.epsilon / 4;
  w->epsilon = options.epsilon > 0 ? options.epsilon : 4.0 * w->noise;
  w->min_points = std::max<std::size_t>(
      6, static_cast<std::size_t>(std::ceil(static_cast<double>(options.min_points) *
                                            static_cast<double>(w->points.size()) /
                                            static_cast<double>(n))));
  return true;
}

double Represented(const WorkingSet& w, const std::vector<int>& idx) {
  double sum = 0;
  for (int i : idx) sum += w.weight[static_cast<std::size_t>(i)];
  return sum;
}

void Complete(const Points3& P, const WorkingSet& w, const std::vector<Proposal>& proposals,
              const Options& options, Result* result) {
  Summary& s = result->summary;
  s.input_points = P.size();
  s.working_points = w.points.size();
  s.spacing = w.spacing;
  s.noise = w.noise;
  s.epsilon = w.epsilon;
  s.proposals = proposals.size();
  // Refit each proposal on the working set.
  std::vector<Region> cand;
  std::vector<int> wlabel(w.points.size(), -1);
  for (const Proposal& prop : proposals) {
    if (prop.indices.size() < 6 ||
        Represented(w, prop.indices) < 0.5 * static_cast<double>(options.min_points))
      continue;
    Region r;
    const bool ok = prop.type
                        ? FitPrimitive(w.points, &w.normals, prop.indices, *prop.type, options, &r)
                        : FitBest(w.points, &w.normals, prop.indices, w.noise, options, &r);
    if (!ok) continue;
    const int id = static_cast<int>(cand.size());
    for (int i : prop.indices)
      if (wlabel[i] < 0) wlabel[i] = id;
    cand.push_back(std::move(r));
  }
  // Extend each region over the working neighbour graph to the free working points that lie
  // within epsilon of its primitive: the methods' own tests (normal smoothness above all)
  // stop where noisy or grazing normals scatter, not where the surface ends (a fifth of the
  // outer cylinder of the casting splice at 30 degrees and 0.04 mm noise stayed free). The
  // same distance test as the labelling below; breadth first, so the result is fixed by the
  // proposals' order.
  {
    std::vector<int> queue;
    for (std::size_t j = 0; j < w.points.size(); ++j)
      if (wlabel[j] >= 0) queue.push_back(static_cast<int>(j));
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int i = queue[head];
      const Region& region = cand[wlabel[i]];
      for (int t = 0; t < w.k; ++t) {
        const int j = w.nbr[static_cast<std::size_t>(i) * w.k + t];
        if (j < 0) break;
        if (wlabel[j] >= 0 || Distance(region, w.points[j]) > w.epsilon) continue;
        wlabel[j] = wlabel[i];
        queue.push_back(j);
      }
    }
  }
  // Label every input point from its working neighbours' regions: within two working
  // spacings, then, for the points left over when the working set is a subsample, within
  // twice and four times that. A uniform subsample is a Poisson sample of the surface: with
  // the median nearest-neighbour distance d, a disc of radius r holds no working point with
  // probability exp(-ln 2 (r / d)^2), 6 % at r = 2d. And d is set by the densest parts: a
  // splice's overlaps hold several views, a flank seen by one at a slant a fraction of that
  // (on the 4.6 M-point casting splice at 30 degrees, a fifth of the outer cylinder had no
  // working point within 4d). The distance test (within epsilon of the region's primitive)
  // is the same at every radius.
  std::vector<int> label(P.size(), -1);
  if (!cand.empty()) {
    const bool subsampled = w.points.size() < P.size();
    const double r_near = 2.0 * w.spacing;
    const spatial::Grid grid(w.points, r_near);
    auto label_of = [&](const Vec3& q, double r, std::vector<int>* seen) {
      const double r2 = r * r;
      seen->clear();
      int best = -1;
      double best_d = w.epsilon;
      grid.ForEachInBox(q, r, [&](int j) {
        const int l = wlabel[j];
        if (l < 0 || (w.points[j] - q).squaredNorm() > r2) return true;
        if (std::find(seen->begin(), seen->end(), l) != seen->end()) return true;
        seen->push_back(l);
        const double d = Distance(cand[l], q);
        if (d <= best_d) {
          best_d = d;
          best = l;
        }
        return true;
      });
      return best;
    };
    spatial::ParallelFor(P.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
      std::vector<int> seen;
      for (std::size_t i = lo; i < hi; ++i) {
        label[i] = label_of(P[i], r_near, &seen);
        for (double r = 2 * r_near; label[i] < 0 && subsampled && r <= 4 * r_near; r *= 2)
          label[i] = label_of(P[i], r, &seen);
      }
    });
  }
  std::vector<std::vector<int>> members(cand.size());
  for (std::size_t i = 0; i < P.size(); ++i)
    if (label[i] >= 0) members[label[i]].push_back(static_cast<int>(i));
  // Working members per region (for the kind, from the working normals).
  std::vector<std::vector<int>> wmembers(cand.size());
  for (std::size_t j = 0; j < w.points.size(); ++j)
    if (wlabel[j] >= 0) wmembers[wlabel[j]].push_back(static_cast<int>(j));
  // Refit on all points; drop small regions.
  std::vector<int> working_of(P.size(), -1);
  for (std::size_t j = 0; j < w.source.size(); ++j) working_of[w.source[j]] = static_cast<int>(j);
  std::vector<Region> out;
  std::vector<char> from_strip;  // per region of out: plane strips refitted as a cylinder
  for (std::size_t c = 0; c < cand.size(); ++c) {
    if (members[c].size() < options.min_points) continue;
    Region r;
    if (!FitPrimitive(P, nullptr, members[c], cand[c].type, options, &r)) continue;
    // Model selection against the cone, which nests the cylinder: a cylinder region that a
    // cone explains far better is a strip of a cone within the tolerance, not a cylinder, and
    // is not reported.
    if (r.type == PrimitiveType::kCylinder && r.rms > 0) {
      // On the region's points that are in the working set (they carry normals).
      std::vector<int> final_working;
      for (int i : members[c])
        if (working_of[i] >= 0) final_working.push_back(working_of[i]);
      if (final_working.size() >= kAlternativeMin) {
        const std::vector<int> sub = Strided(final_working);
        if (ConeRms(w.points, w.normals, sub, r.cylinder) <
            kAlternativeGain * RegionRms(r, w.points, sub))
          continue;
      }
    }
    // Model selection against the cylinder, which nests the plane (a radius going to
    // infinity): a plane region off its plane by more than the noise that a cylinder explains
    // far better is a strip of a narrow cylinder within the tolerance (a bore's wall seen
    // through its mouth). Tried on a strided subsample first.
    bool strip = false;
    if (r.type == PrimitiveType::kPlane && r.rms > 1.5 * w.noise &&
        members[c].size() >= kAlternativeMin) {
      const std::vector<int> sub = Strided(members[c]);
      Region cyl;
      if (FitPrimitive(P, nullptr, sub, PrimitiveType::kCylinder, options, &cyl) &&
          cyl.rms < kAlternativeGain * RegionRms(r, P, sub) &&
          FitPrimitive(P, nullptr, members[c], PrimitiveType::kCylinder, options, &cyl) &&
          cyl.rms < kAlternativeGain * r.rms) {
        r = std::move(cyl);
        strip = true;
      }
    }
    if (r.type == PrimitiveType::kCylinder)
      r.inner = InnerFromNormals(r.cylinder, w.points, w.normals, wmembers[c]);
    r.indices = std::move(members[c]);
    out.push_back(std::move(r));
    from_strip.push_back(strip);
  }
  // Regions of one primitive, adjacent or not, are one region (largest first; a region
  // takes every later one that passes the joint refit).
  {
    std::vector<std::size_t> order(out.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return out[a].indices.size() > out[b].indices.size();
    });
    std::vector<Region> sorted;
    std::vector<char> strips;
    for (std::size_t k : order) {
      sorted.push_back(std::move(out[k]));
      strips.push_back(from_strip[k]);
    }
    out.swap(sorted);
    from_strip.swap(strips);
  }
  for (std::size_t a = 0; options.merge_disjoint && a < out.size(); ++a) {
    if (out[a].indices.empty()) continue;
    for (std::size_t b = a + 1; b < out.size(); ++b) {
      if (out[b].indices.empty()) continue;
      const bool same = SamePrimitive(out[a], out[b]);
      // Two plane strips of one cylinder: tried as the cylinder, on the same rule as below.
      const bool strips = !same && out[a].type == PrimitiveType::kPlane &&
                          out[b].type == PrimitiveType::kPlane &&
                          PlanesOnOneCylinder(P, out[a], out[b], w.spacing, options);
      if (!same && !strips) {
        // A plane strip of a cylinder's wall (a bore seen by one view of a splice, apart
        // from the rest of its wall): the union as the cylinder when the strip lies on it
        // and the union fits no worse than the worse part (as region_growing's merge).
        if (out[a].type == out[b].type) continue;
        const Region& cyl = out[a].type == PrimitiveType::kCylinder ? out[a] : out[b];
        const Region& pla = out[a].type == PrimitiveType::kCylinder ? out[b] : out[a];
        const std::vector<int> sub = Strided(pla.indices);
        double sum = 0;
        for (int i : sub) sum += Distance(cyl, P[i]);
        if (sum > w.epsilon * static_cast<double>(sub.size())) continue;
      }
      std::vector<int> uni;
      uni.reserve(out[a].indices.size() + out[b].indices.size());
      std::merge(out[a].indices.begin(), out[a].indices.end(), out[b].indices.begin(),
                 out[b].indices.end(), std::back_inserter(uni));
      Region m;
      const PrimitiveType type = same ? out[a].type : PrimitiveType::kCylinder;
      if (!FitPrimitive(P, nullptr, uni, type, options, &m)) continue;
      const double bound = same ? 1.25 * std::max({out[a].rms, out[b].rms, w.noise})
                                : std::max(out[a].rms, out[b].rms);
      if (m.rms > bound) continue;
      if (m.type == PrimitiveType::kCylinder) {
        std::vector<int> working;
        for (int i : uni)
          if (working_of[i] >= 0) working.push_back(working_of[i]);
        m.inner = InnerFromNormals(m.cylinder, w.points, w.normals, working);
      }
      m.indices = std::move(uni);
      out[a] = std::move(m);
      out[b].indices.clear();
      if (strips) from_strip[a] = 1;
    }
  }
  // A cylinder takes in the free points within epsilon of it, reached from its points in
  // steps of four working spacings (the labelling's second radius): one made of plane strips
  // (the points between the strips were reached by neither strip's working points), and,
  // when the working set is a subsample, every cylinder (a narrow wall seen by one view of a
  // splice at a slant holds few working points: a piece of it formed a region under
  // min_points, which was dropped, and its points stayed free; steps of two spacings did not
  // cross from one view's piece of a 5 mm flange hole's wall to another's). Not on a full
  // working set: there a free point near a cylinder had a working point of its own, and was
  // left free for a reason (on Fit4CAD's clouds, a fillet's torus or a cone meeting it).
  const bool subsampled = w.points.size() < P.size();
  std::vector<std::size_t> grown;
  for (std::size_t a = 0; a < out.size(); ++a)
    if (!out[a].indices.empty() && out[a].type == PrimitiveType::kCylinder &&
        (from_strip[a] || subsampled))
      grown.push_back(a);
  if (!grown.empty()) {
    std::vector<char> owned(P.size(), 0);
    for (const auto& r : out)
      for (int i : r.indices) owned[i] = 1;
    std::vector<int> free_points;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (!owned[i]) free_points.push_back(static_cast<int>(i));
    const double reach = 4.0 * w.spacing, reach2 = reach * reach;
    for (std::size_t a : grown) {
      Region& g = out[a];
      if (g.indices.empty()) continue;
      std::vector<int> near;
      for (int i : free_points)
        if (!owned[i] && Distance(g, P[i]) <= w.epsilon) near.push_back(i);
      if (near.empty()) continue;
      Points3 np;
      for (int i : near) np.push_back(P[i]);
      const spatial::Grid ngrid(np, reach);
      std::vector<int> queue;
      auto take = [&](const Vec3& q) {
        ngrid.ForEachInBox(q, reach, [&](int f) {
          if (owned[near[f]] || (np[f] - q).squaredNorm() > reach2) return true;
          owned[near[f]] = 1;
          queue.push_back(f);
          return true;
        });
      };
      for (int i : g.indices) take(P[i]);
      for (std::size_t head = 0; head < queue.size(); ++head) take(np[queue[head]]);
      if (queue.empty()) continue;
      std::vector<int> more;
      for (int f : queue) more.push_back(near[f]);
      std::sort(more.begin(), more.end());
      std::vector<int> uni;
      std::merge(g.indices.begin(), g.indices.end(), more.begin(), more.end(),
                 std::back_inserter(uni));
      Region m;
      if (FitPrimitive(P, nullptr, uni, g.type, options, &m)) {
        m.inner = g.inner;
        m.indices = std::move(uni);
        g = std::move(m);
      } else {
        g.indices = std::move(uni);
      }
    }
  }
  // A plane's last refit leaves out its points that lie within epsilon of another region's
  // primitive too (and within that region's bounding box grown by epsilon). Along the edge
  // where two faces meet, the other face's samples nearest the edge lie within epsilon of
  // this plane, all on one side of it, and some are labelled here (presumably where the other
  // face's working points, their normals blended across the edge, joined no region): on the
  // casting splice at 45 degrees and 0.05 mm noise (seeds 1, 2), 63-135 samples of the large
  // face on small faces of 2,000-14,000 points tilted their normals 0.010-0.023 degrees,
  // 5.6-8.6 times the normal's Cramer-Rao bound (a total least-squares plane of their true
  // points: 0.45-1.8 times).
  // Leaving out both sides of the edge alike keeps the fit unbiased.
  {
    std::vector<Eigen::AlignedBox3d> box(out.size());
    for (std::size_t q = 0; q < out.size(); ++q) {
      for (int i : out[q].indices) box[q].extend(P[i]);
      if (!box[q].isEmpty()) {
        box[q].min().array() -= w.epsilon;
        box[q].max().array() += w.epsilon;
      }
    }
    for (std::size_t a = 0; a < out.size(); ++a) {
      Region& r = out[a];
      if (r.indices.empty() || r.type != PrimitiveType::kPlane) continue;
      std::vector<std::uint8_t> shared(r.indices.size(), 0);
      spatial::ParallelFor(r.indices.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t k = lo; k < hi; ++k) {
          const Vec3& x = P[r.indices[k]];
          for (std::size_t q = 0; q < out.size() && !shared[k]; ++q)
            shared[k] = q != a && !out[q].indices.empty() && box[q].contains(x) &&
                        Distance(out[q], x) <= w.epsilon;
        }
      });
      std::vector<int> clear;
      clear.reserve(r.indices.size());
      for (std::size_t k = 0; k < r.indices.size(); ++k)
        if (!shared[k]) clear.push_back(r.indices[k]);
      if (clear.size() == r.indices.size() || 2 * clear.size() < r.indices.size()) continue;
      Region m;
      if (!FitPrimitive(P, nullptr, clear, PrimitiveType::kPlane, options, &m)) continue;
      r.plane = m.plane;
      r.rms = RegionRms(r, P, r.indices);
    }
  }
  out.erase(
      std::remove_if(out.begin(), out.end(), [](const Region& r) { return r.indices.empty(); }),
      out.end());
  std::stable_sort(out.begin(), out.end(), [](const Region& a, const Region& b) {
    return a.indices.size() > b.indices.size();
  });
  result->labels.assign(P.size(), -1);
  s.labelled_points = 0;
  for (std::size_t c = 0; c < out.size(); ++c) {
    for (int i : out[c].indices) result->labels[i] = static_cast<int>(c);
    s.labelled_points += out[c].indices.size();
  }
  result->regions = std::move(out);
  s.termination = Termination::kFeasible;
  if (result->regions.empty()) s.message = "no region of at least min_points points";
}

}  // namespace castbench::segment
