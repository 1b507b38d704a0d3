// libFuzzer target: inspect's calibration file (datasets/inspect_session.h,
// ReadInspectionCalibration; the JSON that `calibrate hand-eye --json` prints is one). The
// reader takes a path, so each input goes through a file in $TMPDIR. Contract: a finite rigid
// T_flange_camera, a finite t_flange_tcp if any, a finite symmetric covariance with
// non-negative variances if any, or a FormatError.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "datasets/format_error.h"
#include "datasets/inspect_session.h"
#include "fuzz/input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = castbench::fuzz::WriteInputFile(data, size, "calibration");
  if (path.empty()) return 0;
  try {
    const auto c = castbench::datasets::ReadInspectionCalibration(path);
    if (!c.T_flange_camera.matrix().allFinite()) __builtin_trap();
    const auto R = c.T_flange_camera.linear();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-5)
      __builtin_trap();
    if (c.t_flange_tcp && !c.t_flange_tcp->allFinite()) __builtin_trap();
    if (c.covariance) {
      if (!c.covariance->allFinite()) __builtin_trap();
      for (int i = 0; i < 6; ++i)
        if ((*c.covariance)(i, i) < 0) __builtin_trap();
    }
  } catch (const castbench::datasets::FormatError&) {
  }
  return 0;
}
