// Conformance of every registered circle method, 2D and 3D (TEST_P over
// circle::Fitters().Names()), the Gander-Golub-Strebel example, RANSAC under outliers, the
// KCR bound, and the statistics: geometric and hyper fits reach the bound on noisy full
// circles, Kasa is biased on short arcs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "algorithms/circle/fit3d.h"
#include "algorithms/circle/fitter.h"
#include "algorithms/circle/kcr.h"
#include "algorithms/circle/ransac.h"
#include "algorithms/core/rng.h"

namespace castbench::circle {
namespace {

// n points on an arc of `arc` radians starting at angle `start`, evenly spaced or random,
// with isotropic Gaussian noise sigma.
Points2 ArcPoints(Rng& rng, const Circle2& c, int n, double arc, double start, double sigma,
                  bool random_angles = false) {
  Points2 pts;
  const bool full = arc >= 2 * M_PI - 1e-12;
  for (int i = 0; i < n; ++i) {
    const double t =
        random_angles ? rng.Uniform(0, arc) : arc * i / (full ? n : std::max(n - 1, 1));
    const double phi = start + t;
    pts.push_back(c.center + c.radius * Vec2(std::cos(phi), std::sin(phi)));
    if (sigma > 0) pts.back() += sigma * Vec2(rng.Normal(), rng.Normal());
  }
  return pts;
}

Vec3 RandomUnit(Rng& rng) {
  Vec3 v;
  do {
    v = Vec3(rng.Normal(), rng.Normal(), rng.Normal());
  } while (v.norm() < 1e-3);
  return v.normalized();
}

bool Finite(const Result& r) {
  return r.circle.center.allFinite() && std::isfinite(r.circle.radius) &&
         std::isfinite(r.summary.rms);
}

class CircleConformance : public ::testing::TestWithParam<std::string> {
 protected:
  const Fitter& fitter() const { return Fitters().Get(GetParam()); }
};

TEST_P(CircleConformance, ExactRecoveryOnNoiseFreePointsIncludingShortArcs) {
  Rng rng(DeriveSeed(1, "circle_exact"));
  for (double arc_deg : {360.0, 180.0, 90.0, 30.0, 10.0}) {
    for (int trial = 0; trial < 10; ++trial) {
      const Circle2 truth{Vec2(rng.Uniform(-100, 100), rng.Uniform(-100, 100)),
                          rng.Uniform(0.5, 50)};
      const int n = 3 + trial * 4;
      const Points2 pts = ArcPoints(rng, truth, n, arc_deg * M_PI / 180, rng.Uniform(0, 2 * M_PI),
                                    0.0, trial % 2 == 1);
      const Result r = fitter().Fit(pts, Options{});
      SCOPED_TRACE("arc " + std::to_string(arc_deg) + " n " + std::to_string(n));
      ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
      // Rounding in the input (~1e-16 * 100 mm) grows like 1/arc² on short arcs.
      const double arc = arc_deg * M_PI / 180;
      const double tol = 1e-12 * (100 + truth.radius) / std::min(1.0, arc * arc);
      EXPECT_LT((r.circle.center - truth.center).norm(), tol);
      EXPECT_NEAR(r.circle.radius, truth.radius, tol);
      EXPECT_LT(r.summary.rms, tol);
    }
  }
}

TEST_P(CircleConformance, InvariantUnderRigidMotionAndLargeOffsets) {
  Rng rng(DeriveSeed(2, "circle_motion"));
  for (double offset : {0.0, 1e3, 1e6}) {
    for (double arc_deg : {360.0, 120.0}) {
      const Circle2 truth{Vec2::Zero(), 5.0};
      const Points2 pts = ArcPoints(rng, truth, 60, arc_deg * M_PI / 180, 0.3, 0.02, true);
      const Result a = fitter().Fit(pts, Options{});
      ASSERT_TRUE(IsUsable(a.summary.termination)) << a.summary.message;
      const Eigen::Rotation2Dd rot(rng.Uniform(0, 2 * M_PI));
      const Vec2 shift = offset * Vec2(std::cos(1.1), std::sin(1.1));
      Points2 moved;
      for (const auto& p : pts) moved.push_back(rot * p + shift);
      const Result b = fitter().Fit(moved, Options{});
      ASSERT_TRUE(IsUsable(b.summary.termination)) << b.summary.message;
      // The moved coordinates carry rounding of ~1e-16 * offset, amplified by the fit.
      const double tol = 1e-10 + 1e-13 * offset;
      SCOPED_TRACE("offset " + std::to_string(offset) + " arc " + std::to_string(arc_deg));
      EXPECT_LT((b.circle.center - (rot * a.circle.center + shift)).norm(), tol);
      EXPECT_NEAR(b.circle.radius, a.circle.radius, tol);
      EXPECT_NEAR(b.summary.rms, a.summary.rms, tol);
    }
  }
}

TEST_P(CircleConformance, DegenerateInputIsReportedWithoutNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Points2 collinear, collinear_far, identical;
  for (int i = 0; i < 12; ++i) {
    collinear.emplace_back(i, 2.0 * i - 1);
    collinear_far.push_back(Vec2(1e6, -2e6) + i * Vec2(0.3, 0.7));
    identical.emplace_back(4, -2);
  }
  const std::vector<std::pair<std::string, Points2>> cases = {
      {"empty", {}},
      {"one", {Vec2(1, 2)}},
      {"two", {Vec2(1, 2), Vec2(4, 5)}},
      {"collinear3", {Vec2(0, 0), Vec2(1, 1), Vec2(3, 3)}},
      {"collinear", collinear},
      {"collinear_far", collinear_far},
      {"identical", identical},
      {"nan", {Vec2(0, 0), Vec2(1, 0), Vec2(0, nan), Vec2(1, 1)}},
      {"inf", {Vec2(0, 0), Vec2(1, 0), Vec2(inf, 1), Vec2(1, 1)}},
  };
  for (const auto& [name, pts] : cases) {
    const Result r = fitter().Fit(pts, Options{});
    EXPECT_FALSE(IsUsable(r.summary.termination)) << name;
    EXPECT_TRUE(r.summary.termination == Termination::kDegenerate ||
                r.summary.termination == Termination::kInvalidInput)
        << name << ": " << ToString(r.summary.termination) << " " << r.summary.message;
    EXPECT_FALSE(r.summary.message.empty()) << name;
    EXPECT_TRUE(Finite(r)) << name;
  }
  Options bad;
  bad.max_iterations = 0;
  EXPECT_EQ(fitter().Fit({Vec2(0, 1), Vec2(1, 0), Vec2(-1, 0)}, bad).summary.termination,
            Termination::kInvalidInput);
}

TEST_P(CircleConformance, Deterministic) {
  Rng rng(DeriveSeed(3, "circle_determinism"));
  Points2 pts = ArcPoints(rng, Circle2{Vec2(3, -4), 7}, 100, 2 * M_PI, 0, 0.03, true);
  for (int i = 0; i < 20; ++i) pts.emplace_back(rng.Uniform(-5, 10), rng.Uniform(-12, 4));
  Options o;
  o.seed = 11;
  const Result a = fitter().Fit(pts, o), b = fitter().Fit(pts, o);
  ASSERT_TRUE(IsUsable(a.summary.termination));
  EXPECT_EQ(a.circle.center, b.circle.center);
  EXPECT_EQ(a.circle.radius, b.circle.radius);
  EXPECT_EQ(a.summary.iterations, b.summary.iterations);
  EXPECT_EQ(a.summary.inliers, b.summary.inliers);
}

TEST_P(CircleConformance, ExactRecoveryIn3D) {
  Rng rng(DeriveSeed(4, "circle_3d"));
  for (double arc_deg : {360.0, 90.0, 30.0}) {
    for (int trial = 0; trial < 8; ++trial) {
      const Vec3 n = RandomUnit(rng), c = 100 * RandomUnit(rng);
      const double radius = rng.Uniform(1, 30);
      const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
      Points3 pts;
      const double arc = arc_deg * M_PI / 180;
      for (int i = 0; i < 5 + 3 * trial; ++i) {
        const double phi = rng.Uniform(0, arc);
        pts.push_back(c + radius * (std::cos(phi) * u + std::sin(phi) * v));
      }
      const Result3 r = Fit3D(GetParam(), pts, Options{});
      SCOPED_TRACE("arc " + std::to_string(arc_deg));
      ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
      const double tol = 1e-12 * (100 + radius) / std::min(1.0, arc * arc);
      EXPECT_LT((r.circle.center - c).norm(), tol);
      EXPECT_NEAR(r.circle.radius, radius, tol);
      EXPECT_NEAR(std::abs(r.circle.normal.dot(n)), 1.0, 1e-12);
      EXPECT_NEAR(r.circle.normal.norm(), 1.0, 1e-14);
      EXPECT_LT(r.summary.rms, tol);
    }
  }
}

TEST_P(CircleConformance, NoisyRingIn3DIsInvariantUnderRigidMotion) {
  Rng rng(DeriveSeed(6, "circle_3d_motion"));
  Points3 ring;
  for (int i = 0; i < 80; ++i) {
    const double phi = rng.Uniform(0, 2 * M_PI);
    ring.push_back(Vec3(5 * std::cos(phi), 5 * std::sin(phi), 0) +
                   0.02 * Vec3(rng.Normal(), rng.Normal(), rng.Normal()));
  }
  const Result3 a = Fit3D(GetParam(), ring, Options{});
  ASSERT_TRUE(IsUsable(a.summary.termination)) << a.summary.message;
  EXPECT_NEAR(std::abs(a.circle.normal.z()), 1.0, 1e-3);
  EXPECT_NEAR(a.circle.radius, 5.0, 0.02);
  for (double offset : {0.0, 1e3, 1e5}) {
    Isometry3 t = Isometry3::Identity();
    t.linear() = Eigen::AngleAxisd(rng.Uniform(0, 2 * M_PI), RandomUnit(rng)).toRotationMatrix();
    t.translation() = offset * RandomUnit(rng);
    Points3 moved;
    for (const auto& p : ring) moved.push_back(t * p);
    const Result3 b = Fit3D(GetParam(), moved, Options{});
    ASSERT_TRUE(IsUsable(b.summary.termination)) << b.summary.message;
    const double tol = 1e-10 + 1e-13 * offset;
    SCOPED_TRACE("offset " + std::to_string(offset));
    EXPECT_LT((b.circle.center - t * a.circle.center).norm(), tol);
    EXPECT_NEAR(b.circle.radius, a.circle.radius, tol);
    EXPECT_NEAR(std::abs(b.circle.normal.dot(t.linear() * a.circle.normal)), 1.0, 1e-12);
    EXPECT_NEAR(b.summary.rms, a.summary.rms, tol);
  }
}

TEST_P(CircleConformance, DegenerateInputIn3D) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::string, Points3>> cases = {
      {"two", {Vec3(1, 2, 3), Vec3(4, 5, 6)}},
      {"collinear", {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(5, 5, 5)}},
      {"identical", {Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1)}},
      {"nan", {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, nan)}},
  };
  for (const auto& [name, pts] : cases) {
    const Result3 r = Fit3D(GetParam(), pts, Options{});
    EXPECT_FALSE(IsUsable(r.summary.termination)) << name;
    EXPECT_FALSE(r.summary.message.empty()) << name;
    EXPECT_TRUE(r.circle.center.allFinite() && r.circle.normal.allFinite() &&
                std::isfinite(r.circle.radius))
        << name;
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, CircleConformance, ::testing::ValuesIn(Fitters().Names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// Gander, Golub & Strebel (1994), section 3, the geometric fit of their six points.
TEST(GanderGolubStrebel, GeometricFitReproducesThePublishedCircle) {
  const Points2 pts = {Vec2(1, 7), Vec2(2, 6), Vec2(5, 8), Vec2(7, 7), Vec2(9, 5), Vec2(3, 7)};
  const Result r = Fitters().Get("geometric").Fit(pts, Options{});
  ASSERT_EQ(r.summary.termination, Termination::kConverged) << r.summary.message;
  std::printf("GGS: centre (%.10f, %.10f) radius %.10f rms %.6g iterations %d\n",
              r.circle.center.x(), r.circle.center.y(), r.circle.radius, r.summary.rms,
              r.summary.iterations);
  EXPECT_NEAR(r.circle.center.x(), 4.7398, 5e-5);
  EXPECT_NEAR(r.circle.center.y(), 2.9835, 5e-5);
  EXPECT_NEAR(r.circle.radius, 4.7142, 5e-5);
  // A stationary point of the orthogonal distances: the gradient vanishes.
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (const auto& p : pts) {
    const Vec2 d = p - r.circle.center;
    const double res = d.norm() - r.circle.radius;
    g += res * Eigen::Vector3d(-d.x() / d.norm(), -d.y() / d.norm(), -1);
  }
  std::printf("GGS gradient norm %.3g\n", g.norm());
  EXPECT_LT(g.norm(), 1e-13);
}

TEST(GeometricCircle, IterationLimitIsReportedWithTheBestCircle) {
  const Points2 pts = {Vec2(1, 7), Vec2(2, 6), Vec2(5, 8), Vec2(7, 7), Vec2(9, 5), Vec2(3, 7)};
  Options o;
  o.max_iterations = 1;
  const Result r = Fitters().Get("geometric").Fit(pts, o);
  EXPECT_EQ(r.summary.termination, Termination::kMaxIterations);
  EXPECT_TRUE(Finite(r));
  EXPECT_GT(r.circle.radius, 0);
}

TEST(CircleRansac, IgnoresOutliers) {
  Rng rng(DeriveSeed(5, "circle_ransac_outliers"));
  const Circle2 truth{Vec2(12, -3), 4};
  Points2 pts = ArcPoints(rng, truth, 120, 2 * M_PI, 0, 0.01, true);
  for (int i = 0; i < 60; ++i) pts.emplace_back(rng.Uniform(5, 19), rng.Uniform(-10, 4));
  Options o;
  o.ransac_threshold = 0.05;
  const Result r = Fitters().Get("ransac").Fit(pts, o);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  EXPECT_LT((r.circle.center - truth.center).norm(), 5e-3);
  EXPECT_NEAR(r.circle.radius, truth.radius, 5e-3);
  EXPECT_GE(r.summary.inliers, 118);
  EXPECT_LE(r.summary.inliers, 130);
  const Result g = Fitters().Get("geometric").Fit(pts, o);
  EXPECT_GT((g.circle.center - truth.center).norm(), 0.05);
}

// A rim seen with a narrower bore's wall below it (a counterbore's step, a blind hole's
// cone seen at a tilt): the wall's samples, off the rim's plane, project inside the rim. A
// circle in space takes as inliers only samples within the threshold of its plane, so the
// wall's samples, though more, do not make the circle; projected with the rest, they do.
TEST(CircleRansac, In3DTakesOnlyItsPlanesInliers) {
  Rng rng(DeriveSeed(7, "circle_ransac_3d_wall"));
  Points3 pts;
  for (int i = 0; i < 60; ++i) {
    const double phi = rng.Uniform(0, 2 * M_PI);
    pts.push_back(Vec3(5 * std::cos(phi), 5 * std::sin(phi), 0.01 * rng.Normal()));
  }
  for (int i = 0; i < 200; ++i) {
    const double phi = rng.Uniform(0, 2 * M_PI);
    pts.push_back(Vec3(4 * std::cos(phi), 4 * std::sin(phi), rng.Uniform(-6, -2)));
  }
  Options o;
  o.ransac_threshold = 0.1;
  const Result3 r = Fit3D("ransac", pts, o);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  EXPECT_NEAR(r.circle.radius, 5.0, 0.01);
  EXPECT_LT(r.circle.center.norm(), 0.01);
  EXPECT_NEAR(std::abs(r.circle.normal.z()), 1.0, 1e-4);
  const Result3 all = Fit3D(Fitters().Get("ransac"), plane::Fitters().Get("ransac"), pts, o);
  ASSERT_TRUE(IsUsable(all.summary.termination)) << all.summary.message;
  EXPECT_NEAR(all.circle.radius, 4.0, 0.05) << "projected with the wall, the wall's circle wins";
}

TEST(CircleKcr, MatchesClosedFormForEvenlySpacedFullCircle) {
  // n evenly spaced points on a full circle: JᵀJ = diag(n/2, n/2, n), so the bound on the
  // centre is 2σ²/n per coordinate (4σ²/n in total) and σ²/n on the radius.
  Rng rng(1);
  const Circle2 c{Vec2(1, 2), 3};
  const Points2 pts = ArcPoints(rng, c, 40, 2 * M_PI, 0.2, 0.0);
  const KcrBound k = CircleKcr(pts, c, 0.1);
  ASSERT_TRUE(k.valid) << k.message;
  EXPECT_NEAR(k.center_mse, 4 * 0.01 / 40, 1e-15);
  EXPECT_NEAR(k.radius_variance, 0.01 / 40, 1e-15);
  EXPECT_FALSE(CircleKcr({Vec2(0, 0), Vec2(1, 0)}, c, 0.1).valid);
  EXPECT_FALSE(CircleKcr({Vec2(4, 2), Vec2(4, 2), Vec2(4, 2)}, c, 0.1).valid);
}

struct ErrorStats {
  double center_mse = 0, radius_mse = 0, radius_bias = 0, bound_center = 0, bound_radius = 0;
  int trials = 0, failures = 0;
  double center_ratio() const { return center_mse / bound_center; }
  double radius_ratio() const { return radius_mse / bound_radius; }
};

// Mean squared errors of each method over seeded trials, and the mean KCR bound.
std::map<std::string, ErrorStats> RunTrials(double arc, int n, double sigma, int trials,
                                            const std::string& stream) {
  std::map<std::string, ErrorStats> stats;
  const Circle2 truth{Vec2(20, -10), 5};
  std::printf("arc %.0f deg, r = %.0f mm, %d points, sigma = %.3f mm, %d trials:\n",
              arc * 180 / M_PI, truth.radius, n, sigma, trials);
  for (int t = 0; t < trials; ++t) {
    Rng rng(DeriveSeed(17, stream, static_cast<std::uint64_t>(t)));
    const Points2 clean = ArcPoints(rng, truth, n, arc, rng.Uniform(0, 2 * M_PI), 0.0, true);
    Points2 noisy = clean;
    for (auto& p : noisy) p += sigma * Vec2(rng.Normal(), rng.Normal());
    const KcrBound k = CircleKcr(clean, truth, sigma);
    for (const auto& name : Fitters().Names()) {
      Options o;
      o.ransac_threshold = 4 * sigma;
      o.seed = static_cast<std::uint64_t>(t);
      const Result r = Fitters().Get(name).Fit(noisy, o);
      ErrorStats& s = stats[name];
      if (!IsUsable(r.summary.termination)) {
        ++s.failures;
        continue;
      }
      s.center_mse += (r.circle.center - truth.center).squaredNorm();
      s.radius_mse += (r.circle.radius - truth.radius) * (r.circle.radius - truth.radius);
      s.radius_bias += r.circle.radius - truth.radius;
      s.bound_center += k.center_mse;
      s.bound_radius += k.radius_variance;
      ++s.trials;
    }
  }
  for (auto& [name, s] : stats) {
    s.center_mse /= s.trials;
    s.radius_mse /= s.trials;
    s.radius_bias /= s.trials;
    s.bound_center /= s.trials;
    s.bound_radius /= s.trials;
    std::printf(
        "  %-10s centre MSE / KCR %.3f  radius MSE / KCR %.3f  radius bias %+.2e mm"
        " (KCR sd %.2e)  failures %d\n",
        name.c_str(), s.center_ratio(), s.radius_ratio(), s.radius_bias, std::sqrt(s.bound_radius),
        s.failures);
  }
  return stats;
}

TEST(CircleStatistics, GeometricAndHyperReachTheKcrBoundOnFullCircles) {
  const auto stats = RunTrials(2 * M_PI, 40, 0.05, 500, "kcr_full");
  for (const std::string name : {"geometric", "hyper"}) {
    const ErrorStats& s = stats.at(name);
    EXPECT_EQ(s.failures, 0) << name;
    // 500 trials estimate an MSE to about ±5 % (centre) and ±6 % (radius); with 5000 trials
    // every ratio here came out at 1.00 ± 0.01.
    EXPECT_GT(s.center_ratio(), 0.85) << name;
    EXPECT_LT(s.center_ratio(), 1.3) << name;
    EXPECT_GT(s.radius_ratio(), 0.85) << name;
    EXPECT_LT(s.radius_ratio(), 1.3) << name;
  }
}

// The radius biases to O(σ²) on a full circle, uniform angles (Al-Sharadqah & Chernov 2009,
// section 7; Berman 1989 for the geometric fit): geometric σ²/(2r), Kasa and Taubin σ²/r,
// Pratt 2σ²/r, hyper 0. They tell the algebraic fits apart where their variances agree.
TEST(CircleStatistics, RadiusBiasesMatchTheSecondOrderTheory) {
  const double sigma = 0.1, r = 5;
  const int trials = 10000;
  const auto stats = RunTrials(2 * M_PI, 40, sigma, trials, "bias_full");
  const double s2r = sigma * sigma / r;
  const std::map<std::string, double> theory = {
      {"geometric", s2r / 2}, {"kasa", s2r}, {"taubin", s2r}, {"pratt", 2 * s2r}, {"hyper", 0}};
  for (const auto& [name, expected] : theory) {
    const ErrorStats& s = stats.at(name);
    const double resolution = std::sqrt(s.radius_mse / trials);  // sd of the mean error
    EXPECT_NEAR(s.radius_bias, expected, 4 * resolution) << name;
  }
}

TEST(CircleStatistics, KasaIsBiasedOnShortArcs) {
  const auto stats = RunTrials(M_PI / 3, 40, 0.05, 500, "kcr_arc60");
  const ErrorStats& kasa = stats.at("kasa");
  const ErrorStats& geo = stats.at("geometric");
  const ErrorStats& hyper = stats.at("hyper");
  // Kasa shrinks the radius; its bias is several times the bound's standard deviation
  // divided by sqrt(500), the resolution of the mean, and dominates its error.
  const double resolution = std::sqrt(kasa.bound_radius / 500);
  EXPECT_LT(kasa.radius_bias, -10 * resolution);
  EXPECT_LT(std::abs(hyper.radius_bias), 4 * resolution);
  EXPECT_GT(kasa.radius_mse, 1.5 * geo.radius_mse);
  EXPECT_GT(kasa.radius_mse, 1.5 * hyper.radius_mse);
}

}  // namespace
}  // namespace castbench::circle
