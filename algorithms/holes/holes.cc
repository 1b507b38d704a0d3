#include "algorithms/holes/holes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "algorithms/circle/fit3d.h"
#include "algorithms/circle/fitter.h"
#include "algorithms/core/timer.h"
#include "algorithms/plane/fitter.h"
#include "algorithms/spatial/grid.h"

namespace castbench::holes {

namespace {

// Calibrated on generated plates (evaluate --suite holes --no-specimen --spacings
// 0.1,0.125,0.15,0.175,0.2,0.25,0.3 --sigmas 0.02, seed 1, 8 mm holes, alpha = 1 mm): the
// mean radial offset of the rolling-circle rim from the true edge, in units of the local
// spacing h, was 0.263 0.260 0.250 0.253 0.314 0.306 0.362 (the same within 0.005 for noise
// 0.01-0.05 mm at 0.1, 0.2, 0.3 mm); least squares: f(h) = 0.19 + 0.52 h / alpha, residual
// scatter about +-0.03. (The disc touches only the protruding samples;
// their depth behind the edge grows with h / alpha, since a disc of radius alpha reaches
// about h^2 / (8 alpha) into a gap of width h.)
constexpr double kBiasA = 0.19, kBiasB = 0.52;
// pcl_angle marks about two rows of samples behind the edge (its angular-gap test on k = 30
// neighbours): f measured 0.562-0.571 over the same nine sweep plates and the specimen, with
// no trend in h: a constant.
constexpr double kBiasPclAngle = 0.564;
// sweep_rolling_band (clearance 0.75 spacing) reaches the samples set back from the
// protruding ones, so its rim lies deeper and hardly depends on h: calibrated (evaluate --suite
// holes --no-specimen --spacings 0.1,0.125,0.15,0.175,0.2,0.25,0.3 --sigmas 0.02
// --hole-diameters 4,8,12 --seed 1) f = 0.522 + 0.031 h / alpha over 21 plates, residual RMS
// 0.014; on seed 7 with 4-16 mm holes within 0.03 of the line (0.06 for a single 16 mm hole
// at 0.3 mm).
constexpr double kBandA = 0.522, kBandB = 0.031;
constexpr double kDefaultBiasFraction = kBandA;  // the default method's, at h -> 0

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void Unite(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

double DefaultBiasFraction() { return kDefaultBiasFraction; }

bool Options::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(link_factor > 0)) return fail("link_factor must be > 0");
  if (min_rim_points < 3) return fail("min_rim_points must be >= 3");
  if (!(min_diameter > 0 && max_diameter > min_diameter)) return fail("bad diameter range");
  if (!(max_rms_spacings > 0)) return fail("max_rms_spacings must be > 0");
  if (!(min_coverage > 0 && min_coverage <= 1)) return fail("min_coverage in (0, 1]");
  if (!filter_options.IsValid(why)) return false;
  if (!boundary_options.IsValid(why)) return false;
  return true;
}

std::vector<Hole> ExtractHoles(const Points3& P, const std::vector<std::uint8_t>& boundary,
                               double h, const Options& options, Summary* summary) {
  std::vector<Hole> holes;
  // The rolling circle marks only the points a disc of radius alpha can touch: on a grid
  // these are sparse along a rim, but two consecutive ones lie on one empty disc, so at most
  // 2 alpha apart: the link is at least 2 alpha.
  const double link = std::max(options.link_factor * h, 2 * options.boundary_options.alpha);
  std::vector<int> B;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (boundary[i]) B.push_back(static_cast<int>(i));
  if (B.empty()) return holes;
  // Rims: connected components of the boundary points at `link`.
  const spatial::Grid gb(P, link, &boundary);
  std::vector<int> slot(P.size(), -1);
  for (std::size_t k = 0; k < B.size(); ++k) slot[B[k]] = static_cast<int>(k);
  UnionFind uf(B.size());
  const double link2 = link * link;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const Vec3& p = P[B[k]];
    gb.ForEachInBox(p, link, [&](int j) {
      if (slot[j] > static_cast<int>(k) && (P[j] - p).squaredNorm() <= link2)
        uf.Unite(static_cast<int>(k), slot[j]);
      return true;
    });
  }
  std::vector<std::vector<int>> rims;
  std::vector<int> rim_of(B.size(), -1);
  for (std::size_t k = 0; k < B.size(); ++k) {
    const int root = uf.Find(static_cast<int>(k));
    if (rim_of[root] < 0) {
      rim_of[root] = static_cast<int>(rims.size());
      rims.emplace_back();
    }
    rims[rim_of[root]].push_back(B[k]);
  }
  summary->rims = rims.size();
  const spatial::Grid grid(P, std::max(1.0, 4 * h));
  const circle::Fitter& fitter2 = circle::Fitters().Get(options.circle);
  const circle::Fitter& geometric = circle::Fitters().Get("geometric");
  const plane::Fitter& plane_ls = plane::Fitters().Get("least_squares");
  const double slab = std::max(4 * h, 0.5);
  for (const auto& rim : rims) {
    if (static_cast<int>(rim.size()) < options.min_rim_points) {
      ++summary->rejected_small;
      continue;
    }
    Points3 pts;
    for (int i : rim) pts.push_back(P[i]);
    const circle::Result3 fit = circle::Fit3D(geometric, plane_ls, pts, circle::Options{});
    if (!IsUsable(fit.summary.termination)) {
      ++summary->rejected_fit;
      continue;
    }
    const double r = fit.circle.radius;
    const Vec3 c = fit.circle.center, n = fit.circle.normal;
    if (!(2 * r >= options.min_diameter && 2 * r <= options.max_diameter) ||
        !(fit.summary.rms <= options.max_rms_spacings * h)) {
      ++summary->rejected_fit;
      continue;
    }
    // Closed: angular bins about the centre.
    Vec3 u, v;
    circle::PlaneBasis(n, &u, &v);
    std::vector<char> bins(36, 0);
    for (const auto& p : pts) {
      const Vec3 d = p - c;
      double ang = std::atan2(v.dot(d), u.dot(d)) + 3.14159265358979323846;
      int b = static_cast<int>(ang / (2 * 3.14159265358979323846) * 36);
      bins[std::clamp(b, 0, 35)] = 1;
    }
    const double coverage = static_cast<double>(std::count(bins.begin(), bins.end(), 1)) / 36.0;
    if (coverage < options.min_coverage) {
      ++summary->rejected_open;
      continue;
    }
    // Material outside, none inside, in the rim's plane.
    const double ann_in = r + 2 * h, ann_w = std::min(std::max(r, 1.0), 3.0);
    const double ann_out = ann_in + ann_w, disc = 0.7 * r;
    Points3 annulus;
    std::size_t inside = 0, behind = 0, front = 0;
    std::vector<std::pair<double, Vec3>> through;  // (height, point) within the rim cylinder
    grid.ForEachInBox(c, ann_out, [&](int j) {
      const Vec3 d = P[j] - c;
      const double hn = n.dot(d);
      const double rho = (d - hn * n).norm();
      if (std::abs(hn) <= slab) {
        if (rho < disc)
          ++inside;
        else if (rho > ann_in && rho < ann_out)
          annulus.push_back(P[j]);
      }
      if (rho < r && std::abs(hn) > slab) through.emplace_back(hn, P[j]);
      return true;
    });
    const double pi = 3.14159265358979323846;
    const double area_out = pi * (ann_out * ann_out - ann_in * ann_in), area_in = pi * disc * disc;
    const double dens_out = static_cast<double>(annulus.size()) / area_out;
    const double dens_in = static_cast<double>(inside) / area_in;
    if (annulus.size() < 10 || dens_out < 0.3 / (h * h) || dens_in > 0.05 * dens_out) {
      ++summary->rejected_material;
      continue;
    }
    // The face plane from the annulus; rim refit in it.
    const plane::Result face = plane_ls.Fit(annulus, plane::Options{});
    if (!IsUsable(face.summary.termination)) {
      ++summary->rejected_fit;
      continue;
    }
    Vec3 axis = face.plane.normal;
    for (const auto& [hn, q] : through) {
      const double s = axis.dot(q - c);
      (s < 0 ? behind : front) += 1;
    }
    if (options.viewpoint) {
      if (axis.dot(*options.viewpoint - c) < 0) axis = -axis;
    } else if (behind != front) {
      if (front > behind) axis = -axis;  // the see-through side is behind the face
    }
    Vec3 fu, fv;
    circle::PlaneBasis(axis, &fu, &fv);
    const Vec3 o = face.plane.point;
    Points2 q2;
    for (const auto& p : pts) q2.emplace_back(fu.dot(p - o), fv.dot(p - o));
    const circle::Result f2 = fitter2.Fit(q2, circle::Options{});
    if (!IsUsable(f2.summary.termination)) {
      ++summary->rejected_fit;
      continue;
    }
    Hole hole;
    hole.center = o + fu * f2.circle.center.x() + fv * f2.circle.center.y();
    hole.axis = axis;
    hole.spacing = std::sqrt(area_out / static_cast<double>(annulus.size()));
    hole.diameter_uncorrected = 2 * f2.circle.radius;
    const double h_alpha = hole.spacing / options.boundary_options.alpha;
    const double f = options.bias_fraction >= 0                 ? options.bias_fraction
                     : options.boundary == "pcl_angle"          ? kBiasPclAngle
                     : options.boundary == "sweep_rolling_band" ? kBandA + kBandB * h_alpha
                                                                : kBiasA + kBiasB * h_alpha;
    hole.diameter = hole.diameter_uncorrected - (options.correct_bias ? 2 * f * hole.spacing : 0);
    hole.rms = f2.summary.rms;
    hole.coverage = coverage;
    for (int i : rim) hole.rim.push_back(static_cast<std::size_t>(i));
    holes.push_back(std::move(hole));
  }
  return holes;
}

Result DetectHoles(const Points3& points, const Options& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("detect-holes: " + why);
  const filter::Filter& filt = filter::Filters().Get(options.filter);
  const boundary::Detector& det = boundary::Detectors().Get(options.boundary);
  circle::Fitters().Get(options.circle);
  const normals::Estimator& est = normals::Estimators().Get(options.normals);
  Result r;
  r.summary.input_points = points.size();
  r.boundary.assign(points.size(), 0);
  if (points.empty()) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "empty cloud";
    return r;
  }
  Stopwatch w;
  filter::Options fo = options.filter_options;
  fo.threads = options.threads;
  filter::Result fr = filt.Apply(points, fo);
  r.summary.seconds_filter = w.Seconds();
  if (!IsUsable(fr.summary.termination)) {
    r.summary.termination = fr.summary.termination;
    r.summary.message = "filter " + options.filter + ": " + fr.summary.message;
    return r;
  }
  r.keep = fr.keep;
  std::vector<std::size_t> index;
  const Points3 F = filter::Select(points, fr.keep, &index);
  r.summary.kept_points = F.size();
  const double h = spatial::EstimateSpacing(F);
  r.summary.spacing = h;
  if (F.size() < 3 || !(h > 0)) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "fewer than 3 distinct points after filtering (" +
                        std::to_string(F.size()) + " of " + std::to_string(points.size()) + ")";
    return r;
  }
  w = Stopwatch();
  normals::Options no = options.normals_options;
  no.threads = options.threads;
  if (!(no.cell > 0)) no.cell = 3 * h;
  if (options.viewpoint) no.viewpoint = options.viewpoint;
  const normals::Result nr = est.Estimate(F, no);
  // kDegenerate (no point has a normal): zero normals, so no boundary points, as before.
  if (!IsUsable(nr.summary.termination) && nr.summary.termination != Termination::kDegenerate) {
    r.summary.termination = nr.summary.termination;
    r.summary.message = "normals " + options.normals + ": " + nr.summary.message;
    return r;
  }
  const Normals3& N = nr.normals;
  r.summary.seconds_normals = w.Seconds();
  w = Stopwatch();
  boundary::Options bo = options.boundary_options;
  bo.threads = options.threads;
  if (!(bo.band > 0)) bo.band = bo.band_spacings * h;  // the spacing is known here
  const boundary::Result br = det.Detect(F, N, bo);
  r.summary.seconds_boundary = w.Seconds();
  if (!IsUsable(br.summary.termination)) {
    r.summary.termination = br.summary.termination;
    r.summary.message = "boundary " + options.boundary + ": " + br.summary.message;
    return r;
  }
  for (std::size_t k = 0; k < F.size(); ++k) r.boundary[index[k]] = br.boundary[k];
  r.summary.boundary_points = br.summary.boundary;
  w = Stopwatch();
  r.holes = ExtractHoles(F, br.boundary, h, options, &r.summary);
  for (auto& hole : r.holes)
    for (auto& i : hole.rim) i = index[i];
  r.summary.seconds_holes = w.Seconds();
  r.summary.termination = Termination::kFeasible;
  if (r.holes.empty()) {
    if (r.summary.boundary_points == 0)
      r.summary.message = "no boundary points";
    else
      r.summary.message = "no hole: " + std::to_string(r.summary.rims) + " rims, rejected " +
                          std::to_string(r.summary.rejected_small) + " small, " +
                          std::to_string(r.summary.rejected_fit) + " not circular, " +
                          std::to_string(r.summary.rejected_open) + " open, " +
                          std::to_string(r.summary.rejected_material) + " without material around";
  }
  return r;
}

}  // namespace castbench::holes
