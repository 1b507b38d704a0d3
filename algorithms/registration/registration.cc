#include "algorithms/registration/registration.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <exception>

#include "algorithms/core/timer.h"
#include "algorithms/normals/normals.h"
#include "algorithms/registration/internal.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::registration {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMinPoints = 10;  // a view with fewer finite points cannot be matched

// Median of |p| over up to 4096 evenly strided points.
double MedianDepth(const Points3& P) {
  if (P.empty()) return 0;
  const std::size_t m = std::min<std::size_t>(P.size(), 4096);
  std::vector<double> d(m);
  for (std::size_t s = 0; s < m; ++s) d[s] = P[s * P.size() / m].norm();
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(m / 2), d.end());
  return d[m / 2];
}

std::string ViewName(std::size_t i) { return "view " + std::to_string(i); }

}  // namespace

bool Options::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(prior_sigma_mm > 0) || !std::isfinite(prior_sigma_mm))
    return fail("prior_sigma_mm must be > 0 (mm)");
  if (!(prior_sigma_deg > 0) || !std::isfinite(prior_sigma_deg))
    return fail("prior_sigma_deg must be > 0 (degrees)");
  if (!(max_correspondence_mm >= 0) || !std::isfinite(max_correspondence_mm))
    return fail("max_correspondence_mm must be >= 0 (mm, 0: auto)");
  if (!(sample_mm >= 0) || !std::isfinite(sample_mm))
    return fail("sample_mm must be >= 0 (mm, 0: auto)");
  if (max_samples < 100) return fail("max_samples must be >= 100");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (!(tolerance > 0) || !std::isfinite(tolerance)) return fail("tolerance must be > 0");
  if (reference < 0) return fail("reference must be >= 0");
  if (threads < 0) return fail("threads must be >= 0 (0: auto)");
  return true;
}

bool IsRigid(const Isometry3& T) {
  const Eigen::Matrix4d& M = T.matrix();
  if (!M.allFinite()) return false;
  if (std::fabs(M(3, 0)) > 0 || std::fabs(M(3, 1)) > 0 || std::fabs(M(3, 2)) > 0 ||
      std::fabs(M(3, 3) - 1) > 0)
    return false;
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6) return false;
  return R.determinant() > 0;
}

double RotationErrorDeg(const Isometry3& A, const Isometry3& B) {
  const Eigen::Matrix3d D = A.linear().transpose() * B.linear();
  const Eigen::AngleAxisd aa(D);
  return std::fabs(aa.angle()) * 180.0 / kPi;
}

double TranslationError(const Isometry3& A, const Isometry3& B) {
  return (A.translation() - B.translation()).norm();
}

Result Registrar::Register(const std::vector<View>& views, const Options& options) const {
  const Stopwatch watch;
  Result r;
  Summary& s = r.summary;
  const std::size_t n = views.size();
  r.T_base_camera.reserve(n);
  for (const auto& v : views)
    r.T_base_camera.push_back(IsRigid(v.T_base_camera_prior) ? v.T_base_camera_prior
                                                             : Isometry3::Identity());
  s.views.assign(n, ViewSummary{});
  auto done = [&](Termination t, std::string message) {
    s.termination = t;
    if (!message.empty()) s.message = s.message.empty() ? message : message + "; " + s.message;
    s.seconds = watch.Seconds();
    return r;
  };
  std::string why;
  if (!options.IsValid(&why)) return done(Termination::kInvalidInput, why);
  if (n == 0) return done(Termination::kInvalidInput, "no views");
  for (std::size_t i = 0; i < n; ++i) {
    const View& v = views[i];
    if (!IsRigid(v.T_base_camera_prior))
      return done(Termination::kInvalidInput,
                  ViewName(i) + ": T_base_camera_prior is not rigid (finite, orthonormal "
                                "rotation with det +1, last row 0 0 0 1)");
    if (!v.normals.empty() && v.normals.size() != v.points.size())
      return done(Termination::kInvalidInput,
                  ViewName(i) + ": " + std::to_string(v.normals.size()) + " normals for " +
                      std::to_string(v.points.size()) + " points (give none or one per point)");
    for (std::size_t k = 0; k < v.normals.size(); ++k) {
      if (!v.points[k].allFinite()) continue;
      const double len = v.normals[k].norm();
      if (!std::isfinite(len) || std::fabs(len - 1) > 1e-3)
        return done(Termination::kInvalidInput, ViewName(i) + ": normal " + std::to_string(k) +
                                                    " is not a unit vector");
    }
  }
  if (static_cast<std::size_t>(options.reference) >= n)
    return done(Termination::kInvalidInput, "reference " + std::to_string(options.reference) +
                                                " is not a view (" + std::to_string(n) +
                                                " views)");
  if (n == 1) return done(Termination::kFeasible, "one view: its prior");

  try {
    Prepared in;
    in.threads = spatial::ResolveThreads(options.threads);
    in.views.resize(n);
    std::string short_views;
    for (std::size_t i = 0; i < n; ++i) {
      PreparedView& pv = in.views[i];
      const View& v = views[i];
      pv.prior = v.T_base_camera_prior;
      for (const auto& l : v.landmarks) {
        const Eigen::LLT<Eigen::Matrix3d> llt(l.covariance);
        if (l.point.allFinite() && l.covariance.allFinite() && llt.info() == Eigen::Success)
          pv.landmarks.push_back(l);
      }
      std::vector<std::size_t> idx;
      for (std::size_t k = 0; k < v.points.size(); ++k)
        if (v.points[k].allFinite()) idx.push_back(k);
      pv.points.reserve(idx.size());
      for (auto k : idx) pv.points.push_back(v.points[k]);
      if (pv.points.size() < kMinPoints) {
        short_views += (short_views.empty() ? "" : ", ") + ViewName(i) + " (" +
                       std::to_string(pv.points.size()) + " finite points)";
      }
      if (!v.normals.empty()) {
        pv.normals.reserve(idx.size());
        for (auto k : idx) pv.normals.push_back(v.normals[k].normalized());
      }
    }
    if (!short_views.empty()) {
      if (!UsesData()) {
        Compute(in, options, &r);
        return done(Termination::kFeasible, "not scored: too few points in " + short_views);
      }
      return done(Termination::kDegenerate, "too few points to register: " + short_views);
    }
    // Normals (where not given), spacing, depth.
    for (std::size_t i = 0; i < n; ++i) {
      PreparedView& pv = in.views[i];
      if (pv.normals.empty()) {
        normals::Options no;
        no.viewpoint = Vec3::Zero();  // camera coordinates: the camera is at the origin
        no.threads = options.threads;
        const normals::Result nr = normals::Estimators().Get("pca_cells").Estimate(pv.points, no);
        if (!IsUsable(nr.summary.termination))
          return done(Termination::kDegenerate,
                      ViewName(i) + ": no normals (" + nr.summary.message + ")");
        pv.normals = nr.normals;  // zero where invalid
      }
      pv.spacing = spatial::EstimateSpacing(pv.points);
      pv.depth = MedianDepth(pv.points);
      if (!(pv.spacing > 0))
        return done(Termination::kDegenerate, ViewName(i) + ": all points coincide");
    }
    // The sample size: one for every view.
    double sample = options.sample_mm;
    double max_spacing = 0, max_depth = 0;
    for (const auto& pv : in.views) {
      max_spacing = std::max(max_spacing, pv.spacing);
      max_depth = std::max(max_depth, pv.depth);
      if (options.sample_mm <= 0) {
        const double area = static_cast<double>(pv.points.size()) * pv.spacing * pv.spacing;
        sample = std::max({sample, 2 * pv.spacing, std::sqrt(area / options.max_samples)});
      }
    }
    in.sample_mm = sample;
    in.grids.reserve(n);
    for (const auto& pv : in.views)
      in.grids.push_back(std::make_unique<spatial::Grid>(pv.points, 2 * pv.spacing));
    for (std::size_t i = 0; i < n; ++i) {
      PreparedView& pv = in.views[i];
      MarkBorder(*in.grids[i], in.threads, &pv);
      std::vector<std::uint8_t> has(pv.points.size());
      for (std::size_t k = 0; k < pv.points.size(); ++k) has[k] = !pv.border[k];
      pv.sample = VoxelSample(pv.points, sample, &has);
      if (pv.sample.size() < kMinPoints)
        return done(Termination::kDegenerate,
                    ViewName(i) + ": " + std::to_string(pv.sample.size()) +
                        " samples off the data's border (too few to register)");
      Vec3 c = Vec3::Zero();
      for (int k : pv.sample) c += pv.points[k];
      c /= static_cast<double>(pv.sample.size());
      double ss = 0;
      for (int k : pv.sample) ss += (pv.points[k] - c).squaredNorm();
      pv.sample_centroid = c;
      pv.sample_radius = std::max(1e-3, std::sqrt(ss / static_cast<double>(pv.sample.size())));
    }
    // Correspondence distances: the final one from the spacing, the start from the priors.
    const double st = options.prior_sigma_mm, sr = options.prior_sigma_deg * kPi / 180.0;
    in.final_correspondence_mm = 3 * max_spacing;
    in.max_correspondence_mm =
        options.max_correspondence_mm > 0
            ? options.max_correspondence_mm
            : 3 * std::sqrt(2 * (3 * st * st + 2 * sr * sr * max_depth * max_depth)) +
                  in.final_correspondence_mm;
    in.final_correspondence_mm = std::min(in.final_correspondence_mm, in.max_correspondence_mm);
    Termination t = Termination::kFailed;
    try {
      t = Compute(in, options, &r);
    } catch (const std::exception& e) {
      s.message = std::string("internal failure: ") + e.what();
      t = Termination::kFailed;
    }
    if (IsUsable(t)) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!IsRigid(r.T_base_camera[i])) {
          for (std::size_t k = 0; k < n; ++k) r.T_base_camera[k] = views[k].T_base_camera_prior;
          return done(Termination::kFailed, ViewName(i) + ": the method returned a pose that is "
                                                          "not rigid (priors returned)");
        }
      }
    } else {
      for (std::size_t k = 0; k < n; ++k) r.T_base_camera[k] = views[k].T_base_camera_prior;
    }
    const std::string free = ScoreSplice(in, &r);
    if (IsUsable(t) && !free.empty() && UsesData()) {
      if (UsesPriors()) return done(t, free + " (held by the priors)");
      // The priors back, scored as such; the free directions found at the method's poses kept.
      std::vector<int> unconstrained;
      for (const auto& vs : s.views) unconstrained.push_back(vs.unconstrained);
      for (std::size_t k = 0; k < n; ++k) r.T_base_camera[k] = views[k].T_base_camera_prior;
      ScoreSplice(in, &r);
      for (std::size_t k = 0; k < n; ++k) s.views[k].unconstrained = unconstrained[k];
      return done(Termination::kDegenerate, free + " (priors returned)");
    }
    return done(t, "");
  } catch (const std::exception& e) {
    for (std::size_t k = 0; k < n; ++k) r.T_base_camera[k] = views[k].T_base_camera_prior;
    return done(Termination::kFailed, std::string("internal failure: ") + e.what());
  }
}

}  // namespace castbench::registration
