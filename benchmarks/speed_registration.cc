// Speed of every registration method on the paper specimen, 3 views at 20 degrees, full size
// (1280 x 1024 pixels at 0.15 mm: ~0.9 M points a view), priors off by the paper's robot
// (generators::RobotAccuracy's defaults: accuracy 0.3 mm / 0.03 degrees, repeatability
// 0.06 mm / 0.005 degrees; RobotErrorModel, seed 1). Data made
// once, outside the timed loop; each run includes the method's own preparation (normals,
// subsample, grids):
//   registration/specimen3/<method>
// Counters: points, usable (0: kDegenerate, the priors returned), rel_mm (mean over the view pairs
// of the RMS surface displacement against the true relative pose, see
// benchmarks/registration_accuracy.h), trans_mm (mean camera centre error), rms (splice RMS),
// iterations.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "algorithms/core/rng.h"
#include "algorithms/registration/registration.h"
#include "benchmarks/registration_accuracy.h"
#include "generators/robot_poses.h"

namespace castbench::bench {

namespace {

struct Specimen3 {
  RegistrationScans scans;
  std::vector<registration::View> views;
};

const Specimen3& GetSpecimen3() {
  static const std::unique_ptr<Specimen3> s = [] {
    auto d = std::make_unique<Specimen3>();
    d->scans = GenerateRegistrationScans("paper-specimen", 1, 0.15);
    const generators::RobotErrorModel model(generators::RobotAccuracy{}, 1);
    Rng rng(1);
    for (std::size_t i = 0; i < d->scans.points.size(); ++i) {
      registration::View v;
      v.points = d->scans.points[i];
      v.T_base_camera_prior = model.Reported(d->scans.flange[i], rng) * d->scans.T_flange_camera;
      d->views.push_back(std::move(v));
    }
    return d;
  }();
  return *s;
}

void BM_Registration(benchmark::State& state, const std::string& method) {
  const Specimen3& s = GetSpecimen3();
  const auto& reg = registration::Registrars().Get(method);
  registration::Result r;
  for (auto _ : state) {
    r = reg.Register(s.views, registration::Options{});
    benchmark::DoNotOptimize(r.T_base_camera.data());
  }
  state.counters["points"] = static_cast<double>(s.scans.finite);
  // A degenerate verdict (the views slide: the priors come back) still has its time; the
  // errors are then the priors'.
  state.counters["usable"] = IsUsable(r.summary.termination) ? 1 : 0;
  if (!IsUsable(r.summary.termination) && r.summary.termination != Termination::kDegenerate) {
    state.SkipWithError((method + ": " + r.summary.message).c_str());
    return;
  }
  const std::size_t n = s.views.size();
  double rel = 0, trans = 0;
  int pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    trans += registration::TranslationError(r.T_base_camera[i], s.scans.truth[i]) /
             static_cast<double>(n);
    for (std::size_t j = i + 1; j < n; ++j) {
      const Isometry3 A = r.T_base_camera[i].inverse() * r.T_base_camera[j];
      const Isometry3 B = s.scans.truth[i].inverse() * s.scans.truth[j];
      double ss = 0;
      std::size_t m = 0;
      for (std::size_t k = 0; k < s.scans.points[j].size(); k += 17) {
        const Vec3& x = s.scans.points[j][k];
        if (!x.allFinite()) continue;
        ss += (A * x - B * x).squaredNorm();
        ++m;
      }
      rel += m > 0 ? std::sqrt(ss / static_cast<double>(m)) : 0;
      ++pairs;
    }
  }
  state.counters["rel_mm"] = pairs > 0 ? rel / pairs : 0;
  state.counters["trans_mm"] = trans;
  state.counters["rms"] = r.summary.rms;
  state.counters["iterations"] = r.summary.iterations;
}

}  // namespace

void RegisterRegistrationBenchmarks() {
  for (const auto& m : registration::Registrars().Names()) {
    benchmark::RegisterBenchmark(("registration/specimen3/" + m).c_str(), BM_Registration, m)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Iterations(1);
  }
}

}  // namespace castbench::bench
