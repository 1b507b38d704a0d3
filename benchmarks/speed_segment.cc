// Speed of every segmentation method on the same whole scan: the casting's top view at full
// resolution (1280 x 1024 pixels, about 1.3 M points with the table; generated once, outside
// the timed loop), normals estimated inside the method (viewpoint: the camera), every point
// labelled. Counters: points, regions, and the scoring of benchmarks/segmentation_accuracy.h
// against the generator's labels (recovered / true surfaces >= 2000 points, spurious and its
// largest size, ARI).
// Target (issue 10): region_growing <= 3 s wall clock on 2 cores; CGAL and PCL timed beside.
// features/casting_view0 and casting_view45 (view 2): what `castbench detect-features` runs
// after reading the file (features::DetectFeatures: the segmentation and the hole pipeline
// side by side), on the top view and on a view 45 degrees off (the casting's cylinders and
// holes at a slant). Issue 10's target, <= 3 s, is for both.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "algorithms/features/features.h"
#include "algorithms/segment/segment.h"
#include "benchmarks/segmentation_accuracy.h"

namespace castbench::bench {

namespace {

struct Scene {
  LabelledCloud cloud;
  Vec3 camera = Vec3::Zero();
};

// View `view` of the casting (seed 1, at full resolution): 0 looks down on it, 1-3 at the
// scene's default 45 degrees from three azimuths. Generated once, every view.
const Scene& GetScene(std::size_t view = 0) {
  static const std::vector<Scene> views = [] {
    std::vector<Scene> out;
    for (auto& cloud : CastingClouds({}, 1, true, false)) {
      Scene sc;
      sc.cloud = std::move(cloud);
      sc.cloud.normals.clear();  // estimated by the method, as detect-features does
      out.push_back(std::move(sc));
    }
    return out;
  }();
  return views.at(view);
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

void BM_Features(benchmark::State& state, const std::string& method, std::size_t view) {
  const Scene& s = GetScene(view);
  const segment::Segmenter& m = segment::Segmenters().Get(method);
  segment::Options o;  // as detect-features: seed 0, every core
  features::Result r;
  for (auto _ : state) {
    r = features::DetectFeatures(s.cloud.points, m, o, holes::Options{});
    benchmark::DoNotOptimize(r.segmentation.labels.data());
  }
  state.counters["points"] = static_cast<double>(s.cloud.points.size());
  state.counters["regions"] = static_cast<double>(r.segmentation.regions.size());
  state.counters["holes"] = static_cast<double>(r.holes.holes.size());
  state.counters["segment_s"] = r.segment_seconds;
  state.counters["holes_s"] = r.hole_seconds;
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
  for (const auto& [label, view] :
       {std::pair<std::string, std::size_t>{"casting_view0", 0}, {"casting_view45", 2}})
    benchmark::RegisterBenchmark(("features/" + label + "/" + segment::kDefaultMethod).c_str(),
                                 BM_Features, std::string(segment::kDefaultMethod), view)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Iterations(3);
}

}  // namespace castbench::bench
