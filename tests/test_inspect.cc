// The end-to-end inspection (issue 12): the robot's pose error model, the inspect verb's input
// files, and (with the registration family) the chain itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "algorithms/core/rng.h"
#include "datasets/format_error.h"
#include "datasets/inspect_session.h"
#include "generators/robot_poses.h"
#include "generators/scenes.h"

namespace castbench {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Isometry3 RandomPose(Rng& rng) {
  Isometry3 T = Isometry3::Identity();
  const Vec3 w(rng.Normal(), rng.Normal(), rng.Normal());
  T.linear() = generators::RotationExp(w);
  T.translation() = Vec3(rng.Uniform(-1500, 1500), rng.Uniform(-1500, 1500), rng.Uniform(0, 1500));
  return T;
}

TEST(RobotErrorModel, ExactRobotReportsTheTruePoseBitForBit) {
  const generators::RobotErrorModel robot({0, 0, 0, 0}, 7);
  Rng rng(1), noise(2);
  for (int k = 0; k < 20; ++k) {
    const Isometry3 T = RandomPose(rng);
    EXPECT_EQ(robot.Reported(T, noise).matrix(), T.matrix());
  }
}

TEST(RobotErrorModel, AccuracyAndRepeatabilityHaveTheirStatedSizes) {
  // Absolute accuracy alone: per-axis RMS over random positions is the stated value, and
  // nearby poses (10 mm apart) err alike.
  const generators::RobotErrorModel acc({0.3, 0.03, 0, 0}, 11);
  Rng rng(3), noise(4);
  double st = 0, sr = 0, near = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const Isometry3 T = RandomPose(rng);
    const Isometry3 R = acc.Reported(T, noise);
    st += (R.translation() - T.translation()).squaredNorm();
    sr += std::pow(Eigen::AngleAxisd(R.linear() * T.linear().transpose()).angle(), 2);
    Isometry3 T2 = T;
    T2.translation() += Vec3(10, 0, 0);
    const Isometry3 R2 = acc.Reported(T2, noise);
    near += ((R2.translation() - T2.translation()) - (R.translation() - T.translation()))
                .squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(st / (3 * n)), 0.3, 0.03);
  EXPECT_NEAR(std::sqrt(sr / (3 * n)) / kDeg, 0.03, 0.004);
  EXPECT_LT(std::sqrt(near / (3 * n)), 0.03);  // 10 mm of an 800 mm wavelength
  // Repeatability alone: independent Gaussian per pose, per-axis sigma as stated.
  const generators::RobotErrorModel rep({0, 0, 0.06, 0.005}, 11);
  double s2 = 0;
  for (int k = 0; k < n; ++k) {
    const Isometry3 T = RandomPose(rng);
    s2 += (rep.Reported(T, noise).translation() - T.translation()).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(s2 / (3 * n)), 0.06, 0.003);
}

TEST(RobotErrorModel, ScenesReportTheTruePosesUnlessAsked) {
  auto build = [](std::vector<std::pair<std::string, std::string>> over) {
    over.emplace_back("views", "3");
    over.emplace_back("view_angle", "20");
    const auto* info = generators::FindScene("paper-specimen");
    return generators::BuildScene("paper-specimen", generators::ResolveParams(*info, over), 5);
  };
  const auto exact = build({});
  for (const auto& v : exact.views) EXPECT_EQ(v.T_base_flange_reported.matrix(), v.T_base_flange.matrix());
  const auto off = build({{"robot_accuracy_mm", "0.3"}, {"robot_accuracy_deg", "0.03"},
                          {"robot_repeatability_mm", "0.06"}});
  for (std::size_t i = 0; i < off.views.size(); ++i) {
    const double e =
        (off.views[i].T_base_flange_reported.translation() - off.views[i].T_base_flange.translation())
            .norm();
    EXPECT_GT(e, 1e-4);
    EXPECT_LT(e, 3.0);
    EXPECT_EQ(off.views[i].T_base_flange.matrix(), exact.views[i].T_base_flange.matrix());
  }
  const auto again = build({{"robot_accuracy_mm", "0.3"}, {"robot_accuracy_deg", "0.03"},
                            {"robot_repeatability_mm", "0.06"}});
  for (std::size_t i = 0; i < off.views.size(); ++i)
    EXPECT_EQ(off.views[i].T_base_flange_reported.matrix(),
              again.views[i].T_base_flange_reported.matrix());
}

class InspectFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("castbench_inspect_files_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const auto p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  std::filesystem::path dir_;
};

TEST_F(InspectFiles, PosesAndCalibrationRoundTrip) {
  Rng rng(9);
  std::vector<datasets::InspectionPose> poses;
  for (int k = 0; k < 3; ++k) poses.push_back({"scan_00" + std::to_string(k) + ".ply", RandomPose(rng)});
  const std::string pp = (dir_ / "poses.json").string();
  datasets::WriteInspectionPoses(poses, pp);
  const auto back = datasets::ReadInspectionPoses(pp);
  ASSERT_EQ(back.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back[k].file, poses[k].file);
    EXPECT_TRUE(back[k].T_base_flange.matrix().isApprox(poses[k].T_base_flange.matrix(), 1e-15));
  }
  datasets::InspectionCalibration c;
  c.T_flange_camera = generators::DefaultHandEye();
  c.t_flange_tcp = generators::DefaultTcp();
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Identity() * 1e-6;
  C(0, 3) = C(3, 0) = 2e-7;
  c.covariance = C;
  const std::string cp = (dir_ / "cal.json").string();
  datasets::WriteInspectionCalibration(c, cp);
  const auto cb = datasets::ReadInspectionCalibration(cp);
  EXPECT_TRUE(cb.T_flange_camera.matrix().isApprox(c.T_flange_camera.matrix(), 1e-15));
  ASSERT_TRUE(cb.t_flange_tcp && cb.covariance);
  EXPECT_EQ(*cb.t_flange_tcp, *c.t_flange_tcp);
  EXPECT_EQ(*cb.covariance, C);
}

TEST_F(InspectFiles, BadFilesNameTheFieldAndProblem) {
  auto expect_error = [&](const std::string& text, const std::string& what, bool poses) {
    const std::string p = Write("f.json", text);
    try {
      if (poses)
        datasets::ReadInspectionPoses(p);
      else
        datasets::ReadInspectionCalibration(p);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const datasets::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  const std::string I = "[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]";
  expect_error("{\"scans\": [{\"file\": \"a.ply\", \"T_base_flange\": [1,0,0,0, 0,2,0,0, 0,0,1,0, "
               "0,0,0,1]}]}",
               "scans[0].T_base_flange: not rigid", true);
  expect_error("{\"scans\": [{\"file\": \"a.ply\"}]}", "scans[0].T_base_flange: missing", true);
  expect_error("{\"scans\": []}", "scans: empty", true);
  expect_error("{\"scans\": [{\"T_base_flange\": " + I + "}]}", "scans[0].file", true);
  expect_error("{\"scans\": [{\"file\": \"a.ply\", \"T_base_flange\": [1,0,0]}]}",
               "expected 16 numbers", true);
  expect_error("{\"scans\": [", "not valid JSON", true);
  expect_error("{\"K\": null}", "T_flange_camera: missing", false);
  expect_error("{\"T_flange_camera\": " + I + ", \"t_flange_tcp\": [1, 2]}",
               "t_flange_tcp: expected 3 numbers", false);
  expect_error("{\"T_flange_camera\": " + I + ", \"covariance_T_flange_camera\": [1, 2]}",
               "expected 36 numbers", false);
  expect_error("{\"T_flange_camera\": " + I + ", \"t_flange_tcp\": [1, 2, \"x\"]}",
               "t_flange_tcp[2]: expected a number", false);
}

}  // namespace
}  // namespace castbench
