#include "algorithms/calibration/opencv_calibrate_camera.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <mutex>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "algorithms/core/timer.h"

namespace castbench::calibration {

CameraCalibration OpenCvCalibrateCamera::Calibrate(const CameraProblem& p, DistortionModel model,
                                                   const CameraOptions& options) const {
  CameraCalibration out;
  Stopwatch watch;
  std::string why;
  auto fail = [&](Termination t, const std::string& m) {
    out.termination = t;
    out.message = m;
    out.seconds = watch.Seconds();
    return out;
  };
  if (!options.IsValid(&why)) return fail(Termination::kInvalidInput, why);
  // The same input checks as ours (counts, finite, planar, views), so both report alike.
  if (p.model.size() < 4)
    return fail(Termination::kInvalidInput, "the model has fewer than 4 points");
  if (!AllFinite(p.model)) return fail(Termination::kInvalidInput, "non-finite model point");
  if (p.views.size() < 3)
    return fail(Termination::kInvalidInput, std::to_string(p.views.size()) + " views (at least 3)");
  double scale = 0;
  for (const auto& X : p.model) scale = std::max(scale, X.head<2>().cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < p.model.size(); ++i) {
    if (std::abs(p.model[i].z()) > 1e-9 * std::max(1.0, scale))
      return fail(Termination::kInvalidInput,
                  "model point " + std::to_string(i) + " is not in Z = 0");
  }
  std::vector<std::vector<cv::Point3f>> object(p.views.size());
  std::vector<std::vector<cv::Point2f>> image(p.views.size());
  double umax = 0, vmax = 0;
  for (std::size_t v = 0; v < p.views.size(); ++v) {
    if (p.views[v].size() != p.model.size())
      return fail(Termination::kInvalidInput,
                  "view " + std::to_string(v) + ": image and model counts differ");
    if (!AllFinite(p.views[v]))
      return fail(Termination::kInvalidInput, "view " + std::to_string(v) + ": non-finite point");
    for (std::size_t i = 0; i < p.model.size(); ++i) {
      object[v].emplace_back(static_cast<float>(p.model[i].x()), static_cast<float>(p.model[i].y()),
                             0.0f);
      image[v].emplace_back(static_cast<float>(p.views[v][i].x()),
                            static_cast<float>(p.views[v][i].y()));
      umax = std::max(umax, p.views[v][i].x());
      vmax = std::max(vmax, p.views[v][i].y());
    }
  }
  const cv::Size size =
      (p.width > 0 && p.height > 0)
          ? cv::Size(p.width, p.height)
          : cv::Size(static_cast<int>(std::ceil(umax)) + 1, static_cast<int>(std::ceil(vmax)) + 1);
  int flags = 0;
  if (model == DistortionModel::kZhang) flags = cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F), dist = cv::Mat::zeros(5, 1, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat std_intr, std_extr, view_err;
  const int iterations = options.refine ? std::max(1, options.max_iterations) : 1;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, iterations,
                                  std::max(options.tolerance, DBL_EPSILON));
  try {
    // OpenCV 4.6's first cv::calibrateCamera in a process differs from every later call on the
    // same input in the last digits (measured: k2 0.000137398561 then 0.000137398366, every
    // later call alike; not its threading: OPENCV_FOR_THREADS_NUM=1 and OMP_NUM_THREADS=1 do
    // not change it). One discarded call on the first input puts every call on the later
    // path, so results do not depend on what ran before in the process.
    static std::once_flag warm;
    std::call_once(warm, [&] {
      cv::Mat K0 = K.clone(), d0 = dist.clone(), s0, s1, e0;
      std::vector<cv::Mat> r0, t0;
      cv::calibrateCamera(object, image, size, K0, d0, r0, t0, s0, s1, e0, flags, criteria);
    });
    cv::calibrateCamera(object, image, size, K, dist, rvecs, tvecs, std_intr, std_extr, view_err,
                        flags, criteria);
  } catch (const cv::Exception& e) {
    return fail(Termination::kFailed, std::string("cv::calibrateCamera: ") + e.what());
  }
  out.intrinsics.model = model;
  out.intrinsics.p.fill(0);
  out.intrinsics.p[kFx] = K.at<double>(0, 0);
  out.intrinsics.p[kFy] = K.at<double>(1, 1);
  out.intrinsics.p[kCx] = K.at<double>(0, 2);
  out.intrinsics.p[kCy] = K.at<double>(1, 2);
  const double* d = dist.ptr<double>();
  out.intrinsics.p[kK1] = d[0];
  out.intrinsics.p[kK2] = d[1];
  if (model == DistortionModel::kBrown) {
    out.intrinsics.p[kP1] = d[2];
    out.intrinsics.p[kP2] = d[3];
    out.intrinsics.p[kK3] = d[4];
  }
  double ss = 0;
  for (std::size_t v = 0; v < p.views.size(); ++v) {
    cv::Mat R;
    cv::Rodrigues(rvecs[v], R);
    Isometry3 T = Isometry3::Identity();
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) T.linear()(a, b) = R.at<double>(a, b);
      T.translation()[a] = tvecs[v].at<double>(a);
    }
    out.T_camera_target.push_back(T);
    const double e = ReprojectionRms(out.intrinsics, T, p.model, p.views[v]);
    out.view_rms_px.push_back(e);
    ss += e * e;
  }
  out.rms_px = std::sqrt(ss / static_cast<double>(p.views.size()));
  if (options.covariance && std_intr.total() >= 9) {
    // OpenCV before 4.7 estimates sigma^2 = SSE / (points - free parameters), counting each
    // point once though it gives two residuals (opencv issue 19803, fixed by PR 22992 in 4.7):
    // its standard deviations are too large by sqrt((2 n - p) / (n - p)), about 1.44 for 15
    // views of 88 corners. Rescaled here to the unbiased SSE / (2 n - p), so they compare with
    // ours; the factor is 1 on a fixed OpenCV.
    int free_intr = 0;
    for (int k = 0; k < kIntrinsicsSize; ++k) free_intr += IsFree(model, k) && k != kSkew ? 1 : 0;
    const double n = static_cast<double>(p.views.size() * p.model.size());
    const double params = free_intr + 6.0 * static_cast<double>(p.views.size());
    double factor = 1;
#if CV_VERSION_MAJOR < 4 || (CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR < 7)
    if (n > params) factor = std::sqrt((n - params) / (2 * n - params));
#endif
    // OpenCV's order: fx fy cx cy k1 k2 p1 p2 k3 ...; the diagonal only.
    const int map[9] = {kFx, kFy, kCx, kCy, kK1, kK2, kP1, kP2, kK3};
    for (int k = 0; k < 9; ++k) {
      if (!IsFree(model, map[k])) continue;
      const double sd = factor * std_intr.at<double>(k);
      out.covariance(map[k], map[k]) = sd * sd;
      out.stddev[map[k]] = sd;
    }
    out.has_covariance = out.covariance.allFinite();
  }
  bool finite = std::isfinite(out.rms_px);
  for (double v : out.intrinsics.p) finite = finite && std::isfinite(v);
  if (!finite) return fail(Termination::kFailed, "cv::calibrateCamera returned non-finite values");
  // OpenCV reports neither its iteration count nor whether it met the tolerance.
  out.termination = Termination::kFeasible;
  if (model == DistortionModel::kZhang)
    out.message = "OpenCV has no skew parameter: skew fixed at 0";
  out.seconds = watch.Seconds();
  return out;
}

}  // namespace castbench::calibration
