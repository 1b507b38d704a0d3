#include <gtest/gtest.h>

#include <set>

#include "algorithms/core/registry.h"
#include "algorithms/core/rng.h"
#include "algorithms/core/termination.h"

namespace castbench {
namespace {

struct Thing {
  virtual ~Thing() = default;
  virtual int Value() const = 0;
};
struct Seven : Thing {
  int Value() const override { return 7; }
};

TEST(Registry, RegistersAndFindsByName) {
  Registry<Thing> r("thing");
  r.Add("seven", "returns 7", std::make_unique<Seven>());
  EXPECT_TRUE(r.Contains("seven"));
  EXPECT_EQ(r.Get("seven").Value(), 7);
  EXPECT_EQ(r.Names(), std::vector<std::string>{"seven"});
  EXPECT_EQ(r.Description("seven"), "returns 7");
}

TEST(Registry, UnknownNameListsTheKnownOnes) {
  Registry<Thing> r("thing");
  r.Add("seven", "", std::make_unique<Seven>());
  r.Add("also_seven", "", std::make_unique<Seven>());
  try {
    r.Get("eight");
    FAIL() << "expected UnknownNameError";
  } catch (const UnknownNameError& e) {
    EXPECT_NE(std::string(e.what()).find("eight"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("seven, also_seven"), std::string::npos);
  }
}

TEST(Registry, RejectsBadAndDuplicateNames) {
  Registry<Thing> r("thing");
  EXPECT_THROW(r.Add("Seven", "", std::make_unique<Seven>()), std::logic_error);
  EXPECT_THROW(r.Add("se-ven", "", std::make_unique<Seven>()), std::logic_error);
  EXPECT_THROW(r.Add("", "", std::make_unique<Seven>()), std::logic_error);
  r.Add("seven_2", "", std::make_unique<Seven>());
  EXPECT_THROW(r.Add("seven_2", "", std::make_unique<Seven>()), std::logic_error);
}

TEST(Rng, SameSeedSameStreamOtherSeedOtherStream) {
  Rng a(123), b(123), c(124);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    differs |= x != c.NextU64();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, SplitMixMatchesTheReferenceSequence) {
  // SplitMix64 (Steele, Lea & Flood 2014) from state 0: the published first outputs.
  EXPECT_EQ(Mix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(Mix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r(7);
  double su = 0, sn = 0, sn2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = r.Normal();
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.02);
}

TEST(Rng, BelowIsInRangeAndCoversIt) {
  Rng r(9);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const auto v = r.Below(7);
    ASSERT_LT(v, 7u);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 7u);
}

TEST(Rng, DerivedSeedsDependOnEveryPart) {
  const auto s = DeriveSeed(1, "uniform_fov", 0);
  EXPECT_EQ(s, DeriveSeed(1, "uniform_fov", 0));
  EXPECT_NE(s, DeriveSeed(2, "uniform_fov", 0));
  EXPECT_NE(s, DeriveSeed(1, "clustered_fov", 0));
  EXPECT_NE(s, DeriveSeed(1, "uniform_fov", 1));
}

TEST(Termination, UsableStatesAndNames) {
  EXPECT_TRUE(IsUsable(Termination::kOptimal));
  EXPECT_TRUE(IsUsable(Termination::kTimeLimit));
  EXPECT_FALSE(IsUsable(Termination::kRefused));
  EXPECT_FALSE(IsUsable(Termination::kInvalidInput));
  EXPECT_EQ(ToString(Termination::kRefused), "refused");
}

}  // namespace
}  // namespace castbench
