// libFuzzer target: plain point files, x y [z] per line, comma or blank separated
// (datasets/point_file.h ParseXyz; the .xyz, .txt and .csv readers).
#include <cstddef>
#include <cstdint>
#include <string>

#include "datasets/point_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto f = castbench::datasets::ParseXyz(text, "fuzz.xyz");
    if (f.points.empty() || (f.dims != 2 && f.dims != 3)) __builtin_trap();
    for (const auto& p : f.points) {
      if (!p.allFinite()) __builtin_trap();
    }
  } catch (const castbench::datasets::FormatError&) {
  }
  return 0;
}
