// Synthetic castings with exact ground truth, scanned by the structured-light camera model:
//  paper-specimen   the multi-target specimen of the paper's Figure 16: a plate with 9
//                   through-holes of 8 mm, 3 x 3 over the area of Table 1's centres.
//  paper-cylinders  the Table 2 theoretical cylinder (axis point, direction, r = 156.734),
//                   scanned 5 times from the robot: each scan a partial arc.
//  casting          an irregular porous casting: flange and cylindrical body with deep narrow
//                   bores close together (inner cylinders), outer cylindrical faces, and holes
//                   on planar and curved faces.
//  tilted-plate     a drilled plate with random through and blind holes of 3-20 mm seen at a
//                   tilt (bore walls visible, the table through the holes), placed anywhere.
//  curved-holes     a tube of random radius 30-80 mm with random radial blind and through holes
//                   of 4-12 mm in its curved face, seen head-on or off.
// Scenes are parametric (--param key=value) and seeded: the seed drives the camera's noise and
// artefacts and, for `casting` and the two scenes above (and `paper-specimen` with
// placement > 0), the geometry and where the part lies; by default the paper scenes keep the
// paper's geometry exactly. Every scene takes `sampling` (0 pixel lattice, 1 jittered,
// 2 laser line scanner; depth_camera.h).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/core/types.h"
#include "generators/depth_camera.h"
#include "generators/part.h"
#include "generators/robot_poses.h"

namespace castbench::generators {

struct SceneParam {
  std::string key;
  double value = 0;  // default
  double min = 0, max = 0;
  bool integer = false;
  std::string help;
};

struct SceneInfo {
  std::string name, description;
  std::vector<SceneParam> params;
};

const std::vector<SceneInfo>& Scenes();
const SceneInfo* FindScene(const std::string& name);

using SceneParams = std::map<std::string, double>;

// The scene's defaults with `overrides` (key, value text) applied. Throws
// std::invalid_argument naming the key for an unknown key, a non-number or a value out of range.
SceneParams ResolveParams(const SceneInfo& scene,
                          const std::vector<std::pair<std::string, std::string>>& overrides);

struct SceneSetup {
  std::string name;
  SceneParams params;
  Part part;
  Background table;
  CameraModel camera;
  Isometry3 T_flange_camera = Isometry3::Identity();
  std::vector<RobotView> views;
};

// Throws std::invalid_argument for an unknown scene or inconsistent parameters (holes that
// do not fit, for instance). The geometry of `casting`, `tilted-plate` and `curved-holes`
// varies with the seed.
SceneSetup BuildScene(const std::string& name, const SceneParams& params, std::uint64_t seed = 0);

struct SceneScans {
  SceneSetup setup;
  std::uint64_t seed = 0;
  std::vector<Scan> scans;  // one per view, camera coordinates
};

// Scan i draws from DeriveSeed(seed, name, i).
SceneScans GenerateScene(SceneSetup setup, std::uint64_t seed, int threads = 0);

// The valid points of every scan in base coordinates, with their labels.
struct Spliced {
  Points3 points;
  std::vector<std::int32_t> surface;
  std::vector<std::uint8_t> boundary;
  std::vector<std::int32_t> frame;  // pixels from the point's pixel to its image's edge
};
Spliced Splice(const SceneScans& s);

}  // namespace castbench::generators
