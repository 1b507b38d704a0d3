// A symmetric travelling-salesman instance: n nodes and a distance between every pair.
// Distances are either an explicit matrix or computed from coordinates under a metric
// (plain Euclidean in 2D/3D, or the TSPLIB 95 integer conventions). Below kMatrixLimit
// nodes the matrix is materialised once, so d(i, j) is a load.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/core/types.h"

namespace castbench::tour {

enum class Metric {
  kExplicit,   // given matrix
  kEuclidean,  // sqrt(dx^2 + dy^2 + dz^2), no rounding (point files; 2D points have z = 0)
  kEuc2d,      // TSPLIB EUC_2D: nint(sqrt(dx^2 + dy^2))
  kCeil2d,     // TSPLIB CEIL_2D: ceil(sqrt(dx^2 + dy^2))
  kAtt,        // TSPLIB ATT pseudo-Euclidean
  kGeo,        // TSPLIB GEO: geographical, coordinates in degrees.minutes
};

const char* ToString(Metric m);

class Instance {
 public:
  static constexpr int kMatrixLimit = 2500;

  Instance() = default;
  // n x n row-major symmetric matrix with a zero diagonal; throws std::invalid_argument
  // when it is not square, not symmetric, negative or not finite.
  static Instance FromMatrix(std::vector<double> matrix, int n, std::string name = "");
  // Points under a coordinate metric; throws std::invalid_argument for NaN/inf.
  static Instance FromPoints(Points3 points, Metric metric, std::string name = "");

  int size() const { return n_; }
  Metric metric() const { return metric_; }
  const std::string& name() const { return name_; }
  const Points3& points() const { return points_; }  // empty for kExplicit
  bool integral() const { return metric_ != Metric::kEuclidean && integral_matrix_; }

  double operator()(int i, int j) const {
    if (!matrix_.empty()) return matrix_[static_cast<std::size_t>(i) * n_ + j];
    return Compute(i, j);
  }

  // The same instance with an extra node appended (index n) at the given point; only for
  // coordinate metrics.
  Instance WithExtraPoint(const Vec3& p) const;

 private:
  double Compute(int i, int j) const;
  void Materialise();

  int n_ = 0;
  Metric metric_ = Metric::kExplicit;
  std::string name_;
  Points3 points_;
  std::vector<double> matrix_;
  bool integral_matrix_ = true;
};

}  // namespace castbench::tour
