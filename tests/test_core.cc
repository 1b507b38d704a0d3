#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <new>
#include <set>
#include <vector>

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

// apps/large_pages.cc, linked into this program: a block of 4 MiB or more starts on a 2 MiB
// huge page; smaller blocks come from malloc; every form of
// new gives memory that can be written whole and deleted; an impossible request is
// std::bad_alloc, or nullptr from the nothrow form. (Under the sanitizers, which replace new
// themselves, only the last part is checked, and not the impossible request: they abort on it.)
TEST(LargePages, BlocksAreWritableAlignedAndReleased) {
  for (std::size_t n : {std::size_t{1}, std::size_t{100}, std::size_t{4} << 20,
                        (std::size_t{4} << 20) - 1, std::size_t{33} << 20}) {
    std::vector<std::uint8_t> v(n, 7);
    v.back() = 9;
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % 16, 0u) << n;
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
    const auto offset = reinterpret_cast<std::uintptr_t>(v.data()) % (std::size_t{2} << 20);
    if (n >= (std::size_t{4} << 20)) {
      EXPECT_EQ(offset, 0u) << n;
    }
#endif
    EXPECT_EQ(v.front(), n == 1 ? 9 : 7) << n;
    EXPECT_EQ(v.back(), 9) << n;
  }
  auto* a = new double[std::size_t{1} << 20];  // 8 MiB
  a[(std::size_t{1} << 20) - 1] = 1.5;
  delete[] a;
  auto* b = new (std::nothrow) char[std::size_t{5} << 20];
  ASSERT_NE(b, nullptr);
  b[0] = 1;
  delete[] b;
  auto big = std::make_unique<std::uint8_t[]>(std::size_t{6} << 20);
  big[(std::size_t{6} << 20) - 1] = 3;
  EXPECT_EQ(big[0] + big[(std::size_t{6} << 20) - 1], 3);
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  const std::size_t impossible = SIZE_MAX / 2;
  EXPECT_THROW(static_cast<void>(::operator new(impossible)), std::bad_alloc);
  EXPECT_EQ(::operator new(impossible, std::nothrow), nullptr);
#endif
}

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
