// Speed of every segmentation method on the same whole scan: the casting's top view at full
// resolution (1280 x 1024 pixels, about 1.3 M points with the table; generated once, outside
// the timed loop), normals estimated inside the method (viewpoint: the camera), every point
// labelled. Counters: points, regions, and the scoring of benchmarks/segmentation_accuracy.h
// against the generator's labels (recovered / true surfaces >= 2000 points, spurious and its
// largest size, ARI).
// Target (issue 10): region_growing <= 3 s wall clock on 2 cores; CGAL and PCL timed beside.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "algorithms/segment/segment.h"
#include "benchmarks/segmentation_accuracy.h"

namespace castbench::bench {

namespace {

struct Scene {
  LabelledCloud cloud;
  Vec3 camera = Vec3::Zero();
};

const Scene& GetScene() {
  static const std::unique_ptr<Scene> s = [] {
    auto sc = std::make_unique<Scene>();
    auto clouds = CastingClouds({}, 1, true, false);
    sc->cloud = std::move(clouds.at(0));
    sc->cloud.normals.clear();  // estimated by the method, as detect-features does
    return sc;
  }();
  return *s;
}

void BM_Segment(benchmark::State& state, const std::string& method) {
  const Scene& s = GetScene();
  const segment::Segmenter& m = segment::Segmenters().Get(method);
  segment::Options o;
  o.seed = 1;
  segment::Result r;
  for (auto _ : state) {
    r = m.Segment(s.cloud.points, nullptr, o);
    benchmark::DoNotOptimize(r.labels.data());
  }
  const SegmentationScore sc = ScoreSegmentation(s.cloud, r, 2000, false);
  state.counters["points"] = static_cast<double>(s.cloud.points.size());
  state.counters["regions"] = static_cast<double>(r.regions.size());
  state.counters["true_surfaces"] = sc.true_surfaces;
  state.counters["recovered"] = sc.recovered;
  state.counters["spurious"] = sc.spurious;
  state.counters["spurious_max"] = static_cast<double>(sc.spurious_max_points);
  state.counters["ari"] = sc.ari;
}

}  // namespace

void RegisterSegmentBenchmarks() {
  for (const auto& name : segment::Segmenters().Names()) {
    benchmark::RegisterBenchmark(("segment/casting_view/" + name).c_str(), BM_Segment, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Iterations(name == segment::kDefaultMethod ? 3 : 1);
  }
}

}  // namespace castbench::bench
