#include "algorithms/holes/holes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "algorithms/circle/fit3d.h"
#include "algorithms/circle/fitter.h"
#include "algorithms/circle/kcr.h"
#include "algorithms/core/timer.h"
#include "algorithms/holes/geometry.h"
#include "algorithms/plane/fitter.h"
#include "algorithms/spatial/grid.h"
#include "algorithms/spatial/parallel.h"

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
// Each calibration's residual per plate (Options::rim_bias kAuto: a measured departure within
// it, and the measurement's own error, is no evidence against the calibration): the band's
// fit RMS above; pcl_angle's range 0.562-0.571 over ten scans (sd about a quarter of it); the
// rolling circle's scatter of about +-0.03.
constexpr double kBandResidual = 0.014, kPclAngleResidual = 0.003, kBiasResidual = 0.03;
// The virtual rims' own systematic error in f against real rims, where the truth was known:
// -0.028 on the holes suite's 0.1 mm lattice plate (seed 1, 0.03 mm noise), -0.011 on the
// specimen at 0.15 mm (its centre hole aside), +0.033 on uniformly random (Poisson) samples
// at 0.3 mm with 0.05 mm noise (320 rims, a ray caster of no code of ours), about 0 on
// holes_anywhere's jittered plates: about 0.02 RMS. Options::rim_bias kAuto counts it with
// the calibration's residual: a departure within both is no evidence against the calibration.
constexpr double kMeasureResidual = 0.02;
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

// The lean (degrees) below which a hole counts as drilled square to its face: an oblique
// mouth's ellipse, or a wall fit that finds a lean, must lean by more.
constexpr double kSquareDeg = 5;
// Rim samples an elliptic mouth (elliptic_rim) is fitted from: six per parameter.
constexpr std::size_t kEllipseRimPoints = 30;

// The samples under a mouth's edge that show a hole narrower than
// Options::min_diameter_spacings to be one, not a gap in a sparse sampling.
constexpr std::size_t kNarrowWallPoints = 10;
// Wall samples that may place an open arc's hole (the wall's fit, wall_led_circle): a 6 mm
// hole at 70 degrees shows about 60 down to 2 mm.
constexpr std::size_t kWallLedPoints = 30;
// The samples looked at for that wall, at most about (a stride over the box beyond: a small
// hole's box holds a few thousand, a 50 mm bore's wall at 0.075 mm some 10^5).
constexpr std::size_t kWallLedVisits = std::size_t{1} << 17;

// The variance inflation of a fit to the rim points for the correlation of their residuals
// along the rim (neighbouring rim samples come from the same few rows of the sampling, so
// they err alike): tau = 1 + 2 sum_k rho_k over the radial residuals ordered by angle, the
// autocorrelations summed in pairs while a pair's sum stays positive (Geyer's initial
// positive sequence), so n / tau is the effective number of independent samples. Clamped to
// [1, n / 3].
double RimCorrelation(const Points2& q, double radius) {
  const std::size_t n = q.size();
  if (n < 8) return 1;
  std::vector<std::pair<double, double>> ae;  // (angle, residual)
  for (const auto& p : q) ae.emplace_back(std::atan2(p.y(), p.x()), p.norm() - radius);
  std::sort(ae.begin(), ae.end());
  double mean = 0;
  for (const auto& x : ae) mean += x.second;
  mean /= static_cast<double>(n);
  std::vector<double> e(n);
  double var = 0;
  for (std::size_t i = 0; i < n; ++i) {
    e[i] = ae[i].second - mean;
    var += e[i] * e[i];
  }
  if (!(var > 0)) return 1;
  auto rho = [&](std::size_t k) {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += e[i] * e[(i + k) % n];  // the rim is closed
    return s / var;
  };
  double tau = 1 + 2 * rho(1);
  for (std::size_t m = 1; 2 * m + 1 < n / 2; ++m) {
    const double pair = rho(2 * m) + rho(2 * m + 1);
    if (!(pair > 0)) break;
    tau += 2 * pair;
  }
  return std::clamp(tau, 1.0, static_cast<double>(n) / 3);
}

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
  if (!(min_diameter_spacings >= 0 && min_diameter_spacings < 1e3))
    return fail("min_diameter_spacings must be in [0, 1000)");
  if (!(max_rms_spacings > 0)) return fail("max_rms_spacings must be > 0");
  if (!(min_coverage > 0 && min_coverage <= 1)) return fail("min_coverage in (0, 1]");
  if (!(link_normal_deg > 0 && link_normal_deg <= 90)) return fail("link_normal_deg in (0, 90]");
  if (!(face_normal_deg > 0 && face_normal_deg < 90)) return fail("face_normal_deg in (0, 90)");
  if (!(rim_normal_deg > 0 && rim_normal_deg < 90)) return fail("rim_normal_deg in (0, 90)");
  if (!(same_surface_deg >= 0 && same_surface_deg < 90)) return fail("same_surface_deg in [0, 90)");
  if (!(same_surface_sigmas >= 0 && std::isfinite(same_surface_sigmas)))
    return fail("same_surface_sigmas must be finite and >= 0");
  if (!(min_face_radius > 0 && std::isfinite(min_face_radius))) return fail("min_face_radius > 0");
  if (!(min_density > 0 && std::isfinite(min_density))) return fail("min_density > 0");
  if (!(max_depth >= 0 && std::isfinite(max_depth))) return fail("max_depth >= 0");
  if (min_wall_points < 12) return fail("min_wall_points >= 12");
  if (!(min_wall_arc_deg > 0 && min_wall_arc_deg <= 360))
    return fail("min_wall_arc_deg in (0, 360]");
  if (!(max_wall_tilt_deg > 0 && max_wall_tilt_deg < 90))
    return fail("max_wall_tilt_deg in (0, 90)");
  if (!(max_oblique_deg >= max_wall_tilt_deg && max_oblique_deg < 90))
    return fail("max_oblique_deg in [max_wall_tilt_deg, 90)");
  if (!(min_disc_samples >= 1 && std::isfinite(min_disc_samples)))
    return fail("min_disc_samples must be finite and >= 1");
  if (coarse_levels < 0 || coarse_levels > 8) return fail("coarse_levels in [0, 8]");
  if (!filter_options.IsValid(why)) return false;
  if (!boundary_options.IsValid(why)) return false;
  return true;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180;

// The turn [lo, hi] of a gap that starts at `from` (radians; face angles below `from` are
// taken a turn on) shows no opening across it: `face` holds (angle, within) of the face
// samples within the rim and beyond it, and the sector has at least `min_beyond` beyond and
// next to none within (at most 1, or 5 % of those beyond).
bool FaceAcross(const std::vector<std::pair<double, bool>>& face, double from, double lo, double hi,
                std::size_t min_beyond) {
  std::size_t inside = 0, beyond = 0;
  for (const auto& [angle, within] : face) {
    const double ang = angle < from ? angle + 2 * kPi : angle;
    if (ang >= lo && ang <= hi) ++(within ? inside : beyond);
  }
  return beyond >= min_beyond &&
         static_cast<double>(inside) <= std::max(1.0, 0.05 * static_cast<double>(beyond));
}

// The largest angular extent (degrees) covered by `pts` about (c, axis), from the largest gap
// between occupied 5-degree bins.
double ArcDegrees(const Points3& pts, const Vec3& c, const Vec3& axis) {
  const int nb = 72;
  Vec3 u, v;
  circle::PlaneBasis(axis, &u, &v);
  std::vector<char> bins(nb, 0);
  for (const auto& p : pts) {
    const Vec3 d = p - c;
    const double ang = std::atan2(v.dot(d), u.dot(d)) + kPi;
    bins[static_cast<std::size_t>(std::clamp(static_cast<int>(ang / (2 * kPi) * nb), 0, nb - 1))] =
        1;
  }
  int occupied = static_cast<int>(std::count(bins.begin(), bins.end(), 1));
  if (occupied == 0) return 0;
  if (occupied == nb) return 360;
  int best = 0;
  for (int s = 0; s < nb; ++s) {
    if (bins[static_cast<std::size_t>(s)]) continue;
    int len = 0;
    while (len < nb && !bins[static_cast<std::size_t>((s + len) % nb)]) ++len;
    best = std::max(best, len);
  }
  return 360.0 * (nb - best) / nb;
}

// The rim bias is capped by the rim's own scatter: samples spread evenly outward from the edge
// over [0, w] lie w / 2 off on average with an RMS of w / sqrt(12), so about sqrt(3) times their
// RMS about the circle. Over the holes_anywhere scenes (tilted plates 0-70 degrees and curved
// faces; lattice, jittered and line sampling; 0.2 mm, 0.03 mm noise; 166 holes) the plain fit's
// radius excess was 1.2-1.8 times the rim's RMS by configuration, and 3 RMS was at least 1.17
// times the calibrated f x h on every hole, so the cap does not bind there. A sampling with
// samples on the edge itself (a CAD model's mesh vertices, as in Fit4CAD's clouds) has a rim
// that fits its circle to a few micrometres and no bias to remove: without the cap its
// diameter came out short by 2 f h (0.5-0.9 mm on Fit4CAD PC8 and PC18).
constexpr double kBiasSpreadCap = 3;
double RimBias(const Options& options, double bias, double rms) {
  return options.correct_bias ? std::min(bias, kBiasSpreadCap * rms) : 0.0;
}

// A "wall+rim" hole's rim circle is fitted seen along its axis, which leans by t from the
// plane face's normal: the rim's offset from the edge, outward in the face, is foreshortened by
// 1 across the lean and by cos t along it, (1 + cos t) / 2 on average. 1 for every other hole.
double LeanForeshortening(const Vec3& axis, const Vec3& face_normal) {
  return 0.5 * (1 + std::clamp(std::abs(axis.dot(face_normal)), 0.0, 1.0));
}
double LeanForeshortening(const Hole& hole) {
  if (hole.axis_source != "wall+rim" || hole.face != FaceKind::kPlane) return 1;
  return LeanForeshortening(hole.axis, hole.face_normal);
}

// Whether the hole's diameter is its rim circle's less the rim bias, seen along the face
// normal ("face") or along a leaning wall's axis ("wall+rim"): the holes whose rim bias is
// measured (VirtualRimBias) and pooled (PoolMeasuredBias).
bool SizedByRimCircle(const Hole& hole) {
  return hole.axis_source == "face" || hole.axis_source == "wall+rim";
}

// The robust refits' band about circle c: the median residual of q2 about it, and 5 robust
// sds (1.4826 MAD) about that, at least 3 noise sigmas.
std::pair<double, double> RobustBand(const Points2& q2, const circle::Circle2& c, double sigma) {
  std::vector<double> e;
  for (const auto& q : q2) e.push_back((q - c.center).norm() - c.radius);
  const double med = internal::Median(e);
  std::vector<double> dev;
  for (double x : e) dev.push_back(std::abs(x - med));
  return {med, std::max(5 * 1.4826 * internal::Median(dev), 3 * sigma)};
}

// Keeps the points of `pts` (with their depths) down to the first gap in depth wider than
// `gap`, counted from the shallowest.
void CutAtDepthGap(double gap, Points3* pts, std::vector<double>* depth) {
  std::vector<std::size_t> order(pts->size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return (*depth)[a] < (*depth)[b]; });
  std::size_t keep = order.size();
  for (std::size_t k = 1; k < order.size(); ++k)
    if ((*depth)[order[k]] - (*depth)[order[k - 1]] > gap) {
      keep = k;
      break;
    }
  if (keep == order.size()) return;
  std::sort(order.begin(), order.begin() + static_cast<long>(keep));
  Points3 p;
  std::vector<double> d;
  for (std::size_t k = 0; k < keep; ++k) {
    p.push_back((*pts)[order[k]]);
    d.push_back((*depth)[order[k]]);
  }
  pts->swap(p);
  depth->swap(d);
}

// Keeps the samples of q2 within tol of circle ci's radius plus offset and refits them with
// `fitter` into *f2, where that drops some and leaves at least min_points; `with` (optional,
// one per sample of q2) is kept alongside. False if nothing changed.
bool RefitNear(const circle::Fitter& fitter, const circle::Circle2& ci, double offset, double tol,
               int min_points, Points2* q2, circle::Result* f2, Points3* with = nullptr) {
  Points2 kq;
  Points3 kp;
  for (std::size_t t = 0; t < q2->size(); ++t)
    if (std::abs(((*q2)[t] - ci.center).norm() - ci.radius - offset) <= tol) {
      kq.push_back((*q2)[t]);
      if (with) kp.push_back((*with)[t]);
    }
  if (kq.size() == q2->size() || static_cast<int>(kq.size()) < min_points) return false;
  const circle::Result k2 = fitter.Fit(kq, circle::Options{});
  if (!IsUsable(k2.summary.termination)) return false;
  *f2 = k2;
  q2->swap(kq);
  if (with) with->swap(kp);
  return true;
}

// The boundary options the hole pipeline runs its method with: the caller's, on `threads`,
// at the cloud's spacing h unless set, with the same-surface test across creases on.
boundary::Options PipelineBoundaryOptions(const Options& options, double h, double noise) {
  boundary::Options bo = options.boundary_options;
  bo.threads = options.threads;
  if (!(bo.spacing > 0)) bo.spacing = h;  // the same estimate, of the same points
  if (options.same_surface_deg > 0 && !(bo.same_surface_deg > 0)) {
    bo.same_surface_deg = options.same_surface_deg;
    bo.same_surface_tolerance = options.same_surface_sigmas * noise;
  }
  return bo;
}

// Rim samples over the virtual holes measured before stopping. One hole's measurement so
// taken scattered by about 0.01 mm of diameter (0.025 h on the radius) over holes_anywhere's
// 0.2 mm plates (126 holes per sampling); PoolMeasuredBias averages it over the cloud.
constexpr std::size_t kVirtualRimSamples = 300;

// The rim bias measured on the hole's own sampling (Options::rim_bias), no calibration:
// virtual holes coaxial with the cutter, wider in radius by 3, 5 and 7 local spacings
// (beyond the rim's own samples, each on its own ring of samples; the next only while those
// measured hold fewer than kVirtualRimSamples rim samples in all), are cut out of the face's
// samples about it (those within dropped); each one's rim is marked by the same boundary
// method with the same options and fitted as the real one is (the marks 1; a circle in the
// face's plane with the robust refits, or the cutter on a cylinder face). The mean radius
// they fit beyond their cuts is the rim bias of that sampling at that place: its spacing, its
// pattern (a lattice, jittered samples, scan lines spread apart by a tilt) and its noise
// (PoolMeasuredBias then pools it over the cloud's holes). Only the samples within
// min(alpha, 5 h_local) outward of a cut are tested (a rim's samples lie within a few
// spacings of its edge), with every sample that can block their discs (within 2.5 alpha
// farther) about them. nullopt where no virtual hole is measured: too few of its rim
// samples, or under three quarters of the turn (the face ends, or is hidden, within reach).
std::optional<double> VirtualRimBias(const Points3& P, const Normals3& N, const spatial::Grid& grid,
                                     const internal::Face& face, const internal::Cutter& cut,
                                     double h_local, double h, double noise,
                                     const Options& options) {
  constexpr double kGaps[3] = {3, 5, 7};  // local spacings
  const double alpha = options.boundary_options.alpha;
  const double depth = std::min(alpha, 5 * h_local), blockers = 2.5 * alpha;
  const double R_first = cut.radius + kGaps[0] * h_local;
  const double reach = cut.radius + kGaps[2] * h_local + depth + blockers;
  const double face_tol = std::max({4 * face.rms, 4 * noise, 0.05});
  auto radial = [&](const Vec3& x) {
    const Vec3 d = x - cut.center;
    return (d - cut.axis.dot(d) * cut.axis).norm();
  };
  // The face's samples about the cutter, once for the three cuts.
  std::vector<int> near;
  std::vector<double> rho_of;
  grid.ForEachInBox(cut.center, reach, [&](int j) {
    if (N[j].squaredNorm() == 0 || std::abs(face.Offset(P[j])) > face_tol) return true;
    const double rho = radial(P[j]);
    if (rho < R_first || rho > reach) return true;
    near.push_back(j);
    rho_of.push_back(rho);
    return true;
  });
  boundary::Options bo = PipelineBoundaryOptions(options, h, noise);
  bo.thin_grid = nullptr;
  const boundary::Detector& det = boundary::Detectors().Get(options.boundary);
  const circle::Fitter& fitter = circle::Fitters().Get(options.circle);
  Vec3 fu, fv;
  circle::PlaneBasis(face.normal, &fu, &fv);
  std::vector<double> biases;
  std::size_t rim_samples = 0;
  for (const double gap : kGaps) {
    if (rim_samples >= kVirtualRimSamples) break;
    const double R = cut.radius + gap * h_local;
    Points3 Q;
    Normals3 NQ;
    std::vector<std::uint8_t> decide;
    for (std::size_t k = 0; k < near.size(); ++k) {
      if (rho_of[k] < R || rho_of[k] > R + depth + blockers) continue;
      Q.push_back(P[near[k]]);
      NQ.push_back(N[near[k]]);
      decide.push_back(rho_of[k] <= R + depth ? 1 : 0);
    }
    if (static_cast<int>(Q.size()) < 3 * options.min_rim_points) continue;
    bo.decide = &decide;
    const boundary::Result br = det.Detect(Q, NQ, bo);
    if (!IsUsable(br.summary.termination)) continue;
    // The decided samples' marks only: pcl_angle and cgal_alpha_shape test every sample, and
    // mark the outer edge of the blockers' ring too.
    Points3 rim;
    for (std::size_t k = 0; k < Q.size(); ++k)
      if (br.boundary[k] == 1 && decide[k]) rim.push_back(Q[k]);
    if (static_cast<int>(rim.size()) < options.min_rim_points ||
        ArcDegrees(rim, cut.center, cut.axis) < 270)
      continue;
    if (face.type != internal::FaceType::kPlane) {
      const internal::Cutter v = internal::FitCutter(face, rim, cut.center, R);
      if (!v.ok) continue;
      biases.push_back(v.radius - R);
      rim_samples += rim.size();
      continue;
    }
    Points2 q2;
    for (const auto& p : rim) q2.emplace_back(fu.dot(p - face.point), fv.dot(p - face.point));
    circle::Result f2 = fitter.Fit(q2, circle::Options{});
    // The real rim's robust refits: samples more than 5 robust sds off dropped, twice.
    for (int round = 0; round < 2 && IsUsable(f2.summary.termination); ++round) {
      const auto [med, tol] = RobustBand(q2, f2.circle, noise);
      if (!RefitNear(fitter, f2.circle, med, tol, options.min_rim_points, &q2, &f2)) break;
    }
    if (!IsUsable(f2.summary.termination)) continue;
    biases.push_back(f2.circle.radius - R);
    rim_samples += q2.size();
  }
  if (biases.empty()) return std::nullopt;
  return std::accumulate(biases.begin(), biases.end(), 0.0) / static_cast<double>(biases.size());
}

double BiasFraction(const Options& options, double h_alpha);

// Options::rim_bias kAuto departs from the calibration only on the scatter of this many holes'
// measurements. One hole's virtual rims share its centre, and so its phase on the sampling:
// on hand-made plates with one 5, 7 or 10 mm hole (0.2 mm square grid jittered by 0.5 and 1
// spacing, 4 seeds each) its 2-3 rims scattered by 0.0015-0.07 h while its own bias lay up to
// 0.13 h from their mean, and measured it was as often worse than calibrated as better (mean
// |diameter error| 0.0198 against 0.0158 mm at jitter 0.5, 0.0125 against 0.0198 at 1).
constexpr std::size_t kAutoMinHoles = 3;

double CalibrationResidual(const Options& options) {
  if (options.boundary == "pcl_angle") return kPclAngleResidual;
  if (options.boundary == "sweep_rolling_band") return kBandResidual;
  return kBiasResidual;
}

// The measured rim bias over the cloud (Options::rim_bias, the header's rim bias): the
// departure d of the measured fraction from the calibrated one, bias / h_local - f(h_local /
// alpha), pooled over the holes measured (weighted by h_local), its standard error from their
// scatter, and each measured hole sized at f(h) + w d.
// Recomputed from each hole's plain fit and measurement, so it may run again over more holes.
void PoolMeasuredBias(const Options& options, std::vector<Hole>* holes, Summary* summary) {
  auto measured = [](const Hole& hole) {  // still sized by its rim circle in a face
    return std::isfinite(hole.rim_bias_measured) && SizedByRimCircle(hole) && hole.spacing > 0 &&
           hole.alpha > 0;
  };
  double sum = 0, spacing = 0;
  std::vector<double> dep;
  for (const Hole& hole : *holes)
    if (measured(hole)) {
      const double f = BiasFraction(options, hole.spacing / hole.alpha);
      dep.push_back(hole.rim_bias_measured / hole.spacing - f);
      sum += hole.rim_bias_measured - f * hole.spacing;
      spacing += hole.spacing;
    }
  if (dep.empty()) return;
  const double d = sum / spacing;
  const double n = static_cast<double>(dep.size());
  double se = std::numeric_limits<double>::infinity();
  if (dep.size() >= 2) {
    double ss = 0;
    for (double x : dep) ss += (x - d) * (x - d);
    se = std::sqrt(ss / (n - 1) / n);
  }
  const double s_cal = CalibrationResidual(options);
  double w = 1;
  if (options.rim_bias == RimBiasMode::kAuto) {
    const double noise = s_cal * s_cal + kMeasureResidual * kMeasureResidual + se * se;
    w = dep.size() >= kAutoMinHoles && d * d > noise ? 1 - noise / (d * d) : 0;
  }
  if (summary) {
    summary->rim_bias_holes = static_cast<int>(dep.size());
    summary->rim_bias_departure = d;
    summary->rim_bias_se = se;
    summary->rim_bias_weight = w;
  }
  for (Hole& hole : *holes)
    if (measured(hole)) {
      const double f = BiasFraction(options, hole.spacing / hole.alpha) + w * d;
      hole.diameter = 2 * (0.5 * hole.diameter_uncorrected -
                           RimBias(options, f * hole.spacing, hole.rms) * LeanForeshortening(hole));
    }
}

double BiasFraction(const Options& options, double h_alpha) {
  if (options.bias_fraction >= 0) return options.bias_fraction;
  if (options.boundary == "pcl_angle") return kBiasPclAngle;
  if (options.boundary == "sweep_rolling_band") return kBandA + kBandB * h_alpha;
  return kBiasA + kBiasB * h_alpha;
}

// A point behind a hole's face seen through its opening: depth into the material, distance
// from the axis, and whether its normal lies along the axis.
struct SeenInside {
  double depth, rho;
  bool flat;
};

// The geometric tests ClassifyKind needs from the cloud around the hole.
struct BottomTests {
  double radius = 0;                               // the cutter's
  double tol = 0;                                  // depth tolerance of a layer
  double wall_max = 0;                             // deepest wall sample seen
  double wall_slack = 0;                           // how far short of a bottom the wall may stop
  std::function<bool(double depth)> wall_in_view;  // the far wall down to `depth` can show
  // The flat layer at `depth`, of `points` samples, continues beyond the part.
  std::function<bool(double depth, double points)> extends_beyond;
};

// Through or blind, from what is seen through the opening:
//  - a flat layer across the axis inside the cutter at one depth is a bottom, or a background
//    if the same layer also reaches beyond the cutter (seen past the exit at a tilt) or
//    continues beyond the part (a through hole on the table: the table is seen around the part
//    at the bottom's depth, over an area far larger than the hole's);
//  - a cone inside the cutter, deeper toward the axis, is a drill point's bottom;
//  - a bottom counts when the wall is seen down to it, or cannot be seen;
//  - with no bottom, a layer beyond the cutter alone is a background.
// Sets hole->kind, depth, bottom_depth, bottom and point_angle_deg.
void ClassifyKind(const std::vector<SeenInside>& seen, const BottomTests& t, Hole* hole) {
  hole->kind = HoleKind::kUnknown;
  const double R = t.radius;
  std::vector<double> flat_in;
  std::size_t n_in = 0;
  for (const auto& q : seen) {
    if (q.rho >= 0.8 * R) continue;
    ++n_in;
    if (q.flat) flat_in.push_back(q.depth);
  }
  if (flat_in.size() >= 20) {
    const double zb = internal::Median(flat_in);
    std::size_t at = 0, past = 0;
    for (double z : flat_in) at += std::abs(z - zb) <= t.tol;
    for (const auto& q : seen)
      if (q.flat && std::abs(q.depth - zb) <= t.tol && q.rho > 1.1 * R) ++past;
    // The layer must hold most of what is seen inside, not only the few samples near a
    // cone's apex whose normals pass the test.
    if (static_cast<double>(at) >= 0.6 * static_cast<double>(flat_in.size()) &&
        static_cast<double>(at) >= 0.5 * static_cast<double>(n_in)) {
      hole->bottom_depth = zb;
      if (past >= 10 || t.extends_beyond(zb, static_cast<double>(at))) {
        hole->kind = HoleKind::kThrough;
      } else if (t.wall_max >= zb - t.wall_slack || !t.wall_in_view(zb)) {
        hole->kind = HoleKind::kBlind;
        hole->depth = zb;
        hole->bottom = "flat";
      }
      return;
    }
  }
  if (n_in >= 20) {
    // depth = a + b rho over the points inside the cutter; a drill point's cone has
    // b = -cot(half angle) (-0.6 for 118 degrees).
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d y = Eigen::Vector2d::Zero();
    double rho_min = R, rho_max = 0;
    for (const auto& q : seen) {
      if (q.rho >= 0.8 * R) continue;
      const Eigen::Vector2d x(1, q.rho);
      A += x * x.transpose();
      y += x * q.depth;
      rho_min = std::min(rho_min, q.rho);
      rho_max = std::max(rho_max, q.rho);
    }
    if (std::abs(A.determinant()) > 1e-12 && rho_max - rho_min >= 0.3 * R) {
      const Eigen::Vector2d line = A.inverse() * y;
      double sq = 0;
      for (const auto& q : seen)
        if (q.rho < 0.8 * R) sq += std::pow(q.depth - line(0) - line(1) * q.rho, 2);
      const double rms = std::sqrt(sq / static_cast<double>(n_in));
      const double shoulder = line(0) + line(1) * R;
      if (rms <= t.tol && line(1) <= -0.2 && line(1) >= -3 && shoulder > 0 &&
          (t.wall_max >= shoulder - t.wall_slack || !t.wall_in_view(shoulder))) {
        hole->kind = HoleKind::kBlind;
        hole->depth = shoulder;
        hole->bottom_depth = line(0);
        hole->bottom = "cone";
        hole->point_angle_deg = 2 * std::atan(-1 / line(1)) / kDegToRad;
        return;
      }
    }
  }
  std::size_t far = 0;
  for (const auto& q : seen) far += q.flat && q.rho > 1.1 * R;
  if (far >= 10) hole->kind = HoleKind::kThrough;
}

// The samples of `grid` within `rad` of p: their count (*m) and covariance about their mean.
Eigen::Matrix3d LocalCovariance(const spatial::Grid& grid, const Vec3& p, double rad, double* m) {
  const Points3& P = grid.points();
  *m = 0;
  Vec3 sum = Vec3::Zero();
  Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  grid.ForEachInBox(p, rad, [&](int j) {
    const Vec3 d = P[j] - p;
    if (d.squaredNorm() > rad * rad) return true;
    *m += 1;
    sum += d;
    ss += d * d.transpose();
    return true;
  });
  if (*m == 0) return ss;
  const Vec3 mean = sum / *m;
  return ss / *m - mean * mean.transpose();
}

// One hole found twice (two rims of one hole, or two passes): centres and diameters within a
// quarter of the smaller diameter.
bool SameHole(const Hole& a, const Hole& b) {
  const double d = std::min(a.diameter, b.diameter);
  return (a.center - b.center).norm() < 0.25 * d && std::abs(a.diameter - b.diameter) < 0.25 * d;
}

// Whether the axis and size came from a wall fit ("wall", "wall+face"), not the rim alone.
bool Walled(const Hole& h) { return h.axis_source.rfind("wall", 0) == 0; }

// Whether holes a and b are the two mouths of one bore: coaxial (5 degrees, a quarter of the
// diameter), of about one size (within half the smaller diameter: on a 1.5 mm sheet sampled
// on both faces the far mouth's rim came out 1.5 mm wide of its 6 mm bore), back to back (each
// axis, out of the material, points away from the other mouth), with the bore's wall at every
// depth between them and nothing inside it. The wall: samples at 0.8 .. 1.2 of the smaller
// radius, min(h, L / 4) clear of either face (whose own samples about the edge lie there too),
// one at least in each slice of max(2 h, L / 16) of the length L between; inside: within half
// that radius, at most a twentieth of the wall's count. Two plates drilled in line, a gap
// between them, are two holes, and so are the steps of a counterbore or a countersink (no wall
// at the smaller radius along the wider step). *wall: the wall samples, when true.
bool OneBore(const Hole& a, const Hole& b, const Points3& P, const spatial::Grid& grid, double h,
             Points3* wall) {
  const double D = std::min(a.diameter, b.diameter), R = 0.5 * D;
  if (!(D > 0) || std::abs(a.diameter - b.diameter) >= 0.5 * D) return false;
  if (std::abs(a.axis.dot(b.axis)) < std::cos(5 * kDegToRad)) return false;
  const Vec3 d = b.center - a.center;
  const double L = -a.axis.dot(d);  // b's mouth below a's
  if (!(L > 0) || !(b.axis.dot(d) > 0) || (d + L * a.axis).norm() >= 0.25 * D) return false;
  const double clear = std::min(h, 0.25 * L), span = L - 2 * clear;
  const int slices = std::clamp(static_cast<int>(std::floor(span / (2 * h))), 1, 16);
  const double step = span / slices;
  std::size_t inside = 0;
  wall->clear();
  for (int k = 0; k < slices; ++k) {
    const Vec3 mid = a.center - a.axis * (clear + (k + 0.5) * step);
    std::size_t here = 0;
    grid.ForEachInBox(mid, std::max(1.2 * R, 0.5 * step), [&](int j) {
      const Vec3 q = P[j] - mid;
      const double t = a.axis.dot(q);
      if (std::abs(t) > 0.5 * step) return true;
      const double rho = (q - t * a.axis).norm();
      if (rho < 0.5 * R) {
        ++inside;
      } else if (rho >= 0.8 * R && rho <= 1.2 * R) {
        ++here;
        wall->push_back(P[j]);
      }
      return true;
    });
    if (here == 0) return false;
  }
  return inside <= std::max<std::size_t>(2, wall->size() / 20);
}

// The bore of `kept` and `far`, two mouths of one bore, from its `wall` samples between them
// (OneBore's: taken by their distance from the axis, not by their normals, since a wall seen
// whole, as densely as its faces, has normals blended with theirs over a normal estimator's
// neighbourhood): a free cylinder, taken for kept's axis, centre (where it pierces kept's
// plane face) and diameter where it passes the gates a mouth's own wall fit passes (radius
// within max(0.1 r, 5 h) of the smaller mouth's, axis within max_wall_tilt_deg). The
// covariance across the axis and the axis's sd are the wall's (WallCenterBound at its RMS,
// inflated for the residuals' correlation around it); along the axis, the face's as before.
void RefitBore(const Hole& far, const Points3& wall, double h, const Options& options, Hole* kept) {
  if (kept->face != FaceKind::kPlane) return;
  const double R = 0.5 * std::min(kept->diameter, far.diameter);
  const Vec3 a = kept->axis;
  if (static_cast<int>(wall.size()) < std::min(options.min_wall_points, 20)) return;
  const internal::Wall w = internal::FitWall(wall, 0.5 * (kept->center + far.center), a, R);
  const double tilt = std::acos(std::clamp(std::abs(w.axis.dot(a)), 0.0, 1.0)) / kDegToRad;
  if (!w.ok || tilt > options.max_wall_tilt_deg ||
      std::abs(w.radius - R) > std::max(0.1 * R, 5 * h))
    return;
  const Vec3 axis = w.axis.dot(a) < 0 ? Vec3(-w.axis) : w.axis;
  const double den = kept->face_normal.dot(axis);
  if (std::abs(den) < 1e-9) return;
  const Vec3 center = w.point + axis * (kept->face_normal.dot(kept->face_point - w.point) / den);
  if ((center - kept->center).norm() > 0.25 * R) return;
  Vec3 u, v;
  circle::PlaneBasis(axis, &u, &v);
  Points2 q2;
  for (const auto& p : w.inliers) {
    const Vec3 d = p - center;
    const Vec3 x = d - d.dot(axis) * axis;
    q2.emplace_back(u.dot(x), v.dot(x));
  }
  const internal::WallBound wb = internal::WallCenterBound(w.inliers, center, axis, u, v);
  if (!wb.valid) return;
  const double rms = std::max(w.rms, 1e-6);
  const double s2 = rms * rms * RimCorrelation(q2, w.radius);
  const double along = kept->axis.dot(kept->center_covariance * kept->axis);
  Eigen::Matrix<double, 3, 2> uv;
  uv.col(0) = u;
  uv.col(1) = v;
  kept->center_covariance =
      uv * (s2 * wb.across) * uv.transpose() + along * axis * axis.transpose();
  kept->axis_sd_deg = std::sqrt(s2 * 0.5 * wb.tilt.trace()) / kDegToRad;
  kept->axis = axis;
  kept->center = center;
  kept->diameter = 2 * w.radius;
  kept->axis_source = "wall";
  kept->rim_bias_measured = std::numeric_limits<double>::quiet_NaN();
  kept->wall_points = w.used;
  kept->wall_rms = w.rms;
  kept->wall_arc_deg = ArcDegrees(w.inliers, center, axis);
}

}  // namespace

const char* ToString(RimBiasMode m) {
  switch (m) {
    case RimBiasMode::kCalibrated:
      return "calibrated";
    case RimBiasMode::kMeasured:
      return "measured";
    default:
      return "auto";
  }
}

std::optional<RimBiasMode> ParseRimBiasMode(const std::string& name) {
  for (RimBiasMode m : {RimBiasMode::kAuto, RimBiasMode::kCalibrated, RimBiasMode::kMeasured})
    if (name == ToString(m)) return m;
  return std::nullopt;
}

const char* ToString(HoleKind k) {
  switch (k) {
    case HoleKind::kThrough:
      return "through";
    case HoleKind::kBlind:
      return "blind";
    default:
      return "unknown";
  }
}

std::vector<Hole> ExtractHoles(const Points3& P, const Normals3& N,
                               const std::vector<std::uint8_t>& boundary, double h,
                               const Options& options, Summary* summary,
                               const spatial::Grid* grid3h, double min_rim_density,
                               const spatial::Grid* around) {
  std::vector<Hole> holes;
  const double sigma = std::max(summary->noise, 1e-4);
  // Consecutive rolling-circle points share an empty disc, so lie within 2 alpha.
  const double link = std::max(options.link_factor * h, 2 * options.boundary_options.alpha);
  const double cos_link = std::cos(options.link_normal_deg * kDegToRad);
  const double cos_face = std::cos(options.face_normal_deg * kDegToRad);
  const double cos_rim = std::cos(options.rim_normal_deg * kDegToRad);
  // A wall sample's normal lies across the axis: within 20 degrees of square to it.
  const double kCosWall = std::cos(70 * kDegToRad);
  std::vector<std::uint8_t> usable(P.size(), 0);
  std::vector<int> B;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (boundary[i] && N[i].squaredNorm() > 0) {
      usable[i] = 1;
      B.push_back(static_cast<int>(i));
    }
  if (B.empty()) return holes;
  // Rims: boundary points linked within `link` whose normals agree (a face rim is not linked
  // to the edges of the bore wall below it, nor to the background's).
  const spatial::Grid gb(P, link, &usable);
  std::vector<int> slot(P.size(), -1);
  for (std::size_t k = 0; k < B.size(); ++k) slot[B[k]] = static_cast<int>(k);
  UnionFind uf(B.size());
  const double link2 = link * link;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const Vec3& p = P[B[k]];
    const Vec3& np = N[B[k]];
    gb.ForEachInBox(p, link, [&](int j) {
      if (slot[j] > static_cast<int>(k) && (P[j] - p).squaredNorm() <= link2 &&
          std::abs(np.dot(N[j])) >= cos_link)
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
  const spatial::Grid grid(P, std::max(1.0, 4 * h), nullptr, options.threads);
  // For the bottom test's patch search, which links samples within 3 h: a grid of that cell
  // scans a few samples per link where `grid` scans (4 h / 3 h)^2 to (1 mm / 3 h)^2 times as
  // many. The caller's, else built when a bottom is first tested.
  std::optional<spatial::Grid> own_link_grid;
  auto link_grid = [&]() -> const spatial::Grid& {
    if (grid3h != nullptr && &grid3h->points() == &P) return *grid3h;
    if (!own_link_grid) own_link_grid.emplace(P, 3 * h);
    return *own_link_grid;
  };
  const circle::Fitter& fitter2 = circle::Fitters().Get(options.circle);
  const circle::Fitter& geometric = circle::Fitters().Get("geometric");
  const plane::Fitter& plane_ls = plane::Fitters().Get("least_squares");
  // The rim each boundary point was linked into; a rim that gave a hole, or that another
  // rim took in (below), is not looked at again.
  std::vector<int> rim_index(P.size(), -1);
  for (std::size_t k = 0; k < rims.size(); ++k)
    for (int i : rims[k]) rim_index[i] = static_cast<int>(k);
  // Rims looked at no more: taken in by another rim, or used up by a hole (see take_in).
  std::vector<std::uint8_t> done(rims.size(), 0);
  const double tan_cone = std::tan(30 * kDegToRad);
  // The gap outward of a rim sample at p on the circle (c, n): the distance to the nearest
  // sample within 30 degrees of outward, on the face (normal along n, height within half the
  // distance), up to `gap_reach`. The edge lies within it: about h across a rim seen head-on,
  // h / cos(tilt) across the rows of a steep view's near edge, where the face ends in a jump.
  const double gap_reach = std::max(8 * h, 1.5);
  // fn(j, along) for the samples of `g` outward of p (away from the axis (c, n)) within 30
  // degrees of outward and the slab (height within max(4 sigma, half the distance)), at
  // along < `reach` (at most gap_reach) and perhaps beyond; fn returns false to stop. False if
  // p lies on the axis (no outward direction). Only samples within the cube of half-width
  // gap_reach about p count (as they always have). The grid is walked over the box of the
  // wedge within that cube rather than the whole cube: the wedge lies within the hull of
  // p +- 4 sigma n and the far rectangle p + reach u +- tan 30 reach w +- max(4 sigma,
  // reach / 2) n, whose box crosses under a third of the cube's section.
  auto for_each_outward = [&](const spatial::Grid& g, double reach, const Vec3& p, const Vec3& c,
                              const Vec3& n, auto&& fn) {
    const Vec3 d = p - c;
    Vec3 u = d - n.dot(d) * n;
    const double un = u.norm();
    if (!(un > 0)) return false;
    u /= un;
    const Vec3 w = n.cross(u);
    const double lift = std::max(4 * sigma, 0.5 * reach);
    Vec3 lo = p - 4 * sigma * n.cwiseAbs(), hi = p + 4 * sigma * n.cwiseAbs();
    for (const double sw : {-1.0, 1.0})
      for (const double sn : {-1.0, 1.0}) {
        const Vec3 corner = p + reach * u + sw * tan_cone * reach * w + sn * lift * n;
        lo = lo.cwiseMin(corner);
        hi = hi.cwiseMax(corner);
      }
    lo = lo.cwiseMax(p - Vec3::Constant(gap_reach));
    hi = hi.cwiseMin(p + Vec3::Constant(gap_reach));
    g.ForEachInAabb(lo, hi, [&](int j) {
      const Vec3 q = P[j] - p;
      const double along = q.dot(u);
      if (!(along > 0 && along < gap_reach)) return true;
      const double up = n.dot(q);
      if ((q - along * u - up * n).norm() > tan_cone * along ||
          std::abs(up) > std::max(4 * sigma, 0.5 * along))
        return true;
      return fn(j, along);
    });
    return true;
  };
  // Both searches below look first within `near_reach` on the finer grid (the caller's of
  // cell 3 h, else `grid`), then, only if that does not decide, up to gap_reach: the answer is
  // the same, at a few times less cost (a rim sample's gap is about h head-on, h / cos(tilt)
  // in a steep view, while gap_reach is 8 h, at least 1.5 mm). The first walk sees every
  // sample (of the cube) outward at along < near_reach, so a gap under near_reach found in it
  // is the gap.
  const spatial::Grid& near_grid = grid3h != nullptr && &grid3h->points() == &P ? *grid3h : grid;
  const double near_reach = std::min(gap_reach, 4 * h + 4 * sigma);
  // The nearest face sample's distance outward of p found by a walk of `g` up to `reach`
  // (gap_reach if none); 0 if p lies on the axis.
  auto walk_gap = [&](const spatial::Grid& g, double reach, const Vec3& p, const Vec3& c,
                      const Vec3& n) {
    double gap = gap_reach;
    const bool off_axis = for_each_outward(g, reach, p, c, n, [&](int j, double along) {
      if (along < gap && N[j].squaredNorm() > 0 && std::abs(N[j].dot(n)) >= cos_face) gap = along;
      return true;
    });
    return off_axis ? gap : 0.0;
  };
  // The gap from the first walk alone: true if that decides it (then *g is the gap).
  auto near_gap = [&](const Vec3& p, const Vec3& c, const Vec3& n, double* g) {
    *g = walk_gap(near_grid, near_reach, p, c, n);
    return *g < near_reach;
  };
  auto outward_gap = [&](const Vec3& p, const Vec3& c, const Vec3& n) {
    double g = 0;
    return near_gap(p, c, n, &g) ? g : walk_gap(grid, gap_reach, p, c, n);
  };
  // internal::Median of the samples' outward gaps. A gap the first walk does not decide is at
  // least near_reach, longer than every gap it does, so where those it decides are more than
  // half the median is among them, and the others need no full walk (a part's outline or a
  // shadow's edge, with no face outward, is most of the rims' samples on a fine scan).
  auto median_gap = [&](const Points3& pts, const Vec3& c, const Vec3& n) {
    std::vector<double> known;
    std::vector<std::size_t> open;
    for (std::size_t t = 0; t < pts.size(); ++t) {
      double g = 0;
      if (near_gap(pts[t], c, n, &g))
        known.push_back(g);
      else
        open.push_back(t);
    }
    const std::size_t k = pts.size() / 2;
    if (known.size() > k) {
      std::nth_element(known.begin(), known.begin() + static_cast<long>(k), known.end());
      return known[k];
    }
    for (std::size_t t : open) known.push_back(walk_gap(grid, gap_reach, pts[t], c, n));
    return internal::Median(known);
  };
  // Whether any sample lies outward of p within reach, whatever its normal: steep noisy views
  // scatter the face's normals past cos_face, but not its samples off the face.
  auto material_outward = [&](const Vec3& p, const Vec3& c, const Vec3& n) {
    bool any = false;
    auto found = [&](int, double) {
      any = true;
      return false;
    };
    if (!for_each_outward(near_grid, near_reach, p, c, n, found)) return true;
    if (!any) for_each_outward(grid, gap_reach, p, c, n, found);
    return any;
  };
  // The radial residual of p about the circle less the outward allowance (a sample may sit
  // up to its outward gap plus the noise outside the edge, `band` already allows some), and
  // its height.
  auto residual = [&](const Vec3& p, const circle::Circle3& ci, double band, double* height) {
    const Vec3 d = p - ci.center;
    *height = ci.normal.dot(d);
    const double e = (d - *height * ci.normal).norm() - ci.radius;
    if (e <= 0) return e;
    const double slack = std::max(0.0, outward_gap(p, ci.center, ci.normal) + 4 * sigma - band);
    return std::max(0.0, e - slack);
  };
  // Whether p lies within `band` of the circle (height and radial residual), with the outward
  // allowance; the outward gap is looked up only for a sample outside the band without it.
  auto on_circle = [&](const Vec3& p, const circle::Circle3& ci, double band) {
    const Vec3 d = p - ci.center;
    const double hn = ci.normal.dot(d);
    const double e = (d - hn * ci.normal).norm() - ci.radius;
    if (hn * hn + e * e <= band * band) return true;
    if (e <= 0 || std::abs(hn) > band) return false;
    double height = 0;
    const double r = residual(p, ci, band, &height);
    return height * height + r * r <= band * band;
  };
  // fn(j) for the samples in the cells of `grid` overlapping the cube [c - r, c + r], at the
  // stride that leaves about `budget` of them (the cells' counts first), so that the cost
  // follows the budget, not the cube: on the 5.15 M-point specimen one circle of r > 5 mm
  // (a wrong fit's) gave local_face 0.86 M ring samples, and the face and wall searches below
  // added 0.33 s to a holes stage of 0.49 s before they were thinned.
  auto for_each_thinned = [&](const Vec3& c, double r, std::size_t budget, auto&& fn) {
    std::size_t total = 0;
    grid.ForEachRunInBox(c, r, [&](const spatial::Grid::Run& run) {
      total += run.end - run.begin;
      return true;
    });
    const std::size_t stride = total / std::max<std::size_t>(budget, 1) + 1;
    std::size_t skip = 0;  // into the next run, to keep the stride across runs
    grid.ForEachRunInBox(c, r, [&](const spatial::Grid::Run& run) {
      std::size_t t = run.begin + skip;
      for (; t < run.end; t += stride) fn(grid.order()[t]);
      skip = t - run.end;
      return true;
    });
  };
  // The face about a rim's circle (c, n, r) of a diameter in range, from its samples
  // r .. 2 r + 1 from c (every k-th, at most kLocalFaceSamples): their normal that most
  // of them agree with (every k-th tried; a steep view's rim circle may lean past 30 degrees
  // from its face), its mean over those within 30 degrees of it, three times, and the face
  // fitted to those within cos_face of that. False if too few.
  constexpr std::size_t kLocalFaceSamples = 2048;
  auto local_face = [&](const circle::Circle3& arc, internal::Face* lf) {
    const Vec3 c0 = arc.center;
    const double r0 = arc.radius, ring_out = 2 * r0 + 1;
    if (!(2 * r0 >= options.min_diameter && 2 * r0 <= options.max_diameter)) return false;
    std::vector<int> ring;
    for_each_thinned(c0, ring_out, 8 * kLocalFaceSamples, [&](int j) {
      const double d = (P[j] - c0).norm();
      if (d >= r0 && d <= ring_out && N[j].squaredNorm() > 0) ring.push_back(j);
    });
    if (ring.size() > kLocalFaceSamples) {
      const std::size_t step = ring.size() / kLocalFaceSamples + 1;
      std::size_t k = 0;
      for (std::size_t t = 0; t < ring.size(); t += step) ring[k++] = ring[t];
      ring.resize(k);
    }
    const double cos30 = std::cos(30 * kDegToRad);
    Vec3 nf = arc.normal;
    {
      const std::size_t stride = ring.size() / 64 + 1;
      std::size_t best = 0;
      for (std::size_t t = 0; t < ring.size(); t += stride) {
        std::size_t agree = 0;
        for (int j : ring) agree += std::abs(N[j].dot(N[ring[t]])) >= cos30;
        if (agree > best) {
          best = agree;
          nf = N[ring[t]];
        }
      }
    }
    for (int round = 0; round < 3; ++round) {
      Vec3 sum = Vec3::Zero();
      std::size_t m = 0;
      for (int j : ring) {
        const double a = N[j].dot(nf);
        if (std::abs(a) < cos30) continue;
        sum += a < 0 ? Vec3(-N[j]) : N[j];
        ++m;
      }
      if (m < 10 || !(sum.norm() > 0)) return false;
      nf = sum.normalized();
    }
    if (nf.dot(arc.normal) < 0) nf = -nf;
    Points3 fp;
    for (int j : ring)
      if (std::abs(N[j].dot(nf)) >= cos_face) fp.push_back(P[j]);
    return fp.size() >= 10 &&
           internal::FitFace(fp, nf, std::max(2 * r0, options.min_face_radius / 2), 1e4, lf);
  };
  std::vector<std::uint8_t> in_rim(P.size(), 0);  // scratch: the points of the current rim
  std::vector<std::uint8_t> used(P.size(), 0);    // the rim points of the holes found
  std::size_t peeled = 0;                         // points of rims split off others
  for (std::size_t ri = 0; ri < rims.size(); ++ri) {
    if (done[ri]) continue;
    // The other rims that `from` holds half or more of are taken in (not looked at again).
    auto take_in = [&](const std::vector<int>& from) {
      std::map<int, std::size_t> taken;
      for (int i : from) ++taken[rim_index[i]];
      for (const auto& [k, count] : taken)
        if (k != static_cast<int>(ri) && 2 * count >= rims[k].size()) done[k] = 1;
    };
    std::vector<int> rim = rims[ri];
    if (static_cast<int>(rim.size()) < options.min_rim_points) {
      ++summary->rejected_small;
      continue;
    }
    Points3 pts;
    for (int i : rim) pts.push_back(P[i]);
    // The rim circle, robustly: a component may also hold edge points of the bore wall below
    // the rim (an oblique view shows it). RANSAC circle in space (plane, then circle), then
    // the geometric fit of the points within the inlier band.
    const double band = std::max(2 * h, 4 * sigma);
    circle::Options ro;
    ro.ransac_threshold = band;
    circle::Result3 fit = circle::Fit3D("ransac", pts, ro);
    if (!IsUsable(fit.summary.termination)) {
      ++summary->rejected_fit;
      continue;
    }
    auto refine = [&]() {
      for (int round = 0; round < 2; ++round) {
        std::vector<int> kept;
        Points3 in;
        for (std::size_t t = 0; t < pts.size(); ++t) {
          if (on_circle(pts[t], fit.circle, band)) {
            kept.push_back(rim[t]);
            in.push_back(pts[t]);
          }
        }
        if (static_cast<int>(in.size()) < options.min_rim_points) break;
        const circle::Result3 f = circle::Fit3D(geometric, plane_ls, in, circle::Options{});
        if (!IsUsable(f.summary.termination)) break;
        fit = f;
        rim.swap(kept);
        pts.swap(in);
      }
    };
    // Whether the boundary points on the fitted circle close a rim: those inward within the
    // band and outward within the band plus twice the rim's typical outward gap (a steep
    // view's near edge is ragged: the rolling circle touches samples a row or two back), from
    // rims that gave no hole, leave gaps longer than the link distance over at most
    // 1 - min_coverage of the turn. A gap counts as closed where the face shows no opening
    // across it: face samples beyond the rim and none within it, in the gap's sector (an
    // outlier or a dropout at the jump edge leaves no empty disc for the rolling circle there),
    // if it is at most one step more than a link. With `bridge_any` (a circle its wall
    // placed, wall_led_circle: the wall says a bore is there, and a steep view's sparse near
    // edge may show no boundary point on the circle over half the turn) a longer gap is
    // bridged sector by sector, each at most 30 degrees, on the same test.
    auto closed = [&](bool bridge_any = false) {
      const Vec3& cc = fit.circle.center;
      const Vec3& cn = fit.circle.normal;
      const double cr = fit.circle.radius;
      const double out = band + 2 * median_gap(pts, cc, cn);
      Points3 on;
      gb.ForEachInBox(cc, cr + out, [&](int j) {
        if (used[j]) return true;
        const Vec3 d = P[j] - cc;
        const double hn = cn.dot(d);
        const double e = (d - hn * cn).norm() - cr;
        if (std::abs(hn) <= band && e >= -band && e <= out) on.push_back(P[j]);
        return true;
      });
      const auto gaps_open = internal::OpenGaps(on, cc, cn, link);
      // Face samples (normal along the axis, within the band of the circle's plane) within
      // the rim (rho 0.5 r .. r - band) and beyond it (r + band .. the outer radius), by angle;
      // gathered once, and only if a gap may be bridged.
      const double outer = cr + out + link;
      std::vector<std::pair<double, bool>> face;  // angle, within
      bool face_read = false;
      Vec3 u, v;
      circle::PlaneBasis(cn, &u, &v);
      double open = 0;
      for (const auto& [from, to] : gaps_open) {
        // Bridged: at most one missing step (a chord within 2 links, and at most a quarter
        // of the turn: on a circle hardly wider than the link, two links span any gap) with
        // the face around it.
        const double chord = 2 * cr * std::sin(std::min(to - from, kPi) / 2);
        const bool one_step = chord <= 2 * link && to - from <= kPi / 2;
        if (!one_step && !bridge_any) {
          open += to - from;
          continue;
        }
        if (!face_read) {
          face_read = true;
          grid.ForEachInBox(cc, outer, [&](int j) {
            const Vec3 d = P[j] - cc;
            const double hn = cn.dot(d);
            if (std::abs(hn) > band || N[j].squaredNorm() == 0 || std::abs(N[j].dot(cn)) < cos_face)
              return true;
            const double rho = (d - hn * cn).norm();
            const bool within = rho >= 0.5 * cr && rho <= cr - band;
            if (within || (rho > cr + band && rho <= outer))
              face.emplace_back(std::atan2(v.dot(d), u.dot(d)), within);
            return true;
          });
        }
        const int sectors = one_step ? 1 : static_cast<int>(std::ceil((to - from) / (kPi / 6)));
        const double width = (to - from) / sectors;
        for (int k = 0; k < sectors; ++k) {
          const double lo = from + k * width;
          if (!FaceAcross(face, from, lo, lo + width, 3)) open += width;
        }
      }
      return 1 - open / (2 * kPi);
    };
    refine();
    // What the circle left of the rim is a rim of its own, looked at later: on a sparse face
    // (a steep view of jittered samples) stray boundary points can link the rims of several
    // holes into one component, and one circle takes only one of them. The points so looked
    // at again total at most the boundary points (a cloud sampled as coarsely as the
    // rolling circle is wide is nearly all boundary, in one component).
    {
      for (int i : rim) in_rim[i] = 1;
      std::vector<int> rest;
      for (int i : rims[ri])
        if (!in_rim[i]) rest.push_back(i);
      for (int i : rim) in_rim[i] = 0;
      if (static_cast<int>(rest.size()) >= options.min_rim_points &&
          rest.size() < rims[ri].size() && peeled + rest.size() <= B.size()) {
        peeled += rest.size();
        for (int i : rest) rim_index[i] = static_cast<int>(rims.size());
        rims.push_back(std::move(rest));
        done.push_back(0);
      }
    }
    // Whether most of the rim's samples see no sample outward of its circle within reach.
    auto bare = [&]() {
      std::size_t far = 0;
      for (const auto& p : pts) far += !material_outward(p, fit.circle.center, fit.circle.normal);
      return 4 * far > pts.size();
    };
    // The closure of the rim as it stands; -1 until known.
    double closure = -1;
    bool fails = static_cast<int>(rim.size()) < options.min_rim_points;
    if (!fails) {
      closure = closed();
      fails = closure < options.min_coverage || bare();
    }
    // A rim's circle that leans past face_normal_deg from the face about it (local_face) is
    // not that face's rim: in a steep view the far edge's crease and the lower edge of the
    // wall seen below it make one component (a 3.7 mm hole at 70 degrees: the circle 55
    // degrees off and 0.8 mm deep, and its samples then see no face outward). A closed rim
    // that is bare may lean less: in a curved face seen at 30 degrees (a 4.05 mm hole,
    // radius 62 mm, lattice, 0.05 mm noise) the circle came out 17 degrees off, 0.35 mm
    // off-centre and 0.25 mm wide, its samples mostly seeing no face outward. Its samples on
    // the face (within the band of it, at least 8), seen along the face normal, give the
    // circle again; the boundary points on that circle and on the face (from rims that gave
    // no hole) are the rim, and their circle is taken if they are at least min_rim_points.
    // For the closed rim the face must be a face at the rim's scale, its residual RMS within
    // the rim's band: on Fit4CAD's PC38 the rings about the bores' rims fit at 2.3 - 2.4 mm
    // (band 1.16 mm), a blend of faces, and a circle refitted in one gave a second hole
    // 2.15 mm down a bore (the curved body's face above: 0.11 mm, band 0.73 mm). Open arcs
    // keep their circles for the gathering below (refitted in a face they lie in already, at
    // a lean near 0, their circles moved and a 4.63 mm hole at 70 degrees was lost). Only a
    // rim that fails as it stands (too few samples, open or bare) is looked at: one that
    // closes with material outward keeps its circle.
    if (fails) {
      internal::Face lf;
      if (local_face(fit.circle, &lf)) {
        const Vec3 o = lf.Project(fit.circle.center), fn = lf.NormalAt(o);
        const bool leans = std::abs(fn.dot(fit.circle.normal)) < cos_face;
        if (leans || (closure >= options.min_coverage && lf.rms <= band)) {
          Vec3 fu, fv;
          circle::PlaneBasis(fn, &fu, &fv);
          auto in_face = [&](const Points3& in) {
            Points2 q2;
            for (const auto& p : in) q2.emplace_back(fu.dot(p - o), fv.dot(p - o));
            return q2;
          };
          auto to_space = [&](const circle::Circle2& ci) {
            return circle::Circle3{lf.Project(o + fu * ci.center.x() + fv * ci.center.y()), fn,
                                   ci.radius};
          };
          Points3 kp;
          for (const auto& p : pts)
            if (std::abs(lf.Offset(p)) <= band) kp.push_back(p);
          const circle::Result f2 =
              kp.size() >= 8 ? geometric.Fit(in_face(kp), circle::Options{}) : circle::Result{};
          if (IsUsable(f2.summary.termination)) {
            const circle::Circle3 fc = to_space(f2.circle);
            std::vector<int> on;
            Points3 op;
            gb.ForEachInBox(fc.center, fc.radius + band + gap_reach, [&](int j) {
              if (!used[j] && std::abs(lf.Offset(P[j])) <= band && on_circle(P[j], fc, band)) {
                on.push_back(j);
                op.push_back(P[j]);
              }
              return true;
            });
            const circle::Result f3 = static_cast<int>(on.size()) >= options.min_rim_points
                                          ? geometric.Fit(in_face(op), circle::Options{})
                                          : circle::Result{};
            if (IsUsable(f3.summary.termination)) {
              fit.circle = to_space(f3.circle);
              rim.swap(on);
              pts.swap(op);
              closure = -1;
            }
          }
        }
      }
    }
    if (static_cast<int>(rim.size()) < options.min_rim_points) {
      ++summary->rejected_small;
      continue;
    }
    if (closure < 0) closure = closed();
    bool wall_led = false;        // placed by its wall (wall_led_circle)
    Vec3 led_out = Vec3::Zero();  // then the face normal out of the material
    // An open arc in a steep view may be the outline of the wall seen through the mouth (its
    // top crease and the lower edge of what the near rim lets be seen: 2 mm down a 6 mm hole
    // at 70 degrees, its face sampled about 1 mm apart), not the rim: the circle through it
    // leans into the bore (53 degrees there), 1.4 mm off. The wall then places the hole: the
    // face about the arc (local_face); the samples below it (2 h .. 2 r + 1 deep, on the side
    // holding three times more, at least kWallLedPoints) at 0.5 .. 1.5 r from the face
    // normal's line through the arc's centre (else within 2 r + 4 of its samples' centroid),
    // their normals across it; their cylinder (FitWall), seen over min_wall_arc_deg within
    // max_wall_tilt_deg of the face normal, pierced into the face near the arc. False where
    // any of it fails.
    auto wall_led_circle = [&](const circle::Circle3& arc, const Points3& arc_pts,
                               circle::Circle3* out, Vec3* out_of) {
      const Vec3 c0 = arc.center;
      const double r0 = arc.radius;
      internal::Face lf;
      if (!local_face(arc, &lf)) return false;
      const Vec3 c1 = lf.Project(c0), a1 = lf.NormalAt(c1);
      const double lo = std::max({2 * h, 4 * sigma, 6 * lf.rms, 0.25}), hi = 2 * r0 + 1;
      // The wall candidates at rlo .. rhi from the face normal's line through cc, by side.
      auto candidates = [&](const Vec3& cc, double rlo, double rhi, Points3 side[2]) {
        for_each_thinned(cc, rhi + hi, kWallLedVisits, [&](int j) {
          if (N[j].squaredNorm() == 0 || std::abs(N[j].dot(a1)) > kCosWall) return;
          const double off = lf.Offset(P[j]);
          if (std::abs(off) < lo || std::abs(off) > hi) return;
          const Vec3 d = P[j] - cc;
          const double rho = (d - a1.dot(d) * a1).norm();
          if (rho >= rlo && rho <= rhi) side[off < 0].push_back(P[j]);
        });
        const int k = side[1].size() >= side[0].size() ? 1 : 0;
        return side[k].size() >= kWallLedPoints && side[k].size() >= 3 * side[1 - k].size() ? k
                                                                                            : -1;
      };
      auto accept = [&](const internal::Wall& w, const Vec3& near, double reach, int k) {
        Vec3 pierce;
        if (!w.ok || w.used < kWallLedPoints || !(w.rms <= std::max(2 * h, 4 * sigma)) ||
            !(2 * w.radius >= options.min_diameter && 2 * w.radius <= options.max_diameter) ||
            std::acos(std::min(1.0, std::abs(w.axis.dot(a1)))) >
                options.max_wall_tilt_deg * kDegToRad ||
            ArcDegrees(w.inliers, w.point, w.axis) < options.min_wall_arc_deg ||
            !lf.Pierce(w.point, w.axis, &pierce) || (pierce - near).norm() > reach)
          return false;
        out->center = pierce;
        const Vec3 fn = lf.NormalAt(pierce);
        out->normal = fn.dot(arc.normal) < 0 ? Vec3(-fn) : fn;
        out->radius = w.radius;
        *out_of = k == 1 ? fn : Vec3(-fn);  // the wall lies at negative offsets for k = 1
        return true;
      };
      {
        Points3 side[2];
        const int k = candidates(c1, 0.5 * r0, 1.5 * r0 + band, side);
        if (k >= 0 && accept(internal::FitWall(side[k], c1, a1, r0), c0, r0, k)) return true;
      }
      // The arc's circle may be far off the hole's (a few stretches of the outline give a
      // circle of half its radius, centred 2.5 mm off): the candidates within 2 r + 4 of the
      // arc's samples' centroid, their RANSAC circle in the face the start.
      Vec3 m = Vec3::Zero();
      for (const auto& p : arc_pts) m += p;
      m = lf.Project(m / static_cast<double>(std::max<std::size_t>(arc_pts.size(), 1)));
      const double reach = 2 * r0 + 4;
      Points3 side[2];
      const int k = candidates(m, 0, reach, side);
      if (k < 0) return false;
      Vec3 fu, fv;
      circle::PlaneBasis(a1, &fu, &fv);
      Points2 q2;
      for (const auto& p : side[k]) q2.emplace_back(fu.dot(p - m), fv.dot(p - m));
      circle::Options rr;
      rr.ransac_threshold = band;
      const circle::Result g = circle::Fitters().Get("ransac").Fit(q2, rr);
      if (!IsUsable(g.summary.termination)) return false;
      const Vec3 s0 = m + fu * g.circle.center.x() + fv * g.circle.center.y();
      return accept(internal::FitWall(side[k], s0, a1, g.circle.radius), m, reach, k);
    };
    // An open arc may be part of a rim that linking split: in a steep view the far edge's
    // samples carry the wall's normals (or ones blended with them) and the near edge's the
    // face's. Take in every boundary point near the arc's circle from rims that gave no hole,
    // fit the circle again (RANSAC, refinement) and keep the union if it closes the rim.
    if (closure < options.min_coverage && 2 * fit.circle.radius >= options.min_diameter &&
        2 * fit.circle.radius <= options.max_diameter) {
      const std::vector<int> rim0 = rim;
      const Points3 pts0 = pts;
      const circle::Result3 fit0 = fit;
      // An arc's circle is loosely held (its radius most of all), so the gathering band is
      // wider; the RANSAC circle of what it gathers, then the refinement, decide.
      const double wide = std::max({band, 0.1 * fit.circle.radius, 0.5});
      std::vector<int> gathered;
      gb.ForEachInBox(fit.circle.center, fit.circle.radius + wide + gap_reach, [&](int j) {
        if (used[j]) return true;
        if (on_circle(P[j], fit.circle, wide)) gathered.push_back(j);
        return true;
      });
      double closure2 = 0;
      if (gathered.size() > rim.size()) {
        Points3 gp;
        for (int i : gathered) gp.push_back(P[i]);
        const circle::Result3 g = circle::Fit3D("ransac", gp, ro);
        if (IsUsable(g.summary.termination)) {
          rim = gathered;
          pts = gp;
          fit = g;
          // The circle of the inner samples in the face's plane decides: the near edge
          // scatters its samples up to a row or two outward, while the far edge (a crease into
          // the wall seen beyond it) and the wall's first samples below it lie on the circle
          // seen along the axis. The face from the annulus about the circle; the gathered
          // samples seen along its normal at the circle's centre (a curved face's rim is a
          // saddle, a circle seen so), refitted five times to those at most
          // max(3 sigma, band / 2) outside the circle (and inward within the gathering band).
          {
            const Vec3 gc = fit.circle.center, gn = fit.circle.normal;
            const double gr = fit.circle.radius;
            const double rin = gr + 2 * h, rout = rin + std::min(std::max(gr, 1.0), 3.0);
            const double gslab = std::max(4 * h, 0.5) + rout * rout / (2 * options.min_face_radius);
            Points3 ann;
            grid.ForEachInBox(gc, std::max(rout, gslab), [&](int j) {
              const Vec3 d = P[j] - gc;
              const double hn = gn.dot(d);
              const double rho = (d - hn * gn).norm();
              if (std::abs(hn) <= gslab && rho > rin && rho < rout && N[j].squaredNorm() > 0 &&
                  std::abs(N[j].dot(gn)) >= cos_face)
                ann.push_back(P[j]);
              return true;
            });
            internal::Face gf;
            if (internal::FitFace(ann, gn, std::max(2 * gr, options.min_face_radius / 2), 1e4,
                                  &gf)) {
              const Vec3 fn = gf.NormalAt(gc);
              Vec3 fu, fv;
              circle::PlaneBasis(fn, &fu, &fv);
              Points2 q2;
              for (const auto& p : pts) q2.emplace_back(fu.dot(p - gc), fv.dot(p - gc));
              circle::Circle2 ci{Vec2::Zero(), gr};
              bool ok = false;
              for (int round = 0; round < 5; ++round) {
                Points2 tight;
                for (const auto& q : q2) {
                  const double e = (q - ci.center).norm() - ci.radius;
                  if (e <= std::max(3 * sigma, 0.5 * band) && e >= -wide) tight.push_back(q);
                }
                if (static_cast<int>(tight.size()) < options.min_rim_points) break;
                const circle::Result f2 = geometric.Fit(tight, circle::Options{});
                if (!IsUsable(f2.summary.termination)) break;
                ci = f2.circle;
                ok = true;
              }
              if (ok) {
                const Vec3 c3 = gc + fu * ci.center.x() + fv * ci.center.y();
                fit.circle.center = c3 - gf.Offset(c3) * fn;
                fit.circle.normal = fn;
                fit.circle.radius = ci.radius;
              }
            }
          }
          closure2 = closed();
          refine();
        }
      }
      // back_to_arc: the arc's rim, points and circle as they were.
      auto back_to_arc = [&]() {
        rim = rim0;
        pts = pts0;
        fit = fit0;
      };
      if (static_cast<int>(rim.size()) >= options.min_rim_points &&
          closure2 >= options.min_coverage) {
        closure = closure2;
        take_in(gathered);
      } else {
        back_to_arc();
        // Placed by the wall: the boundary points on the wall's circle, if they close it.
        circle::Circle3 wc;
        Vec3 wo;
        if (wall_led_circle(fit.circle, pts, &wc, &wo)) {
          std::vector<int> on;
          Points3 op;
          gb.ForEachInBox(wc.center, wc.radius + band + gap_reach, [&](int j) {
            if (!used[j] && on_circle(P[j], wc, band)) {
              on.push_back(j);
              op.push_back(P[j]);
            }
            return true;
          });
          if (static_cast<int>(on.size()) >= options.min_rim_points) {
            rim.swap(on);
            pts.swap(op);
            fit.circle = wc;
            const double closure3 = closed(true);
            if (closure3 >= options.min_coverage) {
              closure = closure3;
              wall_led = true;
              led_out = wo;
              take_in(rim);
            } else {
              back_to_arc();
            }
          }
        }
      }
    }
    // A mouth drilled at a lean t to a plane face is an ellipse of semi-axes r and r / cos t,
    // the major one along the lean, and a circle's band holds only part of it where the
    // semi-axes differ by more than the band (0.077 r at 30 degrees: past about 5 mm at a
    // band of 0.2 mm), so its rim fails as a circle, open or over the RMS gate. The
    // component's samples on the face about it, seen along the face normal, give the
    // cutter's section (internal::FitEllipse), refitted twice to those within the
    // band of it; the boundary points within the band of that section are the rim, and those
    // out to the median outward gap twice beyond it close it about either lean (both project
    // the section to the cutter's circle). It stands with a lean of kSquareDeg ..
    // max_oblique_deg and its minor diameter in range, and below only where the oblique
    // branch takes its lean. Its circle: the section's centre and face normal, the major
    // semi-axis (the face about it lies beyond that).
    struct Mouth {
      std::vector<int> rim;
      Points3 pts;
      circle::Circle3 circle;
      double closure = 0, rms = 0;
    };
    auto elliptic_rim = [&](const std::vector<int>& comp, Mouth* m) {
      // The face: the plane holding most of the component (RANSAC within the band; the rim
      // is a plane curve, the wall's edge below it is not), then the face samples about it
      // (on that plane, their normals along it), fitted. Not local_face: through a wide bore
      // the table is seen parallel to the face, and its samples took that fit between them.
      Points3 cp;
      Vec3 cm = Vec3::Zero();
      for (int i : comp)
        if (!used[i]) {
          cp.push_back(P[i]);
          cm += P[i];
        }
      if (cp.size() < kEllipseRimPoints) return false;
      cm /= static_cast<double>(cp.size());
      plane::Options po;
      po.ransac_threshold = band;
      const plane::Result pr = plane::Fitters().Get("ransac").Fit(cp, po);
      if (!IsUsable(pr.summary.termination)) return false;
      const Vec3 pn = pr.plane.normal;
      double reach_c = 0;
      for (const auto& p : cp) reach_c = std::max(reach_c, (p - cm).norm());
      Points3 fp;
      for_each_thinned(cm, reach_c + 2, 8 * kLocalFaceSamples, [&](int j) {
        if (N[j].squaredNorm() > 0 && std::abs(N[j].dot(pn)) >= cos_face &&
            std::abs(pr.plane.SignedDistance(P[j])) <= band && (P[j] - cm).norm() <= reach_c + 2)
          fp.push_back(P[j]);
      });
      internal::Face lf;
      if (fp.size() < 10 ||
          !internal::FitFace(fp, fit.circle.normal.dot(pn) < 0 ? Vec3(-pn) : pn,
                             std::max(2 * reach_c, options.min_face_radius / 2), 1e4, &lf) ||
          lf.type != internal::FaceType::kPlane)
        return false;
      Vec3 fu, fv;
      circle::PlaneBasis(lf.normal, &fu, &fv);
      const Vec3 o = lf.point;
      auto in_face = [&](const Vec3& p) { return Vec2(fu.dot(p - o), fv.dot(p - o)); };
      Points2 q;
      for (int i : comp)
        if (!used[i] && std::abs(lf.Offset(P[i])) <= band) q.push_back(in_face(P[i]));
      if (q.size() < kEllipseRimPoints) return false;
      internal::Ellipse el = internal::FitEllipse(q);
      const auto section = internal::SectionResidual;
      for (int round = 0; round < 2 && el.ok; ++round) {
        Points2 near;
        for (const auto& x : q)
          if (std::abs(section(el, x)) <= band) near.push_back(x);
        if (near.size() < kEllipseRimPoints) return false;
        el = internal::FitEllipse(near);
      }
      if (!el.ok) return false;
      const double lean = std::acos(std::clamp(el.minor / el.major, 0.0, 1.0));
      if (lean < kSquareDeg * kDegToRad || lean > options.max_oblique_deg * kDegToRad ||
          !(2 * el.minor >= options.min_diameter && 2 * el.minor <= options.max_diameter))
        return false;
      const Vec3 ec = o + fu * el.center.x() + fv * el.center.y();
      const Vec3 major = fu * el.direction.x() + fv * el.direction.y();
      const Vec3 lean_axis = std::cos(lean) * lf.normal + std::sin(lean) * major;
      Points3 rim_pts;
      std::vector<int> rim_idx;
      double ss = 0;
      gb.ForEachInBox(ec, el.major + band, [&](int j) {
        if (used[j] || std::abs(lf.Offset(P[j])) > band) return true;
        const double e = section(el, in_face(P[j]));
        if (std::abs(e) <= band) {
          rim_idx.push_back(j);
          rim_pts.push_back(P[j]);
          ss += e * e;
        }
        return true;
      });
      if (static_cast<int>(rim_idx.size()) < options.min_rim_points ||
          rim_idx.size() < kEllipseRimPoints)
        return false;
      const double out = band + 2 * median_gap(rim_pts, ec, lf.normal);
      Points3 loose;
      gb.ForEachInBox(ec, el.major + out, [&](int j) {
        if (used[j] || std::abs(lf.Offset(P[j])) > band) return true;
        const double e = section(el, in_face(P[j]));
        if (e >= -band && e <= out) loose.push_back(P[j]);
        return true;
      });
      // A gap is bridged where the face comes up to the section all across it: in every bin
      // of the gap (at least 5 degrees, and wide enough to hold about ten samples of the band
      // beyond the section) a face sample just beyond the section (within `out` of it) and
      // next to none within it. On the lean's side the face meets the wall it sees at an
      // obtuse crease, which the rolling circle marks sparsely, and the wall's samples inside
      // carry the wall's normals. An ellipse fitted to what is not a leaning mouth (the
      // outline of a shallow blind bore whose bottom cuts its mouth short, 2.4 mm deep under a
      // 14.5 mm mouth at 30 degrees) has the hole beyond it over its gaps, and the face far
      // off: with 3 face samples anywhere within out + link of it per 30 degrees, such rims
      // of 95 - 101 samples closed over gaps of 120 - 180 degrees.
      Vec3 gu, gv;
      circle::PlaneBasis(lean_axis, &gu, &gv);
      std::vector<std::pair<double, bool>> face_at;  // angle, within
      bool face_read = false;
      double open = 0;
      const double bin = std::max(5 * kDegToRad, 10 * h * h / (std::max(out - band, h) * el.minor));
      for (const auto& [from, to] : internal::OpenGaps(loose, ec, lean_axis, link)) {
        if (!face_read) {
          face_read = true;
          std::vector<double> within_u;  // the within samples' offsets along the major axis
          grid.ForEachInBox(ec, el.major + out, [&](int j) {
            if (N[j].squaredNorm() == 0 || std::abs(N[j].dot(lf.normal)) < cos_face ||
                std::abs(lf.Offset(P[j])) > band)
              return true;
            const Vec2 x = in_face(P[j]);
            const double e = section(el, x);
            const bool within = e >= -0.5 * el.minor && e <= -band;
            if (within || (e > band && e <= out)) {
              const Vec3 d = P[j] - ec;
              face_at.emplace_back(std::atan2(gv.dot(d), gu.dot(d)), within);
              if (within) within_u.push_back(el.direction.dot(x - el.center) / el.major);
            }
            return true;
          });
          // A blind bore shallower than r tan t has its mouth cut short at one end of the
          // major axis, where its bottom meets the face: the face lies within the section
          // there, beyond a chord across the major axis (a 15.1 mm mouth 3.6 mm deep at 30
          // degrees: from 0.75 of the major semi-axis on, over 74 degrees of the turn). Where
          // every face sample within the section lies at one end, past half the major
          // semi-axis, it is that face, no opening.
          if (within_u.size() >= 10) {
            const auto [lo_u, hi_u] = std::minmax_element(within_u.begin(), within_u.end());
            if (*lo_u >= 0.5 || *hi_u <= -0.5)
              for (auto& f : face_at) f.second = false;
          }
        }
        const int bins = static_cast<int>(std::ceil((to - from) / bin));
        const double width = (to - from) / bins;
        for (int k = 0; k < bins; ++k) {
          const double lo = from + k * width;
          if (!FaceAcross(face_at, from, lo, lo + width, 1)) open += width;
        }
      }
      m->closure = 1 - open / (2 * kPi);
      if (m->closure < options.min_coverage) return false;
      m->rim.swap(rim_idx);
      m->pts.swap(rim_pts);
      m->circle = circle::Circle3{
          ec, lf.normal.dot(fit.circle.normal) < 0 ? Vec3(-lf.normal) : lf.normal, el.major};
      m->rms = std::sqrt(ss / static_cast<double>(m->pts.size()));
      return true;
    };
    // In-plane radial RMS (the rim of a hole in a curved face is a saddle: out of plane, but a
    // circle seen along the axis), and the rim points' normals summed along the axis.
    auto radial_stats = [&](double* along) {
      double ss = 0;
      *along = 0;
      for (std::size_t t = 0; t < pts.size(); ++t) {
        double hn = 0;
        const double e = residual(pts[t], fit.circle, band, &hn);
        ss += e * e;
        *along += fit.circle.normal.dot(N[rim[t]]);
      }
      return std::sqrt(ss / static_cast<double>(pts.size()));
    };
    double along = 0;
    double radial_rms = radial_stats(&along);
    const bool circle_fits = 2 * fit.circle.radius >= options.min_diameter &&
                             2 * fit.circle.radius <= options.max_diameter &&
                             radial_rms <= options.max_rms_spacings * h + 3 * sigma;
    bool elliptic_mouth = false;
    if ((!circle_fits || closure < options.min_coverage) && !wall_led) {
      Mouth m;
      if (elliptic_rim(rims[ri], &m)) {
        rim.swap(m.rim);
        pts.swap(m.pts);
        fit.circle = m.circle;
        closure = m.closure;
        elliptic_mouth = true;
        radial_stats(&along);
        radial_rms = m.rms;
        take_in(rim);
      }
    }
    if (!circle_fits && !elliptic_mouth) {
      ++summary->rejected_fit;
      continue;
    }
    const double r = fit.circle.radius;
    const Vec3 c = fit.circle.center;
    // The axis oriented like the rim points' normals.
    const Vec3 n = along < 0 ? Vec3(-fit.circle.normal) : fit.circle.normal;
    const double coverage = internal::Coverage(pts, c, n);
    if (closure < options.min_coverage) {
      ++summary->rejected_open;
      continue;
    }
    // A hole's rim has its face outward of it, all around: a rim whose samples mostly see no
    // face sample outward within reach is the border of a face (the image's edge, the part's
    // outline, the edge of a shadow cast by what lies in front of the face), and the closure
    // above took its turn from unrelated boundary points that wide outward gaps let in.
    if (bare()) {
      ++summary->rejected_material;
      continue;
    }
    // The face around the rim: points in the annulus r + 2h .. r + 2h + w about the rim's
    // axis whose normals agree with it, within a slab wide enough for a curved face
    // (radius >= options.min_face_radius rises (r + 2h + w)^2 / 2R over the annulus).
    const double ann_in = r + 2 * h, ann_w = std::min(std::max(r, 1.0), 3.0);
    const double ann_out = ann_in + ann_w;
    const double slab = std::max(4 * h, 0.5) + ann_out * ann_out / (2 * options.min_face_radius);
    // fn(j) for every point at rho_in < rho < rho_out about the rim's axis, within the slab
    // such a ring needs, whose normal agrees with the axis.
    auto for_each_in_ring = [&](double rho_in, double rho_out, auto&& fn) {
      const double ring_slab =
          std::max(4 * h, 0.5) + rho_out * rho_out / (2 * options.min_face_radius);
      grid.ForEachInBox(c, std::max(rho_out, ring_slab), [&](int j) {
        const Vec3 d = P[j] - c;
        const double hn = n.dot(d);
        if (std::abs(hn) > ring_slab) return true;
        const double rho = (d - hn * n).norm();
        if (rho > rho_in && rho < rho_out && N[j].squaredNorm() > 0 &&
            std::abs(N[j].dot(n)) >= cos_face)
          fn(j);
        return true;
      });
    };
    Points3 annulus;
    for_each_in_ring(ann_in, ann_out, [&](int j) { annulus.push_back(P[j]); });
    internal::Face face;
    if (annulus.size() < 10 ||
        !internal::FitFace(annulus, n, std::max(2 * r, options.min_face_radius / 2), 1e4, &face)) {
      ++summary->rejected_material;
      continue;
    }
    // A second layer in the slab inflates the fit's RMS, and the tolerance below with it: the
    // plate's far face where the rim's circle leans (a thin plate sampled on both sides, as
    // CAD samplings and merged scans are; the bore wall's points in the rim tilt the circle).
    // Concentration steps (refit on the half nearest the fit, three times) find the layer
    // that holds most of the annulus; it is taken if its points within the tolerance below
    // are at least half the annulus and it fits them to under half the first RMS.
    if (face.rms > std::max(2 * sigma, 1e-3)) {
      internal::Face lf = face;
      bool ok = true;
      std::vector<std::pair<double, int>> off(annulus.size());
      for (int step = 0; step < 3 && ok; ++step) {
        for (std::size_t t = 0; t < annulus.size(); ++t)
          off[t] = {std::abs(lf.Offset(annulus[t])), static_cast<int>(t)};
        std::nth_element(off.begin(), off.begin() + off.size() / 2, off.end());
        Points3 half;
        for (std::size_t t = 0; t < off.size() / 2; ++t) half.push_back(annulus[off[t].second]);
        ok = half.size() >= 10 &&
             internal::FitFace(half, n, std::max(2 * r, options.min_face_radius / 2), 1e4, &lf);
      }
      if (ok) {
        const double ltol = std::max({4 * lf.rms, 4 * sigma, 0.05});
        Points3 layer;
        for (const auto& q : annulus)
          if (std::abs(lf.Offset(q)) <= ltol) layer.push_back(q);
        internal::Face f2;
        if (2 * layer.size() >= annulus.size() &&
            internal::FitFace(layer, n, std::max(2 * r, options.min_face_radius / 2), 1e4, &f2) &&
            f2.rms < 0.5 * face.rms) {
          face = f2;
          annulus.swap(layer);
        }
      }
    }
    // Refine the face on the points near it (drops the slab's strays), once.
    {
      const double tol = std::max({4 * face.rms, 4 * sigma, 0.05});
      Points3 near;
      for (const auto& q : annulus)
        if (std::abs(face.Offset(q)) <= tol) near.push_back(q);
      if (near.size() >= 10 && near.size() < annulus.size()) {
        internal::Face f2;
        if (internal::FitFace(near, n, std::max(2 * r, options.min_face_radius / 2), 1e4, &f2)) {
          face = f2;
          annulus.swap(near);
        }
      }
    }
    // A face rim lies on its face: the edge of a bottom or of a shadow on it, seen through a
    // hole, is a circle about the same axis at a depth (a blind hole's cone gives one a little
    // narrower than the rim, beside it).
    {
      std::vector<double> off;
      off.reserve(pts.size());
      for (const auto& q : pts) off.push_back(std::abs(face.Offset(q)));
      if (internal::Median(off) > std::max({6 * face.rms, 4 * sigma, 2 * h, 0.25})) {
        ++summary->rejected_fit;
        continue;
      }
    }
    // A face rim: the circle lies in the face around it. Not tested on the rim points' own
    // normals: a rim is a crease or a jump edge, and in a steep view the far wall, seen
    // densely, pulls the normals of the face's last samples across the axis.
    if (std::abs(face.NormalAt(c).dot(n)) < cos_rim) {
      ++summary->rejected_fit;
      continue;
    }
    // Material outside and none inside, on the face.
    const double area_out = kPi * (ann_out * ann_out - ann_in * ann_in);
    const double disc = 0.7 * r, area_in = kPi * disc * disc;
    const double face_tol = std::max({6 * face.rms, 4 * sigma, 0.25});
    std::size_t inside = 0;
    grid.ForEachInBox(c, disc + face_tol, [&](int j) {
      const Vec3 d = P[j] - c;
      const double hn = n.dot(d);
      if ((d - hn * n).norm() < disc && std::abs(face.Offset(P[j])) <= face_tol) ++inside;
      return true;
    });
    // Material in the annulus and in the ring beyond it (as wide), each at least min_density
    // of the denser of the two (capped at a lattice of the cloud's spacing seen head-on): a
    // steep view and its dropouts thin a face well below 1 / h^2, but a hole in a face has
    // the face around it at one density; a circle inside a bore (its bottom seen through the
    // mouth) has no face beyond it.
    const double ring_in = ann_out, ring_out = ann_out + ann_w;
    const double face_ring_tol = std::max({4 * face.rms, 4 * sigma, 0.05});
    std::size_t beyond = 0;
    for_each_in_ring(ring_in, ring_out, [&](int j) {
      if (std::abs(face.Offset(P[j])) <= face_ring_tol) ++beyond;
    });
    const double dens_beyond =
        static_cast<double>(beyond) / (kPi * (ring_out * ring_out - ring_in * ring_in));
    const double dens_out = static_cast<double>(annulus.size()) / area_out;
    const double dens_in = static_cast<double>(inside) / area_in;
    const double dens_ref = std::min(1 / (h * h), std::max(dens_out, dens_beyond));
    if (!(std::min(dens_out, dens_beyond) >= options.min_density * dens_ref) ||
        dens_in > 0.05 * dens_out) {
      ++summary->rejected_material;
      continue;
    }
    // The rim closed in its face: at every turn about the axis the face is seen outward of the
    // rim (in the annulus), or the rim or its bore wall is seen (the rim's samples; samples
    // within two bands of the circle's cylinder, below the face down to 2 r + 1, their normals
    // across the axis). A rim closed at a notch of a face's outline (its samples on the notch's
    // sides, the closure bridged across its mouth; the table, where a plate hides part of it)
    // has none of them over the mouth, where what lies beyond the outline is seen. Rejected where
    // more than a quarter turn holds none. On tilted plates at 30 degrees the false holes' rims
    // (4 - 14 mm) left 142 - 185 degrees so; the rims within 1 mm of a true hole's centre (1827,
    // every pass, tilts 0 - 70 and curved faces, three samplings) at most 80, all but one under
    // 20. A hole at the edge of a scan (10.3 mm, seen by the line scanner, its face unseen over
    // 108 degrees beyond it) keeps its wall there; a neighbouring mouth empties a sector of the
    // annulus only where it cuts it across its width. The face is read from `around` where
    // given: a coarse pass's part of the cloud may hold only the rim's side of it.
    {
      const spatial::Grid& ag = around != nullptr ? *around : grid;
      const Points3& AP = ag.points();
      Vec3 gu, gv;
      circle::PlaneBasis(n, &gu, &gv);
      auto angle = [&](const Vec3& d) { return std::atan2(gv.dot(d), gu.dot(d)); };
      std::vector<double> turn;
      ag.ForEachInBox(c, std::max(ann_out, slab), [&](int j) {
        const Vec3 d = AP[j] - c;
        const double hn = n.dot(d);
        if (std::abs(hn) > slab || std::abs(face.Offset(AP[j])) > face_ring_tol) return true;
        const double rho = (d - hn * n).norm();
        if (rho > ann_in && rho < ann_out) turn.push_back(angle(d));
        return true;
      });
      for (const auto& p : pts) turn.push_back(angle(p - c));
      const double wall_depth = 2 * r + 1;
      grid.ForEachInBox(c, std::max(r + 2 * band, wall_depth), [&](int j) {
        const Vec3 d = P[j] - c;
        const double hn = n.dot(d);
        if (hn > 0 || hn < -wall_depth || std::abs(N[j].dot(n)) > kCosWall) return true;
        if (std::abs((d - hn * n).norm() - r) <= 2 * band) turn.push_back(angle(d));
        return true;
      });
      if (!(internal::WidestGap(turn) <= kPi / 2)) {
        ++summary->rejected_material;
        continue;
      }
    }
    // The cutter on the face, fitted to the rim samples (circle on a plane, saddle on a
    // cylinder): those the boundary method marks 1 if enough (sweep_rolling_band marks 2 the
    // points only its local band reaches, set back farther than the rim-bias calibration
    // assumes; they close the rim but do not size it).
    Points3 core;
    for (std::size_t t = 0; t < pts.size(); ++t)
      if (boundary[rim[t]] == 1) core.push_back(pts[t]);
    // Only samples on the face size the cutter: at a tilt the wall's first samples below the
    // far edge (within a pixel's footprint along the wall, h / sin(tilt) deep) carry normals
    // blended with the face's and join the rim, inside the circle: they pulled the centre
    // toward the near side by about a tenth of the spacing.
    const double on_face = 3 * std::max(face.rms, 1e-3);
    auto face_only = [&](const Points3& in) {
      Points3 out;
      for (const auto& p : in)
        if (std::abs(face.Offset(p)) <= on_face) out.push_back(p);
      return static_cast<int>(out.size()) >= options.min_rim_points ? out : in;
    };
    Points3 sized = face_only(static_cast<int>(core.size()) >= options.min_rim_points ? core : pts);
    internal::Cutter cut;
    if (wall_led) {
      // The wall's circle, pierced into this face: the rim samples of a steep view's sparse
      // near edge lie up to a row outward and would pull a fit of their own (0.36 mm off on
      // a 6 mm hole at 70 degrees, where the wall's circle was 0.02 mm off).
      cut.center = face.Project(c);
      cut.axis = face.NormalAt(cut.center);
      cut.radius = r;
      cut.rms = radial_rms;
      cut.ok = true;
    } else if (face.type == internal::FaceType::kPlane) {
      Vec3 fu, fv;
      circle::PlaneBasis(face.normal, &fu, &fv);
      const Vec3 o = face.point;
      Points2 q2;
      for (const auto& p : sized) q2.emplace_back(fu.dot(p - o), fv.dot(p - o));
      circle::Result f2 = fitter2.Fit(q2, circle::Options{});
      auto refit_near = [&](const circle::Circle2& ci, double offset, double tol) {
        return RefitNear(fitter2, ci, offset, tol, options.min_rim_points, &q2, &f2, &sized);
      };
      // A rim that fails the RMS gate may hold stretches of other edges far enough off to
      // pull the fit, and the robust sd below with it (a steep view's dropouts link the rims
      // of neighbouring holes): the samples within the rim band of their RANSAC circle, and
      // their fit, get a second chance.
      // An elliptic mouth's samples stay whole: its ellipse is fitted to them below.
      if (!elliptic_mouth && IsUsable(f2.summary.termination) &&
          !(f2.summary.rms <= options.max_rms_spacings * h + 3 * sigma)) {
        circle::Options rr;
        rr.ransac_threshold = band;
        const circle::Result g = circle::Fitters().Get("ransac").Fit(q2, rr);
        if (IsUsable(g.summary.termination)) refit_near(g.circle, 0, band);
      }
      // Robustly: samples more than 5 robust sds (1.4826 MAD about the median residual, at
      // least 3 sigma) off the circle are dropped and it is refitted, twice. The rim band
      // takes in stretches of other edges of the face near the hole: a fillet's crease 0.8 mm
      // beyond the edge held a Fit4CAD hole's rim (PC18) at an RMS of 0.58 mm on noise-free
      // samples, most of them on the edge. A rim's own samples, spread over a step outward of
      // the edge and by the noise, lie within that (a uniform spread within 1.9 of its width
      // of the median). With 3 robust sds the skewed outward spread of steep views lost its
      // tail: diameters moved by up to 0.07 mm on holes_anywhere's steep cases.
      for (int round = 0; round < 2 && !elliptic_mouth && IsUsable(f2.summary.termination);
           ++round) {
        const auto [med, tol] = RobustBand(q2, f2.circle, sigma);
        if (!refit_near(f2.circle, med, tol)) break;
      }
      if (IsUsable(f2.summary.termination)) {
        cut.center = o + fu * f2.circle.center.x() + fv * f2.circle.center.y();
        cut.axis = face.normal;
        cut.radius = f2.circle.radius;
        cut.rms = f2.summary.rms;
        cut.ok = true;
      }
    } else {
      cut = internal::FitCutter(face, sized, c, r);
    }
    if (!cut.ok ||
        !(2 * cut.radius >= options.min_diameter && 2 * cut.radius <= options.max_diameter) ||
        !(elliptic_mouth || cut.rms <= options.max_rms_spacings * h + 3 * sigma)) {
      ++summary->rejected_fit;
      continue;
    }
    Hole hole;
    hole.face = face.type == internal::FaceType::kPlane ? FaceKind::kPlane : FaceKind::kCylinder;
    hole.face_point = face.type == internal::FaceType::kPlane ? face.point : face.body.point;
    hole.face_normal = face.type == internal::FaceType::kPlane ? face.normal : face.body.axis;
    hole.face_radius = face.type == internal::FaceType::kPlane ? 0 : face.body.radius;
    hole.face_rms = face.rms;
    hole.spacing = std::sqrt(area_out / static_cast<double>(annulus.size()));
    hole.alpha = options.boundary_options.alpha;
    hole.diameter_uncorrected = 2 * cut.radius;
    const double f = BiasFraction(options, hole.spacing / options.boundary_options.alpha);
    // The calibrated rim bias f x h_local sizes the rim for every test below; where
    // Options::rim_bias measures it, a hole that stands and keeps the rim circle's diameter is
    // sized at the end by the bias measured on its own sampling (VirtualRimBias, pooled by
    // PoolMeasuredBias), so the measurement changes diameters only, not which holes are found.
    const double r_rim =
        wall_led ? cut.radius : cut.radius - RimBias(options, f * hole.spacing, cut.rms);
    // Under min_diameter_spacings, a hole only where something is seen behind its mouth (the
    // test is below, once that is gathered).
    const bool narrow = 2 * r_rim < options.min_diameter_spacings * hole.spacing;
    Vec3 axis = cut.axis, center = cut.center;
    // The radius from the sampling itself, no calibration: every face sample stands for the
    // same area 1 / rho on the face, so the material between the hole's edge and R_in holds
    // rho x its area. rho comes from the ring R_in .. R_out, both rings centred on the cutter
    // axis, so a linear density gradient (perspective, tilt) cancels. Projected along the
    // axis (weight |n . a| per sample: on a cylinder face the hole's outline projects to the
    // cutter's circle), hole area = pi R_in^2 - (inner weight) / (outer weight / outer area).
    {
      const double R_in = cut.radius + 3 * h, R_out = R_in + ann_w;
      const double tol = std::max({4 * face.rms, 4 * sigma, 0.05});
      double w_in = 0, w_out = 0;
      grid.ForEachInBox(cut.center, R_out + slab, [&](int j) {
        const Vec3 d = P[j] - cut.center;
        const double t = cut.axis.dot(d);
        const double rho = (d - t * cut.axis).norm();
        if (rho >= R_out || std::abs(face.Offset(P[j])) > tol) return true;
        const Vec3 fn = face.NormalAt(P[j]);
        if (N[j].squaredNorm() == 0 || std::abs(N[j].dot(fn)) < cos_face) return true;
        const double wgt = std::abs(fn.dot(cut.axis));
        (rho < R_in ? w_in : w_out) += wgt;
        return true;
      });
      const double A_out = kPi * (R_out * R_out - R_in * R_in);
      if (w_out > 0) {
        const double hole_area = kPi * R_in * R_in - w_in * A_out / w_out;
        if (hole_area > 0) hole.diameter_area = 2 * std::sqrt(hole_area / kPi);
      }
    }
    // Behind the face within the cutter: the bore wall (normals across the axis, at the
    // radius), the bottom (normals along it) or what is seen through the hole.
    const double margin = std::max(3 * h, 0.1 * cut.radius);
    // A hole its wall placed is gathered from as shallow as the wall that placed it.
    const double min_depth =
        wall_led ? std::max({2 * h, 4 * sigma, face_tol}) : std::max(3 * h, 4 * sigma) + face_tol;
    struct Behind {
      Vec3 p;
      double t, rho;
      int kind;  // 0 wall, 1 along the axis (bottom / background), 2 other
    };
    const double reach = 2 * cut.radius + margin;  // the background beyond the cutter too
    const double depth_reach = std::max(options.max_depth, 0.0);
    // A sample's normal is blended over the estimator's neighbourhood, and where that is as
    // wide as the bore the wall's normals mix both sides and the face (pca_cells' block of
    // 3 x 3 x 3 cells of 3 h spans 5.8 mm on a CAD model sampled at 0.65 mm, whose 7.9 mm bore
    // then showed no wall). A sample at the wall's radius that its normal does not make wall
    // is looked at again: wall if the PCA normal of its neighbours within 2 h (at least 6)
    // lies across the axis. A bottom or a layer seen through keeps its normal along the axis.
    auto local_across = [&](int j, const Vec3& ga) {
      double m = 0;
      const Eigen::Matrix3d C = LocalCovariance(grid, P[j], 2 * h, &m);
      if (m < 6) return false;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
      return std::abs(es.eigenvectors().col(0).dot(ga)) <= kCosWall;
    };
    // Along the axis ga through gc in slices of length `reach`, each from a box that holds its
    // cylinder slice; a point is taken by the slice its axial coordinate falls in.
    auto gather_behind = [&](const Vec3& gc, const Vec3& ga) {
      std::vector<Behind> out;
      const int slices = static_cast<int>(std::ceil(depth_reach / reach));
      for (int k = -slices; k <= slices; ++k) {
        const double t0 = (k - 0.5) * reach, t1 = (k + 0.5) * reach;
        grid.ForEachInBox(gc + ga * (k * reach), reach * 1.12, [&](int j) {
          const Vec3 d = P[j] - gc;
          const double t = ga.dot(d);
          if (t < t0 || t >= t1) return true;
          if (std::abs(t) < min_depth || std::abs(t) > depth_reach) return true;
          const double rho = (d - t * ga).norm();
          if (rho > reach) return true;
          const double na = N[j].squaredNorm() > 0 ? std::abs(N[j].dot(ga)) : 0.5;
          int kind = 2;
          if (na <= kCosWall && rho >= 0.8 * cut.radius)
            kind = 0;
          else if (rho >= 0.8 * cut.radius && rho <= cut.radius + margin && local_across(j, ga))
            kind = 0;
          else if (na >= 0.9)
            kind = 1;
          out.push_back({P[j], t, rho, kind});
          return true;
        });
      }
      return out;
    };
    const std::vector<Behind> behind = gather_behind(center, axis);
    // Out of the material: away from the wall; else away from what is seen through; else
    // toward the viewpoint; else, on a cylinder, away from its axis (an outer face). The wall
    // is what `split` takes as wall, at the cutter's radius: faces beyond it whose normals
    // also lie across the axis (a flange rising beside the hole, a fillet) are not the bore.
    std::size_t wall_pos = 0, wall_neg = 0, any_pos = 0, any_neg = 0;
    for (const auto& b : behind) {
      if (b.kind == 0 && b.rho <= cut.radius + margin) (b.t > 0 ? wall_pos : wall_neg) += 1;
      if (b.rho < 0.8 * cut.radius) (b.t > 0 ? any_pos : any_neg) += 1;
    }
    double s = 0;  // +1: axis as is points out of the material
    if (wall_led)
      s = axis.dot(led_out) >= 0 ? 1 : -1;
    else if (wall_pos + wall_neg >= 20 && (wall_pos > 3 * wall_neg || wall_neg > 3 * wall_pos))
      s = wall_neg > wall_pos ? 1 : -1;
    else if (any_pos + any_neg >= 10 && (any_pos > 3 * any_neg || any_neg > 3 * any_pos))
      s = any_neg > any_pos ? 1 : -1;
    else if (options.viewpoint)
      s = axis.dot(*options.viewpoint - center) >= 0 ? 1 : -1;
    else if (face.type == internal::FaceType::kCylinder)
      s = face.sign;  // the oriented normal points away from the body's axis iff sign > 0
    else
      s = 1;
    if (s < 0) axis = -axis;
    // Seen through the opening: the line of sight from the viewpoint crosses the face's plane
    // within the cutter. What lies behind the material around the hole (another hole's
    // bottom, the table beyond the part) is not. Without a viewpoint the hole is taken as seen
    // along its axis: only what lies within the cutter counts.
    auto through_opening = [&](const Vec3& q, const Vec3& gc, const Vec3& ga) {
      if (!options.viewpoint) {
        const Vec3 d = q - gc;
        return (d - ga.dot(d) * ga).norm() <= cut.radius + margin;
      }
      const Vec3 o = *options.viewpoint;
      const double den = ga.dot(q - o);
      if (std::abs(den) < 1e-12) return false;
      const double lam = ga.dot(gc - o) / den;
      if (!(lam > 0 && lam < 1)) return false;
      const Vec3 x = o + lam * (q - o) - gc;
      return (x - ga.dot(x) * ga).norm() <= cut.radius + margin;
    };
    // The wall samples (with their depth into the material, positive) and what is seen
    // through the opening, of points gathered about ga through gc (sign: +1 if ga points out).
    struct Split {
      Points3 wall;
      std::vector<double> wall_depth;
      std::vector<SeenInside> seen;  // not wall, seen through the opening
    };
    auto split = [&](const std::vector<Behind>& from, double sign, const Vec3& gc, const Vec3& ga) {
      Split out;
      const Vec3 out_axis = sign * ga;
      for (const auto& b : from) {
        const double depth = -sign * b.t;
        if (depth <= 0) continue;
        if (b.kind == 0 && b.rho <= cut.radius + margin) {
          out.wall.push_back(b.p);
          out.wall_depth.push_back(depth);
        } else if (b.kind != 0 && through_opening(b.p, gc, out_axis)) {
          out.seen.push_back({depth, b.rho, b.kind == 1});
        }
      }
      return out;
    };
    Split sp = split(behind, s, center, s < 0 ? Vec3(-axis) : axis);
    Points3& wall = sp.wall;
    std::vector<double>& wall_depth = sp.wall_depth;
    std::vector<SeenInside>& seen = sp.seen;
    // A gap of a few missing samples in a face has nothing under its edge: the scan sees the
    // material's surface only. A narrow hole seen at a steep view shows its far wall just below
    // the edge (a 6 mm hole at 70 degrees, its face sampled at 1.3 mm: about 80 wall samples
    // down to 2 mm, 20 of them below the gathering's min_depth, their normals blended with
    // the face's). Counted by position alone, on either side of the face (the axis's sense is
    // a guess where nothing is seen behind): from the face's tolerance to the radius away from
    // it, at 0.8 .. 1 of the cutter's radius plus the margin from the axis.
    //
    // That side must be the material's: beyond the bore, over the same depths, a solid shows
    // nothing. A gap beside a crease does: in a face seen at a grazing view (the side face of
    // a plate, seen at 82 degrees by a line scanner, its samples 1 mm apart), a gap touching
    // the edge to the face at right angles has that face under it, at the cutter's radius
    // and beyond it alike (a 3.03 mm "hole": 86 samples at the radius, 131 in a ring one
    // annulus, 2.09 mm, wide beyond it, 37 in one margin, 0.61 mm). Beyond is the web of one
    // margin past the bore's margin, off the fitted face, and a surface there is as many
    // samples as show a wall. The web is that narrow because a neighbour's mouth may lie
    // beyond it: at 70 degrees, the far wall of a 7.2 mm hole 9.3 mm from a 4.6 mm one, seen
    // through its own mouth, put 48 and 60 samples (lattice, jittered) in the 4.6 mm hole's
    // ring one annulus (2.8 mm) wide, none in its web. Of the 120 narrow rims of true holes
    // with a wall under their edge in the debug sweeps of holes_anywhere, none held more than
    // one sample in its web.
    if (narrow) {
      const double lo = face_tol, hi = std::max(min_depth, cut.radius);
      const double r_at = cut.radius + margin, r_past = r_at + margin;
      std::size_t under[2] = {0, 0}, past[2] = {0, 0};  // below, above the face along axis
      grid.ForEachInBox(center, r_past + hi, [&](int j) {
        const Vec3 d = P[j] - center;
        const double t = axis.dot(d);
        if (std::abs(t) < lo || std::abs(t) > hi) return true;
        const double rho = (d - t * axis).norm();
        const int side = t > 0 ? 1 : 0;
        if (rho >= 0.8 * cut.radius && rho <= r_at)
          ++under[side];
        else if (rho > r_at && rho <= r_past && std::abs(face.Offset(P[j])) >= lo)
          ++past[side];
        return true;
      });
      auto walled = [&](int side) {
        return under[side] >= kNarrowWallPoints && past[side] < kNarrowWallPoints;
      };
      if (!walled(0) && !walled(1)) {
        ++summary->rejected_small;
        continue;
      }
    }
    hole.wall_points = wall.size();
    double wall_depth_mean = 0, wall_depth_sd = 0;
    Points3 wall_used;             // the wall fit's inliers, when the axis comes from the wall
    Vec3 wall_mid = Vec3::Zero();  // the wall axis's point level with the inliers' centroid
    hole.axis_source = "face";
    hole.diameter = 2 * r_rim;
    // Whether a wall is seen well enough to fit (count, arc about (c, a), depth extent).
    auto wall_seen = [&](const Split& w, const Vec3& wc, const Vec3& wa, double* arc,
                         std::size_t min_points) {
      if (w.wall.size() < min_points) return false;
      *arc = ArcDegrees(w.wall, wc, wa);
      std::vector<double> wd = w.wall_depth;
      std::sort(wd.begin(), wd.end());
      const double extent = wd[wd.size() * 95 / 100] - wd[wd.size() * 5 / 100];
      return *arc >= options.min_wall_arc_deg && extent >= std::max(0.5, 0.1 * cut.radius);
    };
    // The axis, centre and diameter from the wall fit w (pierced into the face at `pierce`).
    auto take_wall = [&](const internal::Wall& w, const Vec3& pierce, double arc) {
      axis = w.axis.dot(axis) < 0 ? -w.axis : w.axis;
      center = pierce;
      Vec3 mid = Vec3::Zero();
      for (const auto& p : w.inliers) mid += p;
      mid /= static_cast<double>(std::max<std::size_t>(w.inliers.size(), 1));
      wall_mid = w.point + w.axis * w.axis.dot(mid - w.point);
      hole.diameter = 2 * w.radius;
      hole.axis_source = "wall";
      hole.wall_rms = w.rms;
      hole.wall_points = w.used;
      hole.wall_arc_deg = arc;
      wall_used = w.inliers;
      double m = 0, m2 = 0;
      for (double z : wall_depth) {
        m += z;
        m2 += z * z;
      }
      m /= static_cast<double>(wall_depth.size());
      wall_depth_mean = m;
      wall_depth_sd =
          std::sqrt(std::max(m2 / static_cast<double>(wall_depth.size()) - m * m, 1e-12));
    };
    double wall_tilt = -1;  // degrees from the face normal of the wall fit taken; -1: none
    double rim_rms = 0, rim_axis_sd = 0;  // axis_source "rim": the oblique cutter's fit
    bool sized_by_ellipse = false;        // an oblique mouth's minor axis, axis_source "face"
    {
      double arc = 0;
      // A hole its wall placed takes its axis and diameter from it on the count that placed it.
      const std::size_t min_points =
          wall_led ? kWallLedPoints : static_cast<std::size_t>(options.min_wall_points);
      if (wall_seen(sp, center, axis, &arc, min_points)) {
        const internal::Wall w = internal::FitWall(wall, center, axis, r_rim);
        const double ang = std::acos(std::clamp(std::abs(w.axis.dot(axis)), 0.0, 1.0)) / kDegToRad;
        Vec3 pierce;
        if (w.ok && ang <= options.max_wall_tilt_deg &&
            std::abs(w.radius - r_rim) <= std::max(0.1 * r_rim, 5 * h) &&
            face.Pierce(w.point, w.axis, &pierce) && (pierce - center).norm() <= 0.25 * r_rim) {
          take_wall(w, pierce, arc);
          wall_tilt = ang;
        }
      }
    }
    // An oblique hole, drilled at a lean t to a plane face: its mouth is an ellipse of
    // semi-axes r and r / cos t, the major one along the lean, and its wall leaves the
    // cylinder about the face normal within a depth of margin / tan t, so the gathering above
    // holds its top at most. The ellipse of the rim samples gives t and the lean's line; the
    // two leans along it cut the face in the same ellipse, and the wall decides between them:
    // gathered about each, the wall fit must find that axis again. Tried where a wall fit
    // about the face normal was taken too: gathered about the normal, a leaning wall shows
    // its top only, whose fit may lie within the square tilts (a 5 mm bore at a 30 degree
    // lean took one at 4.3 degrees, 0.2 mm short); a lean's wall fit replaces it only where
    // their axes disagree by more than kSquareDeg and the lean's holds more wall points (a
    // 10 degree lean's wall fitted about the normal finds its lean well). A hole drilled
    // square keeps its path: its wall fits return to the normal from either lean, which
    // rejects them (below).
    const Vec3 square_axis = axis;  // the wall fit's axis if one was taken above
    auto replaces = [&](const auto& lean_fit) {
      return wall_tilt < 0 ||
             (lean_fit.w.used > hole.wall_points &&
              std::abs(lean_fit.w.axis.dot(square_axis)) < std::cos(kSquareDeg * kDegToRad));
    };
    if (face.type == internal::FaceType::kPlane) {
      Vec3 fu, fv;
      circle::PlaneBasis(face.normal, &fu, &fv);
      Points2 q2;
      for (const auto& p : sized) q2.emplace_back(fu.dot(p - face.point), fv.dot(p - face.point));
      const internal::Ellipse el = internal::FitEllipse(q2);
      const double lean = el.ok ? std::acos(std::clamp(el.minor / el.major, 0.0, 1.0)) : 0.0;
      // An ellipse only where its semi-axes differ by more than the sampling and the noise
      // make a circle's rim differ: a quarter spacing (the edge is sampled a lattice step
      // apart, and the rim bias follows the local spacing, which a tilted view makes
      // anisotropic) plus three standard errors of the difference (each semi-axis from about
      // half the n samples: sd 2 sigma / sqrt(n)).
      // Where the sampling itself is anisotropic (a steep view's rows, a line scanner's
      // profiles) the rim's offset from the edge follows the local step outward, so a circle's
      // rim is stretched across the coarse direction by about the amplitude of the outward
      // gaps' second harmonic about the mouth (a rim offset of about half the gap, between
      // the gaps along and across: internal::SecondHarmonic, with one standard error), which
      // is added. Where the step is the same every way (a Poisson or hexagonal sampling, a
      // lattice's four-fold pattern) that is its noise only. Half the gaps' 10th-90th
      // percentile range, taken before, added 0.15 mm on an independent Poisson sampling at
      // 0.2 mm (the harmonic 0.03-0.08): a 20 degree lean's axes differ by 0.064 r, so no
      // mouth under about 6 mm cleared it.
      double ab_floor = 0.25 * h + 6 * sigma / std::sqrt(static_cast<double>(q2.size()));
      bool elliptic = el.ok && el.major - el.minor >= ab_floor && lean >= kSquareDeg * kDegToRad &&
                      lean <= options.max_oblique_deg * kDegToRad;
      // And the ellipse must explain the rim: from enough samples (a rim of a few dozen gives
      // an ellipse of any lean), with a residual RMS well under the circle's (an oblique
      // mouth's departure from its circle is systematic, twice the axes' difference over
      // 2 sqrt 2 where a circle's rim departs by its noise). A small mouth meets neither (a
      // 4 mm mouth at a 20 degree lean departs from its circle by 0.05 mm, its rim's noise
      // and sampling as much): its ellipse is weak, a lean to try only, taken where the wall
      // gathered about it finds it again.
      bool weak = q2.size() < 60;
      // Not from fewer than six samples per parameter of the ellipse: a 9.7 mm mouth at a 30
      // degree lean, 21 of its rim samples found, gave a lean line that led a wall fit of 73
      // samples 50 degrees off the axis.
      if (q2.size() < kEllipseRimPoints) elliptic = false;
      // The mouth's centre, lean line and residual RMS about the cutter it implies (either
      // lean: both cut the face in the ellipse).
      const Vec3 n_out = face.normal.dot(axis) < 0 ? Vec3(-face.normal) : face.normal;
      const Vec3 major = fu * el.direction.x() + fv * el.direction.y();
      const Vec3 ec = face.point + fu * el.center.x() + fv * el.center.y();
      double mouth_rms = 0;
      if (elliptic) {
        const Vec3 a0 = std::cos(lean) * n_out + std::sin(lean) * major;
        double sse = 0;
        for (const auto& p : sized) {
          const Vec3 d = p - ec;
          const double e = (d - d.dot(a0) * a0).norm() - el.minor;
          sse += e * e;
        }
        mouth_rms = std::sqrt(sse / static_cast<double>(sized.size()));
        if (!(mouth_rms <= 0.8 * cut.rms)) weak = true;
      }
      if (elliptic) {
        std::vector<double> gaps, phi;
        for (const auto& p : sized) {
          gaps.push_back(outward_gap(p, ec, face.normal));
          phi.push_back(std::atan2(fv.dot(p - ec), fu.dot(p - ec)));
        }
        ab_floor += internal::SecondHarmonic(phi, gaps);
        if (el.major - el.minor < ab_floor) weak = true;
      }
      if (elliptic) {
        const double r_minor = el.minor - RimBias(options, f * hole.spacing, mouth_rms);
        struct Candidate {
          internal::Wall w;
          Split sp;
          Vec3 a, pierce;
          double arc = 0, tilt = 0;
          circle::Result along;  // the rim seen along w.axis (rim_along)
          Vec3 along_center;     // its circle's centre, in 3D
        };
        std::optional<Candidate> best;
        // At a lean the wall is seen at a graze from most views (head-on at 90 - t): its
        // samples lie a row apart down the wall, so their normals are those of a row, or of
        // the face, and the wall is taken by position: within `wall_band` of the cylinder,
        // gathered twice (the second time about the first fit).
        const double wall_band = std::max({4 * sigma, 2 * h, 0.1});
        // Inward only the noise: what is seen through the mouth (a bottom, the table beyond
        // a through hole) reaches the wall from inside, and seen head-on it is sampled far
        // more densely than the wall seen at a graze.
        const double wall_inside = std::max(3 * sigma, 0.05);
        // The wall of a leaning hole seen head-on is a crescent at a graze, a few dozen
        // samples; the fit must then find the lean it was gathered about again, at the
        // mouth's own radius and centre, which a wrong lean's gathering does not.
        constexpr std::size_t kObliqueWallPoints = 24;
        constexpr int kObliqueRounds = 8;
        // A flat bottom (below), once found, is no wall: seen head-on it is sampled far more
        // densely than the wall at a graze, and its ring at the corner within the band pulled
        // a shallow 15 mm bore's fit 2.4 degrees off its lean.
        std::optional<plane::Plane> bottom_plane;
        double bottom_tol = 0;
        auto oblique_split = [&](const Vec3& gc, const Vec3& ga, double radius) {
          Split out;
          for (const auto& b : gather_behind(gc, ga)) {
            const double depth = -b.t;
            // Under the face, not only along the axis: the face beside the mouth on the
            // lean's side lies within r tan t "below" it along the axis, at rho about r.
            if (depth <= 0 || -n_out.dot(b.p - face.point) < min_depth) continue;
            const bool on_bottom =
                bottom_plane && std::abs(bottom_plane->SignedDistance(b.p)) <= bottom_tol;
            if (!on_bottom && b.rho - radius <= wall_band && b.rho - radius >= -wall_inside) {
              out.wall.push_back(b.p);
              out.wall_depth.push_back(depth);
            } else if (b.rho < radius - wall_band && b.kind != 0 && through_opening(b.p, gc, ga)) {
              out.seen.push_back({depth, b.rho, b.kind == 1});
            }
          }
          // The wall is one surface down from the mouth: what lies in the band past a gap in
          // depth is seen through the bore, not its wall (the table under a through hole,
          // whose samples at the radius pulled a 16 mm bore's fit 4 degrees off its lean).
          // Seen along the face normal the wall's samples step down it by h / tan t; four
          // such steps, and at least 1 mm, make a gap.
          const double t_lean = std::acos(std::clamp(std::abs(ga.dot(n_out)), 0.0, 1.0));
          const double gap =
              std::max(1.0, 4 * h / std::tan(std::max(t_lean, kSquareDeg * kDegToRad)));
          CutAtDepthGap(gap, &out.wall, &out.wall_depth);
          return out;
        };
        const Vec3 leans[2] = {std::cos(lean) * n_out + std::sin(lean) * major,
                               std::cos(lean) * n_out - std::sin(lean) * major};
        // What lies under the face within the mouth's reach (a bottom, the table seen through,
        // the wall) lies in the bore: inside the cylinder of the true lean, while the other
        // lean's bore is displaced by 2 depth tan t. The count inside each, over the points
        // gathered about the face normal above. The square cylinder is no rival: seen head-on
        // what shows of an oblique bore lies within it too (the mouth's minor disc), and a
        // square hole does not get this far (the ellipse's gates above).
        std::size_t in_bore[2] = {0, 0};
        for (const auto& b : behind) {
          if (-n_out.dot(b.p - face.point) < min_depth) continue;
          for (int k = 0; k < 2; ++k) {
            const Vec3 d = b.p - ec;
            const double t = d.dot(leans[k]);
            if (t < 0 && (d - t * leans[k]).norm() <= r_minor + wall_band) ++in_bore[k];
          }
        }
        const int k_more = in_bore[0] >= in_bore[1] ? 0 : 1;
        const std::size_t more = in_bore[k_more];
        const std::size_t rival = in_bore[1 - k_more];
        const int side_inside =
            more >= 20 && more >= rival + std::max<std::size_t>(10, more / 10) ? k_more : -1;
        // A flat bottom, drilled square to the bore, has the axis for its normal: the plane of
        // the samples under the face within the mouth whose normals lie near the face
        // normal's, if they are one plane leaning as the mouth does along its line (a table
        // seen through a through hole lies parallel to the face, a drill point is no plane).
        // It tells the lean's side.
        bool has_bottom = false;
        Vec3 bottom_axis = Vec3::Zero();
        {
          Points3 layer;
          for (const auto& b : behind) {
            if (b.kind != 1 || -n_out.dot(b.p - face.point) < min_depth) continue;
            const Vec3 d = b.p - ec;
            if ((d - d.dot(n_out) * n_out).norm() <= r_minor - wall_band) layer.push_back(b.p);
          }
          const plane::Result pr =
              layer.size() >= 50 ? plane_ls.Fit(layer, plane::Options{}) : plane::Result{};
          if (layer.size() >= 50 && IsUsable(pr.summary.termination) &&
              pr.summary.rms <= std::max(3 * sigma, 0.05)) {
            const Vec3 nb =
                pr.plane.normal.dot(n_out) < 0 ? Vec3(-pr.plane.normal) : pr.plane.normal;
            const double tb = std::acos(std::clamp(nb.dot(n_out), -1.0, 1.0));
            const double on_line = std::abs(nb.dot(major)) / std::max(std::sin(tb), 1e-12);
            if (std::abs(tb - lean) <= std::max(3 * kDegToRad, lean / 4) &&
                on_line >= std::cos(10 * kDegToRad)) {
              has_bottom = true;
              bottom_axis = nb;
              bottom_plane = pr.plane;
              bottom_tol = std::max({3 * sigma, 3 * pr.summary.rms, 0.05});
            }
          }
        }
        // The rim samples seen along a (out of the material), in PlaneBasis(a) about ec, and
        // the circle they fit.
        auto rim_along = [&](const Vec3& a, Vec3* u, Vec3* v) {
          circle::PlaneBasis(a, u, v);
          Points2 qa;
          for (const auto& p : sized) qa.emplace_back(u->dot(p - ec), v->dot(p - ec));
          return fitter2.Fit(qa, circle::Options{});
        };
        // What the square bore about the mouth's centre gathers as wall, which a weak
        // ellipse's lean must beat: seen through the mouth a square hole's wall lies in the
        // square band, and a false lean's fit gathers less of it (two square 17-18 mm mouths
        // on the line scanner seen at 15 degrees took wall fits of 64 and 65 samples leaning
        // 5.8 and 9.4 degrees, where the square band held 75 and 104), while a leaning wall
        // leaves the square band within margin / tan t of the mouth.
        const std::size_t square_wall = weak ? oblique_split(ec, n_out, r_minor).wall.size() : 0;
        int sides_found = 0;  // the leans whose wall fits found them again on min_wall_points
        for (const double side : {1.0, -1.0}) {
          const Vec3 a = std::cos(lean) * n_out + side * std::sin(lean) * major;
          Candidate cand;
          cand.a = a;
          Vec3 gc = ec, ga = a;
          double gr = r_minor;
          bool fitted = false;
          // Gathered again about each fit until it settles: the band about a start a few
          // degrees off the lean cuts a deep wall short (at 8 mm down a 2 degree error moves
          // the wall by 0.3 mm, past the band inside), and the fit follows its gathering; two
          // rounds left a 16 mm through bore at 20 degrees 2.8 degrees short of its lean.
          for (int round = 0; round < kObliqueRounds; ++round) {
            cand.sp = oblique_split(gc, ga, gr);
            if (!wall_seen(cand.sp, gc, ga, &cand.arc, kObliqueWallPoints)) break;
            const internal::Wall w = internal::FitWall(cand.sp.wall, gc, ga, gr);
            if (!w.ok || !face.Pierce(w.point, w.axis, &cand.pierce)) break;
            cand.w = w;
            fitted = true;
            const Vec3 next = w.axis.dot(a) < 0 ? Vec3(-w.axis) : w.axis;
            const bool settled = next.dot(ga) >= std::cos(0.01 * kDegToRad) &&
                                 std::abs(w.radius - gr) <= 1e-3 &&
                                 (cand.pierce - gc).norm() <= 1e-3;
            gc = cand.pierce;
            ga = next;
            gr = w.radius;
            if (settled) break;
          }
          if (!fitted) continue;
          const double off =
              std::acos(std::clamp(std::abs(cand.w.axis.dot(a)), 0.0, 1.0)) / kDegToRad;
          cand.tilt = std::acos(std::clamp(std::abs(cand.w.axis.dot(n_out)), 0.0, 1.0)) / kDegToRad;
          // A weak ellipse's lean is rough (a 4.4 mm mouth's at 22 degrees, its wall's at 30;
          // a 4.9 mm mouth's line 6 degrees off at a 10 degree lean): its wall fit need only
          // stay nearer its own lean than the other one, lean as no square hole does, and hold
          // more wall than the square band (above).
          const Vec3 other = std::cos(lean) * n_out - side * std::sin(lean) * major;
          const double off_other =
              std::acos(std::clamp(std::abs(cand.w.axis.dot(other)), 0.0, 1.0)) / kDegToRad;
          const bool lost =
              weak ? !(off < off_other && cand.tilt >= kSquareDeg && cand.w.used > square_wall)
                   : off > std::max(3.0, lean / kDegToRad / 3);
          if (lost || cand.tilt > options.max_oblique_deg ||
              std::abs(cand.w.radius - r_minor) > std::max(0.1 * r_minor, 5 * h) ||
              (cand.pierce - ec).norm() > 0.25 * r_minor)
            continue;
          // Seen along the wall's axis the mouth is the cutter's circle: its rim must fit a
          // circle there as well as seen along the face normal, within two standard errors
          // of an RMS of n samples (a small mouth's ellipse departs from its circle by no more
          // than its rim's own scatter: a 4.5 mm mouth's RMS was 0.0614 along its lean, 0.0611
          // along the normal). A square mouth seen along a false lean is an ellipse (a 16.9 mm
          // mouth on the line scanner, its weak ellipse at 7 degrees, took a wall fit of 75
          // samples seen through it at 18 degrees, which departs from its circle by 0.15 mm).
          Vec3 u, v;
          cand.along = rim_along(cand.w.axis, &u, &v);
          cand.along_center =
              ec + u * cand.along.circle.center.x() + v * cand.along.circle.center.y();
          const double rms_se = 2 / std::sqrt(2 * static_cast<double>(sized.size()));
          if (!IsUsable(cand.along.summary.termination) ||
              !(cand.along.summary.rms <= cut.rms * (1 + rms_se)))
            continue;
          if (cand.w.used >= static_cast<std::size_t>(options.min_wall_points)) ++sides_found;
          if (!best || cand.w.used > best->w.used) best = std::move(cand);
        }
        // The side: a flat bottom's, else the bore's contents', else a wall fit's that found
        // its lean again; none where the last two disagree, unless the wall fit is the only
        // one on min_wall_points that found its lean: the bore itself is seen there,
        // while what lies beyond a through bore is seen along the line of sight, not the
        // axis (through bores of 12.6 mm leaning 30 degrees, seen 30 degrees off their face:
        // wall fits of 1308 - 1454 samples at their leans, the other lean's finding nothing,
        // and the table seen through them counted inside the other lean's bore).
        bool has_side = has_bottom;
        Vec3 side_axis = leans[has_bottom && bottom_axis.dot(leans[1]) > bottom_axis.dot(leans[0])];
        if (!has_side && side_inside >= 0) {
          has_side = true;
          side_axis = leans[side_inside];
        }
        if (best && has_side && best->a.dot(side_axis) < std::cos(lean)) {
          if (!has_bottom) {
            // best holds the most wall, so it is the one counted when one is.
            if (sides_found == 1)
              side_axis = best->a;
            else
              has_side = false;
          }
        } else if (best && !has_side) {
          has_side = true;
          side_axis = best->a;
        }
        // A weak ellipse stands only with a wall fit on the side taken.
        const bool best_on_side = best && has_side && best->a.dot(side_axis) >= std::cos(lean);
        if (weak && !best_on_side) {
          has_side = false;
          best.reset();
        }
        // A wall seen as well as a square hole's must be (min_wall_points over
        // min_wall_arc_deg, and not at a graze: the line of sight more than 60 degrees from
        // the wall at the median inlier; without a viewpoint, the sight taken along the face
        // normal) gives the axis, centre and diameter, as there. A crescent seen at a graze
        // (its samples a row apart down the wall) only tells the side: its fit's radius runs
        // short by a few tenths of the noise band and its axis by a degree or two, where the
        // mouth's ellipse, from the face's rim samples, holds the minor semi-axis to the
        // rim's own accuracy.
        if (best) {
          std::vector<double> incidence;
          for (const auto& p : best->w.inliers) {
            const Vec3 d = p - best->w.point;
            const Vec3 radial = (d - d.dot(best->w.axis) * best->w.axis).normalized();
            const Vec3 sight =
                options.viewpoint ? Vec3((p - *options.viewpoint).normalized()) : n_out;
            incidence.push_back(std::abs(radial.dot(sight)));
          }
          const bool wall_fit = best->w.used >= static_cast<std::size_t>(options.min_wall_points) &&
                                best->arc >= options.min_wall_arc_deg &&
                                internal::Median(incidence) >= 0.5;
          if (wall_fit && replaces(*best)) {
            has_side = false;
            sp = std::move(best->sp);
            axis = n_out;  // oriented out of the material, as take_wall expects
            take_wall(best->w, best->pierce, best->arc);
            wall_tilt = best->tilt;
          }
        }
        // A wall seen at a graze, whose fit found the lean it was gathered about on the side
        // taken, gives the axis: on holes_anywhere's 20 degree leans seen head-on (tilted-plate,
        // seed 5, lattice) its fits' tilts were 20.00-20.11 degrees, where the ellipse's axes
        // were 0.65-1.37 degrees off. The rim
        // samples seen along that axis lie on the cutter's circle, which gives the centre
        // (pierced into the face) and the radius, the face's rim bias foreshortened by the
        // lean on average by (1 + cos t) / 2: the wall's own radius runs short at a graze.
        bool wall_rim = false;
        // has_side again: a wall seen well enough (above) has taken the hole instead.
        if (has_side && best_on_side && replaces(*best)) {
          const circle::Result& fa = best->along;
          Vec3 pierce;
          if (face.Pierce(best->along_center, best->w.axis, &pierce)) {
            sp = std::move(best->sp);
            axis = n_out;  // oriented out of the material, as take_wall expects
            take_wall(best->w, best->pierce, best->arc);
            center = pierce;
            hole.axis_source = "wall+rim";
            hole.diameter_uncorrected = 2 * fa.circle.radius;
            hole.diameter =
                2 * (fa.circle.radius - RimBias(options, f * hole.spacing, fa.summary.rms) *
                                            LeanForeshortening(axis, face.normal));
            rim_rms = fa.summary.rms;
            wall_rim = true;
          }
        }
        if (!wall_rim && has_side && wall_tilt < 0) {
          // The bottom and through tests look along the lean.
          sp = oblique_split(ec, side_axis, r_minor);
          axis = side_axis;
          center = ec;
          hole.diameter = 2 * r_minor;
          hole.axis_source = "rim";
          // The lean's bound from the ellipse fit (first order): each semi-axis of n rim
          // samples at residual sigma_r has variance about 2 sigma_r^2 / n, so
          // t = acos(b / a) has var(b / a) / sin^2 t, and the lean's line, turned by
          // d theta, moves the axis by sin t d theta, with var(theta) about
          // 2 sigma_r^2 (a^2 + b^2) / (n (a^2 - b^2)^2); both inflated for the residuals'
          // correlation along the rim.
          Points2 qa;
          Vec3 u, v;
          circle::PlaneBasis(axis, &u, &v);
          for (const auto& p : sized) {
            const Vec3 d = p - center;
            const Vec3 w = d - d.dot(axis) * axis;
            qa.emplace_back(u.dot(w), v.dot(w));
          }
          const double n_rim = static_cast<double>(sized.size());
          rim_rms = mouth_rms;
          const double s2 = rim_rms * rim_rms * RimCorrelation(qa, el.minor);
          const double A = el.major, Bm = el.minor, q = Bm / A;
          const double var_t = 2 * s2 * (1 + q * q) / (n_rim * A * A) /
                               std::max(std::sin(lean) * std::sin(lean), 1e-12);
          const double var_th = 2 * s2 * (A * A + Bm * Bm) / (n_rim * std::pow(A * A - Bm * Bm, 2));
          rim_axis_sd = std::sqrt(0.5 * (var_t + std::sin(lean) * std::sin(lean) * var_th));
        } else if (!wall_rim && wall_tilt < 0 && !weak) {
          // A lean whose side nothing shows (the wall unseen, the bore's contents alike
          // under both): the mouth's minor semi-axis is the diameter either way; the axis
          // stays the face normal, its sd the lean's (one of the two leans is the truth).
          hole.diameter = 2 * r_minor;
          sized_by_ellipse = true;
          rim_axis_sd = lean / std::sqrt(2.0);
        }
      }
    }
    // An elliptic mouth (elliptic_rim) stands only where its lean was taken; else it is
    // rejected as its circle was.
    if (elliptic_mouth &&
        std::abs(axis.dot(face.NormalAt(center))) >= std::cos(kSquareDeg * kDegToRad)) {
      ++(circle_fits ? summary->rejected_open : summary->rejected_fit);
      continue;
    }
    {
      BottomTests t;
      t.radius = cut.radius;
      t.tol = std::max({4 * sigma, 2 * h, 0.1});
      for (double z : wall_depth) t.wall_max = std::max(t.wall_max, z);
      t.wall_slack = std::max(1.0, 0.25 * cut.radius);
      // Seen at an angle phi off the axis, the far wall down to `depth` projects onto the face
      // as a band depth * tan(phi) wide, which needs a few sample rows (4 h) to be recognised
      // as wall. Seen head-on, a bottom is not confirmed by a wall that cannot be seen.
      t.wall_in_view = [&](double depth) {
        if (!options.viewpoint) return true;
        const Vec3 view = (center - *options.viewpoint).normalized();
        const double cv = std::clamp(std::abs(view.dot(axis)), 1e-9, 1.0);
        return depth * std::sqrt(1 - cv * cv) / cv >= 4 * h;
      };
      t.extends_beyond = [&](double depth, double points) {
        return internal::PlaneExtendsBeyond(
            link_grid(), N, center - depth * axis, axis, t.tol, reach, 3 * h,
            // Wider than the bottom of any hole the options allow (a disc of diameter D has a
            // standard deviation of D / 4 along any direction): not another blind hole's
            // bottom at a similar depth.
            20 * points, options.max_diameter / 4,
            // Not the face itself: a curved face crosses the bottom's plane in a strip.
            [&](const Vec3& q) { return std::abs(face.Offset(q)) <= face_tol; });
      };
      ClassifyKind(seen, t, &hole);
    }
    // The wall's axis and the face's normal, fused when they agree (internal::FuseAxis): a
    // hole drilled square to its face has its axis along the normal, which the face's
    // thousands of samples fix far better than a short or partly seen wall (at a steep view
    // the wall shows a narrow band). Through the wall's axis at the wall's middle, pierced
    // into the face. An oblique hole keeps the wall's axis.
    const double rho2 = (ann_in * ann_in + ann_out * ann_out) / 2;
    const double n_face = static_cast<double>(annulus.size());
    const double face_axis_sd = std::max(face.rms, sigma) / (std::sqrt(n_face) * std::sqrt(rho2));
    // The wall fit's bound at (center, axis) (in the basis u, v across the axis), with *s2 its
    // residual variance inflated for the correlation of the residuals around the wall (as for
    // the rim). The wall's own RMS, not the cloud's noise: the wall is seen at a graze, so the
    // depth noise lies mostly along it.
    auto wall_bound = [&](const Vec3& u, const Vec3& v, double* s2) {
      Points2 q2;
      for (const auto& p : wall_used) {
        const Vec3 d = p - center;
        const Vec3 w = d - d.dot(axis) * axis;
        q2.emplace_back(u.dot(w), v.dot(w));
      }
      const double rms = std::max(hole.wall_rms, 1e-6);
      *s2 = rms * rms * RimCorrelation(q2, 0.5 * hole.diameter);
      return internal::WallCenterBound(wall_used, center, axis, u, v);
    };
    double fused_axis_sd = -1;
    if (hole.axis_source == "wall") {
      Vec3 u, v;
      circle::PlaneBasis(axis, &u, &v);
      double s2 = 0;
      const internal::WallBound wb = wall_bound(u, v, &s2);
      Vec3 nf = face.NormalAt(center);
      if (nf.dot(axis) < 0) nf = -nf;
      Vec3 fused, pierce;
      double sd = 0;
      if (wb.valid &&
          internal::FuseAxis(axis, u, v, s2 * wb.tilt, nf, face_axis_sd * face_axis_sd, &fused,
                             &sd) &&
          face.Pierce(wall_mid, fused, &pierce) && (pierce - center).norm() <= 0.25 * r_rim) {
        axis = fused;
        center = pierce;
        hole.axis_source = "wall+face";
        fused_axis_sd = sd;
      }
    }
    hole.center = center;
    hole.axis = axis;
    hole.rms = hole.axis_source == "wall+rim" ? rim_rms : cut.rms;
    hole.coverage = coverage;
    {
      Vec3 u, v;
      circle::PlaneBasis(axis, &u, &v);
      Eigen::Matrix2d across = Eigen::Matrix2d::Zero();
      double axis_sd = 0;  // radians
      // "wall+rim": the axis's sd from the wall, the centre's from the rim.
      const bool wall_rim = hole.axis_source == "wall+rim";
      const bool from_wall = hole.axis_source == "wall" || hole.axis_source == "wall+face";
      const bool from_rim = hole.axis_source == "rim" || wall_rim;
      double s2 = 0;
      const internal::WallBound wb =
          from_wall || wall_rim ? wall_bound(u, v, &s2) : internal::WallBound{};
      const double nw = static_cast<double>(std::max<std::size_t>(hole.wall_points, 2));
      const double wall_axis_sd =
          wb.valid ? std::sqrt(s2 * 0.5 * wb.tilt.trace())
                   : hole.wall_rms / (std::sqrt(nw / 2) * std::max(wall_depth_sd, h));
      if (wb.valid && from_wall) {
        across = s2 * wb.across;
        axis_sd = wall_axis_sd;
      } else if (from_wall) {
        axis_sd = wall_axis_sd;
        const double lever = wall_depth_mean * axis_sd;
        across =
            (2 * hole.wall_rms * hole.wall_rms / nw + lever * lever) * Eigen::Matrix2d::Identity();
      } else {
        Points2 q2;
        for (const auto& p : sized) q2.emplace_back(u.dot(p - center), v.dot(p - center));
        // Oblique: the rim samples seen along the axis lie on the cutter's circle.
        const double rr = from_rim ? 0.5 * hole.diameter : cut.radius;
        const double rms = from_rim ? rim_rms : cut.rms;
        const circle::KcrBound kcr =
            circle::CircleKcr(q2, circle::Circle2{Vec2::Zero(), rr}, std::max(rms, 1e-6));
        if (kcr.valid) across = RimCorrelation(q2, rr) * kcr.covariance.topLeftCorner<2, 2>();
        axis_sd = wall_rim   ? wall_axis_sd
                  : from_rim ? rim_axis_sd
                             : std::max(face_axis_sd, rim_axis_sd);
      }
      if (fused_axis_sd >= 0) axis_sd = fused_axis_sd;
      Eigen::Matrix<double, 3, 2> uv;
      uv.col(0) = u;
      uv.col(1) = v;
      const double normal_var = std::max(face.rms, sigma) * std::max(face.rms, sigma) / n_face;
      hole.center_covariance = uv * across * uv.transpose() + normal_var * axis * axis.transpose();
      hole.axis_sd_deg = axis_sd / kDegToRad;
    }
    // A rim that holds its circle loosely is not a hole's: a short stretch of some edge,
    // closed by boundary points that happen to lie near its circle, puts the centre anywhere
    // within a good part of the radius.
    if (!(hole.center_covariance.trace() <= 0.01 * r * r)) {
      ++summary->rejected_open;
      continue;
    }
    // Too few rim samples for its turn (min_rim_density; the coarse passes, see there): the
    // rim is not taken, so its samples still close the rim of that hole gathered from others.
    if (static_cast<double>(rim.size()) < min_rim_density * kPi * hole.diameter) {
      ++summary->rejected_small;
      continue;
    }
    // The same hole twice (two rims of one hole, each closed by gathering the other's
    // points): the first stands.
    if (std::any_of(holes.begin(), holes.end(), [&](const Hole& o) { return SameHole(o, hole); }))
      continue;
    // Its rim points are used (no other rim takes them), and the rims it holds half or more
    // of are taken in; the rest of a rim it holds part of stays: a component may join a large
    // hole's rim to part of a small one's beside it (a 17.2 mm hole at 70 degrees, jittered,
    // 0.05 mm noise, and a 3.99 mm one 14 mm from its centre), and the small hole, its samples
    // in that component taken with the large hole's, was lost.
    for (int i : rim) {
      hole.rim.push_back(static_cast<std::size_t>(i));
      used[static_cast<std::size_t>(i)] = 1;
    }
    take_in(rim);
    done[ri] = 1;
    // Both mouths of one bore (a plate sampled on both sides, as CAD samplings and merged
    // scans are): one through hole, reported from the mouth whose wall gave the axis (else the
    // one found first), with that mouth's rim; both rims are used up.
    {
      Points3 bore;
      const auto other = std::find_if(holes.begin(), holes.end(), [&](const Hole& o) {
        return OneBore(o, hole, P, grid, h, &bore);
      });
      if (other != holes.end()) {
        Hole& kept = Walled(hole) && !Walled(*other) ? hole : *other;
        const Hole& far = &kept == &hole ? *other : hole;
        RefitBore(far, bore, h, options, &kept);
        kept.kind = HoleKind::kThrough;
        kept.depth = -1;
        kept.bottom.clear();
        kept.point_angle_deg = -1;
        if (&kept == &hole) *other = std::move(hole);
        continue;
      }
    }
    if (!wall_led && !sized_by_ellipse && SizedByRimCircle(hole) && options.correct_bias &&
        options.rim_bias != RimBiasMode::kCalibrated && options.bias_fraction < 0) {
      const auto measured = VirtualRimBias(P, N, grid, face, cut, hole.spacing, h, sigma, options);
      if (measured) hole.rim_bias_measured = *measured;
    }
    holes.push_back(std::move(hole));
  }
  PoolMeasuredBias(options, &holes, summary);
  return holes;
}

double EstimateNoise(const Points3& P, double h, int samples) {
  if (P.size() < 10 || !(h > 0)) return 0;
  return EstimateNoise(spatial::Grid(P, 3 * h), h, samples);
}

double EstimateNoise(const spatial::Grid& grid, double h, int samples) {
  const Points3& P = grid.points();
  if (P.size() < 10 || !(h > 0)) return 0;
  const double rad = 3 * h;
  const std::size_t n = P.size();
  const std::size_t stride = std::max<std::size_t>(1, n / static_cast<std::size_t>(samples));
  std::vector<double> rms;
  for (std::size_t i = 0; i < n; i += stride) {
    const Vec3& p = P[i];
    if (!p.allFinite()) continue;
    double m = 0;
    const Eigen::Matrix3d C = LocalCovariance(grid, p, rad, &m);
    if (m < 8) continue;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    // lambda_min is the mean squared distance from the plane: sigma^2 (m - 3) / m for a
    // least-squares plane of m points.
    const double l0 = std::max(0.0, es.eigenvalues()(0));
    rms.push_back(std::sqrt(l0 * m / (m - 3)));
  }
  return internal::Median(rms);
}

namespace {

// The passes at a larger alpha over coarse sampling (Options::coarse_levels), adding their
// holes to r->holes. F: the filtered points (`index` into the input), N their normals, h
// their spacing, grid3h a grid of F with cell 3 h.
void AddCoarseHoles(const Points3& F, const Normals3& N, const std::vector<std::size_t>& index,
                    double h, const spatial::Grid& grid3h, const boundary::Detector& det,
                    const boundary::Options& bo0, const Options& options, Result* r) {
  const int K = options.coarse_levels;
  const double a0 = bo0.alpha, M = options.min_disc_samples;
  if (K <= 0 || F.empty()) return;
  // Samples within 2 alpha of the first point of each marked 3 h cell (counted up to 4 M:
  // m / 4 per disc of radius alpha, four times the samples of that disc alone, so that the
  // level does not scatter from cell to cell), for all the cell's points. A cell of fewer than
  // 3 per disc is an outlier or a stray, not a surface, unless the whole cloud is that sparse:
  // then the floor is a quarter of what its spacing h gives a disc (pi alpha^2 / h^2; a CAD
  // model sampled at h = 1.2 mm holds about 2 samples per disc of 1 mm, and every cell of it
  // is a surface's).
  const auto& runs = grid3h.runs();
  const auto& order = grid3h.order();
  std::vector<std::int8_t> level(runs.size(), 0);
  const double reach = 2 * a0, reach2 = reach * reach, cap = 4 * M;
  const double stray = std::min(3.0, 0.25 * kPi * a0 * a0 / (h * h));
  bool any = false;
  // The rims of the holes found (input indices).
  std::vector<std::uint8_t> on_rim(r->boundary.size(), 0);
  for (const auto& hole : r->holes)
    for (std::size_t i : hole.rim) on_rim[i] = 1;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    // Only where the first pass marked a boundary point that is on no hole's rim: elsewhere
    // its disc did not fall through, or the rim there is found, and no rim is left to find.
    bool marked = false;
    for (std::uint32_t t = runs[k].begin; t < runs[k].end && !marked; ++t) {
      const std::size_t i = index[order[t]];
      marked = r->boundary[i] != 0 && !on_rim[i];
    }
    if (!marked) continue;
    const Vec3& p = F[order[runs[k].begin]];
    double m = 0;
    grid3h.ForEachInBox(p, reach, [&](int j) {
      if ((F[j] - p).squaredNorm() <= reach2) m += 1;
      return m < cap;
    });
    m /= 4;
    if (m >= M || m < stray) continue;
    level[k] = static_cast<std::int8_t>(std::min<double>(K, std::ceil(std::log2(M / m))));
    any = true;
  }
  if (!any) return;
  for (std::size_t c = 0; c < runs.size(); ++c)
    if (level[c] > 0) r->summary.coarse_points += runs[c].end - runs[c].begin;
  std::vector<std::uint8_t> flag(F.size(), 0);  // per pass: 1 subset, 2 exact marks
  const double cell_diag = 3 * h * std::sqrt(3.0);
  for (int k = 1; k <= K; ++k) {
    // Core: the coarse cells of level k - 1 or more (a cell of level j is tried at alpha_1 ..
    // alpha_(j+1): which alpha closes a rim first depends on more than the count, on the rows
    // at its near edge too, and a rim need not be of one level); exact: the cells within
    // alpha_k / 2 of the core; the subset: the cells within 2 alpha_k of those, every sample
    // the test of an exact point looks at (the rest only serve as the face around a rim).
    const double ak = a0 * std::pow(2.0, 0.5 * k);
    std::vector<std::uint8_t> in(runs.size(), 0);  // 1 subset, 2 exact marks
    std::size_t core = 0;
    for (std::size_t c = 0; c < runs.size(); ++c) {
      if (level[c] == 0 || level[c] < k - 1) continue;
      core += runs[c].end - runs[c].begin;
      const Vec3& p = F[order[runs[c].begin]];
      grid3h.ForEachRunInBox(p, 2.5 * ak + 2 * cell_diag, [&](const spatial::Grid::Run& run) {
        const std::size_t q = static_cast<std::size_t>(&run - runs.data());
        if (!in[q]) in[q] = 1;
        return true;
      });
      grid3h.ForEachRunInBox(p, 0.5 * ak + cell_diag, [&](const spatial::Grid::Run& run) {
        in[static_cast<std::size_t>(&run - runs.data())] = 2;
        return true;
      });
    }
    if (core < static_cast<std::size_t>(2 * options.min_rim_points)) continue;
    // The subset in ascending order: each point's flag from its cell, then one scan.
    std::fill(flag.begin(), flag.end(), 0);
    for (std::size_t c = 0; c < runs.size(); ++c)
      if (in[c])
        for (std::uint32_t t = runs[c].begin; t < runs[c].end; ++t)
          flag[static_cast<std::size_t>(order[t])] = in[c];
    std::vector<std::size_t> sub;      // into F, ascending
    std::vector<std::uint8_t> decide;  // per subset point: its mark is exact
    for (std::size_t i = 0; i < F.size(); ++i)
      if (flag[i]) {
        sub.push_back(i);
        decide.push_back(flag[i] == 2);
      }
    Points3 S;
    Normals3 NS;
    S.reserve(sub.size());
    NS.reserve(sub.size());
    for (std::size_t i : sub) {
      S.push_back(F[i]);
      NS.push_back(N[i]);
    }
    const double hs = spatial::EstimateSpacing(S, 1024);
    if (!(hs > 0)) continue;
    boundary::Options bo = bo0;
    bo.alpha = ak;
    bo.spacing = hs;
    bo.decide = &decide;
    const Stopwatch w;
    const boundary::Result br = det.Detect(S, NS, bo);
    r->summary.seconds_boundary += w.Seconds();
    if (!IsUsable(br.summary.termination)) continue;
    ++r->summary.coarse_passes;
    std::vector<std::uint8_t> marks(S.size(), 0);
    for (std::size_t s = 0; s < S.size(); ++s)
      if (decide[s]) marks[s] = br.boundary[s];
    Options ok = options;
    ok.boundary_options.alpha = ak;
    Summary sk;
    sk.noise = r->summary.noise;
    // A rim the circle rolled round at only a few samples, about 2 alpha apart (consecutive
    // ones share an empty disc), is a gap in a sparse sampling, not a sampled edge: a face
    // rim at this alpha has a sample at least every alpha of its turn. Checked before a hole
    // takes its rim's samples: a 17-sample stretch of a 16.6 mm rim at 70 degrees, found as
    // a hole and dropped after, left the rim of 104 that found it open.
    std::vector<Hole> found = ExtractHoles(S, NS, marks, hs, ok, &sk, nullptr, 1 / ak, &grid3h);
    for (auto& hole : found) {
      // Found already, or crossing a hole found (two mouths on a face do not overlap: a circle
      // that does spans several holes' rims at this alpha). A hole found again with its axis
      // from the wall replaces one found by an earlier pass from its rim alone (at a finer
      // alpha a steep view's sparse face leaves the rim's circle a step or two off, and the
      // wall gathered about it too thin to fit).
      Hole* known = nullptr;
      bool crossing = false;
      for (auto& old : r->holes)
        if ((old.center - hole.center).norm() < 0.5 * (old.diameter + hole.diameter)) {
          crossing = true;
          if (!known && SameHole(old, hole)) known = &old;
        }
      if (crossing && !(known && Walled(hole) && !Walled(*known))) continue;
      for (auto& i : hole.rim) i = index[sub[i]];
      if (known)
        *known = std::move(hole);
      else
        r->holes.push_back(std::move(hole));
    }
  }
}

}  // namespace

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
  const double h = spatial::EstimateSpacing(F, 4096, 0.5, options.threads);
  r.summary.spacing = h;
  if (F.size() < 3 || !(h > 0)) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "fewer than 3 distinct points after filtering (" +
                        std::to_string(F.size()) + " of " + std::to_string(points.size()) + ")";
    return r;
  }
  {
    const double alpha = options.boundary_options.alpha;
    const double alpha_max = alpha * std::pow(2.0, 0.5 * std::max(options.coarse_levels, 0));
    std::ostringstream warn;
    if (h < alpha / 100) {
      // Refused, not run: a disc of radius alpha would hold pi (alpha / h)^2 > 31,000 samples
      // for every point (a 0.46 M-point scan in metres ran past 5 minutes).
      warn << "the cloud's spacing " << h << " is under alpha / 100 (alpha " << alpha
           << "): alpha and the diameter limits are in the cloud's units, millimetres; a cloud in "
              "metres needs scaling by 1000 (or a smaller --alpha)";
      r.summary.warning = warn.str();
      r.summary.termination = Termination::kRefused;
      r.summary.message = r.summary.warning;
      return r;
    }
    if (h > 0.5 * alpha_max)
      warn << "the cloud's spacing " << h << " is over half the largest rolling circle tried ("
           << alpha_max
           << "): the circle falls through the sampling; the defaults (alpha, the diameter limits) "
              "are for a cloud in millimetres sampled under about 2 mm, and a larger --alpha may "
              "help";
    r.summary.warning = warn.str();
  }
  w = Stopwatch();
  normals::Options no = options.normals_options;
  no.threads = options.threads;
  if (!(no.cell > 0)) no.cell = 3 * h;
  // One grid of cell 3 h for the cell normals (when that is their cell), the noise estimate
  // and the bottom tests' patch search.
  const spatial::Grid grid3h(F, 3 * h, nullptr, options.threads);
  if (no.cell == 3 * h) no.cells_grid = &grid3h;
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
  r.summary.noise = EstimateNoise(grid3h, h);
  w = Stopwatch();
  boundary::Options bo = PipelineBoundaryOptions(options, h, r.summary.noise);
  bo.thin_grid = &grid3h;  // the sweep's thinned samples where the cell suits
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
  r.holes = ExtractHoles(F, N, br.boundary, h, options, &r.summary, &grid3h);
  for (auto& hole : r.holes)
    for (auto& i : hole.rim) i = index[i];
  // r.boundary stays the first pass's: the boundary method at the caller's alpha.
  const double boundary_before = r.summary.seconds_boundary;
  AddCoarseHoles(F, N, index, h, grid3h, det, bo, options, &r);
  PoolMeasuredBias(options, &r.holes, &r.summary);
  r.summary.seconds_holes = w.Seconds() - (r.summary.seconds_boundary - boundary_before);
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
    if (!r.summary.warning.empty()) r.summary.message += "; " + r.summary.warning;
  }
  return r;
}

namespace {

class Castbench : public Pipeline {
 public:
  Result Detect(const Points3& points, const Options& options) const override {
    return DetectHoles(points, options);
  }
};

class PclPeer : public Pipeline {
 public:
  Result Detect(const Points3& points, const Options& options) const override {
    return PclPeerDetect(points, options);
  }
};

}  // namespace

const Registry<Pipeline>& Pipelines() {
  static const Registry<Pipeline> registry = [] {
    Registry<Pipeline> r("hole pipeline");
    r.Add("castbench", "ours: filter, normals, boundary, rims, face / cutter / wall fits",
          std::make_unique<Castbench>());
    r.Add("pcl_peer", "PCL alone: statistical filter, normals, boundary, clusters, circles",
          std::make_unique<PclPeer>());
    return r;
  }();
  return registry;
}

}  // namespace castbench::holes
