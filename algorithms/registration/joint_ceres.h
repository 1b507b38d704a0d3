// joint_ceres (ours; the paper's splicing of the views, done jointly): every view's pose at
// once, by Ceres (Levenberg-Marquardt, dense normal Cholesky), from
//  - point-to-plane residuals between every overlapping ordered pair (i, j): each voxel sample
//    of view i against its nearest point of view j within the correspondence distance (normals
//    within 20 degrees), on the target's normal (Chen & Medioni 1992), divided by the noise
//    sigma estimated from the current residuals (1.4826 MAD), under a Huber loss at 1.345
//    sigma; correspondences re-found every outer iteration, the distance halved from the start
//    distance to the final one;
//  - the landmarks (View::landmarks) that two views or more hold: per view and landmark, the
//    whitened offset between the view's landmark in the base frame and a free base point;
//  - one prior residual per view: the rotation vector of R_prior^T R (radians over
//    prior_sigma_deg) and R_prior^T (t - t_prior), the camera centre's offset in the prior's
//    camera frame (over prior_sigma_mm): invariant under a rigid motion of the base.
// No view is fixed: the data fix the views' relative poses and the priors the placement of the
// whole splice, which lands at the prior-weighted average (with pure-translation prior errors
// e_i, the views' mean camera-centre offset is the mean of the e_i). Each view's pose is
// perturbed about its samples' centroid (well-conditioned rotations). Ceres runs on one
// thread (its parallel cost sums are not bit-reproducible); the matching runs on
// options.threads, so the result does not depend on them.
// Outer loop: converged when the distance has reached the final one and either the
// correspondences repeat or no pose moved by more than `tolerance` (rotation in radians, the
// centroid's displacement over the samples' RMS radius).
#pragma once

#include "algorithms/registration/registration.h"

namespace castbench::registration {

class JointCeres final : public Registrar {
 protected:
  Termination Compute(const Prepared& in, const Options& options, Result* r) const override;
  bool UsesPriors() const override { return true; }
};

}  // namespace castbench::registration
