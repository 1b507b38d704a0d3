// libFuzzer target: TSPLIB .tsp instances and .opt.tour files (datasets/tsplib.h).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "datasets/tsplib.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto t = castbench::datasets::ParseTsplib(text, "fuzz.tsp");
    const int n = t.instance.size();
    if (n < 1 || n != t.dimension) __builtin_trap();
    // Every distance of the instance is defined and finite.
    for (int i = 0; i < n && i < 64; ++i) {
      for (int j = 0; j < n && j < 64; ++j) {
        if (!std::isfinite(t.instance(i, j))) __builtin_trap();
      }
    }
  } catch (const castbench::datasets::FormatError&) {
  }
  try {
    const auto order = castbench::datasets::ParseTsplibTour(text, "fuzz.opt.tour");
    for (int v : order) {
      if (v < 0) __builtin_trap();
    }
  } catch (const castbench::datasets::FormatError&) {
  }
  return 0;
}
