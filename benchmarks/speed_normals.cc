// Speed of every normals method on the full-size paper specimen (1280 x 1024 pixels at
// 0.15 mm, about 1.29 M points spliced; generated once and filtered by grid_radius outside the
// timed loop, as the hole pipeline feeds its normals stage), no viewpoint (the pipeline's
// case: orientation included):
//   normals/specimen/<method>
// Counters: points, valid (fraction with a normal), flat_mean / crease1_mean / crease2_mean
// (degrees against the truth, see benchmarks/normals_accuracy.h).
// Target (issue 9): crease_aware fits the hole pipeline's budget of 1.5 s on 1.3 M points on
// 2 cores (read, filter, normals, boundary, holes), next to the default pca_cells.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "algorithms/filter/filter.h"
#include "algorithms/normals/normals.h"
#include "benchmarks/normals_accuracy.h"
#include "generators/scenes.h"

namespace castbench::bench {

namespace {

const NormalsScan& GetSpecimen() {
  static const std::unique_ptr<NormalsScan> s = [] {
    const auto params = generators::ResolveParams(*generators::FindScene("paper-specimen"), {});
    const auto scans =
        generators::GenerateScene(generators::BuildScene("paper-specimen", params), 1);
    const NormalsScan all = ScanTruth(scans, params.at("spacing"));
    const auto fr = filter::Filters().Get("grid_radius").Apply(all.points, filter::Options{});
    return std::make_unique<NormalsScan>(SelectPoints(all, fr.keep));
  }();
  return *s;
}

void BM_Normals(benchmark::State& state, const std::string& method) {
  const NormalsScan& s = GetSpecimen();
  const auto& est = normals::Estimators().Get(method);
  normals::Result r;
  for (auto _ : state) {
    r = est.Estimate(s.points);
    benchmark::DoNotOptimize(r.normals.data());
  }
  state.counters["points"] = static_cast<double>(s.points.size());
  if (!IsUsable(r.summary.termination)) {
    state.SkipWithError((method + ": " + r.summary.message).c_str());
    return;
  }
  const NormalsEvaluation e = EvaluateNormals(s, r.normals, r.valid);
  state.counters["valid"] =
      static_cast<double>(r.summary.valid) / static_cast<double>(s.points.size());
  state.counters["flat_mean"] = e.flat.mean;
  state.counters["crease1_mean"] = e.crease1.mean;
  state.counters["crease2_mean"] = e.crease2.mean;
}

}  // namespace

void RegisterNormalsBenchmarks() {
  for (const auto& m : normals::Estimators().Names()) {
    const bool fast = m == "pca_cells" || m == "crease_aware" || m == "pca_knn";
    benchmark::RegisterBenchmark(("normals/specimen/" + m).c_str(), BM_Normals, m)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Iterations(fast ? 3 : 1);
  }
}

}  // namespace castbench::bench
