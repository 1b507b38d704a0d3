// libFuzzer target: NIST .ds point files, the count on the first line then x y z per line
// (datasets/point_file.h ParseNistDs).
#include <cstddef>
#include <cstdint>
#include <string>

#include "datasets/point_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto f = castbench::datasets::ParseNistDs(text, "fuzz.ds");
    if (f.points.empty() || f.dims != 3) __builtin_trap();
    for (const auto& p : f.points) {
      if (!p.allFinite()) __builtin_trap();
    }
  } catch (const castbench::datasets::FormatError&) {
  }
  return 0;
}
