#include "algorithms/features/features.h"

#include <future>

#include "algorithms/core/threads.h"
#include "algorithms/core/timer.h"

namespace castbench::features {

Result DetectFeatures(const Points3& points, const segment::Segmenter& method,
                      const segment::Options& segment_options,
                      const std::optional<holes::Options>& hole_options) {
  Result r;
  auto run_holes = [&] {
    const Stopwatch watch;
    r.holes = holes::DetectHoles(points, *hole_options);
    r.hole_seconds = watch.Seconds();
  };
  const bool side_by_side = hole_options && ResolveThreads(segment_options.threads) > 1;
  // The future's destructor waits for the task, also when the segmentation throws, so the
  // task never outlives `points` or `r`.
  std::future<void> holes_done;
  if (side_by_side) holes_done = std::async(std::launch::async, run_holes);
  {
    const Stopwatch watch;
    r.segmentation = method.Segment(points, nullptr, segment_options);
    r.segment_seconds = watch.Seconds();
  }
  if (side_by_side)
    holes_done.get();
  else if (hole_options)
    run_holes();
  return r;
}

}  // namespace castbench::features
