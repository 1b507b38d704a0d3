// Point clouds on disk: PLY (ascii and binary of either endianness) and PCD (ascii, binary,
// binary_compressed), written through PCL's pcl::io and read by castbench's own checked
// parsers, and XYZ text, with castbench's per-point labels as extra
// vertex properties: `surface` (int, id of the surface hit; -1 outliers, artefacts,
// background) and `boundary` (uchar, 1 near a hole rim or face border). Organised clouds
// (width x height pixels, NaN where invalid) keep their grid. Readers reject malformed,
// truncated and inconsistent files with a FormatError naming the file and the problem, checking
// header counts against the data size before allocating. No PCL type
// appears in this header.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/core/types.h"
#include "datasets/format_error.h"

namespace castbench::datasets {

// A cloud as stored: width x height entries, row-major; NaN xyz marks an invalid pixel.
struct CloudFile {
  int width = 0, height = 1;
  std::vector<Eigen::Vector3f> xyz;
  std::vector<std::int32_t> surface;   // empty or one per entry
  std::vector<std::uint8_t> boundary;  // empty or one per entry
  bool organised() const { return height > 1; }
};

// kBinaryCompressed: PCD only (LZF, PCL's binary_compressed); WritePly rejects it.
enum class Encoding { kBinary, kAscii, kBinaryCompressed };

// Throw FormatError (file name, "cannot write") on failure.
void WritePly(const std::string& path, const CloudFile& cloud, Encoding encoding);
void WritePcd(const std::string& path, const CloudFile& cloud, Encoding encoding);
void WriteXyz(const std::string& path, const CloudFile& cloud);  // valid points only

CloudFile ReadPly(const std::string& path);
CloudFile ReadPcd(const std::string& path);

// As ReadPly / ReadPcd (by extension), with coordinates kept in double precision (files may
// store float64).
struct CloudData {
  int width = 0, height = 1;
  Points3 xyz;  // NaN where invalid
  std::vector<std::int32_t> surface;
  std::vector<std::uint8_t> boundary;
  bool organised() const { return height > 1; }
};
CloudData ReadCloudData(const std::string& path);
// The same from the file's bytes in memory; `path` names the file in errors and its extension
// (.ply or .pcd) selects the format. Throws only FormatError (fuzz/ checks this).
CloudData ParseCloudData(const std::string& bytes, const std::string& path);
// PLY through PCL's parser (after castbench's own checks); for comparing the two readers.
CloudData ReadPlyDataPcl(const std::string& path);

// What the feature methods consume: the finite points of any supported file, with labels
// when the file has them.
struct PointCloud {
  Points3 points;
  std::vector<int> surface, boundary;  // empty when the file has no labels
  int width = 0, height = 1;           // the stored grid (organised when height > 1)
  std::vector<std::size_t> pixel;      // organised clouds: index of each point in the grid
  std::size_t invalid = 0;             // NaN entries dropped
  int dims = 3;                        // 2 for 2-column text files
};

// Dispatches on the extension: .ply .pcd .xyz .txt .csv .ds. An unorganised PLY/PCD entry
// with NaN, any entry with some but not all coordinates NaN, and infinities are errors.
PointCloud ReadPointCloud(const std::string& path);

}  // namespace castbench::datasets
