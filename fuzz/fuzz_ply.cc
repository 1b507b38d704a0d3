// libFuzzer target: PLY clouds from memory (datasets/point_cloud.h ParseCloudData: the
// reader behind ReadPointCloud for .ply files). Seeds: ascii, binary little and big endian,
// organised (range_grid) and with lists .
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "datasets/point_cloud.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const auto c = castbench::datasets::ParseCloudData(bytes, "fuzz.ply");
    // The contract: a width x height grid, labels empty or one per entry.
    if (c.width < 1 || c.height < 1) __builtin_trap();
    if (static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height) != c.xyz.size())
      __builtin_trap();
    if (!c.surface.empty() && c.surface.size() != c.xyz.size()) __builtin_trap();
    if (!c.boundary.empty() && c.boundary.size() != c.xyz.size()) __builtin_trap();
    for (auto b : c.boundary) {
      if (b > 1) __builtin_trap();
    }
  } catch (const castbench::datasets::FormatError&) {
  }
  return 0;
}
