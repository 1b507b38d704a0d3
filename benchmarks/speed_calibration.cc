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

calibration::CameraProblem Problem() {
  const auto& s = Session();
  calibration::CameraProblem p;
  p.model = s.model;
  p.views = s.image;
  p.width = s.spec.width;
  p.height = s.spec.height;
  return p;
}

}  // namespace

void RegisterCalibrationBenchmarks() {
  using calibration::DistortionModel;
  for (const auto& name : calibration::CameraCalibrators().Names()) {
    for (DistortionModel model : {DistortionModel::kBrown, DistortionModel::kZhang}) {
      const std::string bm = "calibration/" + name + "/" + calibration::ToString(model) + "_15x88";
      for (bool closed : {false, true}) {
        if (closed && name != "zhang") continue;
        benchmark::RegisterBenchmark((bm + (closed ? "_closed_form" : "")).c_str(),
                                     [name, model, closed](benchmark::State& state) {
                                       const auto p = Problem();
                                       const auto& cal = calibration::CameraCalibrators().Get(name);
                                       calibration::CameraOptions opt;
                                       opt.refine = !closed;
                                       calibration::CameraCalibration c;
                                       for (auto _ : state) {
                                         c = cal.Calibrate(p, model, opt);
                                         benchmark::DoNotOptimize(c.rms_px);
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
      benchmark::DoNotOptimize(pose.rms_px);
    }
    state.counters["rms_px"] = pose.rms_px;
  })->Unit(benchmark::kMicrosecond);
}

}  // namespace castbench::bench
