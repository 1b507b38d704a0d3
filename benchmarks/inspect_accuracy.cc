#include "benchmarks/inspect_accuracy.h"

#include <Eigen/LU>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "algorithms/calibration/tcp.h"
#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"
#include "algorithms/handeye/handeye.h"
#include "algorithms/registration/registration.h"
#include "generators/calibration_session.h"
#include "generators/depth_camera.h"
#include "generators/robot_poses.h"
#include "generators/scenes.h"

namespace castbench::bench {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The defaults a case's name leaves out, and the spacing the scenes' default camera has.
const InspectCase kDefaultCase;

// Pixels across at `spacing` for the default camera's field of view (n pixels at the default
// spacing).
int Pixels(int n, double spacing) {
  return std::max(16, static_cast<int>(std::lround(n * kDefaultCase.spacing / spacing)));
}

std::string Num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

inspect::Calibration CalibrateRig(const InspectCase& c, std::uint64_t seed) {
  generators::CalibrationSessionSpec spec;
  spec.pixel_sigma = c.pixel_sigma;
  spec.accuracy_mm = c.accuracy_mm;
  spec.accuracy_deg = c.accuracy_deg;
  spec.repeatability_mm = c.repeatability_mm;
  spec.repeatability_deg = c.repeatability_deg;
  spec.T_flange_camera = generators::DefaultHandEye();
  const auto s = generators::GenerateCalibrationSession(spec, seed);
  const handeye::Input in = generators::HandEyeInputOf(s);
  handeye::Options ho;
  ho.pixel_sigma = std::max(c.pixel_sigma, 1e-3);
  ho.robot_sigma_mm = std::hypot(c.accuracy_mm, c.repeatability_mm);
  ho.robot_sigma_deg = std::hypot(c.accuracy_deg, c.repeatability_deg);
  if (ho.robot_sigma_mm == 0 || ho.robot_sigma_deg == 0) ho.robot_sigma_mm = ho.robot_sigma_deg = 0;
  ho.model = spec.intrinsics.model;
  const handeye::Result r = handeye::Solvers().Get("ml").Solve(in, ho);
  if (!IsUsable(r.summary.termination))
    throw std::runtime_error("inspect suite: hand-eye ml failed: " + r.summary.message);
  inspect::Calibration cal;
  cal.T_flange_camera = r.T_flange_camera;
  if (r.has_covariance) cal.covariance = r.covariance;
  cal.t_flange_tcp = generators::DefaultTcp();
  return cal;
}

Vec3 EstimateTcp(const InspectCase& c, const Vec3& pivot, std::uint64_t robot_seed,
                 std::uint64_t seed) {
  const generators::RobotErrorModel robot(
      {c.accuracy_mm, c.accuracy_deg, c.repeatability_mm, c.repeatability_deg}, robot_seed);
  Rng rng(seed);
  const Vec3 tcp = generators::DefaultTcp();
  std::vector<Isometry3> reported;
  for (int k = 0; k < 8; ++k) {
    const double az = 2 * kPi * (k + rng.Uniform()) / 8, tilt = rng.Uniform(15, 30) * kDeg;
    // Tool z pointing down at the pivot, tilted by `tilt` toward azimuth `az`, turned about
    // itself.
    const Vec3 z =
        -Vec3(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
    const Eigen::Matrix3d R =
        inspect::ClosestWithZ(Eigen::Matrix3d(Eigen::AngleAxisd(kPi, Vec3::UnitX())), z) *
        Eigen::AngleAxisd(rng.Uniform(-kPi, kPi), Vec3::UnitZ()).toRotationMatrix();
    Isometry3 T = Isometry3::Identity();
    T.linear() = R;
    T.translation() = pivot - R * tcp;
    reported.push_back(robot.Reported(T, rng));
  }
  const calibration::TcpCalibration t = calibration::CalibrateTcp(reported);
  if (!IsUsable(t.termination))
    throw std::runtime_error("inspect suite: pivot calibration failed: " + t.message);
  return t.t_flange_tcp;
}

std::string InspectCase::Name() const {
  return scene + "_v" + std::to_string(views) + "_a" + Num(view_angle) +
         (noise != kDefaultCase.noise ? "_n" + Num(noise) : std::string()) +
         (spacing != kDefaultCase.spacing ? "_h" + Num(spacing) : std::string()) +
         generators::SamplingSuffix(static_cast<generators::Sampling>(std::clamp(sampling, 0, 2))) +
         "_" + robot + "_" + calibration +
         (pipeline != "castbench" ? "_" + pipeline : std::string());
}

void SetRobot(const std::string& level, InspectCase* c) {
  c->robot = level;
  if (level == "exact") {
    c->accuracy_mm = c->accuracy_deg = c->repeatability_mm = c->repeatability_deg = 0;
  } else if (level == "repeat") {
    c->accuracy_mm = c->accuracy_deg = 0;
    c->repeatability_mm = 0.06;
    c->repeatability_deg = 0.005;
  } else if (level == "paper") {
    c->accuracy_mm = 0.3;
    c->accuracy_deg = 0.03;
    c->repeatability_mm = 0.06;
    c->repeatability_deg = 0.005;
  } else {
    throw std::invalid_argument("unknown robot level '" + level +
                                "' (known: exact, repeat, paper)");
  }
}

InspectEvaluation EvaluateInspection(const inspect::Result& result,
                                     const std::vector<generators::Hole>& truth,
                                     const std::vector<Isometry3>& T_true,
                                     const std::vector<Isometry3>& T_prior,
                                     const inspect::Options& o, const inspect::Calibration& cal) {
  InspectEvaluation e;
  e.holes_true = static_cast<int>(truth.size());
  e.holes_found = static_cast<int>(result.holes.size());
  std::vector<int> hits(truth.size(), 0);
  const inspect::PlacementRule rule = result.placement;
  double sigma_mm = 0, sigma_deg = 0;
  inspect::PriorSigmas(o, cal, &sigma_mm, &sigma_deg);
  for (int k = 0; k < e.holes_found; ++k) {
    const auto& f = result.holes[static_cast<std::size_t>(k)];
    int best = -1;
    double bd = 0;
    for (std::size_t t = 0; t < truth.size(); ++t) {
      const double d = (truth[t].center - f.center).norm();
      const double ang = std::acos(std::clamp(truth[t].axis.dot(f.axis), -1.0, 1.0)) / kDeg;
      if (d < 0.5 * truth[t].diameter && ang < 20 && (best < 0 || d < bd)) {
        best = static_cast<int>(t);
        bd = d;
      }
    }
    if (best < 0) {
      ++e.spurious;
      continue;
    }
    if (hits[static_cast<std::size_t>(best)]++ > 0) {
      ++e.duplicates;
      continue;
    }
    InspectHoleMatch m;
    m.found = k;
    m.truth = best;
    const Vec3 x = truth[static_cast<std::size_t>(best)].center;
    m.error = f.center - x;
    const auto A = inspect::PlacementWeights(T_true, x, sigma_mm, sigma_deg, rule,
                                             o.registration_options.reference, f.views);
    inspect::Vector6 g = inspect::Vector6::Zero();
    for (std::size_t i = 0; i < T_true.size(); ++i)
      g += A[i] * inspect::TwistAbout(T_prior[i] * T_true[i].inverse(), x);
    m.limit = g.tail<3>().norm();
    m.nees = m.error.dot(f.covariance.inverse() * m.error) / 3;
    e.matches.push_back(m);
    const holes::HoleKind want = truth[static_cast<std::size_t>(best)].through
                                     ? holes::HoleKind::kThrough
                                     : holes::HoleKind::kBlind;
    e.kind_correct += f.kind == want;
    e.kind_unknown += f.kind == holes::HoleKind::kUnknown;
  }
  for (int h : hits) e.missed += h == 0;
  const double nm = static_cast<double>(e.matches.size());
  for (const auto& m : e.matches) {
    e.center_mean += m.error.norm() / nm;
    e.center_max = std::max(e.center_max, m.error.norm());
    e.limit_mean += m.limit / nm;
    e.nees += m.nees / nm;
  }
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < e.matches.size(); ++a) {
    for (std::size_t b = a + 1; b < e.matches.size(); ++b) {
      const auto& fa = result.holes[static_cast<std::size_t>(e.matches[a].found)];
      const auto& fb = result.holes[static_cast<std::size_t>(e.matches[b].found)];
      const double d = std::abs((fa.center - fb.center).norm() -
                                (truth[static_cast<std::size_t>(e.matches[a].truth)].center -
                                 truth[static_cast<std::size_t>(e.matches[b].truth)].center)
                                    .norm());
      e.distance_mean += d;
      e.distance_max = std::max(e.distance_max, d);
      ++pairs;
    }
  }
  if (pairs > 0) e.distance_mean /= static_cast<double>(pairs);
  return e;
}

inspect::Options CaseOptions(const InspectCase& c, int threads,
                             const std::vector<Vec3>& flange_positions) {
  inspect::Options o;
  o.registration = c.registration;
  o.holes_pipeline = c.pipeline;
  o.robot_sigma_mm = std::hypot(c.accuracy_mm, c.repeatability_mm);
  o.robot_sigma_deg = std::hypot(c.accuracy_deg, c.repeatability_deg);
  const double total = o.robot_sigma_mm * o.robot_sigma_mm;
  double field = 1;
  if (flange_positions.size() >= 2) {
    double sum = 0;
    int pairs = 0;
    for (std::size_t i = 0; i < flange_positions.size(); ++i)
      for (std::size_t j = i + 1; j < flange_positions.size(); ++j, ++pairs)
        sum += generators::RobotErrorModel::FieldCorrelation(
            (flange_positions[i] - flange_positions[j]).norm());
    field = std::max(sum / pairs, 0.0);
  }
  o.robot_correlation = total > 0 ? field * c.accuracy_mm * c.accuracy_mm / total : 0;
  o.threads = threads;
  return o;
}

std::vector<Vec3> FlangePositions(const generators::SceneSetup& setup) {
  std::vector<Vec3> p;
  for (const auto& v : setup.views) p.push_back(v.T_base_flange.translation());
  return p;
}

std::vector<inspect::Scan> ScansOf(const generators::SceneScans& s, bool reported) {
  std::vector<inspect::Scan> out;
  for (std::size_t i = 0; i < s.scans.size(); ++i) {
    inspect::Scan sc;
    sc.name = "scan_" + std::to_string(i);
    sc.points.reserve(s.scans[i].valid);
    for (const auto& p : s.scans[i].xyz)
      if (p.allFinite()) sc.points.push_back(p.cast<double>());
    sc.T_base_flange =
        reported ? s.setup.views[i].T_base_flange_reported : s.setup.views[i].T_base_flange;
    out.push_back(std::move(sc));
  }
  return out;
}

InspectRun RunInspectCase(const InspectCase& c, int threads) {
  InspectRun run;
  run.c = c;
  const generators::SceneInfo* info = generators::FindScene(c.scene);
  if (!info) throw std::invalid_argument("unknown scene '" + c.scene + "'");
  const auto params =
      generators::ResolveParams(*info, {{"views", std::to_string(c.views)},
                                        {"view_angle", Num(c.view_angle)},
                                        {"noise", Num(c.noise)},
                                        {"sampling", std::to_string(c.sampling)},
                                        {"spacing", Num(c.spacing)},
                                        {"width", std::to_string(Pixels(1280, c.spacing))},
                                        {"height", std::to_string(Pixels(1024, c.spacing))},
                                        {"robot_accuracy_mm", Num(c.accuracy_mm)},
                                        {"robot_accuracy_deg", Num(c.accuracy_deg)},
                                        {"robot_repeatability_mm", Num(c.repeatability_mm)},
                                        {"robot_repeatability_deg", Num(c.repeatability_deg)}});
  const std::uint64_t scene_seed = DeriveSeed(c.seed, "inspect/scene");
  const auto scans = generators::GenerateScene(generators::BuildScene(c.scene, params, scene_seed),
                                               scene_seed, threads);
  const auto& setup = scans.setup;
  run.scene_seed = scene_seed;
  inspect::Calibration cal;
  if (c.calibration == "ml") {
    cal = CalibrateRig(c, DeriveSeed(c.seed, "inspect/calibration-session"));
  } else if (c.calibration == "exact") {
    cal.T_flange_camera = setup.T_flange_camera;
    cal.t_flange_tcp = generators::DefaultTcp();
  } else {
    throw std::invalid_argument("unknown calibration '" + c.calibration + "' (exact, ml)");
  }
  const std::vector<inspect::Scan> in = ScansOf(scans);
  const inspect::Options o = CaseOptions(c, threads, FlangePositions(setup));
  run.result = inspect::Inspect(in, cal, o);
  run.calibration = cal;

  std::vector<Isometry3> T_true, T_prior;
  for (std::size_t i = 0; i < setup.views.size(); ++i) {
    T_true.push_back(setup.views[i].T_base_camera);
    T_prior.push_back(setup.views[i].T_base_flange_reported * cal.T_flange_camera);
  }
  for (const auto& h : setup.part.holes()) run.truth_centers.push_back(h.center);
  run.evaluation = EvaluateInspection(run.result, setup.part.holes(), T_true, T_prior, o, cal);
  run.evaluation.cylinders =
      MatchCylinders(run.result, setup.part.surfaces(), &run.evaluation.cylinders_spurious);
  {
    std::vector<char> matched(setup.part.holes().size(), 0);
    for (const auto& m : run.evaluation.matches) matched[static_cast<std::size_t>(m.truth)] = 1;
    for (std::size_t k = 0; k < setup.part.holes().size(); ++k) {
      bool seen = false;
      for (std::size_t i = 0; i < setup.views.size() && !seen; ++i)
        seen = generators::RimVisibility(setup.part, setup.camera, setup.views[i].T_base_camera,
                                         setup.part.holes()[k]) >= 1;
      run.evaluation.holes_seen += seen;
      run.evaluation.matched_seen += seen && matched[k];
    }
  }
  return run;
}

std::vector<InspectCylinderMatch> MatchCylinders(const inspect::Result& result,
                                                 const std::vector<generators::Surface>& surfaces,
                                                 int* spurious) {
  std::vector<InspectCylinderMatch> out;
  *spurious = 0;
  for (std::size_t k = 0; k < result.cylinders.size(); ++k) {
    const inspect::CylinderFeature& f = result.cylinders[k];
    const generators::Surface* best = nullptr;
    double best_d = 1;
    for (const auto& t : surfaces) {
      if (t.type != generators::Surface::Type::kCylinder) continue;
      if (std::abs(f.radius - t.radius) > std::min(0.05 * t.radius, 0.5)) continue;
      if (std::abs(t.axis.dot(f.axis)) < std::cos(2 * kDeg)) continue;
      const Vec3 w = f.point - t.point;
      const double d = (w - t.axis * t.axis.dot(w)).norm();
      if (d < best_d) {
        best_d = d;
        best = &t;
      }
    }
    if (best == nullptr) {
      ++*spurious;
      continue;
    }
    InspectCylinderMatch m;
    m.found = static_cast<int>(k);
    m.surface = best->id;
    const Vec3 a = best->axis.normalized();
    const Vec3 w = f.point - best->point;
    const Vec3 e = w - a * a.dot(w);
    const Vec3 e1 = a.unitOrthogonal(), e2 = a.cross(e1);
    Eigen::Matrix2d C;
    C << e1.dot(f.covariance * e1), e1.dot(f.covariance * e2), e2.dot(f.covariance * e1),
        e2.dot(f.covariance * e2);
    const Eigen::Vector2d ev(e1.dot(e), e2.dot(e));
    m.point_err = e.norm();
    m.nees_point = C.determinant() > 0 ? ev.dot(C.inverse() * ev) / 2 : std::nan("");
    m.radius_err = f.radius - best->radius;
    m.nees_radius =
        f.radius_sd > 0 ? m.radius_err * m.radius_err / (f.radius_sd * f.radius_sd) : std::nan("");
    m.angle_deg = std::acos(std::min(1.0, std::abs(a.dot(f.axis.normalized())))) / kDeg;
    m.nees_axis = f.axis_sd_deg > 0
                      ? m.angle_deg * m.angle_deg / (2 * f.axis_sd_deg * f.axis_sd_deg)
                      : std::nan("");
    out.push_back(m);
  }
  return out;
}

Record InspectRecord(const InspectRun& run) {
  Record r;
  r.family = "inspect";
  r.method = run.c.registration;
  r.dataset = run.c.Name();
  r.seed = run.c.seed;
  r.termination = std::string(ToString(run.result.summary.termination));
  r.seconds = run.result.summary.seconds;
  const auto& e = run.evaluation;
  r.metrics["holes_true"] = e.holes_true;
  r.metrics["holes_seen"] = e.holes_seen;
  r.metrics["matched_seen"] = e.matched_seen;
  r.metrics["holes_found"] = e.holes_found;
  r.metrics["matched"] = static_cast<double>(e.matches.size());
  r.metrics["missed"] = e.missed;
  r.metrics["duplicates"] = e.duplicates;
  r.metrics["spurious"] = e.spurious;
  r.metrics["kind_correct"] = e.kind_correct;
  r.metrics["kind_unknown"] = e.kind_unknown;
  if (!e.matches.empty()) {
    r.metrics["center_mean"] = e.center_mean;
    r.metrics["center_max"] = e.center_max;
    r.metrics["limit_mean"] = e.limit_mean;
    if (e.limit_mean > 0.05) r.metrics["ratio_to_limit"] = e.center_mean / e.limit_mean;
    r.metrics["nees"] = e.nees;
    r.metrics["nees_n"] = static_cast<double>(e.matches.size());
  }
  if (e.matches.size() >= 2) {
    r.metrics["distance_mean"] = e.distance_mean;
    r.metrics["distance_max"] = e.distance_max;
  }
  r.metrics["cylinders_found"] = static_cast<double>(run.result.cylinders.size());
  r.metrics["cylinders_matched"] = static_cast<double>(e.cylinders.size());
  r.metrics["cylinders_spurious"] = e.cylinders_spurious;
  if (!e.cylinders.empty()) {
    double pe = 0, re = 0, ae = 0, np = 0, nr = 0, na = 0;
    for (const auto& m : e.cylinders) {
      pe += m.point_err;
      re += std::abs(m.radius_err);
      ae += m.angle_deg;
      np += m.nees_point;
      nr += m.nees_radius;
      na += m.nees_axis;
    }
    const double k = static_cast<double>(e.cylinders.size());
    r.metrics["cyl_point_mean"] = pe / k;
    r.metrics["cyl_radius_mean"] = re / k;
    r.metrics["cyl_angle_mean"] = ae / k;
    r.metrics["cyl_nees_point"] = np / k;
    r.metrics["cyl_nees_radius"] = nr / k;
    r.metrics["cyl_nees_axis"] = na / k;
  }
  r.metrics["plan_length"] = run.result.plan.length;
  r.metrics["plan_optimal"] = run.result.plan.optimal ? 1 : 0;
  r.metrics["seconds_registration"] = run.result.summary.seconds_registration;
  r.metrics["seconds_holes"] = run.result.summary.seconds_holes;
  r.metrics["seconds_plan"] = run.result.summary.seconds_plan;
  r.labels["robot"] = run.c.robot;
  r.labels["pipeline"] = run.c.pipeline;
  r.labels["sampling"] = std::to_string(run.c.sampling);
  r.labels["calibration"] = run.c.calibration;
  r.labels["registration_termination"] = run.result.summary.registration_termination;
  if (!run.result.summary.message.empty()) r.labels["message"] = run.result.summary.message;
  return r;
}

std::vector<InspectCase> InspectSuiteCases(const InspectSuiteOptions& options) {
  std::vector<std::string> methods = options.methods;
  if (methods.empty()) methods = registration::Registrars().Names();
  std::vector<InspectCase> cases;
  for (const auto& scene : options.scenes)
    for (const auto& robot : options.robots)
      for (const auto& cal : options.calibrations)
        for (int sampling : options.samplings)
          for (double angle : options.view_angles)
            for (double noise : options.noises)
              for (double spacing : options.spacings)
                for (int i = 0; i < options.instances; ++i)
                  for (const auto& m : methods)
                    for (const auto& pipeline : options.pipelines) {
                      InspectCase c;
                      c.scene = scene;
                      SetRobot(robot, &c);
                      c.calibration = cal;
                      c.sampling = sampling;
                      c.view_angle = angle;
                      c.noise = noise;
                      c.spacing = spacing;
                      c.registration = m;
                      c.pipeline = pipeline;
                      // The instance's seed depends on the scene and the instance alone, so
                      // every method, pipeline and error level sees the same parts and noise.
                      c.seed = DeriveSeed(options.seed, "inspect/" + scene,
                                          static_cast<std::uint64_t>(i));
                      cases.push_back(c);
                    }
  return cases;
}

std::vector<Record> RunInspectSuite(const InspectSuiteOptions& options, std::ostream* progress,
                                    const Shard& shard) {
  const auto cases = InspectSuiteCases(options);
  std::vector<Record> recs;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (!shard.Take(static_cast<long long>(k))) continue;
    const InspectRun run = RunInspectCase(cases[k]);
    Record r = InspectRecord(run);
    r.instance = static_cast<long long>(k);
    r.case_index = static_cast<long long>(k);
    if (progress) {
      *progress << "inspect " << r.dataset << " " << r.method << ": "
                << run.evaluation.matches.size() << "/" << run.evaluation.holes_true
                << " holes, centre mean " << run.evaluation.center_mean << " mm, limit "
                << run.evaluation.limit_mean << ", distances " << run.evaluation.distance_mean
                << ", nees " << run.evaluation.nees << ", " << r.seconds << " s\n";
    }
    recs.push_back(std::move(r));
  }
  SetCases(&recs, static_cast<long long>(cases.size()));
  return recs;
}

NeesConsistency NeesOverRuns(const std::vector<double>& run_mean_nees,
                             const std::vector<int>& run_holes) {
  NeesConsistency c;
  double sum3 = 0;  // sum over the holes of e^T C^-1 e
  std::vector<double> m;
  for (std::size_t r = 0; r < run_mean_nees.size() && r < run_holes.size(); ++r) {
    if (run_holes[r] <= 0 || !std::isfinite(run_mean_nees[r])) continue;
    m.push_back(run_mean_nees[r]);
    c.holes += run_holes[r];
    sum3 += 3.0 * run_mean_nees[r] * run_holes[r];
  }
  c.runs = static_cast<int>(m.size());
  if (m.empty()) return c;
  for (double v : m) c.mean += v / static_cast<double>(m.size());
  c.ci_low = c.ci_high = c.mean;
  if (m.size() >= 2) {
    double var = 0;
    for (double v : m) var += (v - c.mean) * (v - c.mean);
    var /= static_cast<double>(m.size() - 1);
    const boost::math::students_t t(static_cast<double>(m.size() - 1));
    const double half =
        boost::math::quantile(t, 0.975) * std::sqrt(var / static_cast<double>(m.size()));
    c.ci_low = c.mean - half;
    c.ci_high = c.mean + half;
  }
  const boost::math::chi_squared chi2(3.0 * c.holes);
  const double lower = boost::math::cdf(chi2, sum3);
  c.pooled_p = std::min(1.0, 2 * std::min(lower, 1 - lower));
  return c;
}

}  // namespace castbench::bench
