// Speed of the hole pipeline on the full-size paper specimen (about 920k points; generated
// once, written as a binary PLY outside the timed loop):
//   holes/pipeline/<boundary>   read the PLY, filter, normals, boundary, holes (wall clock)
//   holes/boundary/<boundary>   the boundary stage alone, on the filtered cloud and its normals
// Counters: points, boundary points, holes found, boundary F1 against the labels (every point,
// and f1_part: the ScoredForBoundary points, the part's away from the image edge).
// Targets (issue 4): pipeline < 1.5 s on 2 cores; the default boundary stage
// (sweep_rolling_band) >= 5x faster than pcl_angle with a higher F1.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "algorithms/boundary/boundary.h"
#include "algorithms/core/timer.h"
#include "algorithms/filter/filter.h"
#include "algorithms/holes/holes.h"
#include "algorithms/spatial/grid.h"
#include "benchmarks/holes_accuracy.h"
#include "datasets/point_cloud.h"
#include "generators/scenes.h"

namespace castbench::bench {

namespace {

struct Specimen {
  std::string ply;
  PlateScan scan;
  Points3 filtered;
  std::vector<int> filtered_labels;
  std::vector<std::uint8_t> filtered_scored;
  Normals3 normals;
};

const Specimen& GetSpecimen() {
  static const std::unique_ptr<Specimen> s = [] {
    auto sp = std::make_unique<Specimen>();
    const auto params = generators::ResolveParams(*generators::FindScene("paper-specimen"), {});
    const auto scans =
        generators::GenerateScene(generators::BuildScene("paper-specimen", params), 1);
    const generators::Spliced spliced = generators::Splice(scans);
    datasets::CloudFile c;
    c.width = static_cast<int>(spliced.points.size());
    for (const auto& p : spliced.points) c.xyz.push_back(p.cast<float>());
    c.surface = spliced.surface;
    c.boundary = spliced.boundary;
    sp->ply = (std::filesystem::temp_directory_path() / "castbench_speed_holes.ply").string();
    datasets::WritePly(sp->ply, c, datasets::Encoding::kBinary);
    const auto cloud = datasets::ReadPointCloud(sp->ply);
    sp->scan.points = cloud.points;
    sp->scan.surface = cloud.surface;
    sp->scan.boundary = cloud.boundary;
    for (const auto& h : scans.setup.part.holes())
      sp->scan.truth.push_back({h.center, h.axis, h.diameter});
    const auto fr = filter::Filters().Get("grid_radius").Apply(cloud.points, filter::Options{});
    std::vector<std::size_t> index;
    sp->filtered = filter::Select(cloud.points, fr.keep, &index);
    sp->scan.scored = ScoredForBoundary(spliced.surface, spliced.frame, params.at("spacing"));
    for (auto i : index) {
      sp->filtered_labels.push_back(cloud.boundary[i]);
      sp->filtered_scored.push_back(sp->scan.scored[i]);
    }
    const double h = spatial::EstimateSpacing(sp->filtered);
    sp->normals = boundary::EstimateTangentNormals(sp->filtered, 3 * h);
    return sp;
  }();
  return *s;
}

void BM_Pipeline(benchmark::State& state, const std::string& method) {
  const Specimen& s = GetSpecimen();
  holes::Options o;
  o.boundary = method;
  holes::Result r;
  std::size_t n = 0;
  for (auto _ : state) {
    const auto cloud = datasets::ReadPointCloud(s.ply);
    n = cloud.points.size();
    r = holes::DetectHoles(cloud.points, o);
    benchmark::DoNotOptimize(r.holes.data());
  }
  const auto e = EvaluateHoles(s.scan, r);
  state.counters["points"] = static_cast<double>(n);
  state.counters["boundary_points"] = static_cast<double>(r.summary.boundary_points);
  state.counters["holes"] = static_cast<double>(r.holes.size());
  state.counters["diam_err_mean"] = e.diam_err_mean;
  state.counters["center_err_mean"] = e.center_err_mean;
  state.counters["f1"] = e.f1;
  state.counters["f1_part"] = e.f1_part;
}

// The timed loop of a whole registered pipeline on a PLY (read included); counters: points,
// holes, and the last iteration's stages in wall seconds (where the time goes).
holes::Result TimeWhole(benchmark::State& state, const std::string& ply,
                        const std::string& pipeline) {
  const holes::Pipeline& p = holes::Pipelines().Get(pipeline);
  holes::Result r;
  std::size_t n = 0;
  double read_seconds = 0;
  for (auto _ : state) {
    const Stopwatch w;
    const auto cloud = datasets::ReadPointCloud(ply);
    read_seconds = w.Seconds();
    n = cloud.points.size();
    r = p.Detect(cloud.points, holes::Options{});
    benchmark::DoNotOptimize(r.holes.data());
  }
  state.counters["points"] = static_cast<double>(n);
  state.counters["holes"] = static_cast<double>(r.holes.size());
  state.counters["s_read"] = read_seconds;
  state.counters["s_filter"] = r.summary.seconds_filter;
  state.counters["s_normals"] = r.summary.seconds_normals;
  state.counters["s_boundary"] = r.summary.seconds_boundary;
  state.counters["s_holes"] = r.summary.seconds_holes;
  return r;
}

// A whole registered pipeline, for the ratio of ours to the PCL-only peer measured in one
// run: holes/whole/castbench against holes/whole/pcl_peer.
void BM_Whole(benchmark::State& state, const std::string& pipeline) {
  const Specimen& s = GetSpecimen();
  const holes::Result r = TimeWhole(state, s.ply, pipeline);
  const auto e = EvaluateHoles(s.scan, r);
  state.counters["center_err_mean"] = e.center_err_mean;
  state.counters["diam_err_mean"] = e.diam_err_mean;
}

// The specimen scanned at another spacing, the field of view kept (the image's pixels scaled
// by 0.15 / spacing): 0.3, 0.15 and 0.075 mm give about 0.32 M, 1.29 M and 5.15 M points.
// Written once per spacing as a binary PLY.
struct SpecimenFile {
  std::string ply;
  PlateScan truth;  // the part's holes only (no labels: the scaling runs score holes alone)
};

const SpecimenFile& GetSpecimenAt(double spacing) {
  static std::map<double, std::unique_ptr<SpecimenFile>> cache;
  auto& slot = cache[spacing];
  if (slot) return *slot;
  slot = std::make_unique<SpecimenFile>();
  const double scale = 0.15 / spacing;
  const auto params = generators::ResolveParams(
      *generators::FindScene("paper-specimen"),
      {{"spacing", std::to_string(spacing)},
       {"width", std::to_string(static_cast<int>(std::lround(1280 * scale)))},
       {"height", std::to_string(static_cast<int>(std::lround(1024 * scale)))}});
  const auto scans = generators::GenerateScene(generators::BuildScene("paper-specimen", params), 1);
  const generators::Spliced spliced = generators::Splice(scans);
  datasets::CloudFile c;
  c.width = static_cast<int>(spliced.points.size());
  for (const auto& p : spliced.points) c.xyz.push_back(p.cast<float>());
  slot->ply = (std::filesystem::temp_directory_path() /
               ("castbench_speed_holes_" + std::to_string(spacing) + ".ply"))
                  .string();
  datasets::WritePly(slot->ply, c, datasets::Encoding::kBinary);
  for (const auto& h : scans.setup.part.holes())
    slot->truth.truth.push_back({h.center, h.axis, h.diameter});
  return *slot;
}

// Cost against size (issue 9: no faster than the points; <= 4 s at 5.15 M points): the whole
// castbench pipeline, read included, at three spacings.
void BM_Scaling(benchmark::State& state, double spacing) {
  const SpecimenFile& s = GetSpecimenAt(spacing);
  const holes::Result r = TimeWhole(state, s.ply, "castbench");
  std::size_t matched = 0;
  double center_err = 0;
  for (const auto& t : s.truth.truth)
    for (const auto& h : r.holes)
      if ((h.center - t.center).norm() < 0.25 * t.diameter) {
        ++matched;
        center_err += (h.center - t.center).norm();
        break;
      }
  state.counters["holes_true"] = static_cast<double>(matched);
  state.counters["center_err_mean"] = matched ? center_err / static_cast<double>(matched) : 0;
}

void BM_Boundary(benchmark::State& state, const std::string& method) {
  const Specimen& s = GetSpecimen();
  const auto& d = boundary::Detectors().Get(method);
  boundary::Result r;
  for (auto _ : state) {
    r = d.Detect(s.filtered, s.normals, boundary::Options{});
    benchmark::DoNotOptimize(r.boundary.data());
  }
  const auto m = boundary::Evaluate(r.boundary, s.filtered_labels);
  state.counters["points"] = static_cast<double>(s.filtered.size());
  state.counters["boundary_points"] = static_cast<double>(r.summary.boundary);
  state.counters["precision"] = m.precision;
  state.counters["recall"] = m.recall;
  state.counters["f1"] = m.f1;
  const auto mp = boundary::Evaluate(r.boundary, s.filtered_labels, &s.filtered_scored);
  state.counters["precision_part"] = mp.precision;
  state.counters["recall_part"] = mp.recall;
  state.counters["f1_part"] = mp.f1;
}

}  // namespace

void RegisterHolesBenchmarks() {
  for (const char* p : {"castbench", "pcl_peer"})
    benchmark::RegisterBenchmark((std::string("holes/whole/") + p).c_str(), BM_Whole,
                                 std::string(p))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Iterations(1);
  for (const char* spacing : {"0.3", "0.15", "0.075"})
    benchmark::RegisterBenchmark(
        (std::string("holes/scaling/castbench/spacing:") + spacing).c_str(), BM_Scaling,
        std::stod(spacing))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Iterations(1);
  for (const char* m :
       {"sweep_rolling_band", "sweep_rolling_circle", "pcl_angle", "cgal_alpha_shape"}) {
    const bool fast =
        m == std::string("sweep_rolling_band") || m == std::string("sweep_rolling_circle");
    benchmark::RegisterBenchmark((std::string("holes/pipeline/") + m).c_str(), BM_Pipeline,
                                 std::string(m))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Iterations(fast ? 3 : 1);
    benchmark::RegisterBenchmark((std::string("holes/boundary/") + m).c_str(), BM_Boundary,
                                 std::string(m))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Iterations(fast ? 3 : 1);
  }
}

}  // namespace castbench::bench
