// The PCL side of the pairwise methods (included only by pcl_icp.cc, pcl_icp_normals.cc and
// pcl_gicp.cc; DESIGN.md keeps PCL out of public headers): clouds in float, shifted by the
// target's centroid so that float keeps the precision; the coarse-to-fine stages every PCL
// method runs (the correspondence distance halved from the start distance to the final one,
// each stage at most max_iterations iterations, started from the previous stage's answer).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/default_convergence_criteria.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <string>
#include <vector>

#include "algorithms/registration/internal.h"

namespace castbench::registration::pcl_util {

template <typename PointT>
void SetPoint(PointT* q, const Vec3& p, const Vec3& n) {
  q->x = static_cast<float>(p.x());
  q->y = static_cast<float>(p.y());
  q->z = static_cast<float>(p.z());
  if constexpr (std::is_same_v<PointT, pcl::PointNormal>) {
    q->normal_x = static_cast<float>(n.x());
    q->normal_y = static_cast<float>(n.y());
    q->normal_z = static_cast<float>(n.z());
    q->curvature = 0;
  } else {
    (void)n;
  }
}

// The source (the view's samples in the reference frame) and the target (the reference view's
// points `target`, its camera frame), both shifted by -origin.
template <typename PointT>
struct Clouds {
  typename pcl::PointCloud<PointT>::Ptr source{new pcl::PointCloud<PointT>};
  typename pcl::PointCloud<PointT>::Ptr target{new pcl::PointCloud<PointT>};
  Vec3 origin = Vec3::Zero();
};

template <typename PointT>
Clouds<PointT> MakeClouds(const PairInput& in, const std::vector<int>& target) {
  Clouds<PointT> c;
  const PreparedView& ref = in.in->views[in.reference];
  Vec3 o = Vec3::Zero();
  for (int k : target) o += ref.points[k];
  if (!target.empty()) o /= static_cast<double>(target.size());
  c.origin = o;
  c.target->resize(target.size());
  for (std::size_t k = 0; k < target.size(); ++k)
    SetPoint(&(*c.target)[k], ref.points[target[k]] - o, ref.normals[target[k]]);
  c.source->resize(in.source.size());
  for (std::size_t k = 0; k < in.source.size(); ++k)
    SetPoint(&(*c.source)[k], in.source[k] - o, in.source_normals[k]);
  return c;
}

// A rigid double transform from PCL's float matrix: the rotation re-orthonormalised (float
// leaves it orthonormal to ~1e-7 only), in the unshifted frame.
inline Isometry3 Unshift(const Eigen::Matrix4f& M, const Vec3& origin) {
  const Eigen::Matrix4d D = M.cast<double>();
  Eigen::Quaterniond q(Eigen::Matrix3d(D.topLeftCorner<3, 3>()));
  q.normalize();
  Isometry3 S = Isometry3::Identity();
  S.linear() = q.toRotationMatrix();
  S.translation() = D.topRightCorner<3, 1>();
  Isometry3 A = Isometry3::Identity(), B = Isometry3::Identity();
  A.translation() = origin;
  B.translation() = -origin;
  return A * S * B;
}

// Exposes the iteration count (protected in pcl::Registration).
template <typename Base>
class Counted : public Base {
 public:
  int Iterations() const { return this->nr_iterations_; }
};

// Runs `reg` (input and target already set) over the coarse-to-fine stages. `converged(reg)`
// says whether the last stage met its convergence test (not the iteration cap).
template <typename Reg, typename PointT, typename Converged>
Termination RunStages(Reg& reg, const PairInput& in, const Vec3& origin, Converged converged,
                      PairOutput* out) {
  Eigen::Matrix4f guess = Eigen::Matrix4f::Identity();
  pcl::PointCloud<PointT> aligned;
  bool last_converged = false;
  int total = 0;
  for (double d = in.start_distance;; d = std::max(in.final_distance, d / 2)) {
    reg.setMaxCorrespondenceDistance(d);
    reg.setMaximumIterations(in.max_iterations);
    reg.align(aligned, guess);
    total += reg.Iterations();
    if (!reg.getFinalTransformation().allFinite()) {
      out->message = "PCL returned a non-finite transform";
      return Termination::kFailed;
    }
    guess = reg.getFinalTransformation();
    last_converged = converged(reg);
    if (d <= in.final_distance) break;
  }
  out->correction = Unshift(guess, origin);
  out->iterations = total;
  return last_converged ? Termination::kConverged : Termination::kMaxIterations;
}

// The tolerance as PCL's ICP thresholds: the translation step against the samples' extent
// (squared, mm^2) and the rotation step, floored at 1e-4 mm and 1e-5 rad (PCL computes the step
// in float, whose noise keeps finer tests from ever passing), and the relative change of the
// mean squared error, floored at 1e-6.
template <typename Icp>
void SetIcpTolerance(Icp& icp, const PairInput& in) {
  const double radius = in.in->views[in.view].sample_radius;
  icp.setTransformationEpsilon(std::pow(std::max(1e-4, in.tolerance * radius), 2));
  icp.setTransformationRotationEpsilon(std::cos(std::max(1e-5, in.tolerance)));
  icp.setEuclideanFitnessEpsilon(std::max(1e-6, in.tolerance));
}

template <typename Icp>
bool IcpConverged(Icp& icp) {
  return icp.hasConverged() &&
         icp.getConvergeCriteria()->getConvergenceState() !=
             pcl::registration::DefaultConvergenceCriteria<float>::CONVERGENCE_CRITERIA_ITERATIONS;
}

}  // namespace castbench::registration::pcl_util
