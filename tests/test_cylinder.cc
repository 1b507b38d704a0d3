// The cylinder family: conformance over every registered fitter, NIST reference fits, the
// short-arc start, the target accuracy, and the normal estimator.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <set>
#include <thread>

#include "algorithms/core/rng.h"
#include "algorithms/cylinder/fitter.h"
#include "algorithms/cylinder/nlopt_minimum_zone.h"
#include "algorithms/normals/normals.h"
#include "benchmarks/cylinder_accuracy.h"
#include "datasets/point_file.h"
#include "tests/cylinder_sampler.h"
#include "tests/test_util.h"

namespace castbench::cylinder {
namespace {

using testing::SampleCylinder;
constexpr double kDeg = std::numbers::pi / 180;

// Accuracy classes fixed by how each method computes, not by its test outcome:
// double-precision optimisers reach the data's exact cylinder to rounding; PCL computes in
// float (about 7 significant digits on coordinates of ~100 mm).
struct Tol {
  double mm, rad;
};
Tol ExactTol(const std::string& method) {
  if (method == "pcl_ransac") return {2e-3, 2e-5};
  return {1e-7, 1e-9};
}

void ExpectSameCylinder(const Cylinder& truth, const Cylinder& fit, const Vec3& at, Tol tol,
                        const std::string& what) {
  EXPECT_LE(AxisAngle(truth.axis, fit.axis), tol.rad) << what;
  EXPECT_LE(DistanceToAxis(fit, truth.point + truth.axis.normalized() *
                                                  truth.axis.normalized().dot(at - truth.point)),
            tol.mm)
      << what;
  EXPECT_NEAR(fit.radius, truth.radius, tol.mm) << what;
}

bool AllFiniteCylinder(const Cylinder& c) {
  return c.point.allFinite() && c.axis.allFinite() && std::isfinite(c.radius);
}

class CylinderConformance : public ::testing::TestWithParam<std::string> {
 protected:
  const Fitter& fitter() const { return Fitters().Get(GetParam()); }
};

TEST_P(CylinderConformance, ExactRecoveryOnNoiseFreeArcs) {
  const Cylinder truth{Vec3(12, -7, 30), Vec3(0.2, -0.3, 1).normalized(), 48.5};
  for (double arc : {90.0, 180.0, 360.0}) {
    const auto s = SampleCylinder(truth, arc, 80, 3000, 0, 0, 11);
    const Result r = fitter().Fit(s.points, &s.normals, Options{});
    ASSERT_TRUE(IsUsable(r.summary.termination))
        << GetParam() << " arc " << arc << ": " << ToString(r.summary.termination) << " "
        << r.summary.message;
    ExpectSameCylinder(truth, r.cylinder, Centroid(s.points), ExactTol(GetParam()),
                       GetParam() + " arc " + std::to_string(arc));
  }
}

TEST_P(CylinderConformance, InvariantUnderRigidMotion) {
  const Cylinder truth{Vec3(0, 0, 0), Vec3(0, 0, 1), 60};
  const auto s = SampleCylinder(truth, 180, 100, 4000, 0.01, 0, 21);
  const Isometry3 T = Isometry3(Eigen::Translation3d(730, -560, 420) *
                                Eigen::AngleAxisd(1.1, Vec3(1, 2, -0.5).normalized()));
  Points3 moved;
  Normals3 moved_n;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    moved.push_back(T * s.points[i]);
    moved_n.push_back(T.linear() * s.normals[i]);
  }
  const Result a = fitter().Fit(s.points, &s.normals, Options{});
  const Result b = fitter().Fit(moved, &moved_n, Options{});
  ASSERT_TRUE(IsUsable(a.summary.termination)) << a.summary.message;
  ASSERT_TRUE(IsUsable(b.summary.termination)) << b.summary.message;
  Cylinder a_moved{T * a.cylinder.point, T.linear() * a.cylinder.axis, a.cylinder.radius};
  // The same data in another frame: the same answer up to the method's arithmetic. CGAL's
  // sampling is localised in an axis-aligned octree, so its random draws depend on the frame:
  // it is invariant only statistically. And it does not refit: its answer is one minimal
  // sample of two nearby points with normals, measured ~0.2 mm off at 0.01 mm noise.
  Tol tol = ExactTol(GetParam());
  if (GetParam() == "cgal_ransac") tol = {0.5, 0.01};
  ExpectSameCylinder(a_moved, b.cylinder, Centroid(moved), tol, GetParam());
}

TEST_P(CylinderConformance, DegenerateInputIsReported) {
  Points3 plane, line, few = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 1)}, with_nan;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) plane.emplace_back(i, j, 5);
  for (int i = 0; i < 100; ++i) line.emplace_back(i, 2 * i, -i);
  with_nan = SampleCylinder({Vec3::Zero(), Vec3::UnitZ(), 10}, 180, 20, 200, 0, 0, 3).points;
  Points3 noisy_plane, noisy_line;
  Rng rng(12);
  for (int i = 0; i < 3000; ++i) {
    noisy_plane.emplace_back(rng.Uniform(0, 100), rng.Uniform(0, 100), rng.Normal(0, 0.01));
    const double t = rng.Uniform(0, 100);
    if (i < 500)
      noisy_line.push_back(Vec3(t, 2 * t, 0) +
                           Vec3(rng.Normal(0, 0.01), rng.Normal(0, 0.01), rng.Normal(0, 0.01)));
  }
  with_nan[17].y() = std::nan("");
  const std::pair<const char*, const Points3*> cases[] = {
      {"plane", &plane},          {"line", &line},    {"three points", &few},
      {"nan", &with_nan},         {"empty", nullptr}, {"noisy plane", &noisy_plane},
      {"noisy line", &noisy_line}};
  for (const auto& [name, pts] : cases) {
    const Points3 empty;
    const Result r = fitter().Fit(pts ? *pts : empty, nullptr, Options{});
    EXPECT_FALSE(IsUsable(r.summary.termination)) << GetParam() << " " << name;
    EXPECT_TRUE(r.summary.termination == Termination::kDegenerate ||
                r.summary.termination == Termination::kInvalidInput)
        << GetParam() << " " << name << ": " << ToString(r.summary.termination);
    EXPECT_FALSE(r.summary.message.empty()) << GetParam() << " " << name;
    EXPECT_TRUE(AllFiniteCylinder(r.cylinder)) << GetParam() << " " << name;
  }
  Options bad;
  bad.tolerance = -1;
  const Result r = fitter().Fit(with_nan, nullptr, bad);
  EXPECT_EQ(r.summary.termination, Termination::kInvalidInput);
}

// A method that reports an inlier subset (the RANSAC methods) must report the rms of the
// points that lie on its cylinder: with a fifth of the points scattered millimetres
// off, inliers at 0.02 mm noise have an rms far below the inlier threshold, while a wrong
// subset (indices into a reordered range) mixes in outliers.
TEST_P(CylinderConformance, ReportedInliersLieOnTheCylinder) {
  const Cylinder truth{Vec3(2, -4, 9), Vec3(0.3, 0.1, 1).normalized(), 30};
  const auto s = SampleCylinder(truth, 180, 60, 4000, 0.02, 0.2, 41);
  const Options options;
  const Result r = fitter().Fit(s.points, &s.normals, options);
  const bool ransac = GetParam() == "cgal_ransac" || GetParam() == "pcl_ransac";
  if (ransac) {
    ASSERT_TRUE(IsUsable(r.summary.termination)) << GetParam() << ": " << r.summary.message;
  }
  // A minimax or plain least-squares fit may give up on this input; not what is tested here.
  if (!IsUsable(r.summary.termination)) return;
  if (r.summary.inliers >= static_cast<long long>(s.points.size())) return;  // no subset
  EXPECT_GE(r.summary.inliers, 0.6 * static_cast<double>(s.points.size())) << GetParam();
  EXPECT_LE(r.summary.rms, 0.5 * options.inlier_threshold) << GetParam();
}

TEST_P(CylinderConformance, Deterministic) {
  const Cylinder truth{Vec3(5, 5, 5), Vec3(1, 1, 0).normalized(), 25};
  const auto s = SampleCylinder(truth, 120, 60, 3000, 0.02, 0.02, 5);
  const Result a = fitter().Fit(s.points, nullptr, Options{});
  const Result b = fitter().Fit(s.points, nullptr, Options{});
  ASSERT_EQ(a.summary.termination, b.summary.termination);
  EXPECT_EQ(a.cylinder.point, b.cylinder.point);
  EXPECT_EQ(a.cylinder.axis, b.cylinder.axis);
  EXPECT_EQ(a.cylinder.radius, b.cylinder.radius);
  EXPECT_EQ(a.summary.rms, b.summary.rms);
}

TEST_P(CylinderConformance, ThreadSafe) {
  const Cylinder truth{Vec3(-3, 8, 1), Vec3(0.4, 1, 0.2).normalized(), 33};
  const auto s = SampleCylinder(truth, 150, 50, 2000, 0.02, 0.01, 31);
  const Result serial = fitter().Fit(s.points, nullptr, Options{});
  Result results[2];
  std::thread a([&] { results[0] = fitter().Fit(s.points, nullptr, Options{}); });
  std::thread b([&] { results[1] = fitter().Fit(s.points, nullptr, Options{}); });
  a.join();
  b.join();
  for (const Result& r : results) {
    EXPECT_EQ(r.summary.termination, serial.summary.termination);
    EXPECT_EQ(r.cylinder.axis, serial.cylinder.axis);
    EXPECT_EQ(r.cylinder.radius, serial.cylinder.radius);
  }
}

INSTANTIATE_TEST_SUITE_P(AllFitters, CylinderConformance, ::testing::ValuesIn(Fitters().Names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(CylinderRegistry, DefaultIsRegistered) {
  EXPECT_TRUE(Fitters().Contains(kDefaultMethod));
  EXPECT_EQ(Fitters().Names().front(), kDefaultMethod);
}

// NIST reference pairs: axis point (3 lines), direction (3 lines), diameter.
struct NistFit {
  Cylinder c;
};
NistFit ReadFit(const std::string& path) {
  std::ifstream in(path);
  double v[7];
  for (double& x : v) in >> x;
  EXPECT_TRUE(in.good() || in.eof()) << path;
  return {Cylinder{Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5]).normalized(), v[6] / 2}};
}

class CylinderNist : public ::testing::TestWithParam<std::string> {};

TEST_P(CylinderNist, AgreesWithEveryReferenceFit) {
  const std::string dir = testing::DataDir() + "/nist/cylinder/";
  double worst_angle = 0, worst_dist = 0, worst_diam = 0;
  for (int k = 1; k <= 20; ++k) {
    const std::string stem = dir + "cyl" + std::to_string(k);
    const auto pts = datasets::ReadPlainPointFile(stem + ".ds").points;
    const NistFit ref = ReadFit(stem + ".fit");
    const Result r = Fitters().Get(GetParam()).Fit(pts, nullptr, Options{});
    ASSERT_TRUE(IsUsable(r.summary.termination))
        << GetParam() << " cyl" << k << ": " << r.summary.message;
    const Vec3 at = Centroid(pts);
    EXPECT_LE(AxisAngle(ref.c.axis, r.cylinder.axis), 1e-7) << GetParam() << " cyl" << k;
    EXPECT_LE(DistanceToAxis(r.cylinder, Canonical(ref.c, at).point), 1e-6)
        << GetParam() << " cyl" << k;
    EXPECT_NEAR(2 * r.cylinder.radius, 2 * ref.c.radius, 1e-6) << GetParam() << " cyl" << k;
    worst_angle = std::max(worst_angle, AxisAngle(ref.c.axis, r.cylinder.axis));
    worst_dist = std::max(worst_dist, DistanceToAxis(r.cylinder, Canonical(ref.c, at).point));
    worst_diam = std::max(worst_diam, std::fabs(2 * r.cylinder.radius - 2 * ref.c.radius));
  }
  std::cout << "NIST cylinders, " << GetParam() << ": worst angle " << worst_angle
            << " rad, axis distance " << worst_dist << " mm, diameter " << worst_diam << " mm\n";
}

INSTANTIATE_TEST_SUITE_P(LeastSquaresFitters, CylinderNist,
                         ::testing::Values("least_squares", "ceres_lm", "robust_least_squares"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// Points only, noisy short arcs: the robust start must find the axis where the principal
// components of the normals do not.
TEST(CylinderShortArcs, PointsOnlyStartStaysRight) {
  for (const char* m : {"robust_least_squares", "least_squares", "ceres_lm"}) {
    for (double arc : {30.0, 60.0, 90.0}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Cylinder truth{Vec3(-40, 30, 400), Vec3(0.06, -0.16, -0.98).normalized(), 156.734};
        const auto s = SampleCylinder(truth, arc, 60, 5000, 0.03, 0, 100 + seed);
        const Result r = Fitters().Get(m).Fit(s.points, nullptr, Options{});
        ASSERT_TRUE(IsUsable(r.summary.termination)) << m << " " << r.summary.message;
        EXPECT_LE(AxisAngle(truth.axis, r.cylinder.axis), 0.5 * kDeg) << m << " arc " << arc;
        EXPECT_NEAR(r.cylinder.radius, truth.radius, 1.0) << m << " arc " << arc;
      }
    }
  }
}

// The target for the default: 60 degree arc, r 156.734, 0.03 mm noise, 2 % outliers,
// 100,000 points: axis within 0.005 degrees and radius within 0.005 mm.
TEST(CylinderTarget, DefaultMeetsTheAccuracyTarget) {
  const Cylinder truth{Vec3(-47.6108, 28.2363, 434.6591),
                       Vec3(59.6430, -158.7892, -985.2741).normalized(), 156.734};
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const auto s = SampleCylinder(truth, 60, 100, 100000, 0.03, 0.02, seed);
    const Result r = Fitters().Get(kDefaultMethod).Fit(s.points, nullptr, Options{});
    ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
    EXPECT_LE(AxisAngle(truth.axis, r.cylinder.axis) / kDeg, 0.005);
    EXPECT_NEAR(r.cylinder.radius, truth.radius, 0.005);
  }
}

// The Cramer-Rao bound as an oracle: least squares is asymptotically efficient for Gaussian
// noise, so over many instances its RMS error / CRB ratio is about 1 (not far below: the bound
// holds; not far above: the fit is efficient). 40 instances: the ratio's sampling spread is
// ~ 1/sqrt(2 * 40 * dof) ~ 10 %.
TEST(CylinderCramerRao, LeastSquaresReachesTheBound) {
  double sa = 0, sd = 0, sr = 0;
  const int kInstances = 40;
  for (int i = 0; i < kInstances; ++i) {
    bench::CylinderScanSpec spec;
    spec.truth = {Vec3(100, -200, 300), Vec3(0.3, 0.5, -1).normalized(), 80};
    spec.arc_deg = 90;
    spec.length = 60;
    spec.points = 2000;
    spec.sigma = 0.05;
    const auto scan = bench::SampleCylinderScan(spec, DeriveSeed(9, "crb_oracle", i));
    const auto crb = bench::CylinderCramerRao(scan.truth, scan.surface, spec.sigma);
    const Result r = Fitters().Get("least_squares").Fit(scan.points, nullptr, Options{});
    ASSERT_TRUE(IsUsable(r.summary.termination));
    const auto e = bench::CompareCylinders(scan.truth, r.cylinder, scan.surface);
    sa += std::pow(e.angle_deg / crb.angle_deg, 2);
    sd += std::pow(e.axis_dist_mm / crb.axis_dist_mm, 2);
    sr += std::pow(e.radius_err_mm / crb.radius_mm, 2);
  }
  std::cout << "least_squares RMS error / CRB over " << kInstances << " instances: angle "
            << std::sqrt(sa / kInstances) << ", axis distance " << std::sqrt(sd / kInstances)
            << ", radius " << std::sqrt(sr / kInstances) << "\n";
  for (double s : {sa, sd, sr}) {
    const double ratio = std::sqrt(s / kInstances);
    EXPECT_GT(ratio, 0.7);
    EXPECT_LT(ratio, 1.3);
  }
}

// Minimum zone against a known answer: points between two coaxial cylinders r - t and r + t,
// with some exactly on both walls, have the zone width 2t about the true axis; and on noisy
// data the zone is never wider than the least-squares cylinder's.
TEST(CylinderMinimumZone, RecoversAKnownZoneAndBeatsLeastSquares) {
  const Cylinder truth{Vec3(10, 20, 30), Vec3(1, -2, 0.5).normalized(), 70};
  const double t = 0.05;
  Rng rng(77);
  Points3 P;
  const Vec3 a = truth.axis;
  const Vec3 e1 = a.cross(Vec3::UnitX()).normalized(), e2 = a.cross(e1);
  for (int i = 0; i < 3000; ++i) {
    const double phi = rng.Uniform(0, 2 * std::numbers::pi), z = rng.Uniform(-40, 40);
    const double off = i % 10 == 0 ? (i % 20 == 0 ? t : -t) : rng.Uniform(-t, t);
    P.push_back(truth.point + z * a +
                (truth.radius + off) * (std::cos(phi) * e1 + std::sin(phi) * e2));
  }
  const Result mz = Fitters().Get("nlopt_minimum_zone").Fit(P, nullptr, Options{});
  ASSERT_EQ(mz.summary.termination, Termination::kConverged) << mz.summary.message;
  EXPECT_NEAR(ZoneWidth(mz.cylinder, P), 2 * t, 1e-9);
  EXPECT_LE(AxisAngle(mz.cylinder.axis, truth.axis), 1e-8);
  EXPECT_LE(DistanceToAxis(mz.cylinder, truth.point), 1e-7);
  EXPECT_NEAR(mz.cylinder.radius, truth.radius, 1e-9);
  const auto s = SampleCylinder(truth, 120, 60, 3000, 0.02, 0, 8);
  const Result ls = Fitters().Get("least_squares").Fit(s.points, nullptr, Options{});
  const Result mz2 = Fitters().Get("nlopt_minimum_zone").Fit(s.points, nullptr, Options{});
  ASSERT_TRUE(IsUsable(mz2.summary.termination));
  EXPECT_LT(ZoneWidth(mz2.cylinder, s.points), ZoneWidth(ls.cylinder, s.points));
}

TEST(Normals, PcaNormalsAreAccurateAndOutward) {
  const Cylinder truth{Vec3(3, 4, 5), Vec3(0.3, 0.1, 1).normalized(), 40};
  const auto s = SampleCylinder(truth, 270, 80, 8000, 0, 0, 9);
  const auto est = normals::EstimateNormals(s.points);
  ASSERT_EQ(est.normals.size(), s.points.size());
  std::vector<double> err;
  int inward = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    err.push_back(std::acos(std::min(1.0, std::fabs(est.normals[i].dot(s.normals[i])))));
    if (est.normals[i].dot(s.normals[i]) < 0) ++inward;
  }
  std::sort(err.begin(), err.end());
  // PCA over 16 neighbours (~3 mm here) on a curved patch: a lopsided neighbourhood (random
  // sampling; one-sided at the patch's edges) tilts the normal by up to ~ its radius / r.
  EXPECT_LT(err[err.size() / 2], 1 * kDeg);
  EXPECT_LT(err[err.size() * 9 / 10], 2 * kDeg);
  EXPECT_LT(err.back(), 6 * kDeg);
  EXPECT_EQ(inward, 0);
  normals::Options o;
  o.viewpoint = Vec3(0, 0, 0) + truth.point;  // on the axis: every normal points inward
  const auto in = normals::EstimateNormals(s.points, o);
  for (std::size_t i = 0; i < s.points.size(); ++i) ASSERT_LT(in.normals[i].dot(s.normals[i]), 0);
}

// cylinder::Bound against its closed forms: n points evenly over a whole cylinder of length L
// (angles and heights on a grid, centred) give the axis point 2 sigma^2 / n per direction
// across the axis, the tilt 24 sigma^2 / (n L^2) per direction (the heights' variance L^2 / 12
// less the grid's), the radius sigma^2 / n; fewer than five points or no noise: no bound.
TEST(CylinderBound, WholeCylinderClosedForms) {
  const Cylinder c{Vec3(10, -5, 3), Vec3(1, 2, 2).normalized(), 30};
  Vec3 e1 = c.axis.unitOrthogonal(), e2 = c.axis.cross(e1);
  Points3 P;
  const int na = 64, nt = 50;
  const double L = 100, sigma = 0.05;
  double t2 = 0;
  for (int i = 0; i < nt; ++i) {
    const double t = -L / 2 + L * (i + 0.5) / nt;
    t2 += t * t / nt;
    for (int k = 0; k < na; ++k) {
      const double phi = 2 * 3.14159265358979323846 * k / na;
      P.push_back(c.point + t * c.axis + c.radius * (std::cos(phi) * e1 + std::sin(phi) * e2));
    }
  }
  const double n = static_cast<double>(P.size());
  const FitBound b = Bound(c, P, sigma);
  EXPECT_NEAR((b.point - c.point).norm(), 0, 1e-9);
  EXPECT_NEAR(b.axis_point_sd_mm, std::sqrt(2 * 2 * sigma * sigma / n), 1e-9);
  EXPECT_NEAR(b.radius_sd_mm, sigma / std::sqrt(n), 1e-9);
  const double tilt = std::sqrt(2 * 2 * sigma * sigma / (n * t2));  // both directions
  EXPECT_NEAR(b.axis_sd_deg, tilt * 180 / 3.14159265358979323846, 1e-9);
  const Eigen::Matrix3d Cp = b.PointCovariance();
  EXPECT_NEAR(c.axis.dot(Cp * c.axis), 0, 1e-15);
  EXPECT_NEAR(Cp.trace(), b.axis_point_sd_mm * b.axis_point_sd_mm, 1e-15);
  EXPECT_EQ(Bound(c, Points3(P.begin(), P.begin() + 4), sigma).radius_sd_mm, 0);
  EXPECT_EQ(Bound(c, P, 0).axis_sd_deg, 0);
}

}  // namespace
}  // namespace castbench::cylinder
