#include "algorithms/boundary/boundary.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "algorithms/spatial/grid.h"
#include "algorithms/spatial/parallel.h"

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
  if (!(same_surface_deg >= 0 && same_surface_deg < 90)) return fail("same_surface_deg in [0, 90)");
  if (!(same_surface_tolerance >= 0) || !std::isfinite(same_surface_tolerance))
    return fail("same_surface_tolerance must be finite and >= 0");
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
  Normals3 normals(points.size(), Vec3::Zero());
  if (points.size() < 3) return normals;
  if (!(cell > 0)) cell = 3 * spatial::EstimateSpacing(points);
  if (!(cell > 0)) return normals;
  const spatial::Grid grid(points, cell);
  const auto& order = grid.order();
  const auto& runs = grid.runs();
  // Per-cell (run) moments about a common reference point: the first stored point.
  struct Moments {
    double n = 0;
    Vec3 s = Vec3::Zero();
    Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  };
  std::vector<Moments> mom(runs.size());
  if (order.empty()) return normals;
  const Vec3 ref = points[order[0]];
  spatial::ParallelFor(runs.size(), threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t k = lo; k < hi; ++k) {
      Moments& m = mom[k];
      for (std::uint32_t t = runs[k].begin; t < runs[k].end; ++t) {
        const Vec3 q = points[order[t]] - ref;
        m.n += 1;
        m.s += q;
        m.ss += q * q.transpose();
      }
    }
  });
  spatial::ParallelFor(runs.size(), threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t k = lo; k < hi; ++k) {
      double n = 0;
      Vec3 s = Vec3::Zero();
      Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
      grid.ForEachRunInBlock(k, [&](const spatial::Grid::Run& run) {
        const Moments& m = mom[&run - runs.data()];
        n += m.n;
        s += m.s;
        ss += m.ss;
      });
      if (n < 3) continue;
      const Vec3 mean = s / n;
      const Eigen::Matrix3d C = ss / n - mean * mean.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
      const Vec3 ev = es.eigenvalues();
      if (!(ev(2) > 0) || !(ev(1) > 1e-10 * ev(2))) continue;
      const Vec3 nrm = es.eigenvectors().col(0).normalized();
      for (std::uint32_t t = runs[k].begin; t < runs[k].end; ++t) {
        const int i = order[t];
        Vec3 ni = nrm;
        if (viewpoint) {
          if (ni.dot(*viewpoint - points[i]) < 0) ni = -ni;
        } else {
          int a = 0;
          for (int j = 1; j < 3; ++j)
            if (std::abs(ni(j)) > std::abs(ni(a))) a = j;
          if (ni(a) < 0) ni = -ni;
        }
        normals[i] = ni;
      }
    }
  });
  return normals;
}

}  // namespace castbench::boundary
