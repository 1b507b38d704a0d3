// castbench_speed: Google Benchmark suites registered from the method registries.
#include <benchmark/benchmark.h>

namespace castbench::bench {
void RegisterTourBenchmarks();
void RegisterFitBenchmarks();
void RegisterGenerateBenchmarks();
void RegisterCylinderBenchmarks();
void RegisterHolesBenchmarks();
void RegisterNormalsBenchmarks();
void RegisterCalibrationBenchmarks();
void RegisterHandEyeBenchmarks();
void RegisterSegmentBenchmarks();
void RegisterRegistrationBenchmarks();
}  // namespace castbench::bench

int main(int argc, char** argv) {
  castbench::bench::RegisterTourBenchmarks();
  castbench::bench::RegisterFitBenchmarks();
  castbench::bench::RegisterGenerateBenchmarks();
  castbench::bench::RegisterCylinderBenchmarks();
  castbench::bench::RegisterHolesBenchmarks();
  castbench::bench::RegisterNormalsBenchmarks();
  castbench::bench::RegisterCalibrationBenchmarks();
  castbench::bench::RegisterHandEyeBenchmarks();
  castbench::bench::RegisterSegmentBenchmarks();
  castbench::bench::RegisterRegistrationBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
