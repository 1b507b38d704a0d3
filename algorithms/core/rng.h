// Seeded, platform-independent random numbers. No global or time-based RNG anywhere:
// an instance i of dataset `name` with seed s draws from Rng(DeriveSeed(s, name, i)).
// The distributions are our own (not <random>'s), so the same seed gives the same bytes
// with any standard library.
#pragma once

#include <cstdint>
#include <string_view>

namespace castbench {

// SplitMix64 finaliser: a bijective 64-bit mix.
constexpr std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A seed derived from (seed, name, index): independent streams per dataset and instance.
std::uint64_t DeriveSeed(std::uint64_t seed, std::string_view name, std::uint64_t index = 0);

// xoshiro256** (Blackman & Vigna 2018), seeded through SplitMix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  std::uint64_t NextU64();
  double Uniform();                      // [0, 1), 53 random bits
  double Uniform(double lo, double hi);  // [lo, hi)
  std::uint64_t Below(std::uint64_t n);  // [0, n), unbiased; n > 0
  double Normal();                       // standard normal (Marsaglia polar method)
  double Normal(double mean, double sigma) { return mean + sigma * Normal(); }

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace castbench
