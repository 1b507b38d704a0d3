// The registration family (DESIGN.md "One method family"): multi-view registration of scans
// taken by an eye-in-hand camera on a robot. Each view is a point cloud in its camera's
// coordinates with a prior pose T_base_camera = T_base_flange * T_flange_camera from the robot
// (off by the robot's accuracy, ~0.3 mm and 0.03 degrees per axis, and its repeatability,
// 0.06 mm); the output is a refined T_base_camera per view. Units mm and degrees.
// Methods (one .h/.cc each, registered in registry.cc):
//   pose_prior       the priors unchanged (robot pose and hand-eye only)
//   pcl_icp          pcl::IterativeClosestPoint (Besl & McKay 1992), point-to-point
//   pcl_icp_normals  pcl::IterativeClosestPointWithNormals (Chen & Medioni 1992), point-to-plane
//   pcl_gicp         pcl::GeneralizedIterativeClosestPoint (Segal, Haehnel & Thrun 2009)
//   joint_ceres      ours (the paper's splicing done well): every view jointly, point-to-plane
//                    between every overlapping pair, robust loss, one prior residual per view
// The three PCL methods align every view to the reference view (options.reference), which
// keeps its prior; see pairwise.h for why the reference and not the growing union.
//
// Conventions shared by every method (Registrar::Register enforces them):
// - Non-finite points are skipped. Normals, when given, are used where a method needs them;
//   otherwise they are estimated per view by the normals family's pca_cells (toward the camera).
// - Result::T_base_camera has one rigid, finite pose per view, whatever the termination (the
//   priors where the method failed or was not run).
// - Summary::rms and ViewSummary::rms are the same figure for every method: the RMS
//   point-to-plane distance (mm) between every view's subsample and the other views at the
//   final poses, over the matches within the final correspondence distance (the splice RMS).
// - A view whose matches leave some direction of its pose unconstrained (a plane slides in its
//   own plane and turns about its normal) is counted in ViewSummary::unconstrained and named in
//   the message; a method that has no prior to hold that direction (the pairwise ones) reports
//   kDegenerate, joint_ceres (the prior holds it) keeps its termination.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"

namespace castbench::registration {

// A feature a view measured (a hole's centre): every view that holds the same `id` must put it
// at one base point. Only joint_ceres uses landmarks (one residual per view and landmark
// against a free base point, whitened by the covariance); the other methods ignore them. On a
// plate seen from above the data leave the in-plane pose free and the landmarks fix it.
struct Landmark {
  int id = 0;
  Vec3 point = Vec3::Zero();                                        // camera frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 1e-4;  // mm^2, camera frame
};

struct View {
  Points3 points;    // camera coordinates (non-finite points are skipped)
  Normals3 normals;  // optional: empty, or one unit normal per point (camera frame)
  Isometry3 T_base_camera_prior = Isometry3::Identity();
  std::vector<Landmark> landmarks;  // optional
};

struct Options {
  double prior_sigma_mm = 0.3, prior_sigma_deg = 0.03;  // per-axis sigma of each prior's error
  // 0: auto, 3 sigma of the relative error two priors leave at the views' depth (from the prior
  // sigmas) plus the final distance; the methods halve it down to the final distance
  // (3 point spacings).
  double max_correspondence_mm = 0;
  // Correspondence subsampling (voxel edge, mm). 0: auto, 2 point spacings, widened so that a
  // view gives at most max_samples samples (a full 1.3 MP view: ~1.4 mm).
  double sample_mm = 0;
  int max_samples = 10000;
  int max_iterations = 50;
  double tolerance = 1e-7;  // relative change stopping the outer loop
  int reference = 0;        // pairwise methods: the view that anchors the others
  int threads = 0;          // 0: $CASTBENCH_THREADS or the cores; results do not depend on it
  std::uint64_t seed = 0;
  bool IsValid(std::string* why) const;
};

struct ViewSummary {
  double rms = -1;  // splice RMS of this view against the others, mm (-1: no match)
  int iterations = 0;
  std::size_t correspondences = 0;
  int unconstrained = 0;  // directions of the pose the matches leave free (0 to 6)
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  int iterations = 0;
  double rms = -1;  // splice RMS over every view, mm
  std::vector<ViewSummary> views;
  double seconds = 0;
};

struct Result {
  std::vector<Isometry3> T_base_camera;  // one per view
  Summary summary;
};

struct Prepared;  // the checked, prepared input (internal.h)

class Registrar {
 public:
  virtual ~Registrar() = default;
  // const and thread-safe; never throws. Checks the options and the input (no views, a pose
  // that is not rigid, normals that do not match the points, a reference out of range:
  // kInvalidInput), returns one view's prior as it is (kFeasible), refuses a view without
  // finite points (kDegenerate) unless the method uses no data, prepares the views (normals,
  // subsample, grids), runs the method and scores the splice.
  [[nodiscard]] Result Register(const std::vector<View>& views, const Options& options) const;
  // How the method places the splice in the base frame: false/false = each view at its prior
  // (no data used); data without priors = the reference view's prior (the pairwise methods);
  // data and priors = the priors' weighted mean (joint_ceres).
  bool RegistersData() const { return UsesData(); }
  bool WeighsPriors() const { return UsesPriors(); }

 protected:
  // `in`: at least 2 views, each with finite points; r->T_base_camera holds the priors. Sets
  // r->T_base_camera (and optionally per-view iterations, r->summary.iterations and message).
  virtual Termination Compute(const Prepared& in, const Options& options, Result* r) const = 0;
  virtual bool UsesData() const { return true; }
  // True if a prior holds what the data leave free (no kDegenerate for a sliding view).
  virtual bool UsesPriors() const { return false; }
};

const Registry<Registrar>& Registrars();

// The rotation (degrees) and the translation (mm) between two poses: the angle of
// A^-1 B's rotation and |t_A - t_B|.
double RotationErrorDeg(const Isometry3& A, const Isometry3& B);
double TranslationError(const Isometry3& A, const Isometry3& B);
// True if T is finite, its rotation orthonormal with det +1 (to 1e-6) and its last row 0 0 0 1.
bool IsRigid(const Isometry3& T);

}  // namespace castbench::registration
