// Hole extraction: a generated plate (every hole found, errors within the targets),
// the hand-made plate, and degenerate input reported cleanly.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/holes/holes.h"
#include "benchmarks/holes_accuracy.h"
#include "tests/plate_sampler.h"

namespace castbench {
namespace {

using testing::SamplePlate;

TEST(Holes, HandMadePlateOneHole) {
  const auto s = SamplePlate(10, 0.1, 3, 0.005, 0.0, 0, 4);
  const auto r = holes::DetectHoles(s.points);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  ASSERT_EQ(r.holes.size(), 1u) << r.summary.message;
  EXPECT_LT(r.holes[0].center.head<2>().norm(), 0.02);
  EXPECT_NEAR(r.holes[0].center.z(), 5.0, 0.01);
  EXPECT_NEAR(r.holes[0].diameter, 6.0, 0.03);
  EXPECT_GT(std::abs(r.holes[0].axis.z()), 0.99999);
}

// A hole in a face sampled far more sparsely than the rest of the cloud (rows 0.55 mm apart
// and 30 % dropouts, as a steep view gives, beside a face at 0.15 mm that sets the cloud's
// spacing): the filter keeps the sparse face, the band closes its rim, and the material test
// compares the annulus with that face, not with the cloud's spacing.
TEST(Holes, HoleInAFaceSampledSparserThanTheCloud) {
  Points3 P;
  for (int i = 0; i <= 133; ++i)
    for (int j = 0; j <= 133; ++j) P.emplace_back(-10 + 0.15 * i, -10 + 0.15 * j, 0.0);
  Rng rng(17);
  for (int i = 0; i <= 100; ++i)
    for (int j = -18; j <= 18; ++j) {
      const Vec3 p(30 + 0.2 * i, 0.55 * j, 0.005 * rng.Normal());
      const bool dropped = rng.Uniform() < 0.3;
      if (!dropped && std::hypot(p.x() - 40, p.y()) >= 4) P.push_back(p);
    }
  const auto r = holes::DetectHoles(P);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  EXPECT_NEAR(r.summary.spacing, 0.15, 0.01);
  ASSERT_EQ(r.holes.size(), 1u) << r.summary.message;
  // Rim samples sit back from the edge by up to a row gap g = 0.55 mm, differently on each side
  // with the dropouts: the centre scatters by about g / sqrt(rows crossed, 2 x 8 / 0.55) = 0.1.
  EXPECT_LT((r.holes[0].center - Vec3(40, 0, 0)).norm(), 0.15);
  EXPECT_NEAR(r.holes[0].diameter, 8.0, 0.15);
  EXPECT_GT(std::abs(r.holes[0].axis.z()), 0.9999);
}

TEST(Holes, EmptyCloudIsDegenerate) {
  const auto r = holes::DetectHoles({});
  EXPECT_EQ(r.summary.termination, Termination::kDegenerate);
  EXPECT_EQ(r.summary.message, "empty cloud");
}

TEST(Holes, NanOnlyAndCollinearAreReported) {
  Points3 nan_pts(10, Vec3(std::nan(""), 0, 0));
  const auto a = holes::DetectHoles(nan_pts);
  EXPECT_FALSE(IsUsable(a.summary.termination));
  EXPECT_FALSE(a.summary.message.empty());
  Points3 line;
  for (int i = 0; i < 500; ++i) line.emplace_back(0.1 * i, 0.0, 0.0);
  const auto b = holes::DetectHoles(line);
  if (IsUsable(b.summary.termination)) {
    EXPECT_TRUE(b.holes.empty());
    EXPECT_FALSE(b.summary.message.empty());
  }
}

TEST(Holes, PlateWithoutHolesGivesAnEmptyResultWithItsReason) {
  const auto s = SamplePlate(8, 0.1, 0, 0.005, 0.3, 0, 4);
  const auto r = holes::DetectHoles(s.points);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  EXPECT_TRUE(r.holes.empty());
  EXPECT_NE(r.summary.message.find("no hole"), std::string::npos) << r.summary.message;
  EXPECT_GT(r.summary.boundary_points, 0u);  // the border, rejected as a hole
}

TEST(Holes, NanPointsAreDropped) {
  auto s = SamplePlate(10, 0.1, 3, 0.005, 0.0, 0, 4);
  s.points.insert(s.points.begin(), Vec3(std::nan(""), 1, 2));
  const auto r = holes::DetectHoles(s.points);
  ASSERT_EQ(r.holes.size(), 1u);
  EXPECT_EQ(r.keep[0], 0);
}

// The default pipeline on a generated plate: all nine holes, nothing else, within the issue's
// targets (mean centre and diameter error <= 0.02 mm, axis within 0.1 degrees).
void ExpectPlateTargets(const bench::PlateSpec& spec) {
  const auto scan = bench::GeneratePlate(spec);
  const auto r = holes::DetectHoles(scan.points);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  const auto e = bench::EvaluateHoles(scan, r);
  EXPECT_EQ(e.expected, 9);
  EXPECT_EQ(e.matched, 9);
  EXPECT_EQ(e.missed, 0);
  EXPECT_EQ(e.false_holes, 0);
  EXPECT_LE(e.center_err_mean, 0.02);
  EXPECT_LE(e.diam_err_mean, 0.02);
  EXPECT_LE(e.axis_deg_max, 0.1);
  for (const auto& m : e.matches) EXPECT_GT(m.kcr_center, 0);
}

// The target configuration: 0.2 mm spacing, 0.03 mm noise, 0.3 % outliers.
TEST(Holes, GeneratedPlateMeetsTargets) {
  ExpectPlateTargets(bench::SweepPlate(0.2, 0.03, 0.003, 5));
}

// Small holes (4 mm, alpha = 1 mm) at 0.2 mm spacing: the rolling circle touches about one
// rim sample in three, too few for a rim; the default (sweep_rolling_band) finds all nine,
// within the same targets. Seed 11 is not one the bias calibration used.
TEST(Holes, SmallHolesFoundByTheDefault) {
  bench::PlateSpec spec = bench::SweepPlate(0.2, 0.03, 0.003, 11);
  spec.hole_diameter = 4;
  ExpectPlateTargets(spec);
}

}  // namespace
}  // namespace castbench
