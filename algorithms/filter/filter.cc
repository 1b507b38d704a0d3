#include "algorithms/filter/filter.h"

#include <algorithm>
#include <cmath>

namespace castbench::filter {

bool Options::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(spacing >= 0) || !std::isfinite(spacing)) return fail("spacing must be >= 0");
  if (!(radius_factor > 0)) return fail("radius_factor must be > 0");
  if (min_neighbors < 0) return fail("min_neighbors must be >= 0");
  if (!(density_ratio >= 0)) return fail("density_ratio must be >= 0");
  if (!(max_radius_factor >= 1)) return fail("max_radius_factor must be >= 1");
  if (paper_min_count < 0) return fail("paper_min_count must be >= 0");
  if (!(paper_sigma_factor > 0)) return fail("paper_sigma_factor must be > 0");
  if (sor_k < 1) return fail("sor_k must be >= 1");
  if (!(sor_stddev > 0)) return fail("sor_stddev must be > 0");
  if (!(voxel >= 0) || !std::isfinite(voxel)) return fail("voxel must be >= 0");
  return true;
}

bool CheckInput(const Points3& points, const Options& options, Result* failed) {
  std::string why;
  if (!options.IsValid(&why)) {
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = why;
    return false;
  }
  if (points.empty()) {
    failed->summary.termination = Termination::kDegenerate;
    failed->summary.message = "empty cloud";
    return false;
  }
  return true;
}

void Finish(Result* r) {
  r->summary.kept = 0;
  for (auto k : r->keep) r->summary.kept += k != 0;
  r->summary.removed = r->keep.size() - r->summary.kept;
  r->summary.termination = Termination::kFeasible;
}

std::vector<std::uint8_t> FiniteMask(const Points3& points) {
  std::vector<std::uint8_t> m(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) m[i] = points[i].allFinite() ? 1 : 0;
  return m;
}

Metrics Evaluate(const std::vector<std::uint8_t>& keep, const std::vector<int>& surface,
                 const std::vector<int>& boundary) {
  Metrics m;
  if (surface.size() == keep.size()) {
    double out = 0, out_rm = 0, in = 0, in_kept = 0;
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (surface[i] < 0) {
        ++out;
        out_rm += keep[i] == 0;
      } else {
        ++in;
        in_kept += keep[i] != 0;
      }
    }
    if (out > 0) m.outliers_removed = out_rm / out;
    if (in > 0) m.inliers_kept = in_kept / in;
  }
  if (boundary.size() == keep.size()) {
    double b = 0, bk = 0;
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (boundary[i] != 0) {
        ++b;
        bk += keep[i] != 0;
      }
    if (b > 0) m.boundary_kept = bk / b;
  }
  return m;
}

Points3 Select(const Points3& points, const std::vector<std::uint8_t>& keep,
               std::vector<std::size_t>* index) {
  Points3 out;
  if (index) index->clear();
  // Sized first: a scan of millions grown by push_back copies itself about twice over, into
  // fresh pages each time.
  const std::size_t n = std::min(points.size(), keep.size());
  const auto kept = static_cast<std::size_t>(std::count_if(
      keep.begin(), keep.begin() + static_cast<long>(n), [](std::uint8_t k) { return k != 0; }));
  out.reserve(kept);
  if (index) index->reserve(kept);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (i < keep.size() && keep[i]) {
      out.push_back(points[i]);
      if (index) index->push_back(i);
    }
  return out;
}

}  // namespace castbench::filter
