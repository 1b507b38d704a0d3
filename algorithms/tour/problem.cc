#include "algorithms/tour/problem.h"

#include <algorithm>
#include <cmath>

namespace castbench::tour {

bool Problem::IsValid(std::string* why) const {
  if (!instance) {
    *why = "no instance";
    return false;
  }
  if (instance->size() < 1) {
    *why = "the instance has no nodes";
    return false;
  }
  if (start < 0 || start >= instance->size()) {
    *why = "start node " + std::to_string(start) + " is outside 0.." +
           std::to_string(instance->size() - 1);
    return false;
  }
  return true;
}

double TourLength(const Problem& problem, const std::vector<int>& order) {
  double len = 0;
  for (std::size_t i = 1; i < order.size(); ++i) len += problem.d(order[i - 1], order[i]);
  if (problem.closed && order.size() > 1) len += problem.d(order.back(), order.front());
  return len;
}

bool IsValidOrder(const Problem& problem, const std::vector<int>& order, std::string* why) {
  const int n = problem.size();
  if (static_cast<int>(order.size()) != n) {
    *why = "order has " + std::to_string(order.size()) + " nodes, expected " + std::to_string(n);
    return false;
  }
  std::vector<char> seen(n, 0);
  for (int v : order) {
    if (v < 0 || v >= n || seen[v]) {
      *why = "order is not a permutation (node " + std::to_string(v) + ")";
      return false;
    }
    seen[v] = 1;
  }
  if (n > 0 && order.front() != problem.start) {
    *why = "order does not begin at the start node " + std::to_string(problem.start);
    return false;
  }
  return true;
}

std::vector<int> RotateToStart(std::vector<int> order, int start) {
  auto it = std::find(order.begin(), order.end(), start);
  if (it != order.end()) std::rotate(order.begin(), it, order.end());
  return order;
}

DummyReduction ReduceOpenPathToTour(const Problem& problem) {
  const int n = problem.size();
  const int m = n + 1;
  double max_edge = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) max_edge = std::max(max_edge, problem.d(i, j));
  // C exceeds every path length, so a tour not passing dummy -> start costs more than any
  // tour that does. Rounded up to an integer to keep integral instances integral.
  const double offset = std::ceil(max_edge * std::max(1, n) + 1.0);
  std::vector<double> mat(static_cast<std::size_t>(m) * m, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) mat[static_cast<std::size_t>(i) * m + j] = problem.d(i, j);
  for (int i = 0; i < n; ++i) {
    const double c = (i == problem.start) ? 0.0 : offset;
    mat[static_cast<std::size_t>(i) * m + n] = c;
    mat[static_cast<std::size_t>(n) * m + i] = c;
  }
  DummyReduction r;
  r.instance = Instance::FromMatrix(std::move(mat), m, problem.instance->name() + "+dummy");
  r.offset = offset;
  return r;
}

std::vector<int> PathFromDummyTour(const Problem& problem, const std::vector<int>& tour) {
  const int n = problem.size();
  const int m = static_cast<int>(tour.size());
  std::vector<int> path;
  path.reserve(n);
  const int pos = static_cast<int>(std::find(tour.begin(), tour.end(), n) - tour.begin());
  if (pos == m) return path;
  // Walk away from the dummy on the side where start is; if start is not adjacent the
  // result is still a valid path from the dummy's neighbour, rotated to begin at start.
  const int next = tour[(pos + 1) % m];
  const int step = (next == problem.start) ? 1 : -1;
  for (int k = 1; k < m; ++k) path.push_back(tour[((pos + step * k) % m + m) % m]);
  if (path.front() != problem.start) {
    // Not adjacent (a heuristic that failed to place the dummy): make it a valid order.
    auto it = std::find(path.begin(), path.end(), problem.start);
    std::rotate(path.begin(), it, path.end());
  }
  return path;
}

}  // namespace castbench::tour
