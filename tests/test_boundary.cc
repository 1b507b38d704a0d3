// The boundary family: conformance over every registered method, the hand-worked disc with a
// hole, and the exact fast method against the paper's test point for point.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/boundary/boundary.h"
#include "algorithms/core/rng.h"
#include "algorithms/spatial/grid.h"
#include "benchmarks/holes_accuracy.h"
#include "tests/plate_sampler.h"

namespace castbench {
namespace {

using testing::SamplePlate;

Normals3 UpNormals(std::size_t n) { return Normals3(n, Vec3::UnitZ()); }

class BoundaryConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(BoundaryConformance, DegenerateInputReportedCleanly) {
  const auto& d = boundary::Detectors().Get(GetParam());
  EXPECT_EQ(d.Detect({}, {}, boundary::Options{}).summary.termination, Termination::kDegenerate);
  Points3 nan_pts = {Vec3(0, 0, 0), Vec3(std::nan(""), 0, 0), Vec3(1, 0, 0)};
  EXPECT_EQ(d.Detect(nan_pts, UpNormals(3), boundary::Options{}).summary.termination,
            Termination::kInvalidInput);
  EXPECT_EQ(d.Detect(nan_pts, UpNormals(2), boundary::Options{}).summary.termination,
            Termination::kInvalidInput);
  // Collinear points: no tangent plane (zero normals) -> nothing marked, no crash.
  Points3 line;
  for (int i = 0; i < 50; ++i) line.emplace_back(0.1 * i, 0.05 * i, 0);
  const Normals3 N = boundary::EstimateTangentNormals(line, 0.3);
  for (const auto& n : N) EXPECT_EQ(n.squaredNorm(), 0.0);
  const auto r = d.Detect(line, N, boundary::Options{});
  ASSERT_TRUE(IsUsable(r.summary.termination));
  EXPECT_EQ(r.summary.boundary, 0u);
}

// A 12 x 12 mm square grid at 0.1 mm with a hole of radius 2 mm. Worked by hand for the
// empty-circle test with alpha = 1 mm: (a) nothing deeper than 2 spacings inside the material
// is a boundary point; (b) on the straight outer border every point at least alpha from a
// corner is one (the disc outside touches each point of a straight row); (c) around the hole
// two consecutive marked points share an empty disc, so they are at most 2 alpha apart: the
// largest angular gap is at most 2 asin(alpha / R) = 60 degrees.
TEST_P(BoundaryConformance, DiscWithAHole) {
  const double h = 0.1, L = 6, R = 2;
  const auto s = SamplePlate(L, h, R, 0.0, 0.0, 0, 9, 2.0 * h);
  const auto& d = boundary::Detectors().Get(GetParam());
  const auto r = d.Detect(s.points, UpNormals(s.points.size()), boundary::Options{});
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  std::vector<double> angles;
  std::size_t deep = 0, border = 0, border_marked = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Vec3& p = s.points[i];
    if (std::abs(std::abs(p.x()) - L) < 1e-9 && std::abs(p.y()) < L - 1) {
      ++border;
      border_marked += r.boundary[i];
    }
    if (!r.boundary[i]) continue;
    if (!s.near_edge[i]) ++deep;
    if (p.head<2>().norm() < R + 2 * h) angles.push_back(std::atan2(p.y(), p.x()));
  }
  EXPECT_EQ(deep, 0u) << GetParam();
  EXPECT_EQ(border_marked, border) << GetParam();
  ASSERT_GE(angles.size(), 6u) << GetParam();
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * M_PI - angles.back();
  for (std::size_t k = 1; k < angles.size(); ++k) gap = std::max(gap, angles[k] - angles[k - 1]);
  EXPECT_LE(gap, 2 * std::asin(1.0 / R) + 1e-9) << GetParam();
}

TEST_P(BoundaryConformance, DeterministicAcrossThreadCounts) {
  const auto s = SamplePlate(5, 0.15, 1.5, 0.01, 0.5, 0, 2);
  const Normals3 N = boundary::EstimateTangentNormals(s.points, 0.45, 1);
  EXPECT_EQ(N, boundary::EstimateTangentNormals(s.points, 0.45, 3));
  const auto& d = boundary::Detectors().Get(GetParam());
  boundary::Options o1, o3;
  o1.threads = 1;
  o3.threads = 3;
  EXPECT_EQ(d.Detect(s.points, N, o1).boundary, d.Detect(s.points, N, o3).boundary);
}

INSTANTIATE_TEST_SUITE_P(AllDetectors, BoundaryConformance,
                         ::testing::ValuesIn(boundary::Detectors().Names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

void ExpectSweepEqualsPaper(const Points3& P, const Normals3& N, const std::string& what,
                            bool surface = true) {
  const auto a = boundary::Detectors().Get("paper_rolling_circle").Detect(P, N, {});
  const auto b = boundary::Detectors().Get("sweep_rolling_circle").Detect(P, N, {});
  ASSERT_EQ(a.boundary.size(), b.boundary.size());
  std::size_t diff = 0;
  for (std::size_t i = 0; i < a.boundary.size(); ++i) diff += a.boundary[i] != b.boundary[i];
  EXPECT_EQ(diff, 0u) << what << ": " << a.summary.boundary << " vs " << b.summary.boundary;
  if (surface) {
    EXPECT_GT(a.summary.boundary, 0u);
  }
  if (surface) {
    EXPECT_LT(b.summary.tested, P.size() / 2) << "prefilter should settle most points";
  }
}

TEST(SweepRollingCircle, EqualsPaperOnJitteredPlates) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto s = SamplePlate(5, 0.12, 1.5 + 0.3 * static_cast<double>(seed), 0.02, 0.8, 0, seed);
    ExpectSweepEqualsPaper(s.points, boundary::EstimateTangentNormals(s.points, 0.36),
                           "plate " + std::to_string(seed));
  }
}

// Points scattered sparsely in a volume with random normals: points of the cells near p lie
// beyond 2 alpha in 3D yet project close to p, so Q's membership test matters.
TEST(SweepRollingCircle, EqualsPaperOnRandomVolumesWithRandomNormals) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    Points3 P;
    Normals3 N;
    for (int i = 0; i < 250; ++i) {
      P.emplace_back(rng.Uniform(0, 5), rng.Uniform(0, 5), rng.Uniform(0, 3));
      N.push_back(Vec3(rng.Normal(), rng.Normal(), rng.Normal()).normalized());
    }
    ExpectSweepEqualsPaper(P, N, "volume " + std::to_string(seed), false);
  }
}

// 0.1 mm: 25 samples per alpha/2 cell, where the sweep's prefilter tries the thinned
// witnesses (one per alpha/4 cell) first; the marks must not change.
TEST(SweepRollingCircle, EqualsPaperOnGeneratedScans) {
  for (double spacing : {0.3, 0.2, 0.1}) {
    bench::PlateSpec spec;
    spec.spacing = spacing;
    spec.noise = 0.03;
    spec.outliers = 0.003;
    spec.holes = 1;
    spec.multipath = 100;  // many spurious clusters in the hole: tilted normals, sparse Q
    const double field = spacing < 0.15 ? 24 : 40;  // mm across: the paper test is quadratic
    spec.width = static_cast<int>(field / spacing);
    spec.height = static_cast<int>(0.8 * field / spacing);
    const auto scan = bench::GeneratePlate(spec);
    ASSERT_GT(scan.points.size(), 1000u);
    ExpectSweepEqualsPaper(scan.points, boundary::EstimateTangentNormals(scan.points, 3 * spacing),
                           "generated, spacing " + std::to_string(spacing));
  }
}

// The band contains the rolling circle's answer, equals it at zero clearance, and marks
// nothing deeper than the clearance allows.
TEST(SweepRollingBand, ContainsTheRollingCircle) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto s =
        SamplePlate(5, 0.12, 1.5 + 0.3 * static_cast<double>(seed), 0.02, 0.8, 0, seed, 3 * 0.12);
    const Normals3 N = boundary::EstimateTangentNormals(s.points, 0.36);
    const auto circle = boundary::Detectors().Get("sweep_rolling_circle").Detect(s.points, N, {});
    boundary::Options zero;
    zero.band_spacings = 0;
    const auto& band = boundary::Detectors().Get("sweep_rolling_band");
    EXPECT_EQ(band.Detect(s.points, N, zero).boundary, circle.boundary);
    const auto b = band.Detect(s.points, N, {});
    std::size_t extra = 0, deep = 0;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      if (circle.boundary[i]) {
        EXPECT_TRUE(b.boundary[i]) << i;
      }
      extra += b.boundary[i] && !circle.boundary[i];
      deep += b.boundary[i] && !s.near_edge[i];
    }
    EXPECT_GT(extra, 0u) << "the clearance should reach set-back rim samples";
    EXPECT_EQ(deep, 0u);
  }
}

// The automatic band follows the sampling's local gap across its rows: on a square lattice
// it is the global band_spacings x h; on a lattice whose rows lie three times farther apart
// than its columns (a steep view, a line scanner) it is band_spacings x the row gap, which
// reaches the set-back rim samples the column spacing's band leaves out (marked 2).
// Options::decide: the points decided get the marks of the full run (their neighbours all
// still block), the rest 0; a mask of the wrong size is invalid input.
TEST(SweepRollingBand, DecidesOnlyThePointsAskedFor) {
  const auto s = SamplePlate(5, 0.12, 1.8, 0.02, 0.8, 0, 5, 3 * 0.12);
  const Normals3 N = UpNormals(s.points.size());
  for (const char* method :
       {"paper_rolling_circle", "sweep_rolling_circle", "sweep_rolling_band"}) {
    const auto& d = boundary::Detectors().Get(method);
    boundary::Options o;
    const auto full = d.Detect(s.points, N, o);
    ASSERT_TRUE(IsUsable(full.summary.termination));
    std::vector<std::uint8_t> decide(s.points.size(), 0);
    for (std::size_t i = 0; i < decide.size(); ++i) decide[i] = s.points[i].x() > 0.3;
    o.decide = &decide;
    const auto part = d.Detect(s.points, N, o);
    ASSERT_TRUE(IsUsable(part.summary.termination));
    std::size_t marked = 0;
    for (std::size_t i = 0; i < decide.size(); ++i) {
      EXPECT_EQ(part.boundary[i], decide[i] ? full.boundary[i] : 0) << method << " point " << i;
      marked += part.boundary[i] != 0;
    }
    EXPECT_GT(marked, 20u) << method;
    decide.pop_back();
    EXPECT_EQ(d.Detect(s.points, N, o).summary.termination, Termination::kInvalidInput);
  }
}

// Options::thin_grid changes the prefilter's work, not the marks: a dense jittered plate (about
// 28 samples per alpha/2 cell, so the sweeps thin) gives the same marks with a grid of its
// points whose cell lies between alpha / 8 and alpha / 4, with one of a cell outside that range
// and with one of other points (both ignored), as with none.
TEST(SweepRollingBand, GivenThinGridLeavesTheMarks) {
  const auto s = SamplePlate(4, 0.09, 1.6, 0.01, 0.8, 0, 21, 3 * 0.09);
  const Normals3 N = UpNormals(s.points.size());
  const Points3 copy = s.points;
  const spatial::Grid fine(s.points, 0.2), coarse(s.points, 0.4), other(copy, 0.2);
  for (const char* method : {"sweep_rolling_circle", "sweep_rolling_band"}) {
    const auto& d = boundary::Detectors().Get(method);
    boundary::Options o;
    const auto none = d.Detect(s.points, N, o);
    ASSERT_TRUE(IsUsable(none.summary.termination));
    std::size_t marked = 0;
    for (auto b : none.boundary) marked += b != 0;
    EXPECT_GT(marked, 50u) << method;
    for (const spatial::Grid* g : {&fine, &coarse, &other}) {
      o.thin_grid = g;
      const auto with = d.Detect(s.points, N, o);
      ASSERT_TRUE(IsUsable(with.summary.termination));
      EXPECT_EQ(with.boundary, none.boundary) << method << " cell " << g->cell();
    }
  }
}

TEST(SweepRollingBand, BandFollowsTheLocalGap) {
  const auto& band = boundary::Detectors().Get("sweep_rolling_band");
  auto fixed = [&](const Points3& P, double b) {
    boundary::Options o;
    o.band = b;
    return band.Detect(P, UpNormals(P.size()), o).boundary;
  };
  const auto square = SamplePlate(5, 0.15, 2.0, 0, 0, 0, 1);
  EXPECT_EQ(band.Detect(square.points, UpNormals(square.points.size()), {}).boundary,
            fixed(square.points, 0.75 * 0.15));
  Points3 rows;
  for (int i = -33; i <= 33; ++i)
    for (int j = -11; j <= 11; ++j) {
      const Vec3 p(0.15 * i, 0.45 * j, 5.0);
      if (std::hypot(p.x(), p.y()) >= 2.0) rows.push_back(p);
    }
  // Marks 1 where the global band (0.75 x the column spacing, the cloud's h) reaches, 2 where
  // only the local band does; together, the marks of the row gap's band.
  const auto local = band.Detect(rows, UpNormals(rows.size()), {}).boundary;
  const auto wide = fixed(rows, 0.75 * 0.45);
  const auto narrow = fixed(rows, 0.75 * 0.15);
  std::size_t more = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(local[i] != 0, wide[i] != 0) << i;
    EXPECT_EQ(local[i] == 1, narrow[i] != 0) << i;
    more += local[i] == 2;
  }
  EXPECT_GT(more, 0u);
}

// The band's clearance follows the local spacing: a plate sampled at 0.15 mm with a hole has
// the same marks whether or not the cloud also holds a larger plate sampled at 0.3 mm, which
// holds most of the points and so sets the cloud's spacing (a curved body's sides seen at a
// slant, beside a face seen head-on). With the cloud's spacing for the clearance, the dense
// plate's rim would be marked deeper in its own spacings than on the dense plate alone.
TEST(SweepRollingBand, ClearanceFollowsTheLocalSpacing) {
  const auto& band = boundary::Detectors().Get("sweep_rolling_band");
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const auto dense = SamplePlate(5, 0.15, 2.0, 0.01, 0.3, 0, seed);
    const auto sparse = SamplePlate(12, 0.3, 0, 0.01, 0.3, 0, seed + 10);
    Points3 both = dense.points;
    for (const auto& p : sparse.points) both.push_back(p + Vec3(100, 0, 0));
    ASSERT_GT(sparse.points.size(), dense.points.size());
    // The cloud's spacing is the sparse plate's.
    ASSERT_GT(spatial::EstimateSpacing(both), 1.5 * spatial::EstimateSpacing(dense.points));
    const auto alone = band.Detect(dense.points, UpNormals(dense.points.size()), {});
    const auto mixed = band.Detect(both, UpNormals(both.size()), {});
    // The clearance of the cloud's spacing, as the band had before it followed the local one.
    boundary::Options global;
    global.band = 0.75 * spatial::EstimateSpacing(both);
    const auto wide = band.Detect(both, UpNormals(both.size()), global);
    std::size_t marked = 0, differ = 0, marked_wide = 0;

    for (std::size_t i = 0; i < dense.points.size(); ++i) {
      marked += alone.boundary[i] != 0;
      differ += (mixed.boundary[i] != 0) != (alone.boundary[i] != 0);
      marked_wide += wide.boundary[i] != 0;
    }
    EXPECT_GT(marked, 50u);
    // The local spacing is a median over the cells about a point, and the cells lie where the
    // cloud's extent puts them: a few marks may flip, no more.
    EXPECT_LE(differ, marked / 100) << "seed " << seed;
    EXPECT_GT(marked_wide, marked + marked / 10) << "seed " << seed;
  }
}

// Against a brute force: for each point, 3600 centre directions at distance alpha and at
// alpha + band, each tested against every point. Sampled directions can only miss a gap, so
// brute-force marks must be a subset of the sweep's; gaps narrower than the sampling are rare.
TEST(SweepRollingBand, AgreesWithSampledBruteForce) {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const auto s = SamplePlate(2.5, 0.15, 1.2, 0.0, 0.9, 0, seed);
    const Normals3 N = UpNormals(s.points.size());
    boundary::Options o;
    o.band = 0.08;
    const auto b = boundary::Detectors().Get("sweep_rolling_band").Detect(s.points, N, o);
    ASSERT_TRUE(IsUsable(b.summary.termination));
    std::size_t brute_marked = 0, missing = 0, only_sweep = 0;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const Vec2 p = s.points[i].head<2>();
      std::vector<Vec2> near;  // only these can reach a centre within alpha + band of p
      for (std::size_t j = 0; j < s.points.size(); ++j)
        if (j != i && (s.points[j].head<2>() - p).norm() <= 2 * o.alpha + o.band)
          near.push_back(s.points[j].head<2>());
      bool marked = false;
      for (double rho : {o.alpha, o.alpha + o.band}) {
        for (int t = 0; t < 3600 && !marked; ++t) {
          const double th = 2 * M_PI * t / 3600;
          const Vec2 c = p + rho * Vec2(std::cos(th), std::sin(th));
          bool empty = true;
          for (std::size_t j = 0; j < near.size() && empty; ++j)
            if ((near[j] - c).norm() <= o.alpha) empty = false;
          marked = empty;
        }
      }
      brute_marked += marked;
      missing += marked && !b.boundary[i];
      only_sweep += !marked && b.boundary[i];
    }
    EXPECT_EQ(missing, 0u) << "seed " << seed;
    EXPECT_GT(brute_marked, 50u);
    EXPECT_LE(only_sweep, brute_marked / 100 + 1) << "seed " << seed;
  }
}

}  // namespace
}  // namespace castbench
