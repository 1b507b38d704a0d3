#include "benchmarks/holes_accuracy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "algorithms/circle/fit3d.h"
#include "algorithms/circle/kcr.h"
#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"
#include "generators/scenes.h"

namespace castbench::bench {

namespace {
constexpr double kPi = 3.14159265358979323846;
std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

PlateScan GeneratePlate(const PlateSpec& spec) {
  const generators::SceneInfo* info = generators::FindScene("paper-specimen");
  const auto params =
      generators::ResolveParams(*info, {{"spacing", Fmt(spec.spacing)},
                                        {"noise", Fmt(spec.noise)},
                                        {"outliers", Fmt(spec.outliers)},
                                        {"multipath", Fmt(spec.multipath)},
                                        {"width", std::to_string(spec.width)},
                                        {"height", std::to_string(spec.height)},
                                        {"holes", std::to_string(spec.holes)},
                                        {"hole_diameter", Fmt(spec.hole_diameter)}});
  auto scans = generators::GenerateScene(
      generators::BuildScene("paper-specimen", params, spec.seed), spec.seed);
  PlateScan out;
  const generators::Spliced sp = generators::Splice(scans);
  out.points = sp.points;
  out.surface.assign(sp.surface.begin(), sp.surface.end());
  out.boundary.assign(sp.boundary.begin(), sp.boundary.end());
  out.scored = ScoredForBoundary(sp.surface, sp.frame, spec.spacing);
  for (const auto& h : scans.setup.part.holes())
    out.truth.push_back({h.center, h.axis, h.diameter});
  out.camera = scans.setup.views.at(0).T_base_camera.translation();
  return out;
}

std::vector<std::uint8_t> ScoredForBoundary(const std::vector<std::int32_t>& surface,
                                            const std::vector<std::int32_t>& frame, double spacing,
                                            double alpha) {
  const int margin = static_cast<int>(std::ceil(2 * alpha / spacing)) + 1;
  std::vector<std::uint8_t> s(surface.size(), 0);
  for (std::size_t i = 0; i < s.size() && i < frame.size(); ++i)
    s[i] = surface[i] >= 0 && frame[i] >= margin ? 1 : 0;
  return s;
}

PlateSpec SweepPlate(double spacing, double noise, double outliers, std::uint64_t seed) {
  PlateSpec s;
  s.spacing = spacing;
  s.noise = noise;
  s.outliers = outliers;
  s.width = static_cast<int>(std::ceil(112 / spacing));
  s.height = static_cast<int>(std::ceil(88 / spacing));
  s.seed = seed;
  return s;
}

HoleEvaluation EvaluateHoles(const PlateScan& scan, const holes::Result& result) {
  HoleEvaluation e;
  // Expected: holes whose rim and 2 mm around it lie inside the part points' x-y box.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < scan.points.size(); ++i)
    if (i < scan.surface.size() && scan.surface[i] >= 0) {
      lo = lo.cwiseMin(scan.points[i]);
      hi = hi.cwiseMax(scan.points[i]);
    }
  std::vector<int> expected;
  for (std::size_t t = 0; t < scan.truth.size(); ++t) {
    const auto& h = scan.truth[t];
    const double m = h.diameter / 2 + 2;
    if (h.center.x() - m >= lo.x() && h.center.x() + m <= hi.x() && h.center.y() - m >= lo.y() &&
        h.center.y() + m <= hi.y())
      expected.push_back(static_cast<int>(t));
  }
  e.expected = static_cast<int>(expected.size());
  e.found = static_cast<int>(result.holes.size());
  std::vector<char> used(scan.truth.size(), 0);
  double ratio_c = 0, ratio_d = 0;
  int ratio_n = 0;
  for (std::size_t f = 0; f < result.holes.size(); ++f) {
    const auto& h = result.holes[f];
    int best = -1;
    double bd = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < scan.truth.size(); ++t) {
      const double d = (scan.truth[t].center - h.center).norm();
      if (d < bd && d < scan.truth[t].diameter / 4 && !used[t]) {
        bd = d;
        best = static_cast<int>(t);
      }
    }
    if (best < 0) {
      ++e.false_holes;
      continue;
    }
    used[best] = 1;
    const TruthHole& t = scan.truth[best];
    HoleMatch m;
    m.truth = best;
    m.found = static_cast<int>(f);
    m.center_err = bd;
    m.diameter_err = h.diameter - t.diameter;
    m.diameter_err_raw = h.diameter_uncorrected - t.diameter;
    m.axis_deg = std::acos(std::clamp(h.axis.dot(t.axis), -1.0, 1.0)) * 180 / kPi;
    m.bias_fraction = (h.diameter_uncorrected - t.diameter) / 2 / h.spacing;
    // KCR: rim points in the found face frame, about the true centre, at the measured scatter.
    Vec3 u, v;
    circle::PlaneBasis(h.axis, &u, &v);
    Points2 q;
    for (auto i : h.rim)
      q.emplace_back(u.dot(scan.points[i] - h.center), v.dot(scan.points[i] - h.center));
    circle::Circle2 truth2;
    truth2.center = Vec2(u.dot(t.center - h.center), v.dot(t.center - h.center));
    truth2.radius = h.diameter_uncorrected / 2;
    const circle::KcrBound kb = circle::CircleKcr(q, truth2, std::max(h.rms, 1e-6));
    if (kb.valid) {
      m.kcr_center = std::sqrt(kb.center_mse);
      m.kcr_diameter = 2 * std::sqrt(kb.radius_variance);
      ratio_c += m.center_err / m.kcr_center;
      ratio_d += std::abs(m.diameter_err) / m.kcr_diameter;
      ++ratio_n;
    }
    e.matches.push_back(m);
  }
  e.matched = static_cast<int>(e.matches.size());
  for (int t : expected) e.missed += used[t] ? 0 : 1;
  for (const auto& m : e.matches) {
    e.center_err_mean += m.center_err;
    e.center_err_max = std::max(e.center_err_max, m.center_err);
    e.diam_err_mean += std::abs(m.diameter_err);
    e.diam_err_max = std::max(e.diam_err_max, std::abs(m.diameter_err));
    e.diam_bias_raw += m.diameter_err_raw;
    e.bias_fraction += m.bias_fraction;
    e.axis_deg_max = std::max(e.axis_deg_max, m.axis_deg);
  }
  if (e.matched > 0) {
    e.center_err_mean /= e.matched;
    e.diam_err_mean /= e.matched;
    e.diam_bias_raw /= e.matched;
    e.bias_fraction /= e.matched;
  }
  if (ratio_n > 0) {
    e.ratio_center = ratio_c / ratio_n;
    e.ratio_diameter = ratio_d / ratio_n;
  }
  std::vector<std::uint8_t> det(result.boundary.begin(), result.boundary.end());
  const boundary::Metrics bm = boundary::Evaluate(det, scan.boundary);
  e.precision = bm.precision;
  e.recall = bm.recall;
  e.f1 = bm.f1;
  const boundary::Metrics pm = boundary::Evaluate(det, scan.boundary, &scan.scored);
  e.precision_part = pm.precision;
  e.recall_part = pm.recall;
  e.f1_part = pm.f1;
  return e;
}

Record HolesRecord(const std::string& method, const std::string& dataset, std::uint64_t seed,
                   long long instance, const PlateScan& scan, const holes::Result& result,
                   double seconds) {
  const HoleEvaluation e = EvaluateHoles(scan, result);
  Record r;
  r.family = "holes";
  r.method = method;
  r.dataset = dataset;
  r.seed = seed;
  r.instance = instance;
  r.termination = std::string(ToString(result.summary.termination));
  r.seconds = seconds;
  auto& m = r.metrics;
  m["points"] = static_cast<double>(scan.points.size());
  m["expected"] = e.expected;
  m["found"] = e.found;
  m["matched"] = e.matched;
  m["missed"] = e.missed;
  m["false_holes"] = e.false_holes;
  m["center_err_mean"] = e.center_err_mean;
  m["center_err_max"] = e.center_err_max;
  m["diam_err_mean"] = e.diam_err_mean;
  m["diam_err_max"] = e.diam_err_max;
  m["diam_bias_raw"] = e.diam_bias_raw;
  m["bias_fraction"] = e.bias_fraction;
  m["axis_deg_max"] = e.axis_deg_max;
  m["ratio_center"] = e.ratio_center;
  m["ratio_diameter"] = e.ratio_diameter;
  m["boundary_precision"] = e.precision;
  m["boundary_recall"] = e.recall;
  m["boundary_f1"] = e.f1;
  m["boundary_precision_part"] = e.precision_part;
  m["boundary_recall_part"] = e.recall_part;
  m["boundary_f1_part"] = e.f1_part;
  m["boundary_points"] = static_cast<double>(result.summary.boundary_points);
  m["seconds_filter"] = result.summary.seconds_filter;
  m["seconds_normals"] = result.summary.seconds_normals;
  m["seconds_boundary"] = result.summary.seconds_boundary;
  m["seconds_holes"] = result.summary.seconds_holes;
  double kc = 0, kd = 0;
  for (const auto& mm : e.matches) {
    kc += mm.kcr_center;
    kd += mm.kcr_diameter;
  }
  if (e.matched > 0) {
    m["kcr_center"] = kc / e.matched;
    m["kcr_diam"] = kd / e.matched;
  }
  if (!result.summary.message.empty()) r.labels["message"] = result.summary.message;
  return r;
}

std::vector<Record> RunHolesSuite(const HolesSuiteOptions& options, std::ostream* progress) {
  std::vector<std::string> methods = options.methods;
  if (methods.empty()) methods = boundary::Detectors().Names();
  struct Config {
    std::string name;
    PlateSpec spec;
  };
  std::vector<Config> configs;
  for (int i = 0; i < options.instances; ++i) {
    const std::uint64_t seed = DeriveSeed(options.seed, "holes", static_cast<std::uint64_t>(i));
    if (options.specimen) {
      PlateSpec s;
      s.seed = seed;
      configs.push_back({"specimen", s});
    }
    for (double dia : options.hole_diameters)
      for (double sp : options.spacings)
        for (double no : options.noises) {
          PlateSpec s = SweepPlate(sp, no, options.outliers, seed);
          s.hole_diameter = dia;
          configs.push_back(
              {"plate_s" + Fmt(sp) + "_n" + Fmt(no) + (dia != 8 ? "_d" + Fmt(dia) : ""), s});
        }
  }
  std::vector<Record> out;
  long long instance = 0;
  for (const auto& c : configs) {
    const long long case_index = instance;
    if (!options.shard.Take(case_index)) {
      ++instance;
      continue;
    }
    const PlateScan scan = GeneratePlate(c.spec);
    for (const auto& method : methods) {
      if (method == "paper_rolling_circle" && scan.points.size() > options.paper_max_points)
        continue;
      holes::Options o;
      o.boundary = method;
      const Stopwatch w;
      const holes::Result res = holes::DetectHoles(scan.points, o);
      const double sec = w.Seconds();
      out.push_back(HolesRecord(method, c.name, c.spec.seed, instance, scan, res, sec));
      out.back().case_index = case_index;
      out.back().metrics["spacing"] = c.spec.spacing;
      out.back().metrics["noise"] = c.spec.noise;
      out.back().metrics["hole_diameter"] = c.spec.hole_diameter;
      if (progress) {
        auto m = out.back().metrics;
        *progress << c.name << " " << method << ": found " << m["found"] << "/" << m["expected"]
                  << " false " << m["false_holes"] << " centre " << m["center_err_mean"] << " diam "
                  << m["diam_err_mean"] << " (raw bias " << m["diam_bias_raw"] << ", f "
                  << m["bias_fraction"] << ") axis " << m["axis_deg_max"] << " F1 "
                  << m["boundary_f1"] << " (part " << m["boundary_f1_part"] << ") " << sec
                  << " s\n";
      }
    }
    ++instance;
  }
  SetCases(&out, static_cast<long long>(configs.size()));
  return out;
}

}  // namespace castbench::bench
