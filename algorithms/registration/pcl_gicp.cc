#include "algorithms/registration/pcl_gicp.h"

#include <pcl/registration/gicp.h>

#include <algorithm>

#include "algorithms/registration/pcl_util.h"

namespace castbench::registration {

namespace {

Termination Align(const PairInput& in, PairOutput* out) {
  const PreparedView& ref = in.in->views[in.reference];
  const auto c = pcl_util::MakeClouds<pcl::PointXYZ>(in, TargetIndices(ref, in.in->sample_mm));
  pcl_util::Counted<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>> gicp;
  gicp.setInputSource(c.source);
  gicp.setInputTarget(c.target);
  const double radius = in.in->views[in.view].sample_radius;
  gicp.setTransformationEpsilon(std::max(1e-5, in.tolerance * radius));
  gicp.setRotationEpsilon(std::max(1e-6, in.tolerance));
  const int cap = in.max_iterations;
  return pcl_util::RunStages<decltype(gicp), pcl::PointXYZ>(
      gicp, in, c.origin, [cap](auto& r) { return r.Iterations() < cap; }, out);
}

}  // namespace

Termination PclGicp::Compute(const Prepared& in, const Options& options, Result* r) const {
  return RegisterToReference(in, options, &Align, r);
}

}  // namespace castbench::registration
