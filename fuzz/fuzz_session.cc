// libFuzzer target: calibration session JSON (datasets/calibration_session.h,
// ReadCalibrationSession). The reader takes a path, so each input goes through a file in
// $TMPDIR. Built only once datasets/calibration_session.cc exists (fuzz/CMakeLists.txt).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "datasets/calibration_session.h"
#include "datasets/format_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir ? dir : "/tmp") + "/castbench_fuzz_session_" +
           std::to_string(::getpid()) + ".json";
  }();
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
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
