// Every plane, cylinder and hole of a whole scan, without labels: a segmentation method
// (family segment) for the planes and cylinders and the hole pipeline (holes::DetectHoles)
// for the holes, on the same points. What `castbench detect-features` runs, and what its
// speed benchmark times.
#pragma once

#include <optional>

#include "algorithms/core/types.h"
#include "algorithms/holes/holes.h"
#include "algorithms/segment/segment.h"

namespace castbench::features {

struct Result {
  segment::Result segmentation;
  holes::Result holes;                           // empty when no hole options were given
  double segment_seconds = 0, hole_seconds = 0;  // each stage's own wall time
};

// The two stages read the same points and share nothing else. With more than one thread
// (segment_options.threads, 0: every core) they run side by side, each with that many threads
// of its own: each is serial over long stretches (region growing's seeds, the rim
// extraction), so the wall time is about the longer of the two. Each gives the same output
// whatever its thread count, so the result does not depend on this. Without hole_options the
// hole pipeline is skipped.
Result DetectFeatures(const Points3& points, const segment::Segmenter& method,
                      const segment::Options& segment_options,
                      const std::optional<holes::Options>& hole_options);

}  // namespace castbench::features
