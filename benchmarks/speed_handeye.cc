// Speed of every hand-eye method on the target session: 15 views of the 11 x 8
// chessboard (88 corners), 0.2 px pixel noise, 0.06 mm / 0.005 deg repeatability
// (generators/calibration_session.h, seed fixed). Made outside the timed loop: the session and,
// for the closed forms, the pose pairs (Zhang intrinsics + PnP per view), so a closed form's
// time is its own solve on 15 pose pairs (105 motions). ml is timed from the corners: Zhang's
// calibration, PnP, the shah start, the Ceres LM and the covariance. Targets: ml <= 0.5 s,
// closed forms <= 5 ms. The errors of T_flange_camera are attached as counters.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/handeye/handeye.h"
#include "generators/calibration_session.h"

namespace castbench::bench {

namespace {

struct SpeedSession {
  generators::CalibrationSessionData data;
  handeye::Input corners, pairs;
};

const SpeedSession& TargetSession() {
  static std::unique_ptr<SpeedSession> s;
  if (!s) {
    s = std::make_unique<SpeedSession>();
    generators::CalibrationSessionSpec spec;
    spec.views = 15;
    spec.pixel_sigma = 0.2;
    spec.repeatability_mm = 0.06;
    spec.repeatability_deg = 0.005;
    spec.accuracy_mm = 0;
    spec.accuracy_deg = 0;
    s->data = generators::GenerateCalibrationSession(spec, 20261215);
    const auto cam =
        calibration::CalibrateCamera(generators::CameraProblemOf(s->data), spec.intrinsics.model);
    s->corners = generators::HandEyeInputOf(s->data);
    for (const auto& v : s->corners.views) {
      handeye::View p;
      p.T_base_flange = v.T_base_flange;
      p.T_camera_target =
          calibration::SolvePlanarPnP(cam.intrinsics, s->data.model, v.image).T_camera_target;
      s->pairs.views.push_back(p);
    }
  }
  return *s;
}

}  // namespace

void RegisterHandEyeBenchmarks() {
  for (const auto& name : handeye::Solvers().Names()) {
    const std::string bm = "handeye/" + name + "/v15_c88";
    benchmark::RegisterBenchmark(bm.c_str(), [name](benchmark::State& state) {
      const SpeedSession& s = TargetSession();
      const handeye::Solver& solver = handeye::Solvers().Get(name);
      const handeye::Input& in = solver.NeedsImages() ? s.corners : s.pairs;
      handeye::Options o;
      o.pixel_sigma = 0.2;
      o.robot_sigma_mm = 0.06;
      o.robot_sigma_deg = 0.005;
      handeye::Result r;
      for (auto _ : state) {
        r = solver.Solve(in, o);
        benchmark::ClobberMemory();
      }
      if (IsUsable(r.summary.termination)) {
        state.counters["rot_err_deg"] =
            handeye::RotationErrorDeg(r.T_flange_camera, s.data.spec.T_flange_camera);
        state.counters["trans_err_mm"] =
            handeye::TranslationErrorMm(r.T_flange_camera, s.data.spec.T_flange_camera);
      } else {
        state.SkipWithError(("not usable: " + r.summary.message).c_str());
      }
    })->Unit(benchmark::kMillisecond);
  }
}

}  // namespace castbench::bench
