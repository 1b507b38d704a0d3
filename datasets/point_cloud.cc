#include "datasets/point_cloud.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "datasets/point_file.h"

namespace castbench::datasets {

void WriteXyz(const std::string& path, const CloudFile& cloud) {
  std::ofstream out(path);
  if (!out) throw FormatError(path, 0, "cannot write file");
  char buf[96];
  for (const auto& p : cloud.xyz) {
    if (!p.allFinite()) continue;
    std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", double(p.x()), double(p.y()), double(p.z()));
    out << buf;
  }
  if (!out) throw FormatError(path, 0, "cannot write file");
}

PointCloud ReadPointCloud(const std::string& path) {
  const std::string ext = Extension(path);
  PointCloud out;
  if (ext != ".ply" && ext != ".pcd") {
    PointFile pf = ReadPlainPointFile(path);
    out.points = std::move(pf.points);
    out.dims = pf.dims;
    out.width = static_cast<int>(out.points.size());
    return out;
  }
  const CloudData c = ReadCloudData(path);
  out.width = c.width;
  out.height = c.height;
  const bool labels_s = !c.surface.empty(), labels_b = !c.boundary.empty();
  out.points.reserve(c.xyz.size());
  for (std::size_t i = 0; i < c.xyz.size(); ++i) {
    const auto& p = c.xyz[i];
    const int nans = std::isnan(p.x()) + std::isnan(p.y()) + std::isnan(p.z());
    if (nans == 3) {
      if (!c.organised()) {
        throw FormatError(
            path, 0, "point " + std::to_string(i) + " is NaN in an unorganised cloud (height 1)");
      }
      ++out.invalid;
      continue;
    }
    if (nans > 0 || !p.allFinite()) {
      throw FormatError(path, 0, "point " + std::to_string(i) + " has a non-finite coordinate");
    }
    out.points.push_back(p);
    if (labels_s) out.surface.push_back(c.surface[i]);
    if (labels_b) out.boundary.push_back(c.boundary[i]);
    if (c.organised()) out.pixel.push_back(i);
  }
  if (out.points.empty()) throw FormatError(path, 0, "no valid points in file");
  return out;
}

}  // namespace castbench::datasets
