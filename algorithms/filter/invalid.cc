#include "algorithms/filter/methods.h"

namespace castbench::filter {

Result Invalid::Apply(const Points3& points, const Options& options) const {
  Result r;
  if (!CheckInput(points, options, &r)) return r;
  r.keep = FiniteMask(points);
  Finish(&r);
  return r;
}

}  // namespace castbench::filter
