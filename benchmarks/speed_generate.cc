// Speed of the synthetic scans: each scene at its default (full camera) resolution, all cores
// and one core, plus writing the specimen's binary PLY. The scene is built outside the timed
// loop; point counts are attached as counters (the paper's specimen cloud has 920,688
// points). Wall-clock time: the ray casting runs on several threads.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "datasets/point_cloud.h"
#include "generators/scenes.h"

namespace castbench::bench {

namespace {

void BM_Generate(benchmark::State& state, const std::string& scene, int threads, int views,
                 int sampling) {
  auto params = generators::ResolveParams(*generators::FindScene(scene), {});
  params["views"] = views;
  params["sampling"] = sampling;
  const generators::SceneSetup setup = generators::BuildScene(scene, params);
  generators::SceneScans s;
  for (auto _ : state) {
    s = generators::GenerateScene(setup, 1, threads);
    benchmark::DoNotOptimize(s.scans.data());
  }
  double valid = 0, on_part = 0;
  for (const auto& sc : s.scans)
    valid += static_cast<double>(sc.valid), on_part += static_cast<double>(sc.on_part);
  state.counters["valid_points"] = valid;
  state.counters["part_points"] = on_part;
  state.counters["pixels_per_s"] =
      benchmark::Counter(static_cast<double>(s.scans.size() * s.scans[0].xyz.size()),
                         benchmark::Counter::kIsIterationInvariantRate);
}

void BM_WriteSpecimenPly(benchmark::State& state) {
  const auto params = generators::ResolveParams(*generators::FindScene("paper-specimen"), {});
  const auto s = generators::GenerateScene(generators::BuildScene("paper-specimen", params), 1);
  datasets::CloudFile c;
  c.width = s.scans[0].width;
  c.height = s.scans[0].height;
  c.xyz = s.scans[0].xyz;
  c.surface = s.scans[0].surface;
  c.boundary = s.scans[0].boundary;
  const std::string path =
      (std::filesystem::temp_directory_path() / "castbench_speed_specimen.ply").string();
  for (auto _ : state) datasets::WritePly(path, c, datasets::Encoding::kBinary);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}

}  // namespace

void RegisterGenerateBenchmarks() {
  benchmark::RegisterBenchmark("generate/paper-specimen", BM_Generate, "paper-specimen", 0, 1, 0)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
  benchmark::RegisterBenchmark("generate/paper-specimen/threads:1", BM_Generate, "paper-specimen",
                               1, 1, 0)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
  benchmark::RegisterBenchmark("generate/paper-cylinders/1view", BM_Generate, "paper-cylinders", 0,
                               1, 0)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
  benchmark::RegisterBenchmark("generate/casting/1view", BM_Generate, "casting", 0, 1, 0)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
  // Issue 9's scenes, one view each, on every sampling (0 lattice, 1 jittered, 2 line scanner).
  for (const std::string scene : {"tilted-plate", "curved-holes"}) {
    for (int sampling : {0, 1, 2}) {
      static const char* kNames[] = {"lattice", "jittered", "line_scanner"};
      const std::string name = "generate/" + scene + "/" + kNames[sampling];
      benchmark::RegisterBenchmark(name.c_str(), BM_Generate, scene, 0, 1, sampling)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MeasureProcessCPUTime();
    }
  }
  benchmark::RegisterBenchmark("write/paper-specimen/ply_binary", BM_WriteSpecimenPly)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
}

}  // namespace castbench::bench
