// Suite `holes_anywhere` (issue 9): the hole pipeline on holes in any face, seen from any view.
// Scenes tilted-plate (random through and blind holes of 3-20 mm in a flat plate, random
// placement) and curved-holes (random radial holes in a body of random radius 30-80 mm) from
// generators/, swept over view tilt, sampling (lattice, jittered rays, line scanner), spacing
// and noise; every boundary method through the whole pipeline, and the PCL-only peer.
//
// A hole is expected when the scan sees its whole mouth (generators::RimVisibility >= 0.98,
// geometry only). A found hole matches the nearest true hole whose centre lies within a
// quarter diameter; found holes that match a hole only partly in view are neither counted
// nor false; the rest are false. Metrics (mm, degrees):
//   expected, found, matched, missed, false_holes, recall, precision
//   center_err_mean/max, diam_err_mean/max, axis_deg_max (signed: axes must agree)
//   axis_from_wall (matched holes whose axis came from the wall), axis_from_rim (from an
//   oblique hole's elliptic mouth), hole_tilt (the bores' lean), kind_correct (through /
//   blind as the truth; unknown counts as wrong), kind_unknown
//   seconds (the whole detection), points
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "benchmarks/records.h"

namespace castbench::bench {

struct HolesAnywhereOptions {
  std::vector<double> tilts = {0, 15, 30, 45, 60, 70};  // tilted-plate view tilt, degrees
  std::vector<double> curved_tilts = {0, 15, 30};       // curved-holes view angle
  std::vector<double> hole_tilts = {0};    // tilted-plate bore lean (oblique holes), degrees
  std::vector<int> samplings = {0, 1, 2};  // lattice, jittered, line scanner
  std::vector<double> spacings = {0.2};
  std::vector<double> noises = {0.03};
  std::vector<std::string> methods;  // boundary methods; empty: sweep_rolling_band
  bool peer = false;                 // also the pcl_peer pipeline
  bool viewpoint = true;             // give the pipelines the camera's position
  bool curved = true, tilted = true;
  int instances = 1;
  std::uint64_t seed = 1;
  Shard shard;  // cases: the scans (instance, spacing, noise, sampling, scene and tilt)
};

std::vector<Record> RunHolesAnywhere(const HolesAnywhereOptions& options, std::ostream* progress);

}  // namespace castbench::bench
