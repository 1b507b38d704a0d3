// Speed of every tour method over N on the catalogue's uniform layouts (open path from O).
// Data is made outside the timed loop; the length is attached as a counter. Time-limited
// methods run under an iteration cap instead, so the figure measures work, not the limit.
// BM_Reference is a fixed workload: the guard divides every time by it, so a slower or
// busier machine does not look like a regression.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "algorithms/core/rng.h"
#include "algorithms/tour/solver.h"
#include "datasets/catalogue.h"

namespace castbench::bench {

namespace {

// The sizes each method is timed at (beyond them it refuses or takes too long to repeat).
std::vector<int> SizesFor(const std::string& method) {
  static const std::map<std::string, std::vector<int>> sizes = {
      {"enumerate", {5, 8, 10}},          {"held_karp", {8, 12, 16, 20}},
      {"branch_bound", {10, 20, 30, 50}}, {"auto", {10, 20, 50, 200}},
      {"nearest_neighbor", {100, 1000}},  {"two_opt", {100, 1000}},
      {"local_search", {100, 1000}},
  };
  auto it = sizes.find(method);
  return it == sizes.end() ? std::vector<int>{10, 100} : it->second;
}

void BM_Reference(benchmark::State& state) {
  // Sorting 2^18 pseudo-random keys: cache- and branch-heavy like the methods.
  std::vector<std::uint64_t> base(1 << 18);
  Rng rng(42);
  for (auto& v : base) v = rng.NextU64();
  for (auto _ : state) {
    std::vector<std::uint64_t> v = base;
    std::sort(v.begin(), v.end());
    benchmark::DoNotOptimize(v.data());
  }
}

}  // namespace

void RegisterTourBenchmarks() {
  benchmark::RegisterBenchmark("BM_Reference", BM_Reference)->Unit(benchmark::kMillisecond);
  const auto& ds = datasets::FindTourDataset("uniform_fov");
  for (const auto& name : tour::Solvers().Names()) {
    for (int n : SizesFor(name)) {
      const std::string bm = "tour/" + name + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(bm.c_str(), [name, n, &ds](benchmark::State& state) {
        const tour::Problem problem = datasets::MakeTourProblem(ds, n, 7, 0);
        tour::Options opt;
        opt.time_limit = 0;           // no wall-clock limit: capped by iterations instead
        opt.max_iterations = 20 * n;  // local_search kicks; branch_bound nodes
        opt.seed = 1;
        tour::Result r;
        for (auto _ : state) {
          r = tour::Solvers().Get(name).Solve(problem, opt);
          double length = r.length;  // a copy: DoNotOptimize on the member corrupts it (GCC 12)
          benchmark::DoNotOptimize(length);
        }
        state.counters["length"] = r.length;
        state.counters["optimal"] = r.summary.optimal ? 1 : 0;
      })->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace castbench::bench
