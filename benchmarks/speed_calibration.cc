// Speed of the camera calibrators on the session: 15 views of an 11 x 8 chessboard
// (88 corners), 0.2 px noise, Brown's model (and Zhang's for ours), ours vs OpenCV's
// cv::calibrateCamera; our closed form alone; one planar PnP. The session is generated
// outside the timed loop; errors against the truth are counters (fx_err_px, rms_px).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "algorithms/calibration/camera_calibration.h"
#include "generators/calibration_session.h"

namespace castbench::bench {

namespace {

const generators::CalibrationSessionData& Session() {
  static const generators::CalibrationSessionData s =
      generators::GenerateCalibrationSession(generators::CalibrationSessionSpec{}, 20261215);
  return s;
}

calibration::CameraProblem Problem() { return generators::CameraProblemOf(Session()); }

}  // namespace

void RegisterCalibrationBenchmarks() {
  using calibration::DistortionModel;
  for (const auto& name : calibration::CameraCalibrators().Names()) {
    for (DistortionModel model : {DistortionModel::kBrown, DistortionModel::kZhang}) {
      const std::string bm = "calibration/" + name + "/" + calibration::ToString(model) + "_15x88";
      for (int variant : {0, 1, 2}) {  // full, closed form only, no covariance
        const bool closed = variant == 1;
        if (variant > 0 && name != "zhang") continue;
        benchmark::RegisterBenchmark((bm + (variant == 1   ? "_closed_form"
                                            : variant == 2 ? "_no_covariance"
                                                           : ""))
                                         .c_str(),
                                     [name, model, closed, variant](benchmark::State& state) {
                                       const auto p = Problem();
                                       const auto& cal = calibration::CameraCalibrators().Get(name);
                                       calibration::CameraOptions opt;
                                       opt.refine = !closed;
                                       opt.covariance = variant != 2;
                                       calibration::CameraCalibration c;
                                       for (auto _ : state) {
                                         c = cal.Calibrate(p, model, opt);
                                         // A copy: DoNotOptimize on a double lvalue can clobber it
                                         // with this GCC.
                                         const double rms = c.rms_px;
                                         benchmark::DoNotOptimize(rms);
                                       }
                                       state.counters["rms_px"] = c.rms_px;
                                       state.counters["fx_err_px"] = std::abs(
                                           c.intrinsics.fx() - Session().spec.intrinsics.fx());
                                     })
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
  benchmark::RegisterBenchmark("calibration/planar_pnp/88", [](benchmark::State& state) {
    const auto& s = Session();
    calibration::PlanarPose pose;
    for (auto _ : state) {
      pose = calibration::SolvePlanarPnP(s.spec.intrinsics, s.model, s.image[0]);
      const double rms = pose.rms_px;
      benchmark::DoNotOptimize(rms);
    }
    state.counters["rms_px"] = pose.rms_px;
  })->Unit(benchmark::kMicrosecond);
}

}  // namespace castbench::bench
