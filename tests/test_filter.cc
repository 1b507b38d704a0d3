// The filter family: conformance over every registered method, then method-specific cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "algorithms/filter/filter.h"
#include "algorithms/spatial/grid.h"
#include "generators/scenes.h"
#include "tests/plate_sampler.h"

namespace castbench {
namespace {

using testing::SamplePlate;

class FilterConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(FilterConformance, EmptyIsDegenerateNotACrash) {
  const auto r = filter::Filters().Get(GetParam()).Apply({}, filter::Options{});
  EXPECT_EQ(r.summary.termination, Termination::kDegenerate);
}

TEST_P(FilterConformance, NanDroppedMaskSizedAndDeterministic) {
  auto s = SamplePlate(5, 0.2, 1.5, 0.01, 0.3, 20, 7);
  s.points.insert(s.points.begin() + 10, Vec3(std::nan(""), 0, 0));
  s.points.push_back(Vec3(0, std::numeric_limits<double>::infinity(), 0));
  const auto& f = filter::Filters().Get(GetParam());
  filter::Options o1, o2;
  o1.threads = 1;
  o2.threads = 3;
  const auto a = f.Apply(s.points, o1), b = f.Apply(s.points, o2);
  ASSERT_TRUE(IsUsable(a.summary.termination)) << a.summary.message;
  ASSERT_EQ(a.keep.size(), s.points.size());
  EXPECT_EQ(a.keep[10], 0);
  EXPECT_EQ(a.keep.back(), 0);
  EXPECT_EQ(a.keep, b.keep);
  EXPECT_EQ(a.summary.kept + a.summary.removed, s.points.size());
  EXPECT_GT(a.summary.kept, 0u);
}

TEST_P(FilterConformance, RigidMotionDoesNotChangeTheMask) {
  const auto s = SamplePlate(4, 0.2, 1.2, 0.01, 0.3, 15, 3);
  const Isometry3 T =
      Eigen::Translation3d(300, -1200, 650) * Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized());
  Points3 moved;
  for (const auto& p : s.points) moved.push_back(T * p);
  const auto& f = filter::Filters().Get(GetParam());
  filter::Options o;
  o.spacing = 0.2;  // the same spacing for both (the estimate is sampled)
  const auto a = f.Apply(s.points, o), b = f.Apply(moved, o);
  std::size_t diff = 0;
  for (std::size_t i = 0; i < a.keep.size(); ++i) diff += a.keep[i] != b.keep[i];
  // A voxel grid is not invariant by design (a tilted plane meets more voxels): only the
  // counting filters are checked, up to float ties.
  if (GetParam() != "voxel_grid") {
    EXPECT_LE(diff, 2u) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(AllFilters, FilterConformance,
                         ::testing::ValuesIn(filter::Filters().Names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(Filter, OutlierRemoversRemoveFarOutliersAndKeepThePlane) {
  const auto s = SamplePlate(6, 0.2, 2, 0.01, 0.3, 60, 11);
  for (const char* name : {"grid_radius", "pcl_radius", "pcl_statistical"}) {
    const auto r = filter::Filters().Get(name).Apply(s.points, filter::Options{});
    const auto m = filter::Evaluate(r.keep, s.surface, {});
    EXPECT_GE(m.outliers_removed, 0.95) << name;
    if (std::string(name) != "pcl_statistical") {
      EXPECT_GE(m.inliers_kept, 0.99) << name;
    }
  }
}

TEST(Filter, GridRadiusAgreesWithPclRadius) {
  const auto s = SamplePlate(6, 0.2, 2, 0.02, 0.5, 100, 5);
  const auto a = filter::Filters().Get("grid_radius").Apply(s.points, filter::Options{});
  const auto b = filter::Filters().Get("pcl_radius").Apply(s.points, filter::Options{});
  std::size_t diff = 0;
  for (std::size_t i = 0; i < a.keep.size(); ++i) diff += a.keep[i] != b.keep[i];
  EXPECT_LE(diff, a.keep.size() / 1000) << "float ties only";
}

// A face sampled more sparsely than the cloud's spacing says (its rows 0.6 mm apart, as a
// steep view spreads a lattice; the dense plate sets the spacing at 0.15 mm): the count within
// 3 spacings drops it; the second chance keeps it and still drops the outliers 2-5 mm off
// either face.
TEST(Filter, GridRadiusKeepsASparselySampledFace) {
  auto s = SamplePlate(6, 0.15, 2, 0.01, 0, 40, 3);
  Rng rng(9);
  std::size_t sparse = 0;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 20; ++j) {
      s.points.emplace_back(20 + 0.2 * i, 0.6 * j, 5.0 + 0.01 * rng.Normal());
      s.surface.push_back(1);
      ++sparse;
    }
  for (int k = 0; k < 20; ++k) {
    s.points.emplace_back(20 + rng.Uniform(0, 12), rng.Uniform(0, 12), 5.0 + rng.Uniform(2, 5));
    s.surface.push_back(-1);
  }
  auto kept_of = [&](const filter::Result& r, int label) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.points.size(); ++i) n += s.surface[i] == label && r.keep[i];
    return n;
  };
  const auto& grid_radius = filter::Filters().Get("grid_radius");
  filter::Options count_only;
  count_only.density_ratio = 0;
  const auto before = grid_radius.Apply(s.points, count_only);
  EXPECT_LT(kept_of(before, 1), sparse / 2) << "the count alone drops the sparse face";
  const auto r = grid_radius.Apply(s.points, filter::Options{});
  EXPECT_EQ(kept_of(r, 1), sparse);
  EXPECT_EQ(kept_of(r, -1), 0u);
  EXPECT_GE(static_cast<double>(kept_of(r, 0)), 0.99 * static_cast<double>(kept_of(before, 0)));
  EXPECT_GT(r.summary.rescued, 0u);
}

// Four overlapping views of the casting, spliced: the samples of different views interleave,
// so the median nearest-neighbour distance falls well below one view's spacing. grid_radius
// must still keep the part (its radius comes from the upper quartile, see grid_radius.cc).
TEST(Filter, GridRadiusKeepsSplicedOverlappingViews) {
  const auto* info = generators::FindScene("casting");
  const auto params = generators::ResolveParams(*info, {});
  const auto sp = generators::Splice(
      generators::GenerateScene(generators::BuildScene("casting", params, 3), 3));
  const auto r = filter::Filters().Get("grid_radius").Apply(sp.points, filter::Options{});
  std::size_t part = 0, kept = 0;
  for (std::size_t i = 0; i < sp.points.size(); ++i)
    if (sp.surface[i] >= 0) {
      ++part;
      kept += r.keep[i];
    }
  ASSERT_GT(part, 10000u);
  // With the median it kept about 75 %; 99.3 % now (the rest: sparse grazing-angle samples).
  EXPECT_GE(static_cast<double>(kept), 0.98 * static_cast<double>(part));
  // The median would have been too small here (what the test guards against).
  EXPECT_LT(spatial::EstimateSpacing(sp.points), 0.8 * r.summary.spacing);
}

TEST(Filter, PaperRadiusCountAsWritten) {
  const auto s = SamplePlate(6, 0.2, 2, 0.0, 0.0, 30, 5);
  const auto r = filter::Filters().Get("paper_radius_count").Apply(s.points, filter::Options{});
  ASSERT_TRUE(IsUsable(r.summary.termination));
  // Pooled 50-NN distances on a square grid of 0.2 mm: sigma_d about 0.94 h, R = 5 sigma_d.
  EXPECT_NEAR(r.summary.sigma_d, 0.94 * 0.2, 0.03);
  EXPECT_DOUBLE_EQ(r.summary.radius, 5 * r.summary.sigma_d);
  const auto m = filter::Evaluate(r.keep, s.surface, {});
  EXPECT_EQ(m.outliers_removed, 1.0);
  // Interior kept; points on the border removed (fewer than 50 in the half disc).
  std::size_t centre_kept = 0, centre = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (s.surface[i] < 0) continue;
    const double rho = s.points[i].head<2>().norm();
    if (rho > 3 && std::abs(s.points[i].x()) < 4.5 && std::abs(s.points[i].y()) < 4.5) {
      ++centre;
      centre_kept += r.keep[i];
    }
    if (std::abs(s.points[i].x()) > 5.99) {
      EXPECT_EQ(r.keep[i], 0);
    }
  }
  EXPECT_EQ(centre_kept, centre);
}

TEST(Filter, VoxelGridKeepsOnePointPerVoxel) {
  const auto s = SamplePlate(3, 0.1, 1, 0.0, 0.0, 0, 1);
  filter::Options o;
  o.voxel = 0.5;
  const auto r = filter::Filters().Get("voxel_grid").Apply(s.points, o);
  ASSERT_TRUE(IsUsable(r.summary.termination));
  EXPECT_LT(r.summary.kept, s.points.size() / 15);
  EXPECT_GT(r.summary.kept, s.points.size() / 40);
}

// Grid::ForEachRunInSlab visits every cell that holds a point within tol of the plane, for
// planes of any direction (along the column axes, across them, oblique), on a grid whose
// columns were widened (a long thin cloud) and one whose were not.
TEST(Grid, SlabVisitsEveryCellNearThePlane) {
  Rng rng(13);
  Points3 P;
  for (int i = 0; i < 20000; ++i)
    P.emplace_back(rng.Uniform(-40, 40), rng.Uniform(-30, 30), rng.Uniform(-5, 5));
  for (const double cell : {0.7, 2.0, 1e-3}) {  // 1e-3: more columns than allowed, widened
    const spatial::Grid g(P, cell);
    for (int trial = 0; trial < 40; ++trial) {
      Vec3 n = trial == 0   ? Vec3::UnitZ()
               : trial == 1 ? Vec3::UnitX()
               : trial == 2 ? Vec3::UnitY()
                            : Vec3(rng.Normal(), rng.Normal(), rng.Normal());
      n.normalize();
      const Vec3 q(rng.Uniform(-20, 20), rng.Uniform(-20, 20), rng.Uniform(-3, 3));
      const double tol = rng.Uniform(0.05, 1.5);
      std::vector<std::uint8_t> visited(P.size(), 0);
      std::size_t runs = 0;
      g.ForEachRunInSlab(q, n, tol, [&](const spatial::Grid::Run& run) {
        ++runs;
        for (std::uint32_t t = run.begin; t < run.end; ++t) visited[g.order()[t]] = 1;
        return true;
      });
      std::size_t near = 0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (std::abs(n.dot(P[i] - q)) > tol) continue;
        ++near;
        ASSERT_TRUE(visited[i]) << "cell " << cell << " trial " << trial << " point " << i;
      }
      if (cell == 0.7 && trial < 3) {
        // Fewer cells than the grid holds: the slab is not the whole cloud.
        EXPECT_LT(runs, g.runs().size() / 2) << trial;
      }
      EXPECT_GT(near, 0u);
    }
    // Stopping early stops the walk.
    int calls = 0;
    EXPECT_FALSE(g.ForEachRunInSlab(Vec3::Zero(), Vec3::UnitZ(), 10, [&](const auto&) {
      ++calls;
      return false;
    }));
    EXPECT_EQ(calls, 1);
  }
  // Degenerate input visits nothing.
  const spatial::Grid g(P, 1.0);
  int calls = 0;
  auto count = [&](const auto&) {
    ++calls;
    return true;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(g.ForEachRunInSlab(Vec3(nan, 0, 0), Vec3::UnitZ(), 1, count));
  EXPECT_TRUE(g.ForEachRunInSlab(Vec3::Zero(), Vec3::UnitZ(), -1, count));
  EXPECT_EQ(calls, 0);
}

// Grid::ForEachRunInBoxSpread visits the runs ForEachRunInBox visits, each once, for boxes
// spanning one column to many (so both its orders), near the cloud's edge (clamped columns),
// on a grid whose columns were widened; it starts with the box's corner columns when the box
// spans three columns or more; and stopping early stops it.
TEST(Grid, SpreadVisitsTheBoxsRunsOnce) {
  Rng rng(29);
  Points3 P;
  for (int i = 0; i < 20000; ++i)
    P.emplace_back(rng.Uniform(-20, 20), rng.Uniform(-15, 15), rng.Uniform(-3, 3));
  for (const double cell : {0.4, 1.0, 1e-3}) {
    const spatial::Grid g(P, cell);
    for (int trial = 0; trial < 60; ++trial) {
      const Vec3 q(rng.Uniform(-22, 22), rng.Uniform(-17, 17), rng.Uniform(-3, 3));
      const double r = rng.Uniform(0.05, 4);
      std::vector<const spatial::Grid::Run*> raster, spread;
      g.ForEachRunInBox(q, r, [&](const spatial::Grid::Run& run) {
        raster.push_back(&run);
        return true;
      });
      g.ForEachRunInBoxSpread(q, r, [&](const spatial::Grid::Run& run) {
        spread.push_back(&run);
        return true;
      });
      std::vector<const spatial::Grid::Run*> sorted = spread;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "twice";
      std::sort(raster.begin(), raster.end());
      ASSERT_EQ(sorted, raster) << "cell " << cell << " trial " << trial;
    }
  }
  // A box of 5 x 5 columns (the columns span x and y, the cloud's longest axes): the first
  // runs visited lie in the corner column at low x and y, the next ones in the opposite corner
  // (raster order would go on along the first row).
  const spatial::Grid g(P, 1.0);
  const Vec3 q(0.5, 0.5, 0);
  std::vector<Vec3> firsts;  // each visited run's first point
  g.ForEachRunInBoxSpread(q, 2.2, [&](const spatial::Grid::Run& run) {
    firsts.push_back(P[g.order()[run.begin]]);
    return true;
  });
  ASSERT_GT(firsts.size(), 2u);
  auto in_low_corner = [&](const Vec3& x) { return x.x() < q.x() - 1.2 && x.y() < q.y() - 1.2; };
  ASSERT_TRUE(in_low_corner(firsts[0]));
  std::size_t next = 1;
  while (next < firsts.size() && in_low_corner(firsts[next])) ++next;
  ASSERT_LT(next, firsts.size());
  EXPECT_GT(firsts[next].x(), q.x() + 1.2);
  EXPECT_GT(firsts[next].y(), q.y() + 1.2);
  int calls = 0;
  EXPECT_FALSE(g.ForEachRunInBoxSpread(q, 2.2, [&](const auto&) {
    ++calls;
    return false;
  }));
  EXPECT_EQ(calls, 1);
}

// A grid built on several threads (a cloud of at least Grid::kParallelPoints) is the grid
// built on one: the same order and runs, and box queries (which read the column starts) give
// the same points in the same order. With a mask, non-finite points, a cloud whose columns are
// widened, and thread counts that do not divide it evenly.
TEST(Grid, SameForAnyThreadCount) {
  Rng rng(17);
  Points3 P;
  const std::size_t n = spatial::Grid::kParallelPoints + 12345;
  for (std::size_t i = 0; i < n; ++i)
    P.emplace_back(rng.Uniform(-40, 40), rng.Uniform(-30, 30), rng.Uniform(-2, 2));
  P[7] = Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  P[n - 1] = Vec3(0, std::numeric_limits<double>::infinity(), 0);
  std::vector<std::uint8_t> mask(n);
  for (std::size_t i = 0; i < n; ++i) mask[i] = rng.Uniform(0, 1) < 0.7;
  for (const double cell : {0.25, 1.5, 1e-3}) {
    for (const std::vector<std::uint8_t>* m :
         {static_cast<std::vector<std::uint8_t>*>(nullptr), &mask}) {
      const spatial::Grid one(P, cell, m, 1);
      ASSERT_GT(one.stored(), 0u);
      for (const int threads : {2, 3, 7}) {
        const spatial::Grid many(P, cell, m, threads);
        ASSERT_EQ(many.stored(), one.stored()) << cell << " " << threads;
        EXPECT_EQ(many.order(), one.order()) << cell << " " << threads;
        ASSERT_EQ(many.runs().size(), one.runs().size()) << cell << " " << threads;
        for (std::size_t k = 0; k < one.runs().size(); ++k) {
          ASSERT_EQ(many.runs()[k].zc, one.runs()[k].zc) << k;
          ASSERT_EQ(many.runs()[k].begin, one.runs()[k].begin) << k;
          ASSERT_EQ(many.runs()[k].end, one.runs()[k].end) << k;
        }
        for (int trial = 0; trial < 20; ++trial) {
          const Vec3 q(rng.Uniform(-40, 40), rng.Uniform(-30, 30), rng.Uniform(-2, 2));
          const double r = rng.Uniform(0.1, 3);
          std::vector<int> a, b;
          one.ForEachInBox(q, r, [&](int j) {
            a.push_back(j);
            return true;
          });
          many.ForEachInBox(q, r, [&](int j) {
            b.push_back(j);
            return true;
          });
          ASSERT_EQ(a, b) << cell << " " << threads << " " << trial;
          if (m == nullptr && cell == 0.25) {
            // And the box holds what a scan of every point finds in it.
            std::size_t inside = 0;
            for (std::size_t i = 0; i < n; ++i)
              inside += P[i].allFinite() && (P[i] - q).cwiseAbs().maxCoeff() <= r;
            std::size_t found = 0;
            for (int j : a) found += (P[j] - q).cwiseAbs().maxCoeff() <= r;
            EXPECT_EQ(found, inside) << trial;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace castbench
