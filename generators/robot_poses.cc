#include "generators/robot_poses.h"

#include <cmath>

namespace castbench::generators {

Isometry3 LookAt(const Vec3& eye, const Vec3& target, const Vec3& down) {
  const Vec3 z = (target - eye).normalized();
  Vec3 y = down - down.dot(z) * z;
  if (y.norm() < 1e-9) y = z.unitOrthogonal();
  y.normalize();
  const Vec3 x = y.cross(z);
  Isometry3 T = Isometry3::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

Isometry3 DefaultHandEye() {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  Isometry3 T = Isometry3::Identity();
  T.linear() =
      (Eigen::AngleAxisd(90.0 * kDeg, Vec3::UnitZ()) *
       Eigen::AngleAxisd(-1.2 * kDeg, Vec3::UnitY()) * Eigen::AngleAxisd(0.8 * kDeg, Vec3::UnitX()))
          .toRotationMatrix();
  T.translation() = Vec3(32.5, -71.0, 98.4);
  return T;
}

Vec3 DefaultTcp() { return Vec3(4.0, 0.0, 180.0); }

RobotView ViewFromCamera(const Isometry3& T_base_camera, const Isometry3& T_flange_camera) {
  RobotView v;
  v.T_base_camera = T_base_camera;
  v.T_base_flange = T_base_camera * T_flange_camera.inverse();
  v.T_base_flange_reported = v.T_base_flange;
  return v;
}

namespace {
constexpr double kFieldWavelengthMm = 800.0;
}  // namespace

// A smooth random field R^3 -> R^3 with unit per-component RMS over random positions: each
// component sqrt(2/K) sum_k sin(w_k . p + phi_k), |w_k| = 2 pi / 800 mm, random directions.
class RobotErrorModel::Field {
 public:
  explicit Field(Rng& rng) {
    constexpr double kPi = 3.14159265358979323846;
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < kTerms; ++k) {
        Vec3 d(rng.Normal(), rng.Normal(), rng.Normal());
        if (d.norm() < 1e-9) d = Vec3::UnitX();
        w_[c][k] = d.normalized() * (2 * kPi / kFieldWavelengthMm);
        phi_[c][k] = rng.Uniform(0, 2 * kPi);
      }
    }
  }
  Vec3 operator()(const Vec3& p) const {
    Vec3 e = Vec3::Zero();
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < kTerms; ++k) e[c] += std::sin(w_[c][k].dot(p) + phi_[c][k]);
      e[c] *= std::sqrt(2.0 / kTerms);
    }
    return e;
  }

 private:
  static constexpr int kTerms = 4;
  Vec3 w_[3][kTerms];
  double phi_[3][kTerms];
};

RobotErrorModel::RobotErrorModel(const RobotAccuracy& accuracy, std::uint64_t seed)
    : accuracy_(accuracy) {
  Rng rng(seed);
  translation_ = std::make_unique<Field>(rng);
  rotation_ = std::make_unique<Field>(rng);
}
RobotErrorModel::~RobotErrorModel() = default;
RobotErrorModel::RobotErrorModel(RobotErrorModel&&) noexcept = default;
RobotErrorModel& RobotErrorModel::operator=(RobotErrorModel&&) noexcept = default;

Eigen::Matrix3d RotationExp(const Vec3& w) {
  const double a = w.norm();
  if (a == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

double RobotErrorModel::FieldCorrelation(double distance) {
  constexpr double kPi = 3.14159265358979323846;
  const double x = 2 * kPi / kFieldWavelengthMm * std::abs(distance);
  return x < 1e-6 ? 1.0 : std::sin(x) / x;
}

Isometry3 RobotErrorModel::Reported(const Isometry3& T_true, Rng& rng) const {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const Vec3 p = T_true.translation();
  const Vec3 e_t = accuracy_.accuracy_mm * (*translation_)(p) +
                   accuracy_.repeatability_mm * Vec3(rng.Normal(), rng.Normal(), rng.Normal());
  const Vec3 e_r =
      accuracy_.accuracy_deg * kDeg * (*rotation_)(p) +
      accuracy_.repeatability_deg * kDeg * Vec3(rng.Normal(), rng.Normal(), rng.Normal());
  Isometry3 T = Isometry3::Identity();
  T.linear() = RotationExp(e_r) * T_true.linear();
  T.translation() = p + e_t;
  return T;
}

}  // namespace castbench::generators
