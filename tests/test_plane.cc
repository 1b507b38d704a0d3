// Conformance of every registered plane method (TEST_P over plane::Fitters().Names()), the
// least-squares fit against every NIST plane reference pair, and RANSAC under outliers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "algorithms/core/rng.h"
#include "algorithms/plane/fitter.h"
#include "algorithms/plane/least_squares.h"
#include "datasets/point_file.h"
#include "tests/test_util.h"

namespace castbench::plane {
namespace {

using castbench::testing::DataDir;

Vec3 RandomUnit(Rng& rng) {
  Vec3 v;
  do {
    v = Vec3(rng.Normal(), rng.Normal(), rng.Normal());
  } while (v.norm() < 1e-3);
  return v.normalized();
}

Isometry3 RandomMotion(Rng& rng, double offset) {
  Isometry3 t = Isometry3::Identity();
  t.linear() = Eigen::AngleAxisd(rng.Uniform(0, 2 * M_PI), RandomUnit(rng)).toRotationMatrix();
  t.translation() = offset * RandomUnit(rng);
  return t;
}

// n points on the plane (point, normal) spread over a square of side `size`, with noise.
Points3 PlanePoints(Rng& rng, const Vec3& point, const Vec3& normal, int n, double size,
                    double sigma) {
  const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u);
  Points3 pts;
  for (int i = 0; i < n; ++i) {
    pts.push_back(point + rng.Uniform(-size, size) * u + rng.Uniform(-size, size) * v +
                  sigma * rng.Normal() * normal);
  }
  return pts;
}

// Angle between two planes' normals, sign free (radians).
double NormalAngle(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}

bool Finite(const Result& r) {
  return r.plane.point.allFinite() && r.plane.normal.allFinite() && std::isfinite(r.summary.rms);
}

class PlaneConformance : public ::testing::TestWithParam<std::string> {
 protected:
  const Fitter& fitter() const { return Fitters().Get(GetParam()); }
};

TEST_P(PlaneConformance, ExactRecoveryOnNoiseFreePoints) {
  Rng rng(DeriveSeed(1, "plane_exact"));
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 n = RandomUnit(rng), p = 100 * RandomUnit(rng);
    const double size = rng.Uniform(0.5, 200);
    const Points3 pts = PlanePoints(rng, p, n, 3 + trial * 5, size, 0.0);
    const Result r = fitter().Fit(pts, Options{});
    ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
    EXPECT_NEAR(r.plane.normal.norm(), 1.0, 1e-14);
    EXPECT_LT(NormalAngle(r.plane.normal, n), 1e-12);
    EXPECT_LT(std::abs(r.plane.SignedDistance(p)), 1e-11 * (100 + size));
    EXPECT_LT(r.summary.rms, 1e-11 * (100 + size));
    EXPECT_EQ(r.plane.normal, SignConvention(r.plane.normal));
  }
}

TEST_P(PlaneConformance, InvariantUnderRigidMotionAndLargeOffsets) {
  Rng rng(DeriveSeed(2, "plane_motion"));
  for (double offset : {0.0, 1e3, 1e6}) {
    const Vec3 n = RandomUnit(rng);
    const Points3 pts = PlanePoints(rng, Vec3::Zero(), n, 200, 50, 0.02);
    const Result a = fitter().Fit(pts, Options{});
    ASSERT_TRUE(IsUsable(a.summary.termination)) << a.summary.message;
    const Isometry3 t = RandomMotion(rng, offset);
    Points3 moved;
    for (const auto& p : pts) moved.push_back(t * p);
    const Result b = fitter().Fit(moved, Options{});
    ASSERT_TRUE(IsUsable(b.summary.termination)) << b.summary.message;
    // Rounding of the moved coordinates is ~1e-16 * offset; allow that, amplified by the
    // plane's lever arm (50 mm).
    const double tol = 1e-12 + 1e-14 * offset;
    EXPECT_LT(NormalAngle(t.linear() * a.plane.normal, b.plane.normal), tol) << offset;
    EXPECT_LT(std::abs(b.plane.SignedDistance(t * a.plane.point)), 50 * tol) << offset;
    EXPECT_NEAR(a.summary.rms, b.summary.rms, 50 * tol) << offset;
  }
}

TEST_P(PlaneConformance, DegenerateInputIsReportedWithoutNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Points3 collinear, collinear_far, identical;
  for (int i = 0; i < 10; ++i) {
    collinear.emplace_back(i, 2 * i, -3.0 * i);
    collinear_far.push_back(Vec3(1e6, -2e6, 5e5) + i * Vec3(0.3, 0.1, 0.7));
    identical.emplace_back(1, 2, 3);
  }
  const std::vector<std::pair<std::string, Points3>> cases = {
      {"empty", {}},
      {"one", {Vec3(1, 2, 3)}},
      {"two", {Vec3(1, 2, 3), Vec3(4, 5, 6)}},
      {"collinear", collinear},
      {"collinear_far", collinear_far},
      {"identical", identical},
      {"nan", {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, nan, 0), Vec3(1, 1, 0)}},
      {"inf", {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, inf), Vec3(1, 1, 0)}},
  };
  for (const auto& [name, pts] : cases) {
    const Result r = fitter().Fit(pts, Options{});
    EXPECT_FALSE(IsUsable(r.summary.termination)) << name;
    EXPECT_TRUE(r.summary.termination == Termination::kDegenerate ||
                r.summary.termination == Termination::kInvalidInput)
        << name << ": " << ToString(r.summary.termination);
    EXPECT_FALSE(r.summary.message.empty()) << name;
    EXPECT_TRUE(Finite(r)) << name;
  }
  Rng rng(1);
  const Points3 good = PlanePoints(rng, Vec3::Zero(), Vec3::UnitZ(), 10, 1, 0);
  Options bad;
  bad.ransac_threshold = -1;
  EXPECT_EQ(fitter().Fit(good, bad).summary.termination, Termination::kInvalidInput);
}

TEST_P(PlaneConformance, Deterministic) {
  Rng rng(DeriveSeed(3, "plane_determinism"));
  Points3 pts = PlanePoints(rng, Vec3(1, 2, 3), RandomUnit(rng), 300, 20, 0.05);
  for (int i = 0; i < 30; ++i) pts.push_back(20 * RandomUnit(rng));  // some outliers
  Options o;
  o.seed = 7;
  const Result a = fitter().Fit(pts, o), b = fitter().Fit(pts, o);
  ASSERT_TRUE(IsUsable(a.summary.termination));
  EXPECT_EQ(a.plane.point, b.plane.point);
  EXPECT_EQ(a.plane.normal, b.plane.normal);
  EXPECT_EQ(a.summary.rms, b.summary.rms);
  EXPECT_EQ(a.summary.iterations, b.summary.iterations);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, PlaneConformance, ::testing::ValuesIn(Fitters().Names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// plaN.fit: a point on the plane (3 lines), then the unit normal (3 lines).
Plane ReadNistPlaneFit(const std::string& path) {
  std::ifstream in(path);
  double v[6];
  for (double& x : v) {
    if (!(in >> x)) throw std::runtime_error(path + ": expected 6 numbers");
  }
  return Plane{Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5]).normalized()};
}

TEST(NistPlane, LeastSquaresAgreesWithEveryReferencePair) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DataDir()) / "nist" / "plane";
  int sets = 0;
  double worst_distance = 0, worst_angle = 0;
  std::string worst_distance_set, worst_angle_set;
  for (int k = 1; fs::exists(dir / ("pla" + std::to_string(k) + ".ds")); ++k) {
    const std::string name = "pla" + std::to_string(k);
    const auto pf = datasets::ReadPlainPointFile((dir / (name + ".ds")).string());
    const Plane ref = ReadNistPlaneFit((dir / (name + ".fit")).string());
    const Result r = Fitters().Get("least_squares").Fit(pf.points, Options{});
    ASSERT_TRUE(IsUsable(r.summary.termination)) << name << ": " << r.summary.message;
    const double angle = NormalAngle(r.plane.normal, ref.normal);
    const double distance = std::abs(r.plane.SignedDistance(ref.point));
    EXPECT_LT(angle, 1e-10) << name;
    EXPECT_LT(distance, 1e-9) << name;
    if (angle > worst_angle) worst_angle = angle, worst_angle_set = name;
    if (distance > worst_distance) worst_distance = distance, worst_distance_set = name;
    ++sets;
  }
  EXPECT_EQ(sets, 30);
  std::cout << "NIST planes: " << sets << " sets; worst normal angle " << worst_angle << " rad ("
            << worst_angle_set << "), worst reference-point distance " << worst_distance << " mm ("
            << worst_distance_set << ")\n";
  RecordProperty("worst_angle_rad", std::to_string(worst_angle));
  RecordProperty("worst_distance_mm", std::to_string(worst_distance));
}

TEST(PlaneRansac, IgnoresOutliers) {
  Rng rng(DeriveSeed(4, "plane_ransac_outliers"));
  const Vec3 n = RandomUnit(rng), p(10, -5, 30);
  Points3 pts = PlanePoints(rng, p, n, 400, 30, 0.01);
  for (int i = 0; i < 200; ++i) pts.push_back(p + 30 * RandomUnit(rng));  // 1/3 outliers
  Options o;
  o.ransac_threshold = 0.05;
  const Result r = Fitters().Get("ransac").Fit(pts, o);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  EXPECT_LT(NormalAngle(r.plane.normal, n), 2e-3);
  EXPECT_LT(std::abs(r.plane.SignedDistance(p)), 5e-3);
  EXPECT_GE(r.summary.inliers, 395);
  EXPECT_LT(r.summary.inliers, 420);
  const Result ls = Fitters().Get("least_squares").Fit(pts, o);
  EXPECT_GT(NormalAngle(ls.plane.normal, n), 10 * NormalAngle(r.plane.normal, n));
}

}  // namespace
}  // namespace castbench::plane
