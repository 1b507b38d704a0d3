// Conformance of every registered tour method (TEST_P over Solvers().Names()), plus the
// exact methods against brute force and the published TSPLIB optima.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>

#include "algorithms/tour/enumerate.h"
#include "algorithms/tour/held_karp.h"
#include "algorithms/tour/one_tree.h"
#include "algorithms/tour/solver.h"
#include "benchmarks/tour_accuracy.h"
#include "datasets/tsplib.h"
#include "tests/test_util.h"

namespace castbench::tour {
namespace {

using castbench::testing::DataDir;
using castbench::testing::RandomProblem;

bool IsExact(const std::string& m) {
  return m == "enumerate" || m == "held_karp" || m == "branch_bound" || m == "auto";
}

// Brute force with std::next_permutation: an oracle independent of every method.
double BruteForce(const Problem& p) {
  std::vector<int> rest;
  for (int i = 0; i < p.size(); ++i)
    if (i != p.start) rest.push_back(i);
  double best = std::numeric_limits<double>::infinity();
  do {
    std::vector<int> order{p.start};
    order.insert(order.end(), rest.begin(), rest.end());
    best = std::min(best, TourLength(p, order));
  } while (std::next_permutation(rest.begin(), rest.end()));
  return best;
}

Options Repeatable() {
  Options o;
  o.time_limit = 0;  // no wall clock: capped by iterations, so runs repeat exactly
  o.max_iterations = 2000;
  o.seed = 3;
  return o;
}

class TourConformance : public ::testing::TestWithParam<std::string> {
 protected:
  const Solver& solver() const { return Solvers().Get(GetParam()); }
};

TEST_P(TourConformance, ValidOrdersAndExactnessOnSmallInstances) {
  for (bool closed : {false, true}) {
    for (int n = 1; n <= 9; ++n) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const Problem p = RandomProblem(n, seed * 31 + n, closed);
        const Result r = solver().Solve(p, Repeatable());
        SCOPED_TRACE("n=" + std::to_string(n) + " closed=" + std::to_string(closed));
        ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
        std::string why;
        ASSERT_TRUE(IsValidOrder(p, r.order, &why)) << why;
        EXPECT_DOUBLE_EQ(r.length, TourLength(p, r.order));
        const double best = BruteForce(p);
        EXPECT_GE(r.length, best - 1e-9);
        if (IsExact(GetParam())) {
          EXPECT_NEAR(r.length, best, 1e-9);
          EXPECT_TRUE(r.summary.optimal);
        }
        if (r.summary.optimal) {
          EXPECT_NEAR(r.length, best, 1e-9);
        }
        if (r.summary.lower_bound >= 0) {
          EXPECT_LE(r.summary.lower_bound, best + 1e-9);
        }
      }
    }
  }
}

TEST_P(TourConformance, Deterministic) {
  const Problem p = RandomProblem(40, 5, false);
  const Result a = solver().Solve(p, Repeatable());
  const Result b = solver().Solve(p, Repeatable());
  if (!IsUsable(a.summary.termination)) {
    EXPECT_EQ(a.summary.termination, b.summary.termination);
    return;
  }
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.length, b.length);
}

TEST_P(TourConformance, InvariantUnderRigidMotion) {
  const Problem p = RandomProblem(8, 11, false, 3);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Points3 moved;
  for (const auto& q : p.instance->points()) moved.push_back(R * q + Vec3(1000, -500, 250));
  Problem m = p;
  m.instance = std::make_shared<Instance>(Instance::FromPoints(moved, Metric::kEuclidean));
  const Result a = solver().Solve(p, Repeatable());
  const Result b = solver().Solve(m, Repeatable());
  ASSERT_TRUE(IsUsable(a.summary.termination));
  ASSERT_TRUE(IsUsable(b.summary.termination));
  if (IsExact(GetParam())) {
    EXPECT_NEAR(a.length, b.length, 1e-9);
  }
  EXPECT_NEAR(TourLength(p, b.order), b.length, 1e-6);
}

TEST_P(TourConformance, DegenerateInstancesGiveFiniteAnswers) {
  // Collinear features and coincident features: valid orders, finite lengths.
  Points3 line, same;
  for (int i = 0; i < 7; ++i) line.emplace_back(10.0 * ((i * 3) % 7), 0, 0);
  for (int i = 0; i < 5; ++i) same.emplace_back(1, 1, 1);
  for (const auto& pts : {line, same}) {
    Problem p;
    p.instance = std::make_shared<Instance>(Instance::FromPoints(pts, Metric::kEuclidean));
    p.closed = false;
    const Result r = solver().Solve(p, Repeatable());
    ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
    ASSERT_TRUE(std::isfinite(r.length));
    const double best = BruteForce(p);
    EXPECT_GE(r.length, best - 1e-9);
    if (IsExact(GetParam())) {
      EXPECT_NEAR(r.length, best, 1e-9);
    }
  }
}

TEST_P(TourConformance, InvalidProblemIsReportedNotCrashed) {
  Problem p = RandomProblem(5, 1, false);
  p.start = 7;
  const Result r = solver().Solve(p, Repeatable());
  EXPECT_EQ(r.summary.termination, Termination::kInvalidInput);
  EXPECT_FALSE(r.summary.message.empty());
  Problem empty;
  EXPECT_EQ(solver().Solve(empty, Repeatable()).summary.termination, Termination::kInvalidInput);
  Options bad = Repeatable();
  bad.time_limit = std::nan("");
  EXPECT_EQ(solver().Solve(RandomProblem(5, 1, false), bad).summary.termination,
            Termination::kInvalidInput);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, TourConformance, ::testing::ValuesIn(Solvers().Names()),
                         [](const auto& p) { return p.param; });

TEST(Enumerate, RefusesAboveTheLimitWithAClearMessage) {
  Options o;
  o.enumerate_max_nodes = 6;
  const Result r = Solvers().Get("enumerate").Solve(RandomProblem(9, 1, false), o);
  EXPECT_EQ(r.summary.termination, Termination::kRefused);
  EXPECT_NE(r.summary.message.find("8!"), std::string::npos) << r.summary.message;
}

TEST(Enumerate, VisitsAllOrdersWithMeanBetweenExtremes) {
  const Problem p = RandomProblem(6, 2, false);
  const auto st = EnumerateAllOrders(p);
  EXPECT_EQ(st.count, 120);
  EXPECT_LE(st.shortest, st.mean);
  EXPECT_LE(st.mean, st.longest);
  EXPECT_NEAR(st.shortest, BruteForce(p), 1e-9);
}

TEST(HeldKarp, StatesTheMemoryItNeedsAndRefusesBeforeAllocating) {
  Options o;
  o.memory_limit_mb = 1;
  const Result r = Solvers().Get("held_karp").Solve(RandomProblem(20, 1, false), o);
  EXPECT_EQ(r.summary.termination, Termination::kRefused);
  EXPECT_NE(r.summary.message.find("MB"), std::string::npos) << r.summary.message;
  EXPECT_DOUBLE_EQ(HeldKarpTableBytes(21), std::ldexp(1.0, 20) * 20 * 8);
}

TEST(OneTree, BoundIsBelowTheOptimum) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Problem p = RandomProblem(9, seed, true);
    const double best = BruteForce(p);
    const auto b = HeldKarpBound(*p.instance, best, 500);
    EXPECT_LE(b.bound, best + 1e-6);
    EXPECT_GT(b.bound, 0.9 * best);  // the HK bound is tight on small Euclidean instances
  }
}

// ---- TSPLIB: exact methods equal the published optima in closed-tour mode. ----

double PublishedOptimum(const std::string& name) {
  for (const auto& [k, v] : bench::ReadOptima(DataDir() + "/tsplib/optima.txt"))
    if (k == name) return v;
  return -1;
}

Problem Tsplib(const std::string& name) {
  Problem p;
  p.instance = std::make_shared<Instance>(
      datasets::ReadTsplib(DataDir() + "/tsplib/" + name + ".tsp").instance);
  p.closed = true;
  return p;
}

struct ExactCase {
  std::string instance, method;
  friend void PrintTo(const ExactCase& c, std::ostream* os) {
    *os << c.instance << "/" << c.method;
  }
};

class TsplibOptimum : public ::testing::TestWithParam<ExactCase> {};

TEST_P(TsplibOptimum, ExactMethodMatchesThePublishedOptimum) {
  const auto& c = GetParam();
  const Problem p = Tsplib(c.instance);
  Options o;
  o.time_limit = 60;
  const Result r = Solvers().Get(c.method).Solve(p, o);
  ASSERT_EQ(r.summary.termination, Termination::kOptimal) << r.summary.message;
  EXPECT_TRUE(r.summary.optimal);
  EXPECT_DOUBLE_EQ(r.length, PublishedOptimum(c.instance));
}

INSTANTIATE_TEST_SUITE_P(
    Published, TsplibOptimum,
    ::testing::Values(ExactCase{"burma14", "held_karp"}, ExactCase{"ulysses16", "held_karp"},
                      ExactCase{"gr17", "held_karp"}, ExactCase{"burma14", "branch_bound"},
                      ExactCase{"ulysses16", "branch_bound"}, ExactCase{"gr17", "branch_bound"},
                      ExactCase{"gr21", "branch_bound"}, ExactCase{"ulysses22", "branch_bound"},
                      ExactCase{"gr24", "branch_bound"}, ExactCase{"fri26", "branch_bound"},
                      ExactCase{"bays29", "branch_bound"}, ExactCase{"bayg29", "branch_bound"},
                      ExactCase{"dantzig42", "branch_bound"}, ExactCase{"swiss42", "branch_bound"},
                      ExactCase{"att48", "branch_bound"}, ExactCase{"eil51", "branch_bound"},
                      ExactCase{"berlin52", "branch_bound"}, ExactCase{"burma14", "auto"},
                      ExactCase{"fri26", "auto"}),
    [](const auto& p) { return p.param.instance + "_" + p.param.method; });

TEST(TsplibTours, OptimalTourFilesMeasureToThePublishedOptima) {
  int checked = 0;
  for (const auto& [name, optimum] : bench::ReadOptima(DataDir() + "/tsplib/optima.txt")) {
    const std::string tour_path = DataDir() + "/tsplib/" + name + ".opt.tour";
    if (!std::ifstream(tour_path)) continue;
    const Problem p = Tsplib(name);
    const auto order = datasets::ReadTsplibTour(tour_path);
    Problem q = p;
    q.start = order.front();
    std::string why;
    ASSERT_TRUE(IsValidOrder(q, order, &why)) << name << ": " << why;
    EXPECT_DOUBLE_EQ(TourLength(q, order), optimum) << name;
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

}  // namespace
}  // namespace castbench::tour

namespace castbench::tour {
namespace {

TEST(LocalSearch, WithinOnePercentOfTsplibOptimaUnderAFixedKickBudget) {
  // A kick budget instead of the wall clock keeps this deterministic on any machine.
  for (const std::string name : {"kroA100", "ch130", "lin105", "eil101", "a280"}) {
    const Problem p = Tsplib(name);
    Options o;
    o.time_limit = 0;
    o.max_iterations = 20000;
    o.seed = 1;
    const Result r = Solvers().Get("local_search").Solve(p, o);
    ASSERT_TRUE(IsUsable(r.summary.termination)) << name;
    EXPECT_LT(r.length / PublishedOptimum(name) - 1.0, 0.01) << name << " " << r.length;
  }
}

TEST(ExactMethods, AgreeOnOpenPathsBeyondBruteForce) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Problem p = RandomProblem(16, seed, false);
    const Result hk = Solvers().Get("held_karp").Solve(p, Options{});
    const Result bb = Solvers().Get("branch_bound").Solve(p, Options{});
    ASSERT_TRUE(hk.summary.optimal);
    ASSERT_TRUE(bb.summary.optimal);
    EXPECT_NEAR(hk.length, bb.length, 1e-9);
  }
}

}  // namespace
}  // namespace castbench::tour
