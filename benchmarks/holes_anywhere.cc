#include "benchmarks/holes_anywhere.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"
#include "algorithms/holes/holes.h"
#include "generators/scenes.h"

namespace castbench::bench {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

struct Case {
  std::string scene;
  double tilt = 0, spacing = 0.2, noise = 0.03;
  int sampling = 0;
  long long instance = 0;
  double lean = 0;  // tilted-plate hole_tilt
};

Record Evaluate(const std::string& method, const Case& c, std::uint64_t seed,
                const generators::SceneScans& scans, const generators::Spliced& sp,
                const holes::Result& res, double seconds) {
  const auto& truth = scans.setup.part.holes();
  std::vector<char> expected(truth.size(), 0);
  int n_expected = 0;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    const double seen = generators::RimVisibility(scans.setup.part, scans.setup.camera,
                                                  scans.setup.views.at(0).T_base_camera, truth[t]);
    expected[t] = seen >= 0.98;
    n_expected += expected[t];
  }
  std::vector<char> used(truth.size(), 0);
  int matched = 0, false_holes = 0, from_wall = 0, from_rim = 0, kind_ok = 0, kind_unknown = 0;
  double c_sum = 0, c_max = 0, d_sum = 0, d_max = 0, a_sum = 0, a_max = 0, da_sum = 0, dr_sum = 0;
  double dc_sum = 0;
  int rim_n = 0;
  for (const auto& h : res.holes) {
    int best = -1;
    double bd = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < truth.size(); ++t) {
      const double d = (truth[t].center - h.center).norm();
      if (d < bd && d < truth[t].diameter / 4 && !used[t]) {
        bd = d;
        best = static_cast<int>(t);
      }
    }
    if (best < 0) {
      ++false_holes;
      continue;
    }
    used[static_cast<std::size_t>(best)] = 1;
    if (!expected[static_cast<std::size_t>(best)]) continue;  // partly in view: not scored
    const auto& t = truth[static_cast<std::size_t>(best)];
    ++matched;
    const double de = std::abs(h.diameter - t.diameter);
    const double ae = std::acos(std::clamp(h.axis.dot(t.axis), -1.0, 1.0)) * 180 / kPi;
    c_sum += bd;
    d_sum += de;
    c_max = std::max(c_max, bd);
    d_max = std::max(d_max, de);
    a_sum += ae;
    a_max = std::max(a_max, ae);
    // The wall alone, fused with the face normal, or beside the rim (a leaning bore).
    from_wall += h.axis_source.rfind("wall", 0) == 0;
    from_rim += h.axis_source == "rim";
    da_sum += std::abs(h.diameter_area - t.diameter);
    if (h.axis_source == "face") {
      ++rim_n;
      dr_sum += h.diameter_uncorrected - t.diameter;
      dc_sum += std::abs(h.diameter - t.diameter);
    }
    const holes::HoleKind want = t.through ? holes::HoleKind::kThrough : holes::HoleKind::kBlind;
    kind_ok += h.kind == want;
    kind_unknown += h.kind == holes::HoleKind::kUnknown;
  }
  Record r;
  r.family = "holes_anywhere";
  r.method = method;
  r.dataset = c.scene + "/tilt" + Fmt(c.tilt) + "/s" + std::to_string(c.sampling) + "/h" +
              Fmt(c.spacing) + "/n" + Fmt(c.noise) + (c.lean > 0 ? "/lean" + Fmt(c.lean) : "");
  r.seed = seed;
  r.instance = c.instance;
  r.termination = std::string(ToString(res.summary.termination));
  r.seconds = seconds;
  r.labels["scene"] = c.scene;
  auto& m = r.metrics;
  m["tilt"] = c.tilt;
  m["sampling"] = c.sampling;
  m["spacing"] = c.spacing;
  m["noise"] = c.noise;
  m["points"] = static_cast<double>(sp.points.size());
  m["expected"] = n_expected;
  m["found"] = static_cast<double>(res.holes.size());
  m["matched"] = matched;
  m["missed"] = n_expected - matched;
  m["false_holes"] = false_holes;
  m["recall"] = n_expected > 0 ? static_cast<double>(matched) / n_expected : 1.0;
  const int scored = matched + false_holes;
  m["precision"] = scored > 0 ? static_cast<double>(matched) / scored : 1.0;
  m["center_err_mean"] = matched ? c_sum / matched : 0;
  m["center_err_max"] = c_max;
  m["diam_err_mean"] = matched ? d_sum / matched : 0;
  m["diam_err_max"] = d_max;
  m["axis_deg_mean"] = matched ? a_sum / matched : 0;
  m["axis_deg_max"] = a_max;
  m["axis_from_wall"] = from_wall;
  if (c.lean > 0) {
    m["hole_tilt"] = c.lean;
    m["axis_from_rim"] = from_rim;
  }
  m["diam_area_err_mean"] = matched ? da_sum / matched : 0;  // |sample-count diameter - true|
  m["diam_rim_raw_bias"] = rim_n ? dr_sum / rim_n : 0;       // signed, plain rim fit
  m["diam_rim_err_mean"] = rim_n ? dc_sum / rim_n : 0;       // the rim correction applied
  // Options::rim_bias: the holes whose bias was measured, and the weight taken of the measured
  // departure from the calibration (0: the calibrated correction).
  m["rim_bias_holes"] = res.summary.rim_bias_holes;
  m["rim_bias_weight"] = res.summary.rim_bias_weight;
  m["kind_correct"] = kind_ok;
  m["kind_unknown"] = kind_unknown;
  m["noise_estimate"] = res.summary.noise;
  return r;
}

}  // namespace

std::vector<Record> RunHolesAnywhere(const HolesAnywhereOptions& o, std::ostream* progress) {
  std::vector<Case> cases;
  for (int inst = 0; inst < o.instances; ++inst)
    for (double h : o.spacings)
      for (double n : o.noises)
        for (int s : o.samplings) {
          if (o.tilted)
            for (double t : o.tilts)
              for (double lean : o.hole_tilts)
                cases.push_back({"tilted-plate", t, h, n, s, inst, lean});
          if (o.curved)
            for (double t : o.curved_tilts)
              cases.push_back({"curved-holes", t, h, n, s, inst, 0.0});
        }
  std::vector<std::string> methods = o.methods;
  if (methods.empty()) methods = {"sweep_rolling_band"};
  std::vector<Record> out;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (!o.shard.Take(static_cast<long long>(k))) continue;
    const Case& c = cases[k];
    const generators::SceneInfo* info = generators::FindScene(c.scene);
    std::vector<std::pair<std::string, std::string>> given = {
        {"spacing", Fmt(c.spacing)},
        {"noise", Fmt(c.noise)},
        {"outliers", "0.003"},
        {"view_angle", Fmt(c.tilt)},
        {"sampling", std::to_string(c.sampling)}};
    if (c.lean > 0) given.push_back({"hole_tilt", Fmt(c.lean)});
    const auto params = generators::ResolveParams(*info, given);
    const std::uint64_t seed =
        DeriveSeed(o.seed, "holes_anywhere/" + c.scene, static_cast<std::uint64_t>(c.instance));
    const auto scans =
        generators::GenerateScene(generators::BuildScene(c.scene, params, seed), seed);
    const generators::Spliced sp = generators::Splice(scans);
    auto run = [&](const std::string& pipeline, const std::string& method) {
      holes::Options opt;
      opt.boundary = method;
      // One view: its camera is the viewpoint, as a scan's own frame gives it.
      if (o.viewpoint && scans.setup.views.size() == 1)
        opt.viewpoint = scans.setup.views[0].T_base_camera.translation();
      const Stopwatch w;
      const holes::Result res = holes::Pipelines().Get(pipeline).Detect(sp.points, opt);
      const double secs = w.Seconds();
      Record r =
          Evaluate(pipeline == "castbench" ? method : pipeline, c, seed, scans, sp, res, secs);
      r.labels["viewpoint"] = opt.viewpoint ? "camera" : "none";
      r.case_index = static_cast<long long>(k);
      if (progress)
        *progress << "holes_anywhere " << r.dataset << " " << r.method << ": "
                  << r.metrics["matched"] << "/" << r.metrics["expected"] << " found, "
                  << r.metrics["false_holes"] << " false, centre " << r.metrics["center_err_mean"]
                  << " diam " << r.metrics["diam_err_mean"] << " axis " << r.metrics["axis_deg_max"]
                  << " (" << secs << " s)\n";
      out.push_back(std::move(r));
    };
    for (const auto& m : methods) run("castbench", m);
    if (o.peer) run("pcl_peer", "");
  }
  SetCases(&out, static_cast<long long>(cases.size()));
  return out;
}

}  // namespace castbench::bench
