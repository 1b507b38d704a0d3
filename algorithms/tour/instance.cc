#include "algorithms/tour/instance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace castbench::tour {

const char* ToString(Metric m) {
  switch (m) {
    case Metric::kExplicit:
      return "EXPLICIT";
    case Metric::kEuclidean:
      return "EUCLIDEAN";
    case Metric::kEuc2d:
      return "EUC_2D";
    case Metric::kCeil2d:
      return "CEIL_2D";
    case Metric::kAtt:
      return "ATT";
    case Metric::kGeo:
      return "GEO";
  }
  return "?";
}

namespace {

// TSPLIB 95 GEO: degrees.minutes to radians; the degrees are truncated, not rounded.
double GeoRadians(double x) {
  constexpr double kPi = 3.141592;
  const double deg = std::trunc(x);
  const double min = x - deg;
  return kPi * (deg + 5.0 * min / 3.0) / 180.0;
}

}  // namespace

Instance Instance::FromMatrix(std::vector<double> matrix, int n, std::string name) {
  if (n < 0 || matrix.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(n)) {
    throw std::invalid_argument("distance matrix has " + std::to_string(matrix.size()) +
                                " entries, expected " + std::to_string(n) + " x " +
                                std::to_string(n));
  }
  Instance inst;
  inst.n_ = n;
  inst.metric_ = Metric::kExplicit;
  inst.name_ = std::move(name);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double a = matrix[static_cast<std::size_t>(i) * n + j];
      const double b = matrix[static_cast<std::size_t>(j) * n + i];
      if (!std::isfinite(a) || a < 0) {
        throw std::invalid_argument("distance (" + std::to_string(i) + ", " + std::to_string(j) +
                                    ") is negative or not finite");
      }
      if (a != b) {
        throw std::invalid_argument("distance matrix is not symmetric at (" + std::to_string(i) +
                                    ", " + std::to_string(j) + ")");
      }
      if (a != std::floor(a)) inst.integral_matrix_ = false;
    }
    matrix[static_cast<std::size_t>(i) * n + i] = 0.0;
  }
  inst.matrix_ = std::move(matrix);
  return inst;
}

Instance Instance::FromPoints(Points3 points, Metric metric, std::string name) {
  if (metric == Metric::kExplicit) {
    throw std::invalid_argument("FromPoints needs a coordinate metric");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw std::invalid_argument("point " + std::to_string(i) + " has a coordinate that is " +
                                  "NaN or infinite");
    }
  }
  Instance inst;
  inst.n_ = static_cast<int>(points.size());
  inst.metric_ = metric;
  inst.name_ = std::move(name);
  inst.points_ = std::move(points);
  inst.integral_matrix_ = metric != Metric::kEuclidean;
  inst.Materialise();
  return inst;
}

Instance Instance::WithExtraPoint(const Vec3& p) const {
  if (metric_ == Metric::kExplicit) {
    throw std::invalid_argument("an extra start point needs coordinates, not an explicit matrix");
  }
  Points3 pts = points_;
  pts.push_back(p);
  return FromPoints(std::move(pts), metric_, name_);
}

void Instance::Materialise() {
  if (n_ > kMatrixLimit) return;
  std::vector<double> m(static_cast<std::size_t>(n_) * n_, 0.0);
  for (int i = 0; i < n_; ++i) {
    for (int j = i + 1; j < n_; ++j) {
      const double d = Compute(i, j);
      m[static_cast<std::size_t>(i) * n_ + j] = d;
      m[static_cast<std::size_t>(j) * n_ + i] = d;
    }
  }
  matrix_ = std::move(m);
}

double Instance::Compute(int i, int j) const {
  if (i == j) return 0.0;
  const Vec3& a = points_[i];
  const Vec3& b = points_[j];
  const double dx = a.x() - b.x();
  const double dy = a.y() - b.y();
  switch (metric_) {
    case Metric::kEuclidean: {
      const double dz = a.z() - b.z();
      return std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    case Metric::kEuc2d:
      return std::floor(std::sqrt(dx * dx + dy * dy) + 0.5);
    case Metric::kCeil2d:
      return std::ceil(std::sqrt(dx * dx + dy * dy));
    case Metric::kAtt: {
      const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
      const double t = std::floor(r + 0.5);
      return t < r ? t + 1.0 : t;
    }
    case Metric::kGeo: {
      constexpr double kRadius = 6378.388;
      const double lat_i = GeoRadians(a.x()), lon_i = GeoRadians(a.y());
      const double lat_j = GeoRadians(b.x()), lon_j = GeoRadians(b.y());
      const double q1 = std::cos(lon_i - lon_j);
      const double q2 = std::cos(lat_i - lat_j);
      const double q3 = std::cos(lat_i + lat_j);
      const double c = std::clamp(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3), -1.0, 1.0);
      return std::trunc(kRadius * std::acos(c) + 1.0);
    }
    case Metric::kExplicit:
      break;
  }
  return 0.0;
}

}  // namespace castbench::tour
