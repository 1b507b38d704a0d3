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
  CloudData c = ReadCloudData(path);
  out.width = c.width;
  out.height = c.height;
  const bool labels_s = !c.surface.empty(), labels_b = !c.boundary.empty();
  // Compacted in place (the invalid pixels of an organised cloud dropped): no second copy of
  // a scan of millions of points.
  std::size_t k = 0;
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
    if (k != i) {
      c.xyz[k] = p;
      if (labels_s) c.surface[k] = c.surface[i];
      if (labels_b) c.boundary[k] = c.boundary[i];
    }
    if (c.organised()) out.pixel.push_back(i);
    ++k;
  }
  c.xyz.resize(k);
  out.points = std::move(c.xyz);
  if (labels_s) {
    c.surface.resize(k);
    out.surface.assign(c.surface.begin(), c.surface.end());
  }
  if (labels_b) {
    c.boundary.resize(k);
    out.boundary.assign(c.boundary.begin(), c.boundary.end());
  }
  if (out.points.empty()) throw FormatError(path, 0, "no valid points in file");
  return out;
}

}  // namespace castbench::datasets
