// The end-to-end inspection (paper sections 2-3, Figures 13-15): scans from several robot
// poses -> registration (splice) -> holes in every view -> one feature per hole, merged over
// the views that saw it -> robot base frame with an uncertainty per feature -> the probe's
// shortest open path and one flange pose per hole. It composes the families (registration,
// holes, tour, calibration's chain) and owns no algorithm of its own (DESIGN.md, inspect/).
//
// Frames and names (calibration/chain.h): T_base_camera = T_base_flange * T_flange_camera;
// the tool point is T_base_flange * t_flange_tcp. Holes are found in each scan's camera
// coordinates (viewpoint at the origin) and taken to the base by the registered
// T_base_camera of their view.
//
// Order: the holes of every scan first (they do not depend on the poses); then they are
// associated across the views at the priors' placement (the robot's error is a fraction of a
// millimetre, the merge distance half a diameter): a detection joins the nearest hole so far
// that has none from its view, within half the smaller diameter, axes within
// merge_angle_deg, diameters within 25 %. Then the registration, every hole two views saw a
// landmark (registration::Landmark: joint_ceres uses them, and they fix what a plate's surface
// leaves free, its in-plane pose); then each hole fused at the registered poses: the centre
// the information-weighted mean of the detections' recognition covariances, the axis the
// weighted mean of the axes, the diameter the mean.
//
// Uncertainty (first order, in the base frame), the sum of three independent parts:
//  - recognition: each detection's own bound (holes::Hole::center_covariance), rotated to the
//    base and fused over the views as above;
//  - robot: the per-view flange pose error, per-axis sigma robot_sigma_mm and robot_sigma_deg
//    (base-frame rotation vector), correlated between views by robot_correlation (0: the
//    repeatability, independent; 1: the absolute accuracy of nearby poses, common);
//  - hand-eye: calibration.covariance (ml's, a left perturbation of T_flange_camera in the
//    flange frame: the camera turned about its own origin and moved), common to every view.
//  Both pose errors reach a hole through the placement the registration method gives the
//  splice (PlacementRule): the priors' weighted mean for a joint method (every view moves
//  the splice a little), the reference view's error for a pairwise method anchored there, the
//  hole's own views' errors for pose_prior.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"
#include "algorithms/cylinder/fitter.h"
#include "algorithms/holes/holes.h"
#include "algorithms/registration/registration.h"
#include "algorithms/segment/segment.h"
#include "algorithms/tour/solver.h"

namespace castbench::inspect {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

struct Scan {
  std::string name;  // for messages (the file name)
  Points3 points;    // camera coordinates; non-finite points are ignored
  Isometry3 T_base_flange = Isometry3::Identity();  // as the robot reports it
};

struct Calibration {
  Isometry3 T_flange_camera = Isometry3::Identity();
  std::optional<Vec3> t_flange_tcp;  // absent: the tool point is the flange origin
  // Covariance of T_flange_camera: [rotation (rad, left perturbation in the flange frame),
  // translation (mm)] (calibrate hand-eye --method ml prints it).
  std::optional<Matrix6> covariance;
};

struct Options {
  std::string registration = "joint_ceres";
  registration::Options registration_options;  // prior sigmas: set from robot_sigma_* below
  // The registration sees each scan through the filter family's voxel_grid at this leaf (mm;
  // 0: 2 x the scan's spacing, the filter's default; < 0: every point): it matches voxel
  // samples of about 1.4 mm on a full view anyway, and its normals and grids cost in
  // proportion to the points. Measured on the specimen (3 views of 1.27 M points, the paper
  // robot): every point 5.6 s of registration (hole-to-hole error 0.0065 mm), 0.6 mm 3.4 s
  // (0.0071), 1 mm 2.0 s (0.0059).
  double registration_voxel = 1.0;
  std::string holes_pipeline = "castbench";
  holes::Options holes;  // viewpoint and threads are set per scan
  double robot_sigma_mm = 0.06, robot_sigma_deg = 0.005;
  double robot_correlation = 0;  // in [0, 1]
  std::optional<Vec3> start;     // default: the first scan's tool point
  double standoff = 0;           // mm along the hole axis, out of the material
  std::string tour = "auto";
  tour::Options tour_options;
  double merge_angle_deg = 20;
  // Cylinders: the segmentation method run on the splice (every registered scan in the base
  // frame); empty: none.
  std::string cylinders = segment::kDefaultMethod;
  segment::Options segment_options;
  int threads = 0;
  bool IsValid(std::string* why) const;
};

struct HoleFeature {
  Vec3 center = Vec3::Zero();  // base frame
  Vec3 axis = Vec3::UnitZ();   // unit, out of the material
  double diameter = 0;
  holes::HoleKind kind = holes::HoleKind::kUnknown;
  double depth = -1;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of the centre, mm^2: the sum of
  Eigen::Matrix3d covariance_recognition = Eigen::Matrix3d::Zero();  // these three
  Eigen::Matrix3d covariance_robot = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d covariance_hand_eye = Eigen::Matrix3d::Zero();
  double axis_sd_deg = 0;
  std::vector<int> views;          // the scans that saw it
  std::vector<Vec3> view_centers;  // each view's own centre (base frame), same order
};

struct CylinderFeature {
  Vec3 point =
      Vec3::Zero();  // on the axis, base frame: the axis point nearest its points' centroid
  Vec3 axis = Vec3::UnitZ();
  double radius = 0;
  bool inner = false;  // a bore (normals toward the axis)
  double arc_deg = 0, rms = 0;
  std::size_t points = 0;
  std::vector<int> views;  // the scans whose points it holds
  // The axis point's covariance (mm^2; rank 2 in the recognition part: nothing along the axis)
  // as for holes: the fit's first-order bound at its RMS (cylinder::Bound, on the splice's
  // voxel samples), the robot's and the hand-eye's at the point; the axis direction's and the
  // radius's standard deviations. The radius and its sd come from each view's own points
  // (RadiusFromViews), else from the splice's fit.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d covariance_recognition = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d covariance_robot = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d covariance_hand_eye = Eigen::Matrix3d::Zero();
  double axis_sd_deg = 0, radius_sd = 0;
};

struct RegisteredScan {
  Isometry3 T_base_camera = Isometry3::Identity();
  Isometry3 T_base_camera_prior = Isometry3::Identity();
  double rms = -1;
  int iterations = 0;
  std::size_t holes = 0;  // detections in this scan
};

struct PlannedPose {
  int feature = 0;  // index into Result::holes
  Isometry3 T_base_flange = Isometry3::Identity();
  Vec3 tool_point = Vec3::Zero();
};

struct Plan {
  std::string method;
  std::vector<int> order;  // indices into Result::holes, in visiting order
  double length = 0;       // mm, from the start through every tool point
  bool optimal = false;
  double lower_bound = -1;
  Vec3 start = Vec3::Zero();
  std::vector<PlannedPose> poses;  // in visiting order
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  std::string registration_termination;
  std::size_t detections = 0;
  double seconds_registration = 0, seconds_holes = 0, seconds_cylinders = 0, seconds_plan = 0,
         seconds = 0;
};

// How a registration method places the splice in the base frame.
enum class PlacementRule {
  kPerView,       // each view where its prior puts it (pose_prior)
  kReference,     // the reference view's prior (pairwise methods anchored there)
  kPriorAverage,  // the priors' weighted mean (joint methods)
};

struct Result {
  PlacementRule placement =
      PlacementRule::kPerView;  // how the splice was placed (the method's rule, or per view when
                                // the registration failed)
  std::vector<HoleFeature> holes;
  std::vector<CylinderFeature> cylinders;
  std::vector<RegisteredScan> registration;  // one per scan
  Plan plan;
  Summary summary;
};

// The holes of every scan in its camera's coordinates (options.holes_pipeline, viewpoint at
// the camera); a scan without holes gives an empty list. They do not depend on the poses or
// the calibration, so runs that vary only those can detect once and pass them to Inspect.
std::vector<std::vector<holes::Hole>> DetectPerScan(const std::vector<Scan>& scans,
                                                    const Options& options);

// What the registration sees of a scan's (finite) points: the voxel_grid subsample at
// options.registration_voxel (every point when it is negative or the filter keeps < 100).
Points3 RegistrationPoints(const Points3& points, const Options& options);

// A cylinder's radius from each view's own points: the splice's fit, refined by least squares
// on one view's points (at least kMinViewRadiusPoints; a view whose fit strays more than 2
// degrees or max(0.5 mm, 5 %) from the splice's is left out), weighted by the inverse of each
// fit's bound. A radius does not depend on where its view is placed, so the splice's residual
// misregistration stays out of it: a fraction of a micrometre with exact poses and microns with
// the paper's robot, many times the bound of a fit on 10^5 points. views = 0: none fitted.
inline constexpr std::size_t kMinViewRadiusPoints = 200;
struct ViewRadius {
  double radius = 0, sd = 0;
  int views = 0;
};
ViewRadius RadiusFromViews(const cylinder::Cylinder& splice_fit,
                           const std::vector<Points3>& by_view);

// Never throws for bad data: an empty or unusable input is a failure Termination with a
// message naming the scan or the field. Unknown method names throw UnknownNameError.
// `detections`: DetectPerScan's result for these scans, or null to detect here.
Result Inspect(const std::vector<Scan>& scans, const Calibration& calibration,
               const Options& options,
               const std::vector<std::vector<holes::Hole>>* detections = nullptr);

// --- the placement of a splice (also the accuracy suite's limit) -----------------------------

// From the method's registrar (RegistersData, WeighsPriors); UnknownNameError for a bad name.
PlacementRule RuleOf(const std::string& registration_method);

// A rigid error as a twist about the base point c: a point x moves by w x (x - c) + u;
// (w [rad], u [mm]).
Vector6 TwistAbout(const Isometry3& T_error, const Vec3& c);

// The weights A_i of the placement error g = sum_i A_i e_i (twists about c) given the views'
// pose errors e_i (twists about c), for `rule`, priors of per-axis sigma (sigma_mm, sigma_deg)
// about each camera centre, over the views `seen` (kPerView: the mean over them; kReference:
// `reference` alone; kPriorAverage: every view's prior, whatever saw the hole).
std::vector<Matrix6> PlacementWeights(const std::vector<Isometry3>& T_base_camera, const Vec3& c,
                                      double sigma_mm, double sigma_deg, PlacementRule rule,
                                      int reference, const std::vector<int>& seen);

// The registration priors' per-axis sigmas about each camera centre, as Inspect sets them:
// the flange's error plus its rotation's lever to the camera. An exact robot (sigma 0) gets
// 1e-6 mm and 1e-7 degrees, poses held as given: at the former 1e-3 mm and 1e-4 degrees the
// data's own biases moved exactly placed views by 0.3-0.7 um, which no covariance carried
// (hole NEES up to 25, cylinder point NEES 4-10 on the casting at 45 degrees).
void PriorSigmas(const Options& options, const Calibration& calibration, double* sigma_mm,
                 double* sigma_deg);

// Displacement of x under the twist g about c.
Vec3 Displace(const Vector6& g, const Vec3& c, const Vec3& x);

// The flange orientation whose z axis is `z` (unit) and that is closest to R_prev.
Eigen::Matrix3d ClosestWithZ(const Eigen::Matrix3d& R_prev, const Vec3& z);

}  // namespace castbench::inspect
