// Fit4CAD clouds (Romanengo et al. 2021, "Fit4CAD: A point cloud benchmark for fitting simple
// geometric primitives in CAD models"; ../shared/data/fit4cad/README.md): PCn.txt (points),
// PCn_primitives.txt (1-based point indices per primitive), PCn_implicit.txt (each
// primitive's type and implicit equation).
#pragma once

#include <string>
#include <vector>

#include "algorithms/core/types.h"
#include "datasets/format_error.h"

namespace castbench::datasets {

struct Fit4CadPrimitive {
  int id = 0;                        // K of PrimitiveK
  std::string type;                  // Plane, Cylinder, Cone, Sphere, Torus
  std::vector<double> coefficients;  // as in the file
  std::vector<int> indices;          // 0-based point indices
  // Plane and Cylinder only, derived from the coefficients (unit normal / axis).
  Vec3 point = Vec3::Zero(), normal = Vec3::Zero(), axis = Vec3::Zero();
  double radius = 0;
};

struct Fit4CadCloud {
  std::string name;
  Points3 points;
  // Per point: index into primitives (the first that lists it: points on the edges between
  // faces are listed under each face, despite the README), -1 none.
  std::vector<int> label;
  std::vector<Fit4CadPrimitive> primitives;
};

// Throws FormatError naming the file and line for missing files, malformed lines, indices
// out of range, non-finite values and degenerate planes/cylinders.
Fit4CadCloud ReadFit4Cad(const std::string& dir, const std::string& name);
// The cloud names (PCn) in dir, sorted by n.
std::vector<std::string> ListFit4Cad(const std::string& dir);

}  // namespace castbench::datasets
