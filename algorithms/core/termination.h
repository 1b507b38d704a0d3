// How a method run ended. Every family reports failure through this, never by crashing or
// returning NaN (DESIGN.md, "One method family").
#pragma once

#include <string_view>

namespace castbench {

enum class Termination {
  kNotRun,         // the method was not run
  kConverged,      // an iterative method met its tolerance
  kOptimal,        // an exact method proved its answer optimal
  kFeasible,       // a heuristic produced a valid answer, optimality not proven
  kMaxIterations,  // iteration budget exhausted; the answer is the best found
  kTimeLimit,      // time budget exhausted; the answer is the best found
  kRefused,        // the method declines the instance (too large, too much memory)
  kDegenerate,     // the input is degenerate for this method (collinear, too few points)
  kInvalidInput,   // the input violates the method's contract (NaN, bad options)
  kFailed,         // numerical or internal failure
};

std::string_view ToString(Termination t);

// True when the result carries a usable answer.
constexpr bool IsUsable(Termination t) {
  return t == Termination::kConverged || t == Termination::kOptimal ||
         t == Termination::kFeasible || t == Termination::kMaxIterations ||
         t == Termination::kTimeLimit;
}

}  // namespace castbench
