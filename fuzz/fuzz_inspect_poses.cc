// libFuzzer target: inspect's poses.json (datasets/inspect_session.h, ReadInspectionPoses).
// The reader takes a path, so each input goes through a file in $TMPDIR. Contract: at least
// one scan, each with a file name and a finite rigid T_base_flange, or a FormatError.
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
    return std::string(dir ? dir : "/tmp") + "/castbench_fuzz_poses_" + std::to_string(::getpid()) +
           ".json";
  }();
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    const auto poses = castbench::datasets::ReadInspectionPoses(path);
    if (poses.empty()) __builtin_trap();
    for (const auto& p : poses) {
      if (p.file.empty() || !p.T_base_flange.matrix().allFinite()) __builtin_trap();
      const auto R = p.T_base_flange.linear();
      if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-5)
        __builtin_trap();
      if (std::fabs(R.determinant() - 1) > 1e-5) __builtin_trap();
    }
  } catch (const castbench::datasets::FormatError&) {
  }
  return 0;
}
