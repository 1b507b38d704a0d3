// The tour family's tables: the paper's Table 3 regenerated (section 4.2), and the method
// comparison over sizes read from accuracy records.
#pragma once

#include <string>
#include <vector>

#include "benchmarks/records.h"
#include "reports/figures.h"

namespace castbench::reports {

struct Table3Options {
  int layouts = 1000;         // seeded layouts per feature count
  std::uint64_t seed = 2022;  // the catalogue seed for those layouts
  int max_features = 8;       // rows 3..max_features
};

// Markdown section: the paper's 3-feature example recomputed from its coordinates, published
// values beside and disagreements flagged; then the distribution over generated layouts.
// With `figures`, also the worked example's shortest and longest paths drawn over its features.
std::string PaperTable3Section(const Table3Options& options = {},
                               std::vector<Figure>* figures = nullptr);

// Markdown: per (dataset, n, method) mean length, mean gap to the reference, time; and
// the TSPLIB table when records of dataset kind tsplib are present.
std::string TourComparisonSection(const std::vector<bench::Record>& records);

}  // namespace castbench::reports
