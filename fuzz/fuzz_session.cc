// libFuzzer target: calibration session JSON (datasets/calibration_session.h,
// ReadCalibrationSession). The reader takes a path, so each input goes through a file in
// $TMPDIR. Built only once datasets/calibration_session.cc exists (fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>

#include "datasets/calibration_session.h"
#include "datasets/format_error.h"
#include "fuzz/input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = castbench::fuzz::WriteInputFile(data, size, "session");
  if (path.empty()) return 0;
  try {
    const auto s = castbench::datasets::ReadCalibrationSession(path);
    for (const auto& v : s.views) {
      if (!v.image.empty() && v.image.size() != s.model.size()) __builtin_trap();
      for (const auto& p : v.image) {
        if (!p.allFinite()) __builtin_trap();
      }
    }
    for (const auto& p : s.model) {
      if (!p.allFinite()) __builtin_trap();
    }
  } catch (const castbench::datasets::FormatError&) {
  }
  return 0;
}
