// The JSON of detected holes for detect-features, the fields detect-holes prints (the lead's
// detect-holes is gaining its own shared HoleJson: once it lands, this calls it).
#pragma once

#include <vector>

#include "algorithms/holes/holes.h"
#include "apps/cli.h"

namespace castbench::cli {

// [{center, axis, diameter, diameter_uncorrected, rim_points, rms}], one per hole.
Json HolesJson(const std::vector<holes::Hole>& holes);

}  // namespace castbench::cli
