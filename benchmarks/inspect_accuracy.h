// End-to-end accuracy of the inspection (suite `inspect`, issue 12), and the runs behind
// `report paper`'s Table 1.
//
// One run: a scene scanned from its robot poses (the scans see the TRUE camera poses), the
// robot reporting each flange pose with its error (generators::RobotErrorModel at the case's
// accuracy and repeatability), a calibration (exact, or estimated by hand-eye `ml` from a
// generated calibration session of the same rig with pixel noise and the same robot error
// level), then inspect::Inspect with a registration method; the base-frame holes are matched
// to the truth (the nearest true centre within half its diameter, axes within 20 degrees).
//
// Metrics per run (mm unless named):
//   holes_true, holes_found, matched, missed, duplicates (two found holes on one true hole),
//   spurious (found holes on no true hole); kind_correct, kind_unknown (matched holes whose
//   through / blind is right, or not told)
//   center_mean, center_max        |found - true| over the matched holes
//   distance_mean, distance_max    hole-to-hole distances against the truth, every pair
//   limit_mean                     the placement limit: what the priors allow. The
//                                  registration method's placement rule
//                                  (inspect::PlacementWeights) applied to the errors
//                                  injected into the priors (reported flange x estimated
//                                  hand-eye against the true camera pose), at each true centre
//   ratio_to_limit                 center_mean / limit_mean (reported when limit_mean > 0.05)
//   nees                           mean over matched holes of e^T C^-1 e / 3 (C the reported
//                                  covariance): 1 when the covariance is calibrated
//   nees_n                         the number of terms
//   plan_length, plan_optimal, seconds_registration, seconds_holes, seconds_plan
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "algorithms/inspect/inspect.h"
#include "benchmarks/records.h"
#include "generators/part.h"
#include "generators/scenes.h"

namespace castbench::bench {

struct InspectCase {
  std::string scene = "paper-specimen";
  int views = 3;
  double view_angle = 20;
  // The robot at the scans (and in the calibration session).
  double accuracy_mm = 0, accuracy_deg = 0, repeatability_mm = 0, repeatability_deg = 0;
  std::string calibration = "exact";  // "exact" or "ml"
  double pixel_sigma = 0.2;           // the calibration session's
  double noise = 0.02;                // the scanner's depth noise at the working distance
  int sampling = 0;                   // the scene's: 0 lattice, 1 jittered, 2 line scanner
  double spacing = 0.15;              // mm per pixel at the working distance; the field of
                                      // view stays the default camera's (fewer pixels)
  std::string registration = "joint_ceres";
  std::string pipeline = "castbench";  // inspect::Options::holes_pipeline
  std::uint64_t seed = 1;
  std::string robot = "exact";  // the robot level's name, for the record
  std::string Name() const;
};

// The robot levels of the suite: "exact"; "repeat" (0.06 mm, 0.005 deg repeatability only);
// "paper" (the paper robot's 0.3 mm / 0.03 deg absolute accuracy + the repeatability).
// Throws std::invalid_argument for another name.
void SetRobot(const std::string& level, InspectCase* c);

struct InspectHoleMatch {
  int found = -1;  // index into Result::holes
  int truth = -1;  // index into the part's holes
  Vec3 error = Vec3::Zero();
  double limit = 0;  // |placement limit displacement| at the true centre
  double nees = 0;   // e^T C^-1 e / 3
};

// A cylinder of the splice against the part's cylinder it lies on: errors across the true axis,
// of the radius and of the axis direction, each normalised by what inspect reported (NEES:
// the point's across the axis, 2 dof; the axis's 2 dof; the radius's 1 dof).
struct InspectCylinderMatch {
  int found = -1;    // index into Result::cylinders
  int surface = -1;  // the part's Surface id
  double point_err = 0, radius_err = 0, angle_deg = 0;
  double nees_point = 0, nees_axis = 0, nees_radius = 0;
};

// Each reported cylinder matched to the true cylinder with its radius within 5 % and 0.5 mm,
// its axis within 2 degrees and its axis point within 1 mm of the true axis (the nearest by
// axis distance); the others are spurious.
std::vector<InspectCylinderMatch> MatchCylinders(const inspect::Result& result,
                                                 const std::vector<generators::Surface>& surfaces,
                                                 int* spurious);

struct InspectEvaluation {
  std::vector<InspectHoleMatch> matches;
  std::vector<InspectCylinderMatch> cylinders;
  int cylinders_spurious = 0;
  int holes_true = 0, holes_found = 0, missed = 0, duplicates = 0, spurious = 0;
  int kind_correct = 0, kind_unknown = 0;  // over the matched holes: through or blind
  // The holes whose rim some view sees whole (generators::RimVisibility = 1: in view, unblocked,
  // not grazing), and how many of those were matched: recall of what could be seen.
  int holes_seen = 0, matched_seen = 0;
  double center_mean = 0, center_max = 0, distance_mean = 0, distance_max = 0;
  double limit_mean = 0, nees = 0;
};

struct InspectRun {
  InspectCase c;
  std::uint64_t scene_seed = 0;      // the scene's (scans, robot field)
  inspect::Calibration calibration;  // as used
  inspect::Result result;
  InspectEvaluation evaluation;
  std::vector<Vec3> truth_centers;  // the part's holes
};

// The inspect options a case implies: its registration method, the robot's sigmas (accuracy
// and repeatability combined per axis) and their correlation between views: the accuracy's
// share of the variance times the accuracy field's own correlation
// (RobotErrorModel::FieldCorrelation) averaged over the pairs of `flange_positions` (the
// views' true flange positions; none: as if the views coincided).
inspect::Options CaseOptions(const InspectCase& c, int threads,
                             const std::vector<Vec3>& flange_positions = {});
// The views' true flange positions.
std::vector<Vec3> FlangePositions(const generators::SceneSetup& setup);

// Generated scans as inspect's input: the finite points in camera coordinates and the flange
// poses the robot reported (or the true ones).
std::vector<inspect::Scan> ScansOf(const generators::SceneScans& s, bool reported = true);

// Generates, calibrates, inspects and evaluates one case. Throws std::invalid_argument for a
// bad scene or parameters.
InspectRun RunInspectCase(const InspectCase& c, int threads = 0);

// The rig's hand-eye estimated by hand-eye `ml` from a generated calibration session (15
// views, the case's pixel noise and robot), with ml's covariance; t_flange_tcp the true tool.
inspect::Calibration CalibrateRig(const InspectCase& c, std::uint64_t seed);

// The tool by pivot calibration (calibration::CalibrateTcp): 8 flange poses, tilted 15-30
// degrees about a pivot at `pivot`, reported by the case's robot (field seed `robot_seed`).
Vec3 EstimateTcp(const InspectCase& c, const Vec3& pivot, std::uint64_t robot_seed,
                 std::uint64_t seed);

// Matches the found holes to the truth and scores them (the metrics above). T_true and
// T_prior: each scan's true camera pose and its prior (reported flange x the calibration's
// hand-eye), for the placement limit.
InspectEvaluation EvaluateInspection(const inspect::Result& result,
                                     const std::vector<generators::Hole>& truth,
                                     const std::vector<Isometry3>& T_true,
                                     const std::vector<Isometry3>& T_prior,
                                     const inspect::Options& options,
                                     const inspect::Calibration& calibration);

// The cases: scenes x robots x calibrations x samplings x view angles x noises x spacings x
// instances x methods x pipelines. An empty list of view angles keeps each scene's default tilt of
// the views (20 degrees).
struct InspectSuiteOptions {
  std::vector<std::string> robots = {"exact", "paper"};
  std::vector<std::string> calibrations = {"exact", "ml"};
  std::vector<std::string> methods;  // registration methods; empty: every registered one
  std::vector<std::string> scenes = {"paper-specimen"};
  std::vector<int> samplings = {0};
  std::vector<double> view_angles = {20};
  std::vector<double> noises = {0.02};
  std::vector<double> spacings = {0.15};
  std::vector<std::string> pipelines = {"castbench"};  // hole pipelines (+ "pcl_peer")
  int instances = 1;
  std::uint64_t seed = 1;
};

std::vector<InspectCase> InspectSuiteCases(const InspectSuiteOptions& options);
std::vector<Record> RunInspectSuite(const InspectSuiteOptions& options, std::ostream* progress,
                                    const Shard& shard = {});
Record InspectRecord(const InspectRun& run);

// The consistency of the reported covariances over independent runs (seeds): each run's mean
// NEES m_r has expectation 1 when the covariance is calibrated, whatever the correlation of
// the holes within a run (they share the placement error), so the runs are the units.
struct NeesConsistency {
  int runs = 0;       // runs with at least one matched hole
  int holes = 0;      // matched holes over all runs
  double mean = 0;    // mean of m_r
  double ci_low = 0;  // 95 % interval of the mean (Student t over the runs; needs 2 runs)
  double ci_high = 0;
  double pooled_p = 0;  // two-sided p of 3 * sum(nees) against chi2(3 * holes), as if the
                        // holes were independent (optimistic when they share errors)
};
NeesConsistency NeesOverRuns(const std::vector<double>& run_mean_nees,
                             const std::vector<int>& run_holes);

}  // namespace castbench::bench
