#include "algorithms/registration/pcl_icp.h"

#include <pcl/registration/icp.h>

#include "algorithms/registration/pcl_util.h"

namespace castbench::registration {

namespace {

Termination Align(const PairInput& in, PairOutput* out) {
  const PreparedView& ref = in.in->views[in.reference];
  const auto c =
      pcl_util::MakeClouds<pcl::PointXYZ>(in, TargetIndices(ref, in.in->sample_mm / 2));
  pcl_util::Counted<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>> icp;
  icp.setInputSource(c.source);
  icp.setInputTarget(c.target);
  pcl_util::SetIcpTolerance(icp, in);
  return pcl_util::RunStages<decltype(icp), pcl::PointXYZ>(
      icp, in, c.origin, [](auto& r) { return pcl_util::IcpConverged(r); }, out);
}

}  // namespace

Termination PclIcp::Compute(const Prepared& in, const Options& options, Result* r) const {
  return RegisterToReference(in, options, &Align, r);
}

}  // namespace castbench::registration
