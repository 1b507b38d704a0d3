// The end-to-end inspection (issue 12): the robot's pose error model, the inspect verb's input
// files, and (with the registration family) the chain itself.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "algorithms/calibration/chain.h"
#include "algorithms/core/rng.h"
#include "algorithms/cylinder/least_squares.h"
#include "algorithms/inspect/inspect.h"
#include "benchmarks/inspect_accuracy.h"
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
    near +=
        ((R2.translation() - T2.translation()) - (R.translation() - T.translation())).squaredNorm();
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

// The accuracy field's correlation between two flange positions d apart, over robots (seeds),
// is sin(kd)/(kd) with k = 2 pi / 800 mm: 600 robots, translation errors at p and p + d u for
// random p and directions u; each correlation within 0.1 (about 2.5 standard errors).
TEST(RobotErrorModel, FieldCorrelationIsTheModelsOwn) {
  Rng rng(7), noise(8);
  for (double d : {0.0, 150.0, 300.0, 600.0}) {
    double sab = 0, saa = 0, sbb = 0;
    for (int k = 0; k < 600; ++k) {
      const generators::RobotErrorModel robot({0.3, 0, 0, 0}, 1000 + static_cast<std::uint64_t>(k));
      const Isometry3 T = RandomPose(rng);
      Isometry3 T2 = T;
      const Vec3 u = Vec3(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
      T2.translation() += d * u;
      const Vec3 a = robot.Reported(T, noise).translation() - T.translation();
      const Vec3 b = robot.Reported(T2, noise).translation() - T2.translation();
      sab += a.dot(b);
      saa += a.squaredNorm();
      sbb += b.squaredNorm();
    }
    EXPECT_NEAR(sab / std::sqrt(saa * sbb), generators::RobotErrorModel::FieldCorrelation(d), 0.1)
        << "d = " << d;
  }
  EXPECT_DOUBLE_EQ(generators::RobotErrorModel::FieldCorrelation(0), 1);
  EXPECT_NEAR(generators::RobotErrorModel::FieldCorrelation(400), 0, 1e-12);  // k d = pi
}

TEST(RobotErrorModel, ScenesReportTheTruePosesUnlessAsked) {
  auto build = [](std::vector<std::pair<std::string, std::string>> over) {
    over.emplace_back("views", "3");
    over.emplace_back("view_angle", "20");
    const auto* info = generators::FindScene("paper-specimen");
    return generators::BuildScene("paper-specimen", generators::ResolveParams(*info, over), 5);
  };
  const auto exact = build({});
  for (const auto& v : exact.views)
    EXPECT_EQ(v.T_base_flange_reported.matrix(), v.T_base_flange.matrix());
  const auto off = build({{"robot_accuracy_mm", "0.3"},
                          {"robot_accuracy_deg", "0.03"},
                          {"robot_repeatability_mm", "0.06"}});
  for (std::size_t i = 0; i < off.views.size(); ++i) {
    const double e = (off.views[i].T_base_flange_reported.translation() -
                      off.views[i].T_base_flange.translation())
                         .norm();
    EXPECT_GT(e, 1e-4);
    EXPECT_LT(e, 3.0);
    EXPECT_EQ(off.views[i].T_base_flange.matrix(), exact.views[i].T_base_flange.matrix());
  }
  const auto again = build({{"robot_accuracy_mm", "0.3"},
                            {"robot_accuracy_deg", "0.03"},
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
  for (int k = 0; k < 3; ++k)
    poses.push_back({"scan_00" + std::to_string(k) + ".ply", RandomPose(rng)});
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
  expect_error(
      "{\"scans\": [{\"file\": \"a.ply\", \"T_base_flange\": [1,0,0,0, 0,2,0,0, 0,0,1,0, "
      "0,0,0,1]}]}",
      "scans[0].T_base_flange: not rigid", true);
  expect_error("{\"scans\": [{\"file\": \"a.ply\"}]}", "scans[0].T_base_flange: missing", true);
  expect_error("{\"scans\": []}", "scans: empty", true);
  expect_error("{\"scans\": [{\"T_base_flange\": " + I + "}]}", "scans[0].file", true);
  expect_error("{\"scans\": [{\"file\": \"a.ply\", \"T_base_flange\": [1,0,0]}]}",
               "expected 16 numbers", true);
  expect_error("{\"scans\": [", "not valid JSON", true);
  // A number beyond double (nlohmann's out_of_range, not a parse_error; fuzz finding).
  expect_error("{\"scans\": [{\"file\": \"a.ply\", \"T_base_flange\": [5e5240093039]}]}",
               "not valid JSON", true);
  expect_error("{\"T_flange_camera\": [1e999999]}", "not valid JSON", false);
  expect_error("{\"K\": null}", "T_flange_camera: missing", false);
  expect_error("{\"T_flange_camera\": " + I + ", \"t_flange_tcp\": [1, 2]}",
               "t_flange_tcp: expected 3 numbers", false);
  expect_error("{\"T_flange_camera\": " + I + ", \"covariance_T_flange_camera\": [1, 2]}",
               "expected 36 numbers", false);
  expect_error("{\"T_flange_camera\": " + I + ", \"t_flange_tcp\": [1, 2, \"x\"]}",
               "t_flange_tcp[2]: expected a number", false);
}

TEST(Placement, CommonErrorsMoveTheSpliceByThemselves) {
  Rng rng(5);
  std::vector<Isometry3> T;
  for (int k = 0; k < 4; ++k) T.push_back(RandomPose(rng));
  const Vec3 c(100, -50, 300);
  // Every prior off by the same rigid error: the joint placement is off by it too.
  inspect::Vector6 e;
  e << 1e-4, -2e-4, 3e-4, 0.2, -0.1, 0.05;
  const auto A = inspect::PlacementWeights(T, c, 0.3, 0.03, inspect::PlacementRule::kPriorAverage,
                                           0, {0, 1, 2, 3});
  inspect::Vector6 g = inspect::Vector6::Zero();
  Eigen::Matrix<double, 6, 6> sum = Eigen::Matrix<double, 6, 6>::Zero();
  for (const auto& a : A) {
    g += a * e;
    sum += a;
  }
  EXPECT_LT((g - e).norm(), 1e-12);
  EXPECT_LT((sum - Eigen::Matrix<double, 6, 6>::Identity()).norm(), 1e-9);
  // About the centroid of the camera centres, translations average.
  Vec3 centroid = Vec3::Zero();
  for (const auto& t : T) centroid += t.translation() / 4;
  const auto B = inspect::PlacementWeights(T, centroid, 0.3, 0.03,
                                           inspect::PlacementRule::kPriorAverage, 0, {});
  Vec3 mean = Vec3::Zero();
  inspect::Vector6 h = inspect::Vector6::Zero();
  for (int k = 0; k < 4; ++k) {
    inspect::Vector6 ek = inspect::Vector6::Zero();
    ek.tail<3>() = Vec3(rng.Normal(), rng.Normal(), rng.Normal());
    mean += ek.tail<3>() / 4;
    h += B[k] * ek;
  }
  EXPECT_LT((h.tail<3>() - mean).norm(), 1e-9);
  // The reference rule takes the reference view's error; per view the mean over `seen`.
  const auto R =
      inspect::PlacementWeights(T, c, 0.3, 0.03, inspect::PlacementRule::kReference, 2, {});
  EXPECT_TRUE(R[2].isIdentity() && R[0].isZero() && R[1].isZero() && R[3].isZero());
  const auto P =
      inspect::PlacementWeights(T, c, 0.3, 0.03, inspect::PlacementRule::kPerView, 0, {1, 3});
  EXPECT_TRUE(P[0].isZero() && P[2].isZero());
  EXPECT_TRUE(P[1].isApprox(0.5 * Eigen::Matrix<double, 6, 6>::Identity()));
}

TEST(Placement, TwistOfAKnownErrorAndItsDisplacement) {
  Isometry3 E = Isometry3::Identity();
  E.linear() = generators::RotationExp(Vec3(0, 0, 1e-3));
  E.translation() = Vec3(0.1, 0, 0);
  const Vec3 c(10, 0, 0), x(10, 5, 0);
  const inspect::Vector6 g = inspect::TwistAbout(E, c);
  EXPECT_NEAR((inspect::Displace(g, c, x) - (E * x - x)).norm(), 0, 1e-5);  // first order
}

TEST(Plan, ClosestOrientationWithTheToolIntoTheHole) {
  Rng rng(8);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Matrix3d R0 = RandomPose(rng).linear();
    const Vec3 z = Vec3(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
    const Eigen::Matrix3d R = inspect::ClosestWithZ(R0, z);
    EXPECT_LT((R.col(2) - z).norm(), 1e-12);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    // No other rotation with that z is closer: the angle to R0 equals the angle between the
    // z axes (the minimal turn), and turning about z only moves away.
    const double turn = Eigen::AngleAxisd(R * R0.transpose()).angle();
    EXPECT_NEAR(turn, std::acos(std::clamp(R0.col(2).dot(z), -1.0, 1.0)), 1e-9);
    const Eigen::Matrix3d Rz = R * Eigen::AngleAxisd(0.1, Vec3::UnitZ()).toRotationMatrix();
    EXPECT_GT(Eigen::AngleAxisd(Rz * R0.transpose()).angle(), turn - 1e-12);
  }
}

// A small specimen (640 x 512 pixels, 0.3 mm spacing): 3 views at 20 degrees.
std::vector<inspect::Scan> SpecimenScans(const generators::SceneSetup** setup_out,
                                         std::vector<std::pair<std::string, std::string>> over,
                                         std::uint64_t seed) {
  static std::map<std::string, generators::SceneScans> cache;
  over.insert(over.end(), {{"views", "3"},
                           {"view_angle", "20"},
                           {"width", "640"},
                           {"height", "512"},
                           {"spacing", "0.3"}});
  std::string key = std::to_string(seed);
  for (const auto& [k, v] : over) key += k + v;
  auto it = cache.find(key);
  if (it == cache.end()) {
    const auto* info = generators::FindScene("paper-specimen");
    it = cache
             .emplace(key, generators::GenerateScene(
                               generators::BuildScene("paper-specimen",
                                                      generators::ResolveParams(*info, over), seed),
                               seed, 2))
             .first;
  }
  *setup_out = &it->second.setup;
  return bench::ScansOf(it->second);
}

// Where a camera-frame point lands in the base frame when 4000 hand-eyes are drawn as left
// perturbations of T_flange_camera (R = exp(w) R_hat, t = t_hat + dt) from the covariance C
// (rotation, then translation): the covariance of its displacement.
Eigen::Matrix3d DrawnHandEyeCovariance(const Isometry3& T_base_flange,
                                       const Isometry3& T_flange_camera,
                                       const Eigen::Matrix<double, 6, 6>& C, const Vec3& point,
                                       std::uint64_t seed) {
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> L(C);
  Rng rng(seed);
  const Vec3 x0 = T_base_flange * T_flange_camera * point;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    Eigen::Matrix<double, 6, 1> z;
    for (int a = 0; a < 6; ++a) z(a) = rng.Normal();
    const Eigen::Matrix<double, 6, 1> d = L.matrixL() * z;
    Isometry3 X = T_flange_camera;
    X.linear() = generators::RotationExp(d.head<3>()) * X.linear();
    X.translation() += d.tail<3>();
    const Vec3 e = T_base_flange * X * point - x0;
    S += e * e.transpose() / n;
  }
  return S;
}

// The hand-eye part of a hole's covariance is what its stated convention gives: hand-eyes drawn
// as left perturbations of T_flange_camera (R = exp(w) R_hat, t = t_hat + dt) from the stated
// covariance move the hole seen by one view (pose_prior places it by that view) with the
// covariance inspect reports, per axis within 15 % over 4000 draws. A rotation about the
// flange origin instead of the camera's (the old propagation) reported 1.6 to 1.7 times the
// variance here: the hole is 400 mm from the camera, 520 mm from the flange.
TEST(Inspect, HandEyeCovarianceFollowsTheLeftPerturbation) {
  inspect::Scan scan;
  scan.name = "scan_000";
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) scan.points.emplace_back(i * 2.0, j * 2.0, 400.0);
  scan.T_base_flange.linear() = generators::RotationExp(Vec3(0.3, -0.2, 2.5));
  scan.T_base_flange.translation() = Vec3(600, -200, 700);
  holes::Hole h;
  h.center = Vec3(10, 5, 400);
  h.axis = Vec3(0, 0, -1);
  h.diameter = 8;
  h.kind = holes::HoleKind::kThrough;
  h.center_covariance = 1e-8 * Eigen::Matrix3d::Identity();
  h.axis_sd_deg = 0.01;
  const std::vector<std::vector<holes::Hole>> det = {{h}};
  inspect::Calibration cal;
  cal.T_flange_camera = generators::DefaultHandEye();
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
  C.diagonal() << std::pow(0.02 * kDeg, 2), std::pow(0.01 * kDeg, 2), std::pow(0.03 * kDeg, 2),
      0.05 * 0.05, 0.02 * 0.02, 0.04 * 0.04;
  C(0, 4) = C(4, 0) = 0.5 * std::sqrt(C(0, 0) * C(4, 4));
  cal.covariance = C;
  inspect::Options o;
  o.registration = "pose_prior";
  o.cylinders.clear();
  o.threads = 1;
  const auto r = inspect::Inspect({scan}, cal, o, &det);
  ASSERT_EQ(r.holes.size(), 1u) << r.summary.message;
  const Eigen::Matrix3d reported = r.holes[0].covariance_hand_eye;
  const Eigen::Matrix3d S =
      DrawnHandEyeCovariance(scan.T_base_flange, cal.T_flange_camera, C, h.center, 9);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(S(a, a) / reported(a, a), 1, 0.15) << "axis " << a;
}

// A cylinder of the splice carries an uncertainty like a hole's: the fit's bound across its
// axis (nothing along it), the radius's, and the hand-eye's part as hand-eyes drawn from the
// stated covariance move its axis point (per axis within 15 % over 4000 draws).
TEST(Inspect, CylindersCarryTheirUncertainty) {
  inspect::Scan scan;
  scan.name = "scan_000";
  const double R = 40, sigma = 0.02;
  Rng noise(5);
  // A 120-degree patch of a cylinder along the camera's x axis, its near side 300 mm away.
  for (int i = -150; i <= 150; ++i)
    for (int j = -120; j <= 120; ++j) {
      const double phi = j * 0.5 * kDeg, x = i * 0.25;
      const Vec3 n(0, std::sin(phi), -std::cos(phi));
      scan.points.push_back(Vec3(x, 0, 340) + R * n + sigma * noise.Normal() * n);
    }
  scan.T_base_flange.linear() = generators::RotationExp(Vec3(0.3, -0.2, 2.5));
  scan.T_base_flange.translation() = Vec3(600, -200, 700);
  inspect::Calibration cal;
  cal.T_flange_camera = generators::DefaultHandEye();
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
  C.diagonal() << std::pow(0.02 * kDeg, 2), std::pow(0.01 * kDeg, 2), std::pow(0.03 * kDeg, 2),
      0.05 * 0.05, 0.02 * 0.02, 0.04 * 0.04;
  cal.covariance = C;
  inspect::Options o;
  o.registration = "pose_prior";
  o.threads = 1;
  const std::vector<std::vector<holes::Hole>> none(1);
  const auto r = inspect::Inspect({scan}, cal, o, &none);
  ASSERT_EQ(r.cylinders.size(), 1u) << r.summary.message;
  const auto& c = r.cylinders[0];
  EXPECT_NEAR(c.radius, R, 0.01);
  EXPECT_EQ(c.views, std::vector<int>{0});
  // Recognition: positive across the axis, zero along it.
  const Eigen::Matrix3d& Cr = c.covariance_recognition;
  EXPECT_LT(std::abs(c.axis.dot(Cr * c.axis)), 1e-12);
  EXPECT_GT(Cr.trace(), 0);
  EXPECT_LT(std::sqrt(Cr.trace()), 0.01);  // a few hundred voxel samples at 0.02 mm noise
  EXPECT_GT(c.radius_sd, 0);
  EXPECT_LT(c.radius_sd, 0.01);
  EXPECT_GT(c.axis_sd_deg, 0);
  EXPECT_TRUE(c.covariance_robot.allFinite());
  // The hand-eye part against the draws.
  const Vec3 cam = (scan.T_base_flange * cal.T_flange_camera).inverse() * c.point;
  const Eigen::Matrix3d S =
      DrawnHandEyeCovariance(scan.T_base_flange, cal.T_flange_camera, C, cam, 11);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(S(a, a) / c.covariance_hand_eye(a, a), 1, 0.15) << "axis " << a;
  EXPECT_TRUE((c.covariance - c.covariance_recognition - c.covariance_robot - c.covariance_hand_eye)
                  .isZero(1e-15));
}

// A cylinder's radius from its views' own points: two 120-degree patches of one cylinder, the
// second misplaced by 0.02 mm (a splice's residual misregistration). The splice's fit takes
// the misplacement into its radius, many times its bound; the views' fits do not, and their
// fused sd is the scatter of the fused radius over 100 noise draws (mean NEES 1.07; 0.99 over
// 300).
TEST(Inspect, RadiusFromViewsIgnoresTheirPlacement) {
  const double R = 40, sigma = 0.02;
  const cylinder::Cylinder truth{Vec3(3, -2, 1), Vec3(0.1, 0.2, 1).normalized(), R};
  const Vec3 e1 = truth.axis.unitOrthogonal(), e2 = truth.axis.cross(e1);
  const Vec3 shift(0.012, -0.016, 0.004);
  double nees = 0, splice_nees = 0;
  const int draws = 100;
  for (int d = 0; d < draws; ++d) {
    Rng noise(100 + static_cast<std::uint64_t>(d));
    std::vector<Points3> by_view(2);
    Points3 all;
    for (int v = 0; v < 2; ++v)
      for (int i = -40; i <= 40; ++i)
        for (int j = -60; j <= 60; ++j) {
          const double phi = (v == 0 ? 0 : 150) * kDeg + j * kDeg, t = i * 0.5;
          const Vec3 n = std::cos(phi) * e1 + std::sin(phi) * e2;
          Vec3 p = truth.point + t * truth.axis + R * n + sigma * noise.Normal() * n;
          if (v == 1) p += shift;
          by_view[static_cast<std::size_t>(v)].push_back(p);
          all.push_back(p);
        }
    const inspect::ViewRadius vr = inspect::RadiusFromViews(truth, by_view);
    ASSERT_EQ(vr.views, 2);
    ASSERT_GT(vr.sd, 0);
    nees += std::pow((vr.radius - R) / vr.sd, 2);
    cylinder::Cylinder splice = truth;
    cylinder::Options co;
    ASSERT_TRUE(IsUsable(cylinder::RefineLeastSquares(all, nullptr, co, &splice).termination));
    const cylinder::FitBound fb = cylinder::Bound(splice, all, cylinder::Rms(splice, all));
    splice_nees += std::pow((splice.radius - R) / fb.radius_sd_mm, 2);
  }
  nees /= draws;
  splice_nees /= draws;
  EXPECT_GT(nees, 0.6);
  EXPECT_LT(nees, 1.5);
  EXPECT_GT(splice_nees, 10) << "the misplacement should bias the splice's radius";
  // A view with too few points is left out; none fitted gives views = 0.
  std::vector<Points3> few(2);
  few[0].push_back(truth.point + R * e1);
  EXPECT_EQ(inspect::RadiusFromViews(truth, few).views, 0);
}

// The suite's cylinder check: a reported cylinder is matched to the true one it lies on, and
// its errors are normalised by what it reported; one on no true cylinder is spurious.
TEST(InspectSuite, CylindersMatchedAndNormalised) {
  generators::Surface t;
  t.id = 7;
  t.type = generators::Surface::Type::kCylinder;
  t.point = Vec3(0, 0, 0);
  t.axis = Vec3::UnitZ();
  t.radius = 20;
  generators::Surface plane;
  plane.id = 1;
  inspect::Result r;
  inspect::CylinderFeature f;
  f.point = Vec3(0.03, -0.04, 12);  // 0.05 across the axis
  f.axis = Vec3(std::sin(0.01 * kDeg), 0, std::cos(0.01 * kDeg));
  f.radius = 20.02;
  f.covariance = Eigen::Vector3d(0.03 * 0.03, 0.04 * 0.04, 1).asDiagonal();
  f.radius_sd = 0.01;
  f.axis_sd_deg = 0.01;
  r.cylinders.push_back(f);
  f.radius = 35;  // no such cylinder
  r.cylinders.push_back(f);
  int spurious = -1;
  const auto m = bench::MatchCylinders(r, {plane, t}, &spurious);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(spurious, 1);
  EXPECT_EQ(m[0].surface, 7);
  EXPECT_NEAR(m[0].point_err, 0.05, 1e-12);
  EXPECT_NEAR(m[0].nees_point, 1.0, 1e-9);  // (1 + 1) / 2
  EXPECT_NEAR(m[0].radius_err, 0.02, 1e-12);
  EXPECT_NEAR(m[0].nees_radius, 4.0, 1e-9);
  EXPECT_NEAR(m[0].angle_deg, 0.01, 1e-9);
  EXPECT_NEAR(m[0].nees_axis, 0.5, 1e-6);  // one axis' worth over two
}

// The suite's consistency check: runs whose errors are drawn from the reported covariance have
// a mean NEES near 1 with 1 inside the interval; the same errors against a covariance four
// times too small have 4 and a pooled p below 1e-6; one run has no interval; runs without
// matched holes do not count.
TEST(NeesOverRuns, CalibratedAndOptimisticCovariances) {
  Rng rng(3);
  std::vector<double> good, bad;
  std::vector<int> n;
  for (int r = 0; r < 40; ++r) {
    const int holes = 9;
    double s = 0;
    for (int k = 0; k < holes; ++k)
      for (int a = 0; a < 3; ++a) s += std::pow(rng.Normal(), 2);
    good.push_back(s / (3 * holes));
    bad.push_back(4 * s / (3 * holes));
    n.push_back(holes);
  }
  good.push_back(std::nan(""));
  bad.push_back(std::nan(""));
  n.push_back(0);
  const auto g = bench::NeesOverRuns(good, n);
  EXPECT_EQ(g.runs, 40);
  EXPECT_EQ(g.holes, 360);
  EXPECT_NEAR(g.mean, 1, 0.1);
  EXPECT_LT(g.ci_low, 1);
  EXPECT_GT(g.ci_high, 1);
  EXPECT_GT(g.pooled_p, 0.01);
  const auto b = bench::NeesOverRuns(bad, n);
  EXPECT_NEAR(b.mean, 4, 0.4);
  EXPECT_GT(b.ci_low, 1);
  EXPECT_LT(b.pooled_p, 1e-6);
  const auto one = bench::NeesOverRuns({2.0}, {9});
  EXPECT_EQ(one.runs, 1);
  EXPECT_EQ(one.ci_low, one.ci_high);
  EXPECT_EQ(bench::NeesOverRuns({}, {}).runs, 0);
}

TEST(Inspect, ExactPosesFindEveryHoleOnceAndPlanTheProbe) {
  const generators::SceneSetup* setup = nullptr;
  const auto scans = SpecimenScans(&setup, {}, 3);
  inspect::Calibration cal;
  cal.T_flange_camera = setup->T_flange_camera;
  cal.t_flange_tcp = generators::DefaultTcp();
  inspect::Options o;
  o.robot_sigma_mm = o.robot_sigma_deg = 0;
  o.threads = 2;
  const inspect::Result r = inspect::Inspect(scans, cal, o);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  const auto& truth = setup->part.holes();
  ASSERT_EQ(r.holes.size(), truth.size());
  std::vector<int> hit(truth.size(), 0);
  for (const auto& f : r.holes) {
    int best = 0;
    for (std::size_t t = 1; t < truth.size(); ++t)
      if ((truth[t].center - f.center).norm() < (truth[best].center - f.center).norm())
        best = static_cast<int>(t);
    ++hit[best];
    // 0.3 mm spacing: the recognition alone, a few hundredths of a mm.
    EXPECT_LT((truth[best].center - f.center).norm(), 0.08);
    EXPECT_GT(f.axis.dot(truth[best].axis), std::cos(0.5 * kDeg));
    EXPECT_EQ(f.views.size(), 3u);
    EXPECT_GT(f.covariance.trace(), 0);
  }
  for (int h : hit) EXPECT_EQ(h, 1);
  // The plan: every hole once, proven optimal, the tool into each hole.
  EXPECT_TRUE(r.plan.optimal);
  ASSERT_EQ(r.plan.poses.size(), truth.size());
  std::vector<int> order = r.plan.order;
  std::sort(order.begin(), order.end());
  for (int k = 0; k < static_cast<int>(order.size()); ++k) EXPECT_EQ(order[k], k);
  double len = (r.plan.poses[0].tool_point - r.plan.start).norm();
  for (std::size_t k = 0; k < r.plan.poses.size(); ++k) {
    const auto& pp = r.plan.poses[k];
    if (k > 0) len += (pp.tool_point - r.plan.poses[k - 1].tool_point).norm();
    EXPECT_LT((calibration::ToolPoint(pp.T_base_flange, *cal.t_flange_tcp) - pp.tool_point).norm(),
              1e-9);
    EXPECT_LT((pp.T_base_flange.linear().col(2) + r.holes[pp.feature].axis).norm(), 1e-9);
  }
  EXPECT_NEAR(len, r.plan.length, 1e-6);
  EXPECT_LT(
      (r.plan.start - calibration::ToolPoint(scans[0].T_base_flange, *cal.t_flange_tcp)).norm(),
      1e-9);
}

TEST(Inspect, RegistrationKeepsThePartsGeometryUnderRobotError) {
  const generators::SceneSetup* setup = nullptr;
  const auto scans = SpecimenScans(&setup,
                                   {{"robot_accuracy_mm", "0.3"},
                                    {"robot_accuracy_deg", "0.03"},
                                    {"robot_repeatability_mm", "0.06"},
                                    {"robot_repeatability_deg", "0.005"}},
                                   4);
  inspect::Calibration cal;
  cal.T_flange_camera = setup->T_flange_camera;
  inspect::Options o;
  o.robot_sigma_mm = std::hypot(0.3, 0.06);
  o.robot_sigma_deg = std::hypot(0.03, 0.005);
  o.threads = 2;
  auto distances = [&](const inspect::Result& r) {
    // Mean error of the hole-to-hole distances against the truth.
    const auto& truth = setup->part.holes();
    std::vector<int> match;
    for (const auto& f : r.holes) {
      int best = 0;
      for (std::size_t t = 1; t < truth.size(); ++t)
        if ((truth[t].center - f.center).norm() < (truth[best].center - f.center).norm())
          best = static_cast<int>(t);
      match.push_back(best);
    }
    double s = 0;
    int n = 0;
    for (std::size_t a = 0; a < r.holes.size(); ++a)
      for (std::size_t b = a + 1; b < r.holes.size(); ++b, ++n)
        s += std::abs((r.holes[a].center - r.holes[b].center).norm() -
                      (truth[match[a]].center - truth[match[b]].center).norm());
    return n ? s / n : 1e9;
  };
  o.registration = "pose_prior";
  const auto prior = inspect::Inspect(scans, cal, o);
  o.registration = "joint_ceres";
  const auto joint = inspect::Inspect(scans, cal, o);
  ASSERT_TRUE(IsUsable(joint.summary.termination)) << joint.summary.message;
  EXPECT_EQ(joint.holes.size(), setup->part.holes().size());
  // The robot's error does not merge the views' holes well; registration does.
  EXPECT_LT(distances(joint), 0.03);
  EXPECT_LT(distances(joint), distances(prior));
}

TEST(Inspect, BadInputIsReportedNotCrashed) {
  inspect::Calibration cal;
  inspect::Options o;
  EXPECT_EQ(inspect::Inspect({}, cal, o).summary.termination, Termination::kInvalidInput);
  inspect::Scan s;
  s.name = "scan_007.ply";
  s.points = {Vec3(0, 0, 400), Vec3(1, 0, 400), Vec3(0, 1, 400)};
  s.T_base_flange.matrix()(0, 0) = 2;
  const auto r = inspect::Inspect({s}, cal, o);
  EXPECT_EQ(r.summary.termination, Termination::kInvalidInput);
  EXPECT_NE(r.summary.message.find("scan_007.ply"), std::string::npos);
  s.T_base_flange = Isometry3::Identity();
  s.points = {Vec3::Constant(std::nan(""))};
  EXPECT_EQ(inspect::Inspect({s}, cal, o).summary.termination, Termination::kInvalidInput);
  o.robot_correlation = 2;
  EXPECT_EQ(inspect::Inspect({s}, cal, o).summary.termination, Termination::kInvalidInput);
  // A cloud without holes: no features, no plan, not an error.
  inspect::Options ok;
  s.points.clear();
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) s.points.emplace_back(i * 0.3, j * 0.3, 400);
  const auto none = inspect::Inspect({s}, cal, ok);
  EXPECT_TRUE(IsUsable(none.summary.termination));
  EXPECT_TRUE(none.holes.empty() && none.plan.poses.empty());
}

}  // namespace
}  // namespace castbench
