// evaluate --shard K/N and castbench merge: shards partition a suite's cases whatever N, and
// merging them gives the unsharded records in the unsharded order; duplicates and gaps are
// errors naming the files.
#include <gtest/gtest.h>

#include <functional>

#include "benchmarks/calibration_accuracy.h"
#include "benchmarks/cylinder_accuracy.h"
#include "benchmarks/holes_anywhere.h"
#include "benchmarks/normals_accuracy.h"
#include "benchmarks/records.h"
#include "benchmarks/registration_accuracy.h"

namespace castbench::bench {
namespace {

CylinderSuiteOptions Small() {
  CylinderSuiteOptions o;
  o.arcs = {60, 180};
  o.sigmas = {0.03};
  o.outliers = {0, 0.05};
  o.instances = 2;  // 2 x 1 x 2 x 2 = 8 cases
  o.points = 200;
  o.methods = {"robust_least_squares", "ceres_lm"};
  return o;
}

// Records compare equal but for the wall-clock time.
std::string Key(Record r) {
  r.seconds = 0;
  return ToJsonLine(r);
}

TEST(Shards, ParseShardChecksItsRange) {
  EXPECT_EQ(ParseShard("0/1").n, 1);
  EXPECT_EQ(ParseShard("2/3").k, 2);
  for (const char* bad : {"3/3", "1", "-1/3", "1/0", "a/b", "1/3/4", "", "/3", "1/"}) {
    EXPECT_THROW(ParseShard(bad), std::invalid_argument) << bad;
  }
}

TEST(Shards, MergedShardsEqualTheUnshardedRun) {
  CylinderSuiteOptions o = Small();
  const std::vector<Record> all = RunCylinderArcs(o, nullptr);
  ASSERT_EQ(all.size(), 16u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].case_index, static_cast<long long>(i / 2));
    EXPECT_EQ(all[i].cases, 8);
  }
  for (long long n : {1, 2, 3, 5, 8, 11}) {  // N need not divide the cases; N > cases is fine
    std::vector<std::vector<Record>> shards;
    std::vector<std::string> names;
    std::size_t total = 0;
    // Given in reverse order: merge orders by case, not by file.
    for (long long k = n - 1; k >= 0; --k) {
      o.shard = {k, n};
      shards.push_back(RunCylinderArcs(o, nullptr));
      for (const auto& r : shards.back()) EXPECT_EQ(r.case_index % n, k);
      total += shards.back().size();
      names.push_back("shard" + std::to_string(k));
    }
    EXPECT_EQ(total, all.size()) << n;
    const std::vector<Record> merged = MergeShards(shards, names);
    ASSERT_EQ(merged.size(), all.size()) << n;
    for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(Key(merged[i]), Key(all[i])) << n;
  }
}

TEST(Shards, MergeRejectsDuplicatesGapsAndStrangers) {
  CylinderSuiteOptions o = Small();
  o.shard = {0, 2};
  const auto a = RunCylinderArcs(o, nullptr);
  o.shard = {1, 2};
  const auto b = RunCylinderArcs(o, nullptr);
  auto message = [](const std::vector<std::vector<Record>>& in,
                    const std::vector<std::string>& names) {
    try {
      MergeShards(in, names);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("merged");
  };
  EXPECT_NE(message({a, b, a}, {"a", "b", "a2"}).find("case 0 is in both a and a2"),
            std::string::npos);
  EXPECT_NE(message({a}, {"a"}).find("4 of 8 cases missing (1, 3, 5, 7)"), std::string::npos);
  o.shard = {};
  o.instances = 1;
  const auto other = RunCylinderArcs(o, nullptr);  // 4 cases, not 8
  EXPECT_NE(message({a, other}, {"a", "other"}).find("suite of 4 cases"), std::string::npos);
  std::vector<Record> loose = b;
  loose[0].case_index = -1;
  EXPECT_NE(message({a, loose}, {"a", "loose"}).find("loose: record 1 has no case index"),
            std::string::npos);
  EXPECT_EQ(message({b, a}, {"b", "a"}), "merged");
  // The case fields survive the trip through a record line.
  const Record r = ParseJsonLine(ToJsonLine(b[3]), "x", 1);
  EXPECT_EQ(r.case_index, b[3].case_index);
  EXPECT_EQ(r.cases, 8);
}

// A suite run as N shards, merged, equals its unsharded run, for a few N.
void ExpectShardsMerge(const std::function<std::vector<Record>(Shard)>& run,
                       std::size_t expect_cases, std::vector<long long> ns = {2, 3}) {
  const std::vector<Record> all = run({});
  ASSERT_FALSE(all.empty());
  for (const auto& r : all) {
    ASSERT_EQ(r.cases, static_cast<long long>(expect_cases));
    ASSERT_GE(r.case_index, 0);
  }
  for (long long n : ns) {
    std::vector<std::vector<Record>> shards;
    std::vector<std::string> names;
    for (long long k = 0; k < n; ++k) {
      shards.push_back(run({k, n}));
      for (const auto& r : shards.back()) EXPECT_EQ(r.case_index % n, k);
      names.push_back("shard" + std::to_string(k));
    }
    const std::vector<Record> merged = MergeShards(shards, names);
    ASSERT_EQ(merged.size(), all.size()) << n;
    for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(Key(merged[i]), Key(all[i])) << n;
  }
}

TEST(Shards, NormalsSuiteShards) {
  NormalsSuiteOptions o;
  o.spacings = {0.3};
  o.noises = {0.03};
  o.tilts = {0, 30};
  o.radii = {30};
  o.curved_tilts = {0};
  o.methods = {"pca_knn"};
  o.instances = 2;
  const std::size_t cases = NormalsSuiteCases(o).size() * 2;
  ExpectShardsMerge(
      [&](Shard s) {
        o.shard = s;
        return RunNormalsSuite(o, nullptr);
      },
      cases);
}

TEST(Shards, CalibrationSuiteShards) {
  CalibrationSuiteOptions o;
  o.views = {5};
  o.pixel_sigmas = {0.2};
  o.robot_sigmas = {0, 0.06};
  o.methods = {"tsai", "park"};
  o.sessions = 2;  // 4 sessions
  ExpectShardsMerge(
      [&](Shard s) {
        o.shard = s;
        return RunCalibrationSuite(o, nullptr);
      },
      4);
}

TEST(Shards, RegistrationSuiteShards) {
  RegistrationSuiteOptions o;
  o.scenes = {"paper-specimen"};
  o.seeds = {1};
  o.levels = {0, 1, 2};
  o.spacings = {1};
  o.methods = {"pose_prior"};
  ExpectShardsMerge(
      [&](Shard s) {
        o.shard = s;
        return RunRegistrationSuite(o, nullptr);
      },
      3);
}

TEST(Shards, HolesAnywhereSuiteShards) {
  HolesAnywhereOptions o;
  o.tilts = {0, 30};
  o.curved = false;
  o.samplings = {0};
  o.spacings = {1};  // coarse: the test is of the cases, not of the holes
  ExpectShardsMerge(
      [&](Shard s) {
        o.shard = s;
        return RunHolesAnywhere(o, nullptr);
      },
      2, {2});  // its cases take seconds
}

}  // namespace
}  // namespace castbench::bench

namespace castbench::bench {
namespace {

TEST(CalibrationSuite, CircleGridTargetsAreCellsOfTheirOwn) {
  CalibrationSuiteOptions o;
  o.views = {8};
  o.pixel_sigmas = {0.2};
  o.robot_sigmas = {0.06};
  o.methods = {"park"};
  o.sessions = 1;
  o.targets = {"chessboard", "circles"};
  const auto recs = RunCalibrationSuite(o, nullptr);
  ASSERT_EQ(recs.size(), 6u);  // zhang, opencv_calibrate_camera and park, per target
  for (std::size_t i = 0; i < recs.size(); ++i) {
    const bool circles = i >= 3;
    EXPECT_EQ(recs[i].labels.at("target"), circles ? "circles" : "chessboard");
    EXPECT_EQ(recs[i].dataset,
              std::string("calibration/v8_px0.2_r0.06") + (circles ? "_circles" : ""));
    EXPECT_EQ(recs[i].cases, 2);
  }
  // The two sessions differ (a circle grid's points are where its ellipses' centres are).
  EXPECT_NE(recs[2].Metric("trans_err_mm"), recs[5].Metric("trans_err_mm"));
  o.targets = {"checkers"};
  EXPECT_THROW(RunCalibrationSuite(o, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace castbench::bench

namespace castbench::bench {
namespace {

// With an absolute-accuracy error in the sessions, ml's prior on each flange pose includes
// it (as the inspect suite's calibration does): its bound grows to cover it. Measured over 30
// sessions (15 views, 0.2 px, 0.06 mm, 0.3 mm accuracy): ml's translation RMS 0.816 mm against
// a bound of 0.223 before, 0.650 mm against 0.500 after; park 0.697 mm.
TEST(CalibrationSuite, MlPriorIncludesTheRobotsAccuracy) {
  CalibrationSuiteOptions o;
  o.views = {8};
  o.pixel_sigmas = {0.2};
  o.robot_sigmas = {0.06};
  o.methods = {"ml"};
  o.sessions = 1;
  auto bound = [&](double accuracy) {
    o.accuracy_mm = accuracy;
    for (const auto& r : RunCalibrationSuite(o, nullptr))
      if (r.method == "ml") return r.Metric("crb_trans_mm");
    return -1.0;
  };
  const double without = bound(0), with = bound(0.3);
  EXPECT_GT(without, 0);
  EXPECT_GT(with, 1.5 * without);
}

}  // namespace
}  // namespace castbench::bench
