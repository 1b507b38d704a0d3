// Speed of every cylinder method on the target scan: a 60 degree arc of radius
// 156.734 mm (the paper's theoretical model's pose), 100 mm long, 0.03 mm noise, 2 %
// outliers, 100,000 points, and on a 10,000-point version. The scan is made outside the
// timed loop; methods get no normals (those that need them estimate them inside the timed
// fit). The errors against the truth are attached as counters (angle_deg, radius_err_mm,
// axis_dist_mm); the target for the default is angle < 0.005 deg, |radius error| < 0.005 mm,
// time < 100 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "algorithms/cylinder/fitter.h"
#include "algorithms/normals/normals.h"
#include "benchmarks/cylinder_accuracy.h"

namespace castbench::bench {

namespace {

const CylinderScan& TargetScan(int points) {
  static std::map<int, std::unique_ptr<CylinderScan>> cache;
  auto& slot = cache[points];
  if (!slot) {
    CylinderScanSpec spec;
    spec.truth = {Vec3(-47.6108, 28.2363, 434.6591),
                  Vec3(59.6430, -158.7892, -985.2741).normalized(), 156.734};
    spec.arc_deg = 60;
    spec.length = 100;
    spec.points = points;
    spec.sigma = 0.03;
    spec.outlier_fraction = 0.02;
    slot = std::make_unique<CylinderScan>(SampleCylinderScan(spec, 20240605));
  }
  return *slot;
}

}  // namespace

void RegisterCylinderBenchmarks() {
  // The shared normal estimator (PCA over 16 neighbours, MST orientation) on the target scan.
  for (int n : {10000, 100000}) {
    const std::string bm = "normals/pca_k16/arc60_" + std::to_string(n);
    benchmark::RegisterBenchmark(bm.c_str(), [n](benchmark::State& state) {
      const CylinderScan& scan = TargetScan(n);
      for (auto _ : state) {
        auto est = normals::EstimateNormals(scan.points);
        benchmark::DoNotOptimize(est.normals.data());
      }
    })->Unit(benchmark::kMillisecond);
  }
  for (const auto& name : cylinder::Fitters().Names()) {
    for (int n : {10000, 100000}) {
      const std::string bm = "cylinder/" + name + "/arc60_" + std::to_string(n);
      benchmark::RegisterBenchmark(bm.c_str(), [name, n](benchmark::State& state) {
        const CylinderScan& scan = TargetScan(n);
        const cylinder::Options opt;
        cylinder::Result r;
        for (auto _ : state) {
          r = cylinder::Fitters().Get(name).Fit(scan.points, nullptr, opt);
          benchmark::ClobberMemory();
        }
        if (IsUsable(r.summary.termination)) {
          const CylinderErrors e = CompareCylinders(scan.truth, r.cylinder, scan.surface);
          state.counters["angle_deg"] = e.angle_deg;
          state.counters["radius_err_mm"] = e.radius_err_mm;
          state.counters["axis_dist_mm"] = e.axis_dist_mm;
        } else {
          state.SkipWithError(("not usable: " + r.summary.message).c_str());
        }
      })->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace castbench::bench
