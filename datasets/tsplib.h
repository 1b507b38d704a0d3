// Readers for TSPLIB 95 files (Reinelt 1991, "TSPLIB - A traveling salesman problem library"):
// symmetric .tsp instances with NODE_COORD_SECTION (EUC_2D, CEIL_2D, ATT, GEO) or an
// EDGE_WEIGHT_SECTION in any EXPLICIT layout, and .opt.tour files. Both "KEY: VALUE" and
// "KEY : VALUE" headers are accepted. Malformed or truncated files throw FormatError.
#pragma once

#include <string>
#include <vector>

#include "algorithms/tour/instance.h"
#include "datasets/format_error.h"

namespace castbench::datasets {

struct TsplibInstance {
  std::string name, comment, edge_weight_type, edge_weight_format;
  int dimension = 0;
  tour::Instance instance;
};

TsplibInstance ReadTsplib(const std::string& path);
TsplibInstance ParseTsplib(const std::string& text, const std::string& file_name);

// An optimal-tour file: the order, 0-based.
std::vector<int> ReadTsplibTour(const std::string& path);
std::vector<int> ParseTsplibTour(const std::string& text, const std::string& file_name);

}  // namespace castbench::datasets
