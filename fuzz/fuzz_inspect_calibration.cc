// libFuzzer target: inspect's calibration file (datasets/inspect_session.h,
// ReadInspectionCalibration; the JSON that `calibrate hand-eye --json` prints is one). The
// reader takes a path, so each input goes through a file in $TMPDIR. Contract: a finite rigid
// T_flange_camera, a finite t_flange_tcp if any, a finite symmetric covariance with
// non-negative variances if any, or a FormatError.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "datasets/format_error.h"
#include "datasets/inspect_session.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir ? dir : "/tmp") + "/castbench_fuzz_calibration_" +
           std::to_string(::getpid()) + ".json";
  }();
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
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
