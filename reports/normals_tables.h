// The normals family's report (`castbench report normals --records normals.jsonl`): normal
// error against the truth per method, on flat faces, curved faces (radius 30-80 mm), hole
// walls and within 1/2/4 spacings of a crease, from the records of `evaluate --suite normals`.
#pragma once

#include <string>
#include <vector>

#include "benchmarks/records.h"

namespace castbench::reports {

std::string NormalsSection(const std::vector<bench::Record>& records);

}  // namespace castbench::reports
