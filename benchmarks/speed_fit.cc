// Speed of every circle and plane method over the number of points. Circles: a full hole rim
// of radius 5 mm with noise 0.03 mm; planes: a 100 x 100 mm patch with the same noise. Data is made
// outside the timed loop; the error against the truth is attached as a counter.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "algorithms/circle/fit3d.h"
#include "algorithms/circle/fitter.h"
#include "algorithms/core/rng.h"
#include "algorithms/plane/fitter.h"

namespace castbench::bench {

namespace {

Points2 Rim(int n, std::uint64_t seed) {
  Rng rng(DeriveSeed(seed, "speed_circle_rim"));
  Points2 pts;
  for (int i = 0; i < n; ++i) {
    const double phi = rng.Uniform(0, 2 * M_PI);
    pts.emplace_back(40 + 5 * std::cos(phi) + 0.03 * rng.Normal(),
                     -25 + 5 * std::sin(phi) + 0.03 * rng.Normal());
  }
  return pts;
}

Points3 Patch(int n, std::uint64_t seed) {
  Rng rng(DeriveSeed(seed, "speed_plane_patch"));
  const Vec3 normal = Vec3(0.2, -0.3, 1).normalized();
  const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u);
  Points3 pts;
  for (int i = 0; i < n; ++i) {
    pts.push_back(Vec3(100, 200, 300) + rng.Uniform(-50, 50) * u + rng.Uniform(-50, 50) * v +
                  0.03 * rng.Normal() * normal);
  }
  return pts;
}

}  // namespace

void RegisterFitBenchmarks() {
  for (const auto& name : circle::Fitters().Names()) {
    for (int n : {50, 500, 5000}) {
      const std::string bm = "circle/" + name + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(bm.c_str(), [name, n](benchmark::State& state) {
        const Points2 pts = Rim(n, 7);
        circle::Options opt;
        opt.seed = 1;
        circle::Result r;
        for (auto _ : state) {
          r = circle::Fitters().Get(name).Fit(pts, opt);
          // A copy: DoNotOptimize on a double lvalue ("+m,r") can clobber it with this GCC.
          const double radius = r.circle.radius;
          benchmark::DoNotOptimize(radius);
        }
        state.counters["center_err_mm"] = (r.circle.center - Vec2(40, -25)).norm();
        state.counters["radius_err_mm"] = r.circle.radius - 5;
      })->Unit(benchmark::kMicrosecond);
    }
  }
  for (const auto& name : plane::Fitters().Names()) {
    for (int n : {1000, 100000}) {
      const std::string bm = "plane/" + name + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(bm.c_str(), [name, n](benchmark::State& state) {
        const Points3 pts = Patch(n, 7);
        plane::Options opt;
        opt.seed = 1;
        plane::Result r;
        for (auto _ : state) {
          r = plane::Fitters().Get(name).Fit(pts, opt);
          const double nx = r.plane.normal.x();
          benchmark::DoNotOptimize(nx);
        }
        const Vec3 truth = Vec3(0.2, -0.3, 1).normalized();
        state.counters["normal_err_deg"] =
            std::atan2(r.plane.normal.cross(truth).norm(), std::abs(r.plane.normal.dot(truth))) *
            180 / M_PI;
      })->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace castbench::bench
