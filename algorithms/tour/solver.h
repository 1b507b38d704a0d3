// The tour family's method interface (DESIGN.md, "One method family").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/tour/problem.h"

namespace castbench::tour {

struct Options {
  double time_limit = 2.0;          // seconds, for time-limited methods; <= 0: no limit
  std::uint64_t seed = 0;           // randomised methods derive their streams from this
  int enumerate_max_nodes = 11;     // enumerate refuses instances with more nodes
  double memory_limit_mb = 4096.0;  // held_karp refuses when its table would exceed this
  long long max_iterations = -1;    // iteration cap for iterative methods (local_search kicks,
                                    // branch_bound nodes); -1: none. Makes runs repeatable.
  bool IsValid(std::string* why) const;
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  std::string method;       // the method that actually ran (auto names its choice)
  bool optimal = false;     // proven optimal
  double lower_bound = -1;  // a proven lower bound on the optimum; -1 if none
  long long iterations = -1;
  double seconds = 0;
};

struct Result {
  std::vector<int> order;  // visiting order, starts at problem.start; empty if unusable
  double length = -1;
  Summary summary;
};

class Solver {
 public:
  virtual ~Solver() = default;
  // const and thread-safe; never throws for a valid problem, reports failure in summary.
  [[nodiscard]] virtual Result Solve(const Problem& problem, const Options& options) const = 0;
};

const Registry<Solver>& Solvers();

// Validates problem and options; on failure fills a Result with kInvalidInput.
bool CheckInput(const Problem& problem, const Options& options, const char* method, Result* failed);

}  // namespace castbench::tour
