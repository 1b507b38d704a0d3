// Accuracy runs of the registration family (suite `registration`): every method on generated
// multi-view scans whose true camera poses are known, with priors from a robot error model.
// One record per (method, case).
//
// Cases: scene x seed x prior error level, scenes
//   paper-specimen  views=3 view_angle=20 (the plate with 9 holes on the table)
//   casting         its defaults (4 views, one from above and three at 45 degrees)
// at `spacing` (the camera's resolution scaled so the field stays the same: the default 0.6 mm
// is 320 x 256 pixels, 0.3 mm 640 x 512, 0.15 the full 1280 x 1024), and levels
//   0 exact   the priors are the true poses
//   1 robot   the paper's robot: accuracy 0.3 mm / 0.03 degrees per axis, repeatability
//             0.06 mm / 0.005 degrees (generators::RobotAccuracy's defaults)
//   2 bad     accuracy 1 mm / 0.2 degrees per axis, the same repeatability
// drawn by generators::RobotErrorModel::Reported on the true T_base_flange of every view
// (T_base_camera_prior = reported flange x T_flange_camera; the accuracy is a smooth field,
// so nearby views err alike); the methods are told the level's sigmas (accuracy and
// repeatability combined; level 0: the robot's, as a user would).
//
// Metrics (mm and degrees):
//   rot_deg_v<i>, trans_mm_v<i>   T_base_camera of view i against the truth (the angle of
//                                 R_true^T R, the camera centre's offset)
//   rot_deg_mean/max, trans_mm_mean/max   over the views
//   rel_mm_mean/max               over the pairs i < j: RMS displacement of view j's points
//                                 under the estimated instead of the true T_i^-1 T_j (how far
//                                 the splice puts one view from another on the surface)
//   rel_deg_mean/max              the angle of the relative rotation's error, over the pairs
//   rms                           splice RMS (point-to-plane between views at the final poses)
//   rms_truth                     the same at the true poses (the floor: noise and sampling)
//   placement_mm                  |mean_i (c_i - c_i_true)|: the splice's common offset
//   limit_mm                      |mean_i (c_i_prior - c_i_true)|: what the priors' average
//                                 allows (joint_ceres should land there, not below)
//   correspondences, views, points
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "algorithms/core/types.h"
#include "benchmarks/records.h"

namespace castbench::bench {

// A scene's scans for registration: points in camera coordinates (NaN pixels kept), the true
// T_base_camera and T_base_flange per view, the hand-eye.
struct RegistrationScans {
  std::string scene;
  std::vector<Points3> points;
  std::vector<Isometry3> truth, flange;
  Isometry3 T_flange_camera = Isometry3::Identity();
  std::size_t finite = 0;  // finite points over all views
};
// `scene` as listed above at `spacing`; throws std::invalid_argument for an unknown scene.
RegistrationScans GenerateRegistrationScans(const std::string& scene, std::uint64_t seed,
                                            double spacing, int threads = 0);

struct RegistrationCase {
  std::string scene = "paper-specimen";
  std::uint64_t scene_seed = 1;
  int level = 1;
  double spacing = 0.6;
  std::string Name() const;  // e.g. paper-specimen_s1_robot_h0.6
};

struct RegistrationSuiteOptions {
  std::vector<std::string> scenes = {"paper-specimen", "casting"};
  std::vector<std::uint64_t> seeds = {1, 2};
  std::vector<int> levels = {0, 1, 2};
  std::vector<double> spacings = {0.6};  // 0.3, 0.15 (the full camera): --spacings
  std::vector<std::string> methods;      // empty: every registered one
  std::uint64_t seed = 1;                // the prior errors' seed (with the case name)
  int threads = 0;
  Shard shard;  // cases: RegistrationSuiteCases
};

const char* RegistrationLevelName(int level);  // "exact", "robot", "bad"

std::vector<RegistrationCase> RegistrationSuiteCases(const RegistrationSuiteOptions& options);

std::vector<Record> RunRegistrationSuite(const RegistrationSuiteOptions& options,
                                         std::ostream* progress);

}  // namespace castbench::bench
