#include "algorithms/plane/least_squares.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace castbench::plane {

Result FitLeastSquaresPlane(const Points3& points, const std::vector<int>* indices) {
  Result r;
  const std::size_t n = indices ? indices->size() : points.size();
  auto at = [&](std::size_t i) -> const Vec3& {
    return indices ? points[static_cast<std::size_t>((*indices)[i])] : points[i];
  };
  if (n < 3) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "a plane needs at least 3 points, got " + std::to_string(n);
    return r;
  }
  // Two passes: the centroid, then the scatter of the centred points.
  Vec3 c = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) c += at(i);
  c /= static_cast<double>(n);
  Vec3 corr = Vec3::Zero();  // a second pass removes the centroid's rounding error
  for (std::size_t i = 0; i < n; ++i) corr += at(i) - c;
  c += corr / static_cast<double>(n);
  // The SVD of the centred points, not the eigenvectors of their scatter matrix: the
  // singular values keep their relative accuracy (so a collinear cloud is recognised) and the
  // normal's error grows like 1/gap of singular values, not of their squares. The n x 3 matrix
  // A is not formed (for a million points its allocation alone cost more than the fit): its
  // QR factor R (3 x 3, upper triangular) is built block by block, each block's Householder QR
  // taken of the previous R stacked on the next kBlock rows (a tall-skinny QR, backward stable
  // like one QR of A), and A = QR has the singular values and right singular vectors of R.
  constexpr int kBlock = 128;
  using Block = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kBlock + 3, 3>;
  Block stack(kBlock + 3, 3);
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  Eigen::HouseholderQR<Block> qr(kBlock + 3, 3);
  double extent = 0;  // the largest coordinate magnitude: sets the rounding floor of the input
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock) {
    const auto m = static_cast<Eigen::Index>(std::min<std::size_t>(kBlock, n - i0));
    stack.resize(m + 3, 3);
    stack.topRows<3>() = R;
    for (Eigen::Index k = 0; k < m; ++k) {
      const Vec3& p = at(i0 + static_cast<std::size_t>(k));
      stack.row(3 + k) = (p - c).transpose();
      extent = std::max(extent, p.cwiseAbs().maxCoeff());
    }
    qr.compute(stack);
    R = qr.matrixQR().topRows<3>().triangularView<Eigen::Upper>();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullV);
  const Vec3 s = svd.singularValues();  // descending
  // Width across the best line relative to its length (zero for collinear points), and in
  // absolute terms against the rounding of coordinates as large as `extent`.
  const double width = s[1] / std::sqrt(static_cast<double>(n));
  if (!(s[0] > 0) || s[1] < 1e-10 * s[0] || width < 1e-13 * extent) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = s[0] > 0 ? "points are collinear: the plane is undetermined"
                                 : "all points are identical: the plane is undetermined";
    return r;
  }
  r.plane.point = c;
  r.plane.normal = SignConvention(svd.matrixV().col(2).normalized());
  r.summary.termination = Termination::kOptimal;
  r.summary.iterations = 0;
  r.summary.inliers = static_cast<int>(n);
  double ss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = r.plane.SignedDistance(at(i));
    ss += d * d;
  }
  r.summary.rms = std::sqrt(ss / static_cast<double>(n));
  return r;
}

Result LeastSquares::Fit(const Points3& points, const Options& options) const {
  Result failed;
  if (!CheckInput(points, options, &failed)) return failed;
  return FitLeastSquaresPlane(points);
}

}  // namespace castbench::plane
