#include "algorithms/boundary/boundary.h"

#include <cmath>

#include "algorithms/normals/normals.h"

namespace castbench::boundary {

bool Options::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(alpha > 0) || !std::isfinite(alpha)) return fail("alpha must be > 0");
  if (!(pcl_angle_threshold > 0)) return fail("pcl_angle_threshold must be > 0");
  if (pcl_k < 3) return fail("pcl_k must be >= 3");
  if (!(tile > 0)) return fail("tile must be > 0");
  if (!(tile_normal_deg > 0 && tile_normal_deg < 90)) return fail("tile_normal_deg in (0, 90)");
  if (!std::isfinite(band) || band >= alpha) return fail("band must be finite and < alpha");
  if (!(band_spacings >= 0 && band_spacings < 10)) return fail("band_spacings in [0, 10)");
  if (!std::isfinite(spacing)) return fail("spacing must be finite");
  if (!(same_surface_deg >= 0 && same_surface_deg < 90)) return fail("same_surface_deg in [0, 90)");
  if (!(same_surface_tolerance >= 0) || !std::isfinite(same_surface_tolerance))
    return fail("same_surface_tolerance must be finite and >= 0");
  if (!castbench::normals::Estimators().Contains(normals)) {
    if (why) *why = "unknown normals method '" + normals + "'";
    return false;
  }
  return true;
}

bool CheckInput(const Points3& points, const Normals3& normals, const Options& options,
                Result* failed) {
  std::string why;
  if (!options.IsValid(&why)) {
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = why;
    return false;
  }
  if (normals.size() != points.size()) {
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = "one normal per point expected";
    return false;
  }
  if (options.decide && options.decide->size() != points.size()) {
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = "one decide flag per point expected";
    return false;
  }
  if (!AllFinite(points) || !AllFinite(normals)) {
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = "non-finite point or normal (filter with `invalid` first)";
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
  r->summary.boundary = 0;
  for (auto b : r->boundary) r->summary.boundary += b != 0;
  r->summary.termination = Termination::kFeasible;
}

Metrics Evaluate(const std::vector<std::uint8_t>& detected, const std::vector<int>& labels,
                 const std::vector<std::uint8_t>* scored) {
  Metrics m;
  for (std::size_t i = 0; i < detected.size() && i < labels.size(); ++i) {
    if (scored && (i >= scored->size() || !(*scored)[i])) continue;
    const bool d = detected[i] != 0, l = labels[i] != 0;
    m.detected += d;
    m.labelled += l;
    m.true_positive += d && l;
  }
  if (m.detected > 0)
    m.precision = static_cast<double>(m.true_positive) / static_cast<double>(m.detected);
  if (m.labelled > 0)
    m.recall = static_cast<double>(m.true_positive) / static_cast<double>(m.labelled);
  if (m.precision + m.recall > 0) m.f1 = 2 * m.precision * m.recall / (m.precision + m.recall);
  return m;
}

Normals3 EstimateTangentNormals(const Points3& points, double cell, int threads,
                                std::optional<Vec3> viewpoint) {
  return normals::CellNormals(points, cell, threads, viewpoint);
}

Normals3 TangentNormals(const Points3& points, const Options& options,
                        std::optional<Vec3> viewpoint, Termination* termination) {
  normals::Options no;
  no.threads = options.threads;
  no.viewpoint = viewpoint;
  const normals::Result r = normals::Estimators().Get(options.normals).Estimate(points, no);
  if (termination) *termination = r.summary.termination;
  return r.normals;
}

}  // namespace castbench::boundary
