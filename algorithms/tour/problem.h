// The two problems of the tour family:
//  - closed tour: visit every node once and return (the TSP);
//  - open path from a fixed start: the paper's problem (section 2.2): from the end
//    effector's initial point O = node `start`, visit every other node once, no return.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "algorithms/tour/instance.h"

namespace castbench::tour {

struct Problem {
  std::shared_ptr<const Instance> instance;
  bool closed = true;
  int start = 0;  // open path: the fixed first node; closed tour: the node the order starts at

  int size() const { return instance ? instance->size() : 0; }
  double d(int i, int j) const { return (*instance)(i, j); }
  bool IsValid(std::string* why) const;
};

// Length of `order` (a permutation of 0..n-1) for the problem: sum of consecutive legs,
// plus the closing leg for a closed tour.
double TourLength(const Problem& problem, const std::vector<int>& order);

// True if `order` is a permutation of 0..n-1 starting at problem.start.
bool IsValidOrder(const Problem& problem, const std::vector<int>& order, std::string* why);

// Rotates a closed tour so it begins at `start` (the direction is kept).
std::vector<int> RotateToStart(std::vector<int> order, int start);

// The open path from `start` as a closed tour on n + 1 nodes: node n is a dummy joined to
// `start` at cost 0 and to every other node at cost C (> any path length), so an optimal
// tour passes dummy -> start and its length is path + C. Exact and heuristic closed-tour
// methods solve open paths through this; PathFromDummyTour maps a tour back.
struct DummyReduction {
  Instance instance;  // n + 1 nodes, explicit matrix
  double offset = 0;  // C: tour length = path length + C when start is next to the dummy
};
DummyReduction ReduceOpenPathToTour(const Problem& problem);
// The path (starting at problem.start) read off a closed tour of the reduced instance.
std::vector<int> PathFromDummyTour(const Problem& problem, const std::vector<int>& tour);

}  // namespace castbench::tour
