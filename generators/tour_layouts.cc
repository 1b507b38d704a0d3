#include "generators/tour_layouts.h"

#include <algorithm>
#include <cmath>

#include "algorithms/core/rng.h"

namespace castbench::generators {

const char* ToString(Layout layout) {
  switch (layout) {
    case Layout::kUniform:
      return "uniform";
    case Layout::kClustered:
      return "clustered";
    case Layout::kGridJitter:
      return "grid";
  }
  return "?";
}

bool ParseLayout(const std::string& name, Layout* layout) {
  for (Layout l : {Layout::kUniform, Layout::kClustered, Layout::kGridJitter}) {
    if (name == ToString(l)) {
      *layout = l;
      return true;
    }
  }
  return false;
}

Points3 GenerateLayout(const LayoutSpec& spec, std::uint64_t seed) {
  Rng rng(seed);
  Points3 pts;
  pts.reserve(std::max(0, spec.n));
  switch (spec.layout) {
    case Layout::kUniform:
      for (int i = 0; i < spec.n; ++i) {
        const double x = rng.Uniform(0, spec.width);
        const double y = rng.Uniform(0, spec.height);
        pts.emplace_back(x, y, 0.0);
      }
      break;
    case Layout::kClustered: {
      const int k = std::max(1, spec.clusters);
      Points2 centres;
      for (int c = 0; c < k; ++c) {
        const double x = rng.Uniform(0, spec.width);
        const double y = rng.Uniform(0, spec.height);
        centres.emplace_back(x, y);
      }
      for (int i = 0; i < spec.n; ++i) {
        const Vec2& c = centres[rng.Below(static_cast<std::uint64_t>(k))];
        const double x = std::clamp(c.x() + rng.Normal(0, spec.cluster_sigma), 0.0, spec.width);
        const double y = std::clamp(c.y() + rng.Normal(0, spec.cluster_sigma), 0.0, spec.height);
        pts.emplace_back(x, y, 0.0);
      }
      break;
    }
    case Layout::kGridJitter: {
      if (spec.n <= 0) break;
      const int cols = static_cast<int>(std::ceil(std::sqrt(spec.n * spec.width / spec.height)));
      const int rows = (spec.n + cols - 1) / cols;
      const double cw = spec.width / cols, ch = spec.height / rows;
      for (int i = 0; i < spec.n; ++i) {
        const int r = i / cols, c = i % cols;
        const double jx = rng.Uniform(-spec.jitter, spec.jitter) * cw;
        const double jy = rng.Uniform(-spec.jitter, spec.jitter) * ch;
        pts.emplace_back((c + 0.5) * cw + jx, (r + 0.5) * ch + jy, 0.0);
      }
      break;
    }
  }
  return pts;
}

}  // namespace castbench::generators
