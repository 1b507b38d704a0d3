// Wall-clock stopwatch and deadline for time-limited methods.
#pragma once

#include <chrono>

namespace castbench {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  double Seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

// A time budget; a non-positive limit means "no limit".
class Deadline {
 public:
  explicit Deadline(double seconds) : limit_(seconds) {}
  bool Expired() const { return limit_ > 0 && watch_.Seconds() >= limit_; }
  double Elapsed() const { return watch_.Seconds(); }
  double limit() const { return limit_; }

 private:
  double limit_;
  Stopwatch watch_;
};

}  // namespace castbench
