// Whole-file reads shared by every text reader (TSPLIB, XYZ, NIST .ds, Fit4CAD).
#pragma once

#include <string>

#include "datasets/format_error.h"

namespace castbench::datasets {

// Reads a whole file; throws FormatError if it cannot be opened.
std::string ReadFileText(const std::string& path);

}  // namespace castbench::datasets
