// Random feature layouts for inspection-path planning: where the features to inspect lie in
// a camera's field of view. All sizes in millimetres; the field of view is the rectangle
// [0, width] x [0, height] at z = 0 (the paper's section 4.2 example spans 600 x 450 mm with
// the end effector starting at the origin O).
#pragma once

#include <cstdint>
#include <string>

#include "algorithms/core/types.h"

namespace castbench::generators {

enum class Layout {
  kUniform,     // independent uniform points in the field of view
  kClustered,   // Gaussian clusters around uniform centres (features grouped on faces)
  kGridJitter,  // a near-square grid with uniform jitter (a regular hole pattern)
};

struct LayoutSpec {
  Layout layout = Layout::kUniform;
  int n = 10;
  double width = 600.0, height = 450.0;
  int clusters = 4;             // kClustered
  double cluster_sigma = 30.0;  // kClustered, mm
  double jitter = 0.25;         // kGridJitter: fraction of the cell size
};

const char* ToString(Layout layout);
bool ParseLayout(const std::string& name, Layout* layout);

// n points of the layout; the same (spec, seed) gives the same points on every platform.
Points3 GenerateLayout(const LayoutSpec& spec, std::uint64_t seed);

}  // namespace castbench::generators
