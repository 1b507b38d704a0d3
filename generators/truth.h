// Ground truth of a generated scene as truth.json (DESIGN.md "Data, truth and records"):
// every hole (centre on the entry face, unit axis out of the material, diameter), every
// cylinder (point, axis, radius, inner or outer), every planar face, the camera intrinsics and
// the robot poses. Coordinates are robot base coordinates; transforms are 4x4 row-major
// matrices named T_to_from.
#pragma once

#include <string>
#include <vector>

#include "generators/scenes.h"

namespace castbench::generators {

struct TruthFiles {
  std::vector<std::string> scans;  // one per scan, camera coordinates
  std::string spliced;             // all scans in base coordinates
};

// truth.json text (pretty-printed, deterministic).
std::string TruthJson(const SceneScans& s, const TruthFiles& files);

}  // namespace castbench::generators
