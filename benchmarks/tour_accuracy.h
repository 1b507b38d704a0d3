// Accuracy runs of the tour family: every registered method on generated layouts of many
// sizes (the comparison table) and on TSPLIB instances with published optima. One record per
// (method, dataset, instance); the reference for the gap is the best proven optimum among the
// exact methods, or else the best proven lower bound (Held-Karp 1-tree bound).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "benchmarks/records.h"

namespace castbench::bench {

struct TourSuiteOptions {
  std::vector<int> sizes = {3, 5, 8, 10, 12, 15, 20, 30, 50, 100, 200, 500, 1000};
  std::vector<std::string> datasets = {"uniform_fov", "clustered_fov"};
  std::vector<std::string> methods;  // empty: every registered method
  int instances = 2;
  std::uint64_t seed = 1;
  double time_limit = 2.0;
  Shard shard;  // cases: (dataset, size, instance)
};

std::vector<Record> RunTourComparison(const TourSuiteOptions& options, std::ostream* progress);

struct TsplibSuiteOptions {
  std::string directory;  // holds NAME.tsp and optima.txt
  std::vector<std::string> instances = {
      "burma14",   "ulysses16", "gr17",   "gr21",     "ulysses22", "fri26",   "bays29",
      "dantzig42", "att48",     "eil51",  "berlin52", "st70",      "kroA100", "kroA200",
      "lin318",    "pcb442",    "att532", "gr666",    "rat783",    "dsj1000", "pr1002"};
  std::vector<std::string> methods;
  double time_limit = 2.0;
  Shard shard;  // cases: instances
};

// Closed tours; the reference is the published optimum from optima.txt.
std::vector<Record> RunTsplibSuite(const TsplibSuiteOptions& options, std::ostream* progress);

// Reads "name : value" lines of optima.txt.
std::vector<std::pair<std::string, double>> ReadOptima(const std::string& path);

}  // namespace castbench::bench
