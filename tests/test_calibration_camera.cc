// Camera calibration (issue 11, camera part): Zhang's published result, exact recovery on
// noise-free synthetic sessions for both models and both calibrators, the covariance against
// Monte Carlo, planar PnP, TCP pivot calibration, the chain, the session reader and writer,
// and the calibration-session generator.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/SVD>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/calibration/chain.h"
#include "algorithms/calibration/tcp.h"
#include "algorithms/core/rng.h"
#include "datasets/calibration_session.h"
#include "datasets/format_error.h"
#include "generators/calibration_session.h"
#include "tests/test_util.h"

namespace castbench::calibration {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

CameraProblem ProblemOf(const generators::CalibrationSessionData& g, bool exact) {
  CameraProblem p;
  p.model = g.model;
  p.views = exact ? g.image_exact : g.image;
  p.width = g.spec.width;
  p.height = g.spec.height;
  return p;
}

generators::CalibrationSessionSpec NoiseFree(DistortionModel model, bool with_skew = true) {
  generators::CalibrationSessionSpec spec;
  spec.intrinsics = generators::CalibrationSessionSpec::DefaultIntrinsics(model);
  if (!with_skew) spec.intrinsics.p[kSkew] = 0;
  spec.pixel_sigma = 0;
  return spec;
}

// OpenCV's calibrateCamera takes float points: pixel coordinates below 2048 are rounded to
// 2^-13 px or finer, a uniform error of standard deviation at most 2^-13 / sqrt(12) = 3.5e-5 px.
// Its noise-free results are then as far from the truth as a calibration with that pixel noise:
// our covariance at that sigma times 6 (6 standard deviations) bounds the difference.
constexpr double kFloatSigma = 3.5e-5;
std::array<double, kIntrinsicsSize> FloatTolerance(const CameraProblem& p, DistortionModel m) {
  CameraOptions opt;
  opt.pixel_sigma = kFloatSigma;
  const CameraCalibration c = CalibrateCamera(p, m, opt);
  std::array<double, kIntrinsicsSize> tol{};
  for (int k = 0; k < kIntrinsicsSize; ++k) tol[k] = 6 * c.stddev[k] + 1e-12;
  return tol;
}

double RotationAngleDeg(const Isometry3& A, const Isometry3& B) {
  return Eigen::AngleAxisd(A.linear().transpose() * B.linear()).angle() / kDeg;
}

// ---- Zhang's published result ------------------------------------------------------------

// Zhang, MSR-TR-98-71, the 5 images of his report (shared/data/zhang): alpha 832.50,
// beta 832.53, gamma 0.2045, u0 303.959, v0 206.585, k1 -0.2286, k2 0.1904. The tolerance
// is half a unit of the last published digit (the values are rounded, nothing more is known).
TEST(CalibrationZhang, ReproducesPublishedResult) {
  const auto s = datasets::ReadZhangFolder(testing::DataDir() + "/zhang");
  ASSERT_EQ(s.views.size(), 5u);
  ASSERT_EQ(s.model.size(), 256u);
  CameraProblem p;
  p.model = s.model;
  for (const auto& v : s.views) p.views.push_back(v.image);
  const CameraCalibration c = CalibrateCamera(p, DistortionModel::kZhang);
  ASSERT_TRUE(IsUsable(c.termination)) << c.message;
  const auto& q = c.intrinsics.p;
  EXPECT_NEAR(q[kFx], 832.50, 0.005);
  EXPECT_NEAR(q[kFy], 832.53, 0.005);
  EXPECT_NEAR(q[kSkew], 0.2045, 0.00005);
  EXPECT_NEAR(q[kCx], 303.959, 0.0005);
  EXPECT_NEAR(q[kCy], 206.585, 0.0005);
  EXPECT_NEAR(q[kK1], -0.2286, 0.00005);
  EXPECT_NEAR(q[kK2], 0.1904, 0.00005);
  EXPECT_EQ(q[kP1], 0);
  EXPECT_EQ(q[kP2], 0);
  EXPECT_EQ(q[kK3], 0);
  std::printf(
      "zhang: alpha %.4f beta %.4f gamma %.5f u0 %.4f v0 %.4f k1 %.6f k2 %.6f rms %.4f px\n",
      q[kFx], q[kFy], q[kSkew], q[kCx], q[kCy], q[kK1], q[kK2], c.rms_px);
  EXPECT_LT(c.rms_px, 0.5);
  EXPECT_TRUE(c.has_covariance);
}

// ---- conformance over every calibrator ---------------------------------------------------

class CameraCalibratorTest : public ::testing::TestWithParam<std::string> {};

// Exact recovery on noise-free sessions of several seeds, both models (Zhang's with its skew
// only for our calibrator: OpenCV has no skew, so its zhang-model data has skew 0).
TEST_P(CameraCalibratorTest, NoiseFreeExactRecovery) {
  const auto& cal = CameraCalibrators().Get(GetParam());
  const bool opencv = GetParam() == "opencv_calibrate_camera";
  const double px = opencv ? 1e-3 : 1e-7;
  for (DistortionModel model : {DistortionModel::kZhang, DistortionModel::kBrown}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const auto spec = NoiseFree(model, !opencv);
      const auto g = generators::GenerateCalibrationSession(spec, seed);
      const CameraCalibration c = cal.Calibrate(ProblemOf(g, true), model, CameraOptions{});
      ASSERT_TRUE(IsUsable(c.termination)) << GetParam() << " " << c.message;
      const auto& t = spec.intrinsics.p;
      const auto& q = c.intrinsics.p;
      const std::string what = GetParam() + " " + ToString(model) + " seed " + std::to_string(seed);
      // Ours: double precision throughout, 1e-8 px-relative; OpenCV: its float input.
      std::array<double, kIntrinsicsSize> tol;
      if (opencv) {
        tol = FloatTolerance(ProblemOf(g, true), model);
      } else {
        tol.fill(1e-7);
        for (int k : {kFx, kFy, kSkew, kCx, kCy}) tol[k] = 1e-8 * t[kFx];
      }
      for (int k = 0; k < kIntrinsicsSize; ++k)
        EXPECT_NEAR(q[k], t[k], tol[k]) << what << " parameter " << k;
      EXPECT_LT(c.rms_px, px) << what;
      ASSERT_EQ(c.T_camera_target.size(), g.T_camera_target.size());
      for (std::size_t v = 0; v < g.T_camera_target.size(); ++v) {
        EXPECT_LT(RotationAngleDeg(c.T_camera_target[v], g.T_camera_target[v]),
                  opencv ? 1e-3 : 1e-7);
        EXPECT_LT((c.T_camera_target[v].translation() - g.T_camera_target[v].translation()).norm(),
                  opencv ? 1e-2 : 1e-6);
      }
    }
  }
}

TEST_P(CameraCalibratorTest, BadInputIsReported) {
  const auto& cal = CameraCalibrators().Get(GetParam());
  const auto g = generators::GenerateCalibrationSession(NoiseFree(DistortionModel::kBrown), 7);
  CameraProblem p = ProblemOf(g, true);
  p.views.resize(2);
  p.views[0].pop_back();
  EXPECT_EQ(cal.Calibrate(p, DistortionModel::kZhang, {}).termination, Termination::kInvalidInput);
  p = ProblemOf(g, true);
  p.views[1][3].x() = std::nan("");
  EXPECT_EQ(cal.Calibrate(p, DistortionModel::kBrown, {}).termination, Termination::kInvalidInput);
  p = ProblemOf(g, true);
  p.model[5].z() = 1.0;
  EXPECT_EQ(cal.Calibrate(p, DistortionModel::kBrown, {}).termination, Termination::kInvalidInput);
}

TEST_P(CameraCalibratorTest, Deterministic) {
  const auto& cal = CameraCalibrators().Get(GetParam());
  generators::CalibrationSessionSpec spec;
  const auto g = generators::GenerateCalibrationSession(spec, 11);
  const auto a = cal.Calibrate(ProblemOf(g, false), DistortionModel::kBrown, {});
  const auto b = cal.Calibrate(ProblemOf(g, false), DistortionModel::kBrown, {});
  ASSERT_TRUE(IsUsable(a.termination));
  EXPECT_EQ(a.intrinsics.p, b.intrinsics.p);
  EXPECT_EQ(a.rms_px, b.rms_px);
}

INSTANTIATE_TEST_SUITE_P(All, CameraCalibratorTest,
                         ::testing::ValuesIn(CameraCalibrators().Names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// Ours and OpenCV's agree on noise-free data (brown, and zhang without skew) to OpenCV's float
// input precision.
TEST(CalibrationCamera, OursAndOpenCvAgreeNoiseFree) {
  const auto& ours = CameraCalibrators().Get("zhang");
  const auto& cv = CameraCalibrators().Get("opencv_calibrate_camera");
  for (DistortionModel model : {DistortionModel::kZhang, DistortionModel::kBrown}) {
    const auto g = generators::GenerateCalibrationSession(NoiseFree(model, false), 21);
    const auto a = ours.Calibrate(ProblemOf(g, true), model, {});
    const auto b = cv.Calibrate(ProblemOf(g, true), model, {});
    ASSERT_TRUE(IsUsable(a.termination) && IsUsable(b.termination));
    const auto tol = FloatTolerance(ProblemOf(g, true), model);
    for (int k = 0; k < kIntrinsicsSize; ++k) {
      EXPECT_NEAR(a.intrinsics.p[k], b.intrinsics.p[k], tol[k]) << ToString(model) << " " << k;
      std::printf("%s parameter %d: ours - opencv %.3g (float bound %.3g)\n",
                  ToString(model).c_str(), k, a.intrinsics.p[k] - b.intrinsics.p[k], tol[k]);
    }
  }
}

// The noisy case: both reach the same minimum of the same cost (OpenCV's is the same
// reprojection error), and our standard deviations match OpenCV's (its 4.6 denominator
// corrected, see opencv_calibrate_camera.cc).
TEST(CalibrationCamera, OursAndOpenCvAgreeNoisy) {
  const auto& ours = CameraCalibrators().Get("zhang");
  const auto& cv = CameraCalibrators().Get("opencv_calibrate_camera");
  generators::CalibrationSessionSpec spec;
  const auto g = generators::GenerateCalibrationSession(spec, 5);
  const auto a = ours.Calibrate(ProblemOf(g, false), DistortionModel::kBrown, {});
  const auto b = cv.Calibrate(ProblemOf(g, false), DistortionModel::kBrown, {});
  ASSERT_TRUE(IsUsable(a.termination) && IsUsable(b.termination));
  EXPECT_NEAR(a.rms_px, b.rms_px, 1e-4);
  for (int k = 0; k < kIntrinsicsSize; ++k) {
    if (!IsFree(DistortionModel::kBrown, k)) continue;
    EXPECT_NEAR(a.intrinsics.p[k], b.intrinsics.p[k], 0.05 * a.stddev[k]) << k;
    EXPECT_NEAR(a.stddev[k], b.stddev[k], 0.05 * a.stddev[k]) << k;
  }
}

// The covariance is the Cramer-Rao bound: over sessions with known Gaussian pixel noise the
// normalised squared errors (estimate - truth)^2 / variance average 1.
TEST(CalibrationCamera, CovarianceMatchesMonteCarlo) {
  const int n = 40;
  generators::CalibrationSessionSpec spec;
  spec.pixel_sigma = 0.2;
  CameraOptions opt;
  opt.pixel_sigma = 0.2;
  std::array<double, kIntrinsicsSize> z2{};
  for (int s = 0; s < n; ++s) {
    const auto g = generators::GenerateCalibrationSession(spec, 1000 + s);
    const auto c = CalibrateCamera(ProblemOf(g, false), DistortionModel::kBrown, opt);
    ASSERT_TRUE(IsUsable(c.termination) && c.has_covariance) << c.message;
    for (int k = 0; k < kIntrinsicsSize; ++k) {
      if (!IsFree(DistortionModel::kBrown, k)) continue;
      const double e = c.intrinsics.p[k] - spec.intrinsics.p[k];
      z2[k] += e * e / c.covariance(k, k) / n;
    }
  }
  // E[z^2] = 1, its standard error sqrt(2 / 40) = 0.22: accept [0.45, 1.75] (2.5 sigma).
  for (int k = 0; k < kIntrinsicsSize; ++k) {
    if (!IsFree(DistortionModel::kBrown, k)) continue;
    EXPECT_GT(z2[k], 0.45) << "parameter " << k;
    EXPECT_LT(z2[k], 1.75) << "parameter " << k;
  }
}

TEST(CalibrationCamera, ParallelPlanesAreDegenerate) {
  generators::CalibrationSessionSpec spec = NoiseFree(DistortionModel::kZhang);
  const auto g = generators::GenerateCalibrationSession(spec, 3);
  CameraProblem p = ProblemOf(g, true);
  // Every view the first one's orientation, translated: parallel target planes.
  for (std::size_t v = 0; v < p.views.size(); ++v) {
    Isometry3 T = g.T_camera_target[0];
    const double d = static_cast<double>(v);
    T.translation() += Vec3(10.0 * d, -7.0 * d, 15.0 * d);
    for (std::size_t i = 0; i < p.model.size(); ++i)
      p.views[v][i] = Project(spec.intrinsics, T * p.model[i]);
  }
  for (DistortionModel m : {DistortionModel::kZhang, DistortionModel::kBrown}) {
    const auto c = CalibrateCamera(p, m);
    EXPECT_EQ(c.termination, Termination::kDegenerate) << ToString(m) << ": " << c.message;
  }
}

TEST(CalibrationCamera, ClosedFormIsNearOnNoisyData) {
  generators::CalibrationSessionSpec spec;
  CameraOptions opt;
  opt.refine = false;
  for (std::uint64_t seed : {1u, 2u}) {
    const auto g = generators::GenerateCalibrationSession(spec, seed);
    const auto c = CalibrateCamera(ProblemOf(g, false), DistortionModel::kBrown, opt);
    ASSERT_EQ(c.termination, Termination::kFeasible) << c.message;
    EXPECT_NEAR(c.intrinsics.fx(), spec.intrinsics.fx(), 0.02 * spec.intrinsics.fx());
    EXPECT_LT(c.rms_px, 5.0);
  }
}

// ---- planar PnP --------------------------------------------------------------------------

TEST(CalibrationPnP, ExactOnNoiseFreeData) {
  for (DistortionModel model : {DistortionModel::kZhang, DistortionModel::kBrown}) {
    const auto spec = NoiseFree(model);
    const auto g = generators::GenerateCalibrationSession(spec, 9);
    for (std::size_t v = 0; v < g.image.size(); ++v) {
      const PlanarPose pose = SolvePlanarPnP(spec.intrinsics, g.model, g.image_exact[v]);
      ASSERT_TRUE(IsUsable(pose.termination)) << pose.message;
      EXPECT_LT(RotationAngleDeg(pose.T_camera_target, g.T_camera_target[v]), 1e-8);
      EXPECT_LT((pose.T_camera_target.translation() - g.T_camera_target[v].translation()).norm(),
                1e-6);
      EXPECT_LT(pose.rms_px, 1e-8);
    }
  }
}

TEST(CalibrationPnP, DegenerateAndInvalid) {
  const auto spec = NoiseFree(DistortionModel::kBrown);
  const auto g = generators::GenerateCalibrationSession(spec, 9);
  Points3 line;
  Points2 img;
  for (int i = 0; i < 6; ++i) {
    line.emplace_back(10.0 * i, 0, 0);
    img.push_back(Project(spec.intrinsics, g.T_camera_target[0] * line.back()));
  }
  EXPECT_EQ(SolvePlanarPnP(spec.intrinsics, line, img).termination, Termination::kDegenerate);
  Points3 three(g.model.begin(), g.model.begin() + 3);
  Points2 three_img(g.image_exact[0].begin(), g.image_exact[0].begin() + 3);
  EXPECT_EQ(SolvePlanarPnP(spec.intrinsics, three, three_img).termination,
            Termination::kDegenerate);
  Points2 short_img = g.image_exact[0];
  short_img.pop_back();
  EXPECT_EQ(SolvePlanarPnP(spec.intrinsics, g.model, short_img).termination,
            Termination::kInvalidInput);
}

// ---- TCP ---------------------------------------------------------------------------------

std::vector<Isometry3> PivotPoses(const Vec3& tcp, const Vec3& pivot, int n, Rng& rng,
                                  bool one_axis) {
  std::vector<Isometry3> poses;
  const Vec3 axis = Vec3(0.3, -0.2, 0.93).normalized();
  for (int i = 0; i < n; ++i) {
    Vec3 w = one_axis
                 ? Vec3(rng.Uniform(-40, 40) * kDeg * axis)
                 : Vec3(rng.Uniform(-30, 30), rng.Uniform(-30, 30), rng.Uniform(-30, 30)) * kDeg;
    Isometry3 T = Isometry3::Identity();
    T.linear() = (Eigen::AngleAxisd(w.norm(), w.normalized()) *
                  Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()))
                     .toRotationMatrix();
    T.translation() = pivot - T.linear() * tcp;
    poses.push_back(T);
  }
  return poses;
}

TEST(CalibrationTcp, ExactAndDegenerate) {
  Rng rng(42);
  const Vec3 tcp(1.5, -2.0, 187.25), pivot(912.0, -130.5, 42.0);
  for (int trial = 0; trial < 3; ++trial) {
    const auto poses = PivotPoses(tcp, pivot, 4 + 3 * trial, rng, false);
    const TcpCalibration r = CalibrateTcp(poses);
    ASSERT_TRUE(IsUsable(r.termination)) << r.message;
    EXPECT_LT((r.t_flange_tcp - tcp).norm(), 1e-9);
    EXPECT_LT((r.pivot_base - pivot).norm(), 1e-9);
    EXPECT_LT(r.rms, 1e-9);
  }
  const TcpCalibration d = CalibrateTcp(PivotPoses(tcp, pivot, 8, rng, true));
  EXPECT_EQ(d.termination, Termination::kDegenerate) << d.message;
  EXPECT_EQ(CalibrateTcp(PivotPoses(tcp, pivot, 2, rng, false)).termination,
            Termination::kInvalidInput);
  auto bad = PivotPoses(tcp, pivot, 5, rng, false);
  bad[2].linear() *= 1.01;
  EXPECT_EQ(CalibrateTcp(bad).termination, Termination::kInvalidInput);
}

// With touch noise the LS pivot is unbiased: error well inside the noise level.
TEST(CalibrationTcp, NoisyTouches) {
  Rng rng(7);
  const Vec3 tcp(0.5, 0.5, 150), pivot(800, 100, 20);
  auto poses = PivotPoses(tcp, pivot, 20, rng, false);
  for (auto& T : poses) T.translation() += 0.05 * Vec3(rng.Normal(), rng.Normal(), rng.Normal());
  const TcpCalibration r = CalibrateTcp(poses);
  ASSERT_TRUE(IsUsable(r.termination));
  EXPECT_LT((r.t_flange_tcp - tcp).norm(), 0.1);
  EXPECT_GT(r.rms, 0.02);
  EXPECT_LT(r.rms, 0.12);
}

// ---- the chain ---------------------------------------------------------------------------

TEST(CalibrationChain, RoundTrips) {
  const auto spec = NoiseFree(DistortionModel::kBrown);
  const auto g = generators::GenerateCalibrationSession(spec, 4);
  for (std::size_t v = 0; v < g.image.size(); ++v) {
    const Isometry3 T_base_camera = BaseFromCamera(g.T_base_flange_true[v], spec.T_flange_camera);
    EXPECT_TRUE(
        (T_base_camera * g.T_camera_target[v]).matrix().isApprox(g.T_base_target.matrix(), 1e-12));
    for (std::size_t i = 0; i < g.model.size(); i += 7) {
      Ray ray;
      ASSERT_TRUE(PixelToBaseRay(spec.intrinsics, g.T_base_flange_true[v], spec.T_flange_camera,
                                 g.image_exact[v][i], &ray));
      const Vec3 X = g.T_base_target * g.model[i];
      EXPECT_LT(RayPointDistance(ray, X), 1e-8);
      Vec2 uv;
      ASSERT_TRUE(
          BaseToPixel(spec.intrinsics, g.T_base_flange_true[v], spec.T_flange_camera, X, &uv));
      EXPECT_LT((uv - g.image_exact[v][i]).norm(), 1e-9);
    }
  }
  const Vec3 tcp(0.5, -1.0, 200);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Isometry3 F = FlangeForToolPoint(Vec3(700, 20, 30), R, tcp);
  EXPECT_LT((ToolPoint(F, tcp) - Vec3(700, 20, 30)).norm(), 1e-12);
}

TEST(CalibrationChain, UndistortInvertsDistort) {
  for (DistortionModel model : {DistortionModel::kZhang, DistortionModel::kBrown}) {
    const Intrinsics in = generators::CalibrationSessionSpec::DefaultIntrinsics(model);
    for (double x = -0.4; x <= 0.4; x += 0.1) {
      for (double y = -0.35; y <= 0.35; y += 0.07) {
        const Vec2 uv = Project(in, Vec3(x, y, 1));
        Vec2 xy;
        ASSERT_TRUE(UndistortToNormalised(in, uv, &xy));
        EXPECT_LT((xy - Vec2(x, y)).norm(), 1e-12);
      }
    }
  }
}

// ---- session files -----------------------------------------------------------------------

class SessionFiles : public ::testing::Test {
 protected:
  std::string dir_ =
      (std::filesystem::temp_directory_path() / ("castbench_calib_" + std::to_string(::getpid())))
          .string();
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string p = dir_ + "/" + name;
    std::ofstream(p) << text;
    return p;
  }
};

datasets::CalibrationSession SessionOf(const generators::CalibrationSessionData& g) {
  datasets::CalibrationSession s;
  s.width = g.spec.width;
  s.height = g.spec.height;
  s.model = g.model;
  for (std::size_t k = 0; k < g.image.size(); ++k) {
    datasets::CalibrationView v;
    v.T_base_flange = g.T_base_flange[k];
    v.image = g.image[k];
    s.views.push_back(v);
  }
  return s;
}

TEST_F(SessionFiles, RoundTrip) {
  generators::CalibrationSessionSpec spec;
  spec.views = 4;
  const auto g = generators::GenerateCalibrationSession(spec, 3);
  const auto s = SessionOf(g);
  const std::string p = dir_ + "/s.json";
  datasets::WriteCalibrationSession(s, p);
  const auto r = datasets::ReadCalibrationSession(p);
  EXPECT_EQ(r.width, s.width);
  EXPECT_EQ(r.height, s.height);
  ASSERT_EQ(r.model.size(), s.model.size());
  ASSERT_EQ(r.views.size(), s.views.size());
  for (std::size_t k = 0; k < s.views.size(); ++k) {
    EXPECT_EQ(r.views[k].image, s.views[k].image);
    ASSERT_TRUE(r.views[k].T_base_flange.has_value());
    EXPECT_EQ(r.views[k].T_base_flange->matrix(), s.views[k].T_base_flange->matrix());
  }
  EXPECT_EQ(datasets::CalibrationSessionJson(r), datasets::CalibrationSessionJson(s));
  EXPECT_EQ(r.circle_diameter, 0);
  // A circle grid's diameter travels with the session.
  auto c = s;
  c.circle_diameter = 10;
  datasets::WriteCalibrationSession(c, p);
  EXPECT_EQ(datasets::ReadCalibrationSession(p).circle_diameter, 10);
}

// Each bad file throws FormatError naming the file and the field.
TEST_F(SessionFiles, BadSessionsRejected) {
  const std::string id = "[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]";
  const std::string model = "[[0,0,0],[10,0,0],[0,10,0],[10,10,0]]";
  const std::string img = "[[1,1],[20,1],[1,20],[20,22]]";
  auto view = [&](const std::string& T, const std::string& im) {
    return "{\"T_base_flange\": " + T + ", \"image\": " + im + "}";
  };
  auto session = [&](const std::string& m, const std::string& views) {
    return "{\"image_size\": [640, 480], \"model\": " + m + ", \"views\": [" + views + "]}";
  };
  const std::string v = view(id, img);
  struct Case {
    std::string name, text, expect;
  };
  const std::vector<Case> cases = {
      {"not_json", "{\"model\": [", "not valid JSON"},
      {"number_beyond_double", "{\"model\": [[44e4000000000000, 0]]}", "not valid JSON"},
      {"two_views", session(model, v + "," + v), "at least 3"},
      {"three_points", session("[[0,0,0],[10,0,0],[0,10,0]]", v + "," + v + "," + v), "at least 4"},
      {"view_three_points", session(model, v + "," + v + "," + view(id, "[[1,1],[2,2],[3,1]]")),
       "views[2].image"},
      {"count_mismatch",
       session("[[0,0,0],[10,0,0],[0,10,0],[10,10,0],[20,0,0]]", v + "," + v + "," + v),
       "one per model point"},
      {"not_rigid",
       session(model, v + "," + view("[1,0,0,0, 0,1.1,0,0, 0,0,1,0, 0,0,0,1]", img) + "," + v),
       "views[1].T_base_flange: not rigid"},
      {"reflection",
       session(model, v + "," + v + "," + view("[1,0,0,0, 0,1,0,0, 0,0,-1,0, 0,0,0,1]", img)),
       "det R"},
      {"fifteen_numbers",
       session(model, v + "," + v + "," + view("[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0]", img)),
       "16 numbers"},
      {"nan_text", session(model, v + "," + v + "," + view(id, "[[1,1],[20,1],[1,\"NaN\"],[2,2]]")),
       "views[2].image[2][1]"},
      {"no_image", session(model, v + "," + v + ",{\"T_base_flange\": " + id + "}"), "neither"},
      {"bad_size", "{\"image_size\": [0, 480], \"model\": " + model + ", \"views\": []}",
       "image_size"},
      {"bad_circle_diameter", "{\"circle_diameter\": -10, \"model\": " + model + ", \"views\": []}",
       "circle_diameter"},
  };
  for (const auto& c : cases) {
    const std::string p = Write(c.name + ".json", c.text);
    try {
      datasets::ReadCalibrationSession(p);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const datasets::FormatError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(p), std::string::npos) << c.name << ": " << m;
      EXPECT_NE(m.find(c.expect), std::string::npos) << c.name << ": " << m;
    }
  }
  EXPECT_THROW(datasets::ReadCalibrationSession(dir_ + "/missing.json"), datasets::FormatError);
  EXPECT_THROW(datasets::ReadZhangFolder(dir_), datasets::FormatError);
  EXPECT_THROW(datasets::ReadFlangePoses(
                   Write("tcp.json", "{\"views\": [{\"T_base_flange\": " + id + "}]}")),
               datasets::FormatError);
}

// ---- the generator -----------------------------------------------------------------------

TEST(CalibrationGenerator, DeterministicAndSeeded) {
  generators::CalibrationSessionSpec spec;
  const auto a = generators::GenerateCalibrationSession(spec, 17);
  const auto b = generators::GenerateCalibrationSession(spec, 17);
  const auto c = generators::GenerateCalibrationSession(spec, 18);
  EXPECT_EQ(generators::CalibrationTruthJson(a), generators::CalibrationTruthJson(b));
  EXPECT_EQ(datasets::CalibrationSessionJson(SessionOf(a)),
            datasets::CalibrationSessionJson(SessionOf(b)));
  EXPECT_NE(datasets::CalibrationSessionJson(SessionOf(a)),
            datasets::CalibrationSessionJson(SessionOf(c)));
}

TEST(CalibrationGenerator, NoiseLevelsAndConditioning) {
  generators::CalibrationSessionSpec spec;
  spec.views = 300;
  spec.accuracy_mm = 0;
  spec.accuracy_deg = 0;
  const auto g = generators::GenerateCalibrationSession(spec, 5);
  double px = 0, mm = 0;
  std::size_t npx = 0;
  for (std::size_t v = 0; v < g.image.size(); ++v) {
    for (std::size_t i = 0; i < g.model.size(); ++i) {
      px += (g.image[v][i] - g.image_exact[v][i]).squaredNorm();
      npx += 2;
      const Vec2& uv = g.image_exact[v][i];
      ASSERT_TRUE(uv.x() >= 0 && uv.y() >= 0 && uv.x() < spec.width && uv.y() < spec.height);
    }
    mm += (g.T_base_flange[v].translation() - g.T_base_flange_true[v].translation()).squaredNorm();
    // T_base_target = T_base_flange_true * T_flange_camera * T_camera_target.
    EXPECT_TRUE((g.T_base_flange_true[v] * spec.T_flange_camera * g.T_camera_target[v])
                    .matrix()
                    .isApprox(g.T_base_target.matrix(), 1e-12));
  }
  EXPECT_NEAR(std::sqrt(px / static_cast<double>(npx)), spec.pixel_sigma, 0.02 * spec.pixel_sigma);
  EXPECT_NEAR(std::sqrt(mm / (3.0 * static_cast<double>(g.image.size()))), spec.repeatability_mm,
              0.1 * spec.repeatability_mm);
  // Well conditioned for hand-eye: the relative flange motions (view 0 to view v) are not all
  // about parallel axes, so the stacked [R_i - I] of AX = XB's translation part has full rank.
  Eigen::MatrixXd A(3 * 14, 3);
  for (int v = 1; v < 15; ++v) {
    const Eigen::Matrix3d R =
        (g.T_base_flange_true[0].inverse() * g.T_base_flange_true[v]).linear();
    A.block<3, 3>(3 * (v - 1), 0) = R - Eigen::Matrix3d::Identity();
  }
  const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
  std::printf("generator: sigma(R_i - I) over 14 motions: %.3f %.3f %.3f\n", sv[0], sv[1], sv[2]);
  EXPECT_GT(sv[2] / sv[0], 0.2);
}

TEST(CalibrationGenerator, AbsoluteAccuracyError) {
  generators::CalibrationSessionSpec spec;
  spec.views = 40;
  spec.repeatability_mm = 0;
  spec.repeatability_deg = 0;
  const auto g = generators::GenerateCalibrationSession(spec, 6);
  double mm = 0, deg = 0;
  for (std::size_t v = 0; v < g.image.size(); ++v) {
    mm = std::max(
        mm, (g.T_base_flange[v].translation() - g.T_base_flange_true[v].translation()).norm());
    deg = std::max(deg, RotationAngleDeg(g.T_base_flange[v], g.T_base_flange_true[v]));
  }
  // A smooth field of per-axis RMS 0.3 mm / 0.03 deg: present, bounded by its amplitude.
  EXPECT_GT(mm, 0.05);
  EXPECT_LT(mm, 2 * std::sqrt(3.0) * 0.3 * 2);
  EXPECT_GT(deg, 0.005);
  EXPECT_LT(deg, 2 * std::sqrt(3.0) * 0.03 * 2);
}

// Circle-grid points are ellipse centres: off the projected circle centres by the perspective
// bias (small, nonzero), so calibration on them leaves a small systematic residual.
TEST(CalibrationGenerator, CircleGridBias) {
  auto spec = NoiseFree(DistortionModel::kBrown);
  spec.target = generators::CalibrationTarget::kCircleGrid;
  const auto g = generators::GenerateCalibrationSession(spec, 2);
  double max_bias = 0;
  for (std::size_t v = 0; v < g.image.size(); ++v) {
    for (std::size_t i = 0; i < g.model.size(); ++i) {
      const Vec2 centre = Project(spec.intrinsics, g.T_camera_target[v] * g.model[i]);
      max_bias = std::max(max_bias, (centre - g.image_exact[v][i]).norm());
    }
  }
  EXPECT_GT(max_bias, 1e-3);
  EXPECT_LT(max_bias, 1.0);
  const auto c = CalibrateCamera(ProblemOf(g, true), DistortionModel::kBrown);
  ASSERT_TRUE(IsUsable(c.termination));
  EXPECT_NEAR(c.intrinsics.fx(), spec.intrinsics.fx(), 0.01 * spec.intrinsics.fx());
}

TEST(CalibrationGenerator, BadSpecThrows) {
  generators::CalibrationSessionSpec spec;
  spec.views = 2;
  EXPECT_THROW(generators::GenerateCalibrationSession(spec, 1), std::invalid_argument);
  spec = {};
  spec.working_distance = 60;  // the board cannot fit in the image that close
  EXPECT_THROW(generators::GenerateCalibrationSession(spec, 1), std::invalid_argument);
}

}  // namespace
}  // namespace castbench::calibration
