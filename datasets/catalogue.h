// The catalogue: named, seeded dataset specs. An instance i of dataset `name` with seed s is
// generated from DeriveSeed(s, name + size, i), so (name, size, seed, i) reproduces it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/tour/problem.h"
#include "generators/tour_layouts.h"

namespace castbench::datasets {

struct TourDataset {
  std::string name;
  std::string description;
  generators::LayoutSpec spec;  // spec.n is set per instance
};

const std::vector<TourDataset>& TourDatasets();
// Throws std::invalid_argument naming the known datasets.
const TourDataset& FindTourDataset(const std::string& name);

// The paper's problem on a generated layout: node 0 is the end effector's start O at the
// origin, nodes 1..n the n features; open path from node 0 (closed: the tour through all).
tour::Problem MakeTourProblem(const TourDataset& dataset, int n, std::uint64_t seed,
                              std::uint64_t instance, bool closed = false);

}  // namespace castbench::datasets
