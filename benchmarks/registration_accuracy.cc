#include "benchmarks/registration_accuracy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"
#include "algorithms/registration/registration.h"
#include "generators/robot_poses.h"
#include "generators/scenes.h"

namespace castbench::bench {

namespace {

std::string Fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// The robot of a level (generators/robot_poses.h); level 0 is not drawn.
generators::RobotAccuracy Accuracy(int level) {
  generators::RobotAccuracy a;  // the paper's robot: 0.3 mm / 0.03 deg, 0.06 mm / 0.005 deg
  if (level == 2) {
    a.accuracy_mm = 1.0;
    a.accuracy_deg = 0.2;
  }
  return a;
}

// RMS displacement of view j's points (every 5th finite one) under A instead of B.
double DisplacementRms(const Points3& P, const Isometry3& A, const Isometry3& B) {
  double ss = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < P.size(); k += 5) {
    if (!P[k].allFinite()) continue;
    ss += (A * P[k] - B * P[k]).squaredNorm();
    ++n;
  }
  return n > 0 ? std::sqrt(ss / static_cast<double>(n)) : 0;
}

}  // namespace

const char* RegistrationLevelName(int level) {
  switch (level) {
    case 0:
      return "exact";
    case 1:
      return "robot";
    case 2:
      return "bad";
    default:
      return "unknown";
  }
}

std::string RegistrationCase::Name() const {
  return scene + "_s" + std::to_string(scene_seed) + "_" + RegistrationLevelName(level) + "_h" +
         Fmt(spacing);
}

RegistrationScans GenerateRegistrationScans(const std::string& scene, std::uint64_t seed,
                                            double spacing, int threads) {
  const generators::SceneInfo* info = generators::FindScene(scene);
  if (!info) throw std::invalid_argument("unknown scene '" + scene + "'");
  const int w = static_cast<int>(std::lround(1280 * 0.15 / spacing));
  const int h = static_cast<int>(std::lround(1024 * 0.15 / spacing));
  std::vector<std::pair<std::string, std::string>> over = {
      {"spacing", Fmt(spacing)}, {"width", std::to_string(w)}, {"height", std::to_string(h)}};
  if (scene == "paper-specimen") {
    over.push_back({"views", "3"});
    over.push_back({"view_angle", "20"});
  }
  const auto params = generators::ResolveParams(*info, over);
  const auto scans =
      generators::GenerateScene(generators::BuildScene(scene, params, seed), seed, threads);
  RegistrationScans out;
  out.scene = scene;
  out.T_flange_camera = scans.setup.T_flange_camera;
  for (std::size_t i = 0; i < scans.scans.size(); ++i) {
    Points3 P;
    P.reserve(scans.scans[i].xyz.size());
    for (const auto& x : scans.scans[i].xyz) P.push_back(x.cast<double>());
    out.points.push_back(std::move(P));
    out.truth.push_back(scans.scans[i].T_base_camera);
    out.flange.push_back(scans.setup.views[i].T_base_flange);
    out.finite += scans.scans[i].valid;
  }
  return out;
}

std::vector<RegistrationCase> RegistrationSuiteCases(const RegistrationSuiteOptions& options) {
  std::vector<RegistrationCase> out;
  for (double h : options.spacings)
    for (const auto& s : options.scenes)
      for (auto seed : options.seeds)
        for (int level : options.levels) {
          RegistrationCase c;
          c.scene = s;
          c.scene_seed = seed;
          c.level = level;
          c.spacing = h;
          out.push_back(c);
        }
  return out;
}

std::vector<Record> RunRegistrationSuite(const RegistrationSuiteOptions& options,
                                         std::ostream* progress) {
  std::vector<std::string> methods = options.methods;
  if (methods.empty()) methods = registration::Registrars().Names();
  std::vector<Record> out;
  const std::vector<RegistrationCase> cases = RegistrationSuiteCases(options);
  std::string have;  // the scene whose scans are in `scans`
  RegistrationScans scans;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    if (!options.shard.Take(static_cast<long long>(ci))) continue;
    const RegistrationCase& c = cases[ci];
    const std::string key = c.scene + "/" + std::to_string(c.scene_seed) + "/" + Fmt(c.spacing);
    if (key != have) {
      scans = GenerateRegistrationScans(c.scene, c.scene_seed, c.spacing, options.threads);
      have = key;
    }
    const std::size_t n = scans.points.size();
    // The priors: reported flange poses times the hand-eye.
    const generators::RobotAccuracy acc = Accuracy(c.level);
    const generators::RobotErrorModel model(acc, DeriveSeed(options.seed, c.Name(), 1));
    Rng rng(DeriveSeed(options.seed, c.Name()));
    std::vector<registration::View> views(n), truth_views(n);
    Vec3 prior_offset = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      views[i].points = scans.points[i];
      const Isometry3 reported =
          c.level == 0 ? scans.flange[i] : model.Reported(scans.flange[i], rng);
      views[i].T_base_camera_prior = reported * scans.T_flange_camera;
      prior_offset += (views[i].T_base_camera_prior.translation() - scans.truth[i].translation()) /
                      static_cast<double>(n);
      truth_views[i].points = scans.points[i];
      truth_views[i].T_base_camera_prior = scans.truth[i];
    }
    registration::Options ro;
    ro.threads = options.threads;
    ro.prior_sigma_mm = std::hypot(acc.accuracy_mm, acc.repeatability_mm);
    ro.prior_sigma_deg = std::hypot(acc.accuracy_deg, acc.repeatability_deg);
    const double rms_truth =
        registration::Registrars().Get("pose_prior").Register(truth_views, ro).summary.rms;
    for (const auto& m : methods) {
      const Stopwatch w;
      const registration::Result r = registration::Registrars().Get(m).Register(views, ro);
      const double seconds = w.Seconds();
      Record rec;
      rec.family = "registration";
      rec.method = m;
      rec.dataset = c.Name();
      rec.seed = DeriveSeed(options.seed, c.Name());
      rec.instance = 0;
      rec.case_index = static_cast<long long>(ci);
      rec.termination = std::string(ToString(r.summary.termination));
      rec.seconds = seconds;
      rec.labels["scene"] = c.scene;
      rec.labels["level"] = RegistrationLevelName(c.level);
      rec.metrics["scene_seed"] = static_cast<double>(c.scene_seed);
      rec.metrics["spacing"] = c.spacing;
      rec.metrics["views"] = static_cast<double>(n);
      rec.metrics["points"] = static_cast<double>(scans.finite);
      rec.metrics["iterations"] = r.summary.iterations;
      rec.metrics["rms"] = r.summary.rms;
      rec.metrics["rms_truth"] = rms_truth;
      rec.metrics["limit_mm"] = prior_offset.norm();
      double corr = 0;
      for (const auto& vs : r.summary.views) corr += static_cast<double>(vs.correspondences);
      rec.metrics["correspondences"] = corr;
      if (!r.summary.message.empty()) rec.labels["message"] = r.summary.message;
      // Scored whatever the termination: the poses returned (the priors where it failed).
      double rs = 0, rm = 0, ts = 0, tm = 0;
      Vec3 offset = Vec3::Zero();
      for (std::size_t i = 0; i < n; ++i) {
        const double a = registration::RotationErrorDeg(r.T_base_camera[i], scans.truth[i]);
        const double t = registration::TranslationError(r.T_base_camera[i], scans.truth[i]);
        rec.metrics["rot_deg_v" + std::to_string(i)] = a;
        rec.metrics["trans_mm_v" + std::to_string(i)] = t;
        rs += a / static_cast<double>(n);
        ts += t / static_cast<double>(n);
        rm = std::max(rm, a);
        tm = std::max(tm, t);
        offset += (r.T_base_camera[i].translation() - scans.truth[i].translation()) /
                  static_cast<double>(n);
      }
      rec.metrics["rot_deg_mean"] = rs;
      rec.metrics["rot_deg_max"] = rm;
      rec.metrics["trans_mm_mean"] = ts;
      rec.metrics["trans_mm_max"] = tm;
      rec.metrics["placement_mm"] = offset.norm();
      double em = 0, ex = 0, am = 0, ax = 0;
      int pairs = 0;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
          const Isometry3 A = r.T_base_camera[i].inverse() * r.T_base_camera[j];
          const Isometry3 B = scans.truth[i].inverse() * scans.truth[j];
          const double e = DisplacementRms(scans.points[j], A, B);
          const double a = registration::RotationErrorDeg(A, B);
          em += e;
          am += a;
          ex = std::max(ex, e);
          ax = std::max(ax, a);
          ++pairs;
        }
      rec.metrics["rel_mm_mean"] = pairs > 0 ? em / pairs : 0;
      rec.metrics["rel_mm_max"] = ex;
      rec.metrics["rel_deg_mean"] = pairs > 0 ? am / pairs : 0;
      rec.metrics["rel_deg_max"] = ax;
      out.push_back(rec);
      if (progress) {
        *progress << "registration " << m << " " << c.Name() << ": " << rec.termination << " rel "
                  << rec.Metric("rel_mm_mean") << " mm / " << rec.Metric("rel_deg_mean")
                  << " deg, abs " << ts << " mm / " << rs << " deg, rms " << r.summary.rms
                  << " (truth " << rms_truth << "), " << seconds << " s\n";
      }
    }
  }
  SetCases(&out, static_cast<long long>(cases.size()));
  return out;
}

}  // namespace castbench::bench
