// libFuzzer target: inspect's poses.json (datasets/inspect_session.h, ReadInspectionPoses).
// The reader takes a path, so each input goes through a file in $TMPDIR. Contract: at least
// one scan, each with a file name and a finite rigid T_base_flange, or a FormatError.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "datasets/format_error.h"
#include "datasets/inspect_session.h"
#include "fuzz/input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = castbench::fuzz::WriteInputFile(data, size, "poses");
  if (path.empty()) return 0;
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
