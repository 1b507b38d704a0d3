#include "algorithms/handeye/opencv_peers.h"

#include <memory>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "algorithms/handeye/methods.h"

namespace castbench::handeye {

namespace {

cv::Mat RotationMat(const Isometry3& T) {
  cv::Mat R(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R.at<double>(r, c) = T.linear()(r, c);
  }
  return R;
}
cv::Mat TranslationMat(const Isometry3& T) {
  cv::Mat t(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r) t.at<double>(r, 0) = T.translation()(r);
  return t;
}
// Raw (not re-orthonormalised: a bad OpenCV answer must show as such).
bool ToIsometry(const cv::Mat& R, const cv::Mat& t, Isometry3* T) {
  if (R.rows != 3 || R.cols != 3 || t.total() != 3) return false;
  cv::Mat R64, t64;
  R.convertTo(R64, CV_64F);
  t.convertTo(t64, CV_64F);
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M(r, c) = R64.at<double>(r, c);
    M(r, 3) = t64.at<double>(r);
  }
  T->matrix() = M;
  return M.allFinite();
}

class OpenCvHandEye final : public PairSolver {
 public:
  explicit OpenCvHandEye(cv::HandEyeCalibrationMethod method) : method_(method) {}
  bool SolvePairs(const std::vector<Isometry3>& F, const std::vector<Isometry3>& C, Isometry3* X,
                  Isometry3*, bool*, std::string* why) const override {
    std::vector<cv::Mat> Rg, tg, Rc, tc;
    for (std::size_t i = 0; i < F.size(); ++i) {
      Rg.push_back(RotationMat(F[i]));
      tg.push_back(TranslationMat(F[i]));
      Rc.push_back(RotationMat(C[i]));
      tc.push_back(TranslationMat(C[i]));
    }
    cv::Mat R, t;
    try {
      cv::calibrateHandEye(Rg, tg, Rc, tc, R, t, method_);
    } catch (const cv::Exception& e) {
      *why = std::string("cv::calibrateHandEye threw: ") + e.what();
      return false;
    }
    if (!ToIsometry(R, t, X)) {
      *why = "cv::calibrateHandEye returned a non-finite transform";
      return false;
    }
    return true;
  }

 private:
  cv::HandEyeCalibrationMethod method_;
};

class OpenCvRobotWorld final : public PairSolver {
 public:
  explicit OpenCvRobotWorld(cv::RobotWorldHandEyeCalibrationMethod method) : method_(method) {}
  bool SolvePairs(const std::vector<Isometry3>& F, const std::vector<Isometry3>& C, Isometry3* X,
                  Isometry3* Z, bool* has_z, std::string* why) const override {
    std::vector<cv::Mat> Rw, tw, Rb, tb;
    for (std::size_t i = 0; i < F.size(); ++i) {
      const Isometry3 base2gripper = F[i].inverse(Eigen::Isometry);
      Rw.push_back(RotationMat(C[i]));
      tw.push_back(TranslationMat(C[i]));
      Rb.push_back(RotationMat(base2gripper));
      tb.push_back(TranslationMat(base2gripper));
    }
    cv::Mat Rbw, tbw, Rgc, tgc;
    try {
      cv::calibrateRobotWorldHandEye(Rw, tw, Rb, tb, Rbw, tbw, Rgc, tgc, method_);
    } catch (const cv::Exception& e) {
      *why = std::string("cv::calibrateRobotWorldHandEye threw: ") + e.what();
      return false;
    }
    Isometry3 base2world, gripper2cam;
    if (!ToIsometry(Rbw, tbw, &base2world) || !ToIsometry(Rgc, tgc, &gripper2cam) ||
        !IsRigid(base2world, 1e-6) || !IsRigid(gripper2cam, 1e-6)) {
      *why = "cv::calibrateRobotWorldHandEye returned a non-rigid or non-finite transform";
      return false;
    }
    *X = gripper2cam.inverse(Eigen::Isometry);
    *Z = base2world.inverse(Eigen::Isometry);
    *has_z = true;
    return true;
  }

 private:
  cv::RobotWorldHandEyeCalibrationMethod method_;
};

}  // namespace

void AddOpenCvPeers(Registry<Solver>* r) {
  r->Add("opencv_tsai", "OpenCV 4.6 cv::calibrateHandEye, CALIB_HAND_EYE_TSAI",
         std::make_unique<OpenCvHandEye>(cv::CALIB_HAND_EYE_TSAI));
  r->Add("opencv_park", "OpenCV 4.6 cv::calibrateHandEye, CALIB_HAND_EYE_PARK",
         std::make_unique<OpenCvHandEye>(cv::CALIB_HAND_EYE_PARK));
  r->Add("opencv_horaud", "OpenCV 4.6 cv::calibrateHandEye, CALIB_HAND_EYE_HORAUD",
         std::make_unique<OpenCvHandEye>(cv::CALIB_HAND_EYE_HORAUD));
  r->Add("opencv_andreff", "OpenCV 4.6 cv::calibrateHandEye, CALIB_HAND_EYE_ANDREFF",
         std::make_unique<OpenCvHandEye>(cv::CALIB_HAND_EYE_ANDREFF));
  r->Add("opencv_daniilidis", "OpenCV 4.6 cv::calibrateHandEye, CALIB_HAND_EYE_DANIILIDIS",
         std::make_unique<OpenCvHandEye>(cv::CALIB_HAND_EYE_DANIILIDIS));
  r->Add("opencv_shah",
         "OpenCV 4.6 cv::calibrateRobotWorldHandEye, CALIB_ROBOT_WORLD_HAND_EYE_SHAH",
         std::make_unique<OpenCvRobotWorld>(cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH));
  r->Add("opencv_li", "OpenCV 4.6 cv::calibrateRobotWorldHandEye, CALIB_ROBOT_WORLD_HAND_EYE_LI",
         std::make_unique<OpenCvRobotWorld>(cv::CALIB_ROBOT_WORLD_HAND_EYE_LI));
}

}  // namespace castbench::handeye
