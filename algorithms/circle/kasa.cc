#include "algorithms/circle/kasa.h"

#include <Eigen/QR>

namespace castbench::circle {

Result Kasa::Fit(const Points2& points, const Options& options) const {
  Normalized f;
  Result failed;
  if (!CheckInput(points, options, &f, &failed)) return failed;
  const Eigen::Index n = static_cast<Eigen::Index>(f.points.size());
  Eigen::MatrixXd m(n, 3);
  Eigen::VectorXd rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec2& p = f.points[static_cast<std::size_t>(i)];
    m.row(i) << p.x(), p.y(), 1.0;
    rhs[i] = -p.squaredNorm();
  }
  const Eigen::Vector3d bcd = m.colPivHouseholderQr().solve(rhs);
  return FromAlgebraic(Eigen::Vector4d(1.0, bcd[0], bcd[1], bcd[2]), f, points, 0);
}

}  // namespace castbench::circle
