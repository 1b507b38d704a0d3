// The hand-eye family: conformance over every registered solver (exact recovery on noise-free
// pose pairs and images, invariance under a change of base and target frames, degenerate and
// invalid input reported without NaN, determinism), agreement of each closed form with its
// OpenCV peer, and the public reference data (Tabb DS1, camodocal).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
#include <set>

#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/core/rng.h"
#include "algorithms/handeye/handeye.h"
#include "datasets/handeye_reference.h"
#include "generators/calibration_session.h"
#include "tests/handeye_sampler.h"
#include "tests/test_util.h"

namespace castbench::handeye {
namespace {

using testing::PosePairsOnly;
using testing::SampleHandEye;

class HandEyeConformance : public ::testing::TestWithParam<std::string> {
 protected:
  const Solver& solver() const { return Solvers().Get(GetParam()); }
};

bool Finite(const Result& r) {
  return r.T_flange_camera.matrix().allFinite() && r.T_base_target.matrix().allFinite();
}

// OpenCV 4.6's calibrateHandEye Tsai, Horaud and Daniilidis return wrong answers on some
// noise-free pose sets (OpenCV issue 24871, fixed after 4.6): for these peers the exact-recovery
// tests count and print the misses instead of asserting (HandEye.OpenCvAgreementOnNoiseFreePairs
// gives the rates). Every other method, ours and OpenCV's, must be exact.
bool KnownBrokenInOpenCv46(const std::string& m) {
  return m == "opencv_tsai" || m == "opencv_horaud" || m == "opencv_daniilidis";
}
bool IsOpenCv(const std::string& m) { return m.rfind("opencv_", 0) == 0; }

bool Exact(const Result& r, const Isometry3& X, const Isometry3& Z, double deg, double mm) {
  return IsUsable(r.summary.termination) && RotationErrorDeg(r.T_flange_camera, X) <= deg &&
         TranslationErrorMm(r.T_flange_camera, X) <= mm &&
         RotationErrorDeg(r.T_base_target, Z) <= deg &&
         TranslationErrorMm(r.T_base_target, Z) <= mm;
}

TEST_P(HandEyeConformance, ExactRecoveryOnNoiseFreePosePairs) {
  if (solver().NeedsImages()) GTEST_SKIP() << "needs image points";
  int misses = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
    const auto s = SampleHandEye(5 + int(seed), seed);
    const Result r = solver().Solve(PosePairsOnly(s.input), {});
    if (KnownBrokenInOpenCv46(GetParam())) {
      misses += !Exact(r, s.X, s.Z, 1e-6, 1e-6);
      continue;
    }
    ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message << " seed " << seed;
    EXPECT_LE(RotationErrorDeg(r.T_flange_camera, s.X), 1e-6) << "seed " << seed;
    EXPECT_LE(TranslationErrorMm(r.T_flange_camera, s.X), 1e-6) << "seed " << seed;
    EXPECT_LE(RotationErrorDeg(r.T_base_target, s.Z), 1e-6) << "seed " << seed;
    EXPECT_LE(TranslationErrorMm(r.T_base_target, s.Z), 1e-6) << "seed " << seed;
    EXPECT_LE(r.summary.residual_deg, 1e-6);
    EXPECT_LE(r.summary.residual_mm, 1e-6);
  }
  if (KnownBrokenInOpenCv46(GetParam())) {
    std::cout << GetParam() << ": " << misses << " of 8 noise-free sets not recovered\n";
  }
}

TEST_P(HandEyeConformance, ExactRecoveryOnNoiseFreeImages) {
  // Intrinsics from Zhang's method on the session's corners, PnP per view (ml: then refined).
  for (std::uint64_t seed : {11u, 12u}) {
    const auto s = SampleHandEye(10, seed);
    Input in = s.input;
    for (auto& v : in.views) v.T_camera_target.reset();
    Options o;
    o.robot_sigma_mm = 0;
    o.robot_sigma_deg = 0;
    const Result r = solver().Solve(in, o);
    if (KnownBrokenInOpenCv46(GetParam()) && !Exact(r, s.X, s.Z, 1e-5, 1e-4)) {
      std::cout << GetParam() << " seed " << seed << ": not recovered\n";
      continue;
    }
    ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
    EXPECT_LE(RotationErrorDeg(r.T_flange_camera, s.X), 1e-5) << "seed " << seed;
    EXPECT_LE(TranslationErrorMm(r.T_flange_camera, s.X), 1e-4) << "seed " << seed;
    EXPECT_LE(TranslationErrorMm(r.T_base_target, s.Z), 1e-4) << "seed " << seed;
    ASSERT_TRUE(r.intrinsics.has_value());
    EXPECT_NEAR(r.intrinsics->fx(), s.K.fx(), 1e-4);
    EXPECT_NEAR(r.intrinsics->cy(), s.K.cy(), 1e-4);
    EXPECT_LE(r.summary.rms_px, 1e-5);
  }
}

// On noisy pairs: a change of base frame G (F -> G F) leaves X unchanged and moves Z to G Z; a
// change of target frame H (C -> C H) leaves X unchanged and moves Z to Z H. Exact for our
// methods up to rounding, except Z under H for the AX = XB methods and li: the former's Z is the
// chordal mean of F_i X C_i, whose translation moves by (mean R - nearest rotation) t_H; li's
// t_Z belongs to the unconstrained linear solve's R_Z, which is then projected onto SO(3), so
// it moves by (R_Z linear - R_Z) t_H (0.05 mm here; OpenCV's li does the same). Only X and the
// base-frame change are checked there. OpenCV's peers are not frame-invariant on noisy data;
// their deviations are printed, not asserted.
TEST_P(HandEyeConformance, InvariantUnderBaseAndTargetFrames) {
  if (solver().NeedsImages()) GTEST_SKIP() << "the target frame is fixed by the model points";
  const auto s = SampleHandEye(12, 21, 0, 0.05, 0.01);  // noisy robot
  const Input in = PosePairsOnly(s.input);
  const Result r0 = solver().Solve(in, {});
  ASSERT_TRUE(IsUsable(r0.summary.termination)) << r0.summary.message;
  Isometry3 G = Isometry3::Identity(), H = Isometry3::Identity();
  G.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  G.translation() = Vec3(300, -200, 150);
  H.linear() = Eigen::AngleAxisd(-1.1, Vec3(-2, 1, 0.5).normalized()).toRotationMatrix();
  H.translation() = Vec3(40, 10, -5);
  const bool z_equivariant = GetParam() == "shah";
  for (int change = 0; change < 2; ++change) {
    Input moved = in;
    for (auto& v : moved.views) {
      if (change == 0) v.T_base_flange = G * v.T_base_flange;
      if (change == 1) v.T_camera_target = *v.T_camera_target * H;
    }
    const Result r1 = solver().Solve(moved, {});
    ASSERT_TRUE(IsUsable(r1.summary.termination)) << r1.summary.message;
    const Isometry3 Z1 = change == 0 ? G * r0.T_base_target : r0.T_base_target * H;
    const double dx_deg = RotationErrorDeg(r0.T_flange_camera, r1.T_flange_camera);
    const double dx_mm = TranslationErrorMm(r0.T_flange_camera, r1.T_flange_camera);
    const double dz_deg = RotationErrorDeg(Z1, r1.T_base_target);
    const double dz_mm = TranslationErrorMm(Z1, r1.T_base_target);
    if (IsOpenCv(GetParam())) {
      std::cout << GetParam() << (change == 0 ? " base" : " target") << " frame change: X moves "
                << dx_deg << " deg " << dx_mm << " mm, Z " << dz_deg << " deg " << dz_mm << " mm\n";
      continue;
    }
    EXPECT_LE(dx_deg, 1e-8) << change;
    EXPECT_LE(dx_mm, 1e-8) << change;
    if (change == 0 || z_equivariant) {
      EXPECT_LE(dz_deg, 1e-8) << change;
      EXPECT_LE(dz_mm, 1e-7) << change;
    }
  }
}

TEST_P(HandEyeConformance, DegenerateReportedWithoutNaN) {
  const auto s = SampleHandEye(6, 31);
  const Input base = solver().NeedsImages() ? s.input : PosePairsOnly(s.input);
  // Two views.
  Input two = base;
  two.views.resize(2);
  Result r = solver().Solve(two, {});
  EXPECT_EQ(r.summary.termination, Termination::kDegenerate) << r.summary.message;
  EXPECT_TRUE(Finite(r));
  // All flange motions about one axis: rotate the first view about a fixed base axis.
  Input parallel = base;
  const Vec3 axis = Vec3(0.3, -0.2, 1).normalized();
  const Isometry3 F0 = s.input.views[0].T_base_flange;
  for (std::size_t i = 0; i < parallel.views.size(); ++i) {
    Isometry3 Rot = Isometry3::Identity();
    Rot.linear() = Eigen::AngleAxisd(0.2 * double(i), axis).toRotationMatrix();
    Rot.translation() = Vec3(10.0 * double(i), 0, 0);
    parallel.views[i].T_base_flange = Rot * F0;
    const Isometry3 T_ct = (Rot * F0 * s.X).inverse(Eigen::Isometry) * s.Z;
    parallel.views[i].T_camera_target = T_ct;
    if (!parallel.views[i].image.empty()) {
      parallel.views[i].image.clear();
      for (const Vec3& P : parallel.model) {
        parallel.views[i].image.push_back(calibration::Project(s.K, T_ct * P));
      }
    }
  }
  r = solver().Solve(parallel, {});
  EXPECT_EQ(r.summary.termination, Termination::kDegenerate) << r.summary.message;
  EXPECT_TRUE(Finite(r));
  // No rotation at all (pure translations).
  Input still = parallel;
  for (std::size_t i = 0; i < still.views.size(); ++i) {
    Isometry3 Tr = Isometry3::Identity();
    Tr.translation() = Vec3(5.0 * double(i), -3.0 * double(i), 2.0 * double(i * i));
    still.views[i].T_base_flange = Tr * F0;
    const Isometry3 T_ct = (Tr * F0 * s.X).inverse(Eigen::Isometry) * s.Z;
    still.views[i].T_camera_target = T_ct;
    if (!still.views[i].image.empty()) {
      still.views[i].image.clear();
      for (const Vec3& P : still.model) {
        still.views[i].image.push_back(calibration::Project(s.K, T_ct * P));
      }
    }
  }
  r = solver().Solve(still, {});
  EXPECT_EQ(r.summary.termination, Termination::kDegenerate) << r.summary.message;
  EXPECT_TRUE(Finite(r));
}

TEST_P(HandEyeConformance, InvalidInputReported) {
  const auto s = SampleHandEye(6, 41);
  const Input base = solver().NeedsImages() ? s.input : PosePairsOnly(s.input);
  Input bad = base;
  bad.views[2].T_base_flange.matrix()(0, 0) = std::nan("");
  Result r = solver().Solve(bad, {});
  EXPECT_EQ(r.summary.termination, Termination::kInvalidInput) << r.summary.message;
  EXPECT_TRUE(Finite(r));
  bad = base;
  bad.views[1].T_base_flange.matrix()(0, 1) += 0.1;  // not a rotation
  r = solver().Solve(bad, {});
  EXPECT_EQ(r.summary.termination, Termination::kInvalidInput) << r.summary.message;
  Options o;
  o.pixel_sigma = -1;
  r = solver().Solve(base, o);
  EXPECT_EQ(r.summary.termination, Termination::kInvalidInput) << r.summary.message;
  if (solver().NeedsImages()) {
    r = solver().Solve(PosePairsOnly(s.input), {});
    EXPECT_EQ(r.summary.termination, Termination::kInvalidInput) << r.summary.message;
    EXPECT_NE(r.summary.message.find("image points"), std::string::npos) << r.summary.message;
  }
}

TEST_P(HandEyeConformance, Deterministic) {
  const auto s = SampleHandEye(10, 51, 0.3, 0.06, 0.01);
  const Input in = solver().NeedsImages() ? s.input : PosePairsOnly(s.input);
  const Result a = solver().Solve(in, {}), b = solver().Solve(in, {});
  ASSERT_EQ(a.summary.termination, b.summary.termination);
  EXPECT_EQ(0, std::memcmp(a.T_flange_camera.data(), b.T_flange_camera.data(), 16 * 8));
  EXPECT_EQ(0, std::memcmp(a.T_base_target.data(), b.T_base_target.data(), 16 * 8));
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, HandEyeConformance, ::testing::ValuesIn(Solvers().Names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(HandEye, RegistryHasEveryMethodAndItsPeer) {
  for (const char* m : {"ml", "tsai", "park", "horaud", "andreff", "daniilidis", "shah", "li"}) {
    EXPECT_TRUE(Solvers().Contains(m)) << m;
    if (std::string(m) != "ml") {
      EXPECT_TRUE(Solvers().Contains(std::string("opencv_") + m)) << m;
    }
  }
  EXPECT_EQ(std::string(kDefaultMethod), "ml");
}

// Every closed form agrees with its OpenCV 4.6 peer to 1e-6 on noise-free pairs wherever
// OpenCV does not fail; the failures are counted and printed (OpenCV issue 24871).
TEST(HandEye, OpenCvAgreementOnNoiseFreePairs) {
  std::map<std::string, int> failed, runs;
  for (const char* m : {"tsai", "park", "horaud", "andreff", "daniilidis", "shah", "li"}) {
    const std::string peer = std::string("opencv_") + m;
    for (std::uint64_t seed = 100; seed < 120; ++seed) {
      const auto s = SampleHandEye(5 + int(seed % 11), seed);
      const Input in = PosePairsOnly(s.input);
      const Result ours = Solvers().Get(m).Solve(in, {});
      const Result cv = Solvers().Get(peer).Solve(in, {});
      ASSERT_TRUE(IsUsable(ours.summary.termination)) << m << " " << ours.summary.message;
      ++runs[peer];
      // OpenCV "fails" when it errs or its answer is off the exact one by more than 1e-3.
      if (!IsUsable(cv.summary.termination) || RotationErrorDeg(cv.T_flange_camera, s.X) > 1e-3 ||
          TranslationErrorMm(cv.T_flange_camera, s.X) > 1e-3) {
        ++failed[peer];
        continue;
      }
      EXPECT_LE(RotationErrorDeg(ours.T_flange_camera, cv.T_flange_camera), 1e-6)
          << m << " seed " << seed;
      EXPECT_LE(TranslationErrorMm(ours.T_flange_camera, cv.T_flange_camera), 1e-6)
          << m << " seed " << seed;
      if (peer == "opencv_shah" || peer == "opencv_li") {
        EXPECT_LE(TranslationErrorMm(ours.T_base_target, cv.T_base_target), 1e-6) << m;
      }
    }
  }
  for (const auto& [peer, n] : runs) {
    std::cout << peer << ": " << failed[peer] << " of " << n << " noise-free sets failed\n";
  }
}

Input FromReference(const datasets::HandEyeReference& ref) {
  Input in;
  for (std::size_t i = 0; i < ref.T_base_flange.size(); ++i) {
    View v;
    v.T_base_flange = ref.T_base_flange[i];
    v.T_camera_target = ref.T_camera_target[i];
    in.views.push_back(v);
  }
  return in;
}

// Tabb DS1: every pose-pair method runs; the robot-world methods (ours and OpenCV's) agree
// with Tabb's reference X and Z within 1 degree and 50 mm, as OpenCV's regression test asks.
// Daniilidis' two null vectors have parallel real parts, so one root of the unit-norm
// quadratic is spurious (at infinity on exact data); with noise it could win the rule of the
// largest |q|^2 and gave X 180 degrees off, its translation 1e6 mm away. These generated
// sessions (the calibration suite's, 5 and 40 views, seeds where it happened) must now give
// what Park and OpenCV's Daniilidis give: within a degree of the truth.
TEST(HandEyeDaniilidis, NoSpuriousRootOnGeneratedSessions) {
  struct Case {
    const char* dataset;
    int views;
    double px;
    int session;
  };
  for (const Case& c :
       {Case{"calibration/v40_px0.2_r0", 40, 0.2, 23}, Case{"calibration/v5_px0.2_r0", 5, 0.2, 65},
        Case{"calibration/v40_px1_r0", 40, 1.0, 15}}) {
    generators::CalibrationSessionSpec spec;
    spec.views = c.views;
    spec.pixel_sigma = c.px;
    spec.repeatability_mm = spec.repeatability_deg = 0;
    spec.accuracy_mm = spec.accuracy_deg = 0;
    const auto s = generators::GenerateCalibrationSession(
        spec, DeriveSeed(1, c.dataset, static_cast<std::uint64_t>(c.session)));
    const calibration::CameraProblem cp = generators::CameraProblemOf(s);
    calibration::CameraOptions co;
    co.covariance = false;
    const auto K =
        calibration::CameraCalibrators().Get("zhang").Calibrate(cp, spec.intrinsics.model, co);
    ASSERT_TRUE(IsUsable(K.termination));
    Input in;
    in.model = s.model;
    for (int i = 0; i < c.views; ++i) {
      View v;
      v.T_base_flange = s.T_base_flange[static_cast<std::size_t>(i)];
      const auto p =
          calibration::SolvePlanarPnP(K.intrinsics, s.model, s.image[static_cast<std::size_t>(i)]);
      ASSERT_TRUE(IsUsable(p.termination));
      v.T_camera_target = p.T_camera_target;
      in.views.push_back(v);
    }
    const Result r = Solvers().Get("daniilidis").Solve(in, Options{});
    ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
    EXPECT_LT(RotationErrorDeg(r.T_flange_camera, spec.T_flange_camera), 1) << c.dataset;
    EXPECT_LT(TranslationErrorMm(r.T_flange_camera, spec.T_flange_camera), 10) << c.dataset;
  }
}

// A circle grid's image points are its ellipses' centres, off the projected circle centres by
// the perspective (up to a few tenths of a pixel here). Told the circles' radius, ml models
// that and recovers a noise-free session exactly; taking the points as projected centres, it
// is biased.
TEST(HandEyeMl, CircleGridEllipseCentres) {
  generators::CalibrationSessionSpec spec;
  spec.views = 8;
  spec.target = generators::CalibrationTarget::kCircleGrid;
  spec.pixel_sigma = 1e-9;
  spec.repeatability_mm = spec.repeatability_deg = 0;
  spec.accuracy_mm = spec.accuracy_deg = 0;
  const auto s = generators::GenerateCalibrationSession(spec, 17);
  Input in = generators::HandEyeInputOf(s);
  EXPECT_EQ(in.circle_radius, spec.circle_diameter / 2);
  in.circle_radius = 0;  // the points taken as projected centres
  Options o;
  o.pixel_sigma = 0.2;
  o.robot_sigma_mm = o.robot_sigma_deg = 0;
  o.compute_covariance = false;
  const Solver& ml = Solvers().Get("ml");
  const Result plain = ml.Solve(in, o);
  in.circle_radius = spec.circle_diameter / 2;
  const Result circles = ml.Solve(in, o);
  ASSERT_TRUE(IsUsable(plain.summary.termination)) << plain.summary.message;
  ASSERT_TRUE(IsUsable(circles.summary.termination)) << circles.summary.message;
  EXPECT_LT(circles.summary.rms_px, 1e-5);
  EXPECT_GT(plain.summary.rms_px, 1e-3);
  EXPECT_LT(TranslationErrorMm(circles.T_flange_camera, spec.T_flange_camera), 1e-4);
  EXPECT_LT(RotationErrorDeg(circles.T_flange_camera, spec.T_flange_camera), 1e-5);
  EXPECT_GT(TranslationErrorMm(plain.T_flange_camera, spec.T_flange_camera), 1e-3);
  in.circle_radius = -1;
  EXPECT_EQ(ml.Solve(in, o).summary.termination, Termination::kInvalidInput);
}

TEST(HandEyeReference, TabbDs1) {
  const auto ref = datasets::ReadTabb(castbench::testing::DataDir() + "/handeye/tabb_ds1");
  ASSERT_EQ(ref.T_base_flange.size(), 88u);
  const Input in = FromReference(ref);
  double ref_deg = 0, ref_mm = 0;
  MotionResiduals(ref.T_base_flange, ref.T_camera_target, ref.X_reference, &ref_deg, &ref_mm);
  std::cout << "tabb_ds1 reference X: AX=XB residual rms " << ref_deg << " deg " << ref_mm
            << " mm\n";
  for (const std::string& m : Solvers().Names()) {
    if (Solvers().Get(m).NeedsImages()) continue;
    const Result r = Solvers().Get(m).Solve(in, {});
    std::cout << "tabb_ds1 " << m << ": " << ToString(r.summary.termination);
    if (IsUsable(r.summary.termination)) {
      std::cout << " residual " << r.summary.residual_deg << " deg " << r.summary.residual_mm
                << " mm; X vs reference " << RotationErrorDeg(r.T_flange_camera, ref.X_reference)
                << " deg " << TranslationErrorMm(r.T_flange_camera, ref.X_reference)
                << " mm; Z vs reference " << RotationErrorDeg(r.T_base_target, ref.Z_reference)
                << " deg " << TranslationErrorMm(r.T_base_target, ref.Z_reference) << " mm";
    } else {
      std::cout << " (" << r.summary.message << ")";
    }
    std::cout << "\n";
    if (m.rfind("opencv_", 0) != 0) {
      ASSERT_TRUE(IsUsable(r.summary.termination)) << m;
    }
    if (m == "shah" || m == "li" || m == "opencv_shah" || m == "opencv_li") {
      ASSERT_TRUE(IsUsable(r.summary.termination)) << m << ": " << r.summary.message;
      EXPECT_LE(RotationErrorDeg(r.T_flange_camera, ref.X_reference), 1.0) << m;
      EXPECT_LE(TranslationErrorMm(r.T_flange_camera, ref.X_reference), 50.0) << m;
      EXPECT_LE(RotationErrorDeg(r.T_base_target, ref.Z_reference), 1.0) << m;
      EXPECT_LE(TranslationErrorMm(r.T_base_target, ref.Z_reference), 50.0) << m;
    }
  }
}

// camodocal's 42 noisy pairs: every method runs and reports; agreement is loose (see below).
TEST(HandEyeReference, Camodocal) {
  const auto ref = datasets::ReadCamodocal(castbench::testing::DataDir() + "/handeye/camodocal");
  ASSERT_EQ(ref.T_base_flange.size(), 42u);
  const Input in = FromReference(ref);
  double ref_deg = 0, ref_mm = 0;
  MotionResiduals(ref.T_base_flange, ref.T_camera_target, ref.X_reference, &ref_deg, &ref_mm);
  // The README's residuals: A_i = T1_0^-1 T1_i, B_i = T2_0^-1 T2_i, i.e. ours F_0^-1 F_i and
  // C_0 C_i^-1.
  double max_deg = 0, max_mm = 0;
  for (std::size_t i = 1; i < ref.T_base_flange.size(); ++i) {
    const Isometry3 A = ref.T_base_flange[0].inverse(Eigen::Isometry) * ref.T_base_flange[i];
    const Isometry3 B = ref.T_camera_target[0] * ref.T_camera_target[i].inverse(Eigen::Isometry);
    max_deg = std::max(max_deg, RotationErrorDeg(A * ref.X_reference, ref.X_reference * B));
    max_mm = std::max(max_mm, TranslationErrorMm(A * ref.X_reference, ref.X_reference * B));
  }
  std::cout << "camodocal reference X: AX=XB residual rms " << ref_deg << " deg " << ref_mm
            << " mm, worst pair to view 0 " << max_deg << " deg " << max_mm << " mm\n";
  for (const std::string& m : Solvers().Names()) {
    if (Solvers().Get(m).NeedsImages()) continue;
    const Result r = Solvers().Get(m).Solve(in, {});
    std::cout << "camodocal " << m << ": " << ToString(r.summary.termination);
    if (IsUsable(r.summary.termination)) {
      std::cout << " residual " << r.summary.residual_deg << " deg " << r.summary.residual_mm
                << " mm; X vs reference " << RotationErrorDeg(r.T_flange_camera, ref.X_reference)
                << " deg " << TranslationErrorMm(r.T_flange_camera, ref.X_reference) << " mm";
    } else {
      std::cout << " (" << r.summary.message << ")";
    }
    std::cout << "\n";
    if (m.rfind("opencv_", 0) != 0) {
      ASSERT_TRUE(IsUsable(r.summary.termination)) << m;
    }
    // Tsai's P' = tan(theta/2) n is singular at a hand-eye rotation of 180 degrees; this X
    // turns by 174 degrees, and both Tsai implementations are far off: reported only.
    // OpenCV's peers are reported only (opencv_li is 55 mm off here).
    if (m == "tsai" || m.rfind("opencv_", 0) == 0) continue;
    // Loose: within the reference's own worst pair residual (README: 20 deg, 38 mm).
    EXPECT_LE(RotationErrorDeg(r.T_flange_camera, ref.X_reference), max_deg) << m;
    EXPECT_LE(TranslationErrorMm(r.T_flange_camera, ref.X_reference), max_mm) << m;
    // Ours are least-squares fits to these pairs: they fit them no worse than the reference.
    EXPECT_LE(r.summary.residual_deg, ref_deg) << m;
    EXPECT_LE(r.summary.residual_mm, ref_mm) << m;
  }
}

TEST(HandEyeReference, ReadersNameTheProblem) {
  EXPECT_THROW(datasets::ReadTabb("/nonexistent"), std::runtime_error);
  try {
    datasets::ReadCamodocal("/nonexistent/dir");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("TransformPairsInput.yml"), std::string::npos);
  }
}

}  // namespace
}  // namespace castbench::handeye

namespace castbench::handeye {
namespace {

// ml is efficient: over noisy sessions (pixel and robot noise as ml models them) its errors of
// T_flange_camera are consistent with its covariance (the Mahalanobis distance e^T Sigma^-1 e
// of the 6-vector [rotation (rad, left), translation] is chi-square with 6 degrees of freedom:
// mean 6, the mean of 24 draws within [4, 8.5] except with probability ~1e-3) and smaller than
// the closed forms' on the same sessions.
TEST(HandEyeMl, ErrorsMatchItsCovariance) {
  const int n = 24;
  double d2 = 0, ml_t2 = 0, park_t2 = 0, ml_r2 = 0, park_r2 = 0;
  for (int k = 0; k < n; ++k) {
    const auto s = testing::SampleHandEye(12, 7000 + std::uint64_t(k), 0.2, 0.06, 0.005);
    Input in = s.input;
    for (auto& v : in.views) v.T_camera_target.reset();
    Options o;
    o.pixel_sigma = 0.2;
    o.robot_sigma_mm = 0.06;
    o.robot_sigma_deg = 0.005;
    const Result r = Solvers().Get("ml").Solve(in, o);
    ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
    ASSERT_TRUE(r.has_covariance);
    Eigen::Matrix<double, 6, 1> e;
    const Eigen::AngleAxisd aa(r.T_flange_camera.linear() * s.X.linear().transpose());
    e.head<3>() = aa.angle() * aa.axis();
    e.tail<3>() = r.T_flange_camera.translation() - s.X.translation();
    d2 += e.dot(r.covariance.ldlt().solve(e));
    ml_t2 += e.tail<3>().squaredNorm();
    ml_r2 += std::pow(RotationErrorDeg(r.T_flange_camera, s.X), 2);
    const Result p = Solvers().Get("park").Solve(in, o);
    ASSERT_TRUE(IsUsable(p.summary.termination));
    park_t2 += std::pow(TranslationErrorMm(p.T_flange_camera, s.X), 2);
    park_r2 += std::pow(RotationErrorDeg(p.T_flange_camera, s.X), 2);
  }
  std::cout << "ml: mean Mahalanobis^2 " << d2 / n << " (chi2(6) mean 6); RMS translation "
            << std::sqrt(ml_t2 / n) << " mm, rotation " << std::sqrt(ml_r2 / n) << " deg; park "
            << std::sqrt(park_t2 / n) << " mm, " << std::sqrt(park_r2 / n) << " deg\n";
  EXPECT_GE(d2 / n, 4.0);
  EXPECT_LE(d2 / n, 8.5);
  EXPECT_LT(ml_t2, park_t2);
  EXPECT_LT(ml_r2, park_r2);
}

}  // namespace
}  // namespace castbench::handeye
