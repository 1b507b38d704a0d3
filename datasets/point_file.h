// Plain point files: .xyz / .txt / .csv (x y [z] per line, comma or blank separated, '#'
// comments) and NIST .ds (first line the number of points, then x y z per line). PLY and PCD
// are read through PCL in point_cloud.h, whose ReadPointCloud reads every format. Every reader
// rejects malformed and truncated files, NaN and infinities with a FormatError naming the file
// and line.
#pragma once

#include <string>

#include "algorithms/core/types.h"
#include "datasets/format_error.h"

namespace castbench::datasets {

struct PointFile {
  Points3 points;
  int dims = 3;  // 2 when every line had two coordinates (z is then 0)
};

PointFile ParseXyz(const std::string& text, const std::string& file_name);
PointFile ParseNistDs(const std::string& text, const std::string& file_name);

// Dispatches on the extension (.xyz .txt .csv .ds); throws FormatError for others.
PointFile ReadPlainPointFile(const std::string& path);

// Lower-cased extension including the dot ("" if none).
std::string Extension(const std::string& path);

}  // namespace castbench::datasets
