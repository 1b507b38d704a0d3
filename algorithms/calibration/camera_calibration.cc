#include "algorithms/calibration/camera_calibration.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "algorithms/core/timer.h"

namespace castbench::calibration {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Reprojection residual of one corner: intrinsics (10) and pose (angle-axis, translation).
struct ReprojectionCost {
  ReprojectionCost(const Vec3& X, const Vec2& uv) : X_(X), uv_(uv) {}
  template <typename T>
  bool operator()(const T* intr, const T* pose, T* res) const {
    const T P[3] = {T(X_.x()), T(X_.y()), T(X_.z())};
    T Pc[3];
    ceres::AngleAxisRotatePoint(pose, P, Pc);
    Pc[0] += pose[3];
    Pc[1] += pose[4];
    Pc[2] += pose[5];
    if (!(Pc[2] > T(0))) return false;  // behind the camera: reject the step
    T uv[2];
    Project(intr, Pc, uv);
    res[0] = uv[0] - T(uv_.x());
    res[1] = uv[1] - T(uv_.y());
    return true;
  }
  static ceres::CostFunction* Create(const Vec3& X, const Vec2& uv) {
    return new ceres::AutoDiffCostFunction<ReprojectionCost, 2, kIntrinsicsSize, 6>(
        new ReprojectionCost(X, uv));
  }
  Vec3 X_;
  Vec2 uv_;
};

void PoseToParams(const Isometry3& T, double* pose) {
  const Eigen::AngleAxisd aa(T.linear());
  const Vec3 w = aa.angle() * aa.axis();
  for (int k = 0; k < 3; ++k) {
    pose[k] = w[k];
    pose[3 + k] = T.translation()[k];
  }
}

Isometry3 ParamsToPose(const double* pose) {
  const Vec3 w(pose[0], pose[1], pose[2]);
  const double angle = w.norm();
  Isometry3 T = Isometry3::Identity();
  if (angle > 0) T.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  T.translation() = Vec3(pose[3], pose[4], pose[5]);
  return T;
}

// The nearest rotation (Frobenius) to M.
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

// [r1 r2 t] ~ A^-1 H (A = K for pixel homographies, I for normalised ones) -> T_camera_target.
// False if the homography is singular.
bool PoseFromHomography(const Eigen::Matrix3d& Kinv_H, Isometry3* T) {
  const double n1 = Kinv_H.col(0).norm(), n2 = Kinv_H.col(1).norm();
  if (!(n1 > 0 && n2 > 0) || !std::isfinite(n1 + n2)) return false;
  double lambda = 2.0 / (n1 + n2);
  if (Kinv_H(2, 2) * lambda < 0) lambda = -lambda;  // the target in front of the camera
  Eigen::Matrix3d M;
  M.col(0) = lambda * Kinv_H.col(0);
  M.col(1) = lambda * Kinv_H.col(1);
  M.col(2) = M.col(0).cross(M.col(1));
  if (!(M.col(2).norm() > 1e-12)) return false;
  *T = Isometry3::Identity();
  T->linear() = NearestRotation(M);
  T->translation() = lambda * Kinv_H.col(2);
  return T->matrix().allFinite();
}

Termination FromCeres(const ceres::Solver::Summary& s) {
  switch (s.termination_type) {
    case ceres::CONVERGENCE:
      return Termination::kConverged;
    case ceres::NO_CONVERGENCE:
      return Termination::kMaxIterations;
    default:
      return Termination::kFailed;
  }
}

std::vector<int> FixedIndices(DistortionModel model) {
  std::vector<int> fixed;
  for (int k = 0; k < kIntrinsicsSize; ++k) {
    if (!IsFree(model, k)) fixed.push_back(k);
  }
  return fixed;
}

bool ModelIsPlanar(const Points3& model, std::string* why) {
  double scale = 0;
  for (const auto& X : model) scale = std::max(scale, X.head<2>().cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < model.size(); ++i) {
    if (std::abs(model[i].z()) > 1e-9 * std::max(1.0, scale)) {
      *why = "model point " + std::to_string(i) + " has Z = " + std::to_string(model[i].z()) +
             " (a planar target in Z = 0 is expected)";
      return false;
    }
  }
  return true;
}

Points2 ModelXY(const Points3& model) {
  Points2 xy;
  xy.reserve(model.size());
  for (const auto& X : model) xy.emplace_back(X.x(), X.y());
  return xy;
}

// Validates a problem: counts, finiteness, planarity, enough views.
bool CheckProblem(const CameraProblem& p, DistortionModel model, CameraCalibration* out) {
  auto fail = [&](Termination t, const std::string& m) {
    out->termination = t;
    out->message = m;
    return false;
  };
  const std::size_t min_views = model == DistortionModel::kBrown ? 2 : 3;
  if (p.model.size() < 4)
    return fail(Termination::kInvalidInput,
                "the model has " + std::to_string(p.model.size()) + " points (at least 4)");
  if (!AllFinite(p.model)) return fail(Termination::kInvalidInput, "non-finite model point");
  std::string why;
  if (!ModelIsPlanar(p.model, &why)) return fail(Termination::kInvalidInput, why);
  if (p.views.size() < min_views)
    return fail(Termination::kInvalidInput, std::to_string(p.views.size()) + " views (model " +
                                                ToString(model) + " needs at least " +
                                                std::to_string(min_views) + ")");
  for (std::size_t v = 0; v < p.views.size(); ++v) {
    if (p.views[v].size() != p.model.size())
      return fail(Termination::kInvalidInput,
                  "view " + std::to_string(v) + " has " + std::to_string(p.views[v].size()) +
                      " image points for " + std::to_string(p.model.size()) + " model points");
    if (!AllFinite(p.views[v]))
      return fail(Termination::kInvalidInput, "view " + std::to_string(v) + ": non-finite point");
  }
  if (p.width < 0 || p.height < 0) return fail(Termination::kInvalidInput, "negative image size");
  return true;
}

// Zhang's v_ij (eq. 8) of the columns i, j of H.
Eigen::Matrix<double, 1, 6> Vij(const Eigen::Matrix3d& H, int i, int j) {
  const Vec3 a = H.col(i), b = H.col(j);
  Eigen::Matrix<double, 1, 6> v;
  v << a[0] * b[0], a[0] * b[1] + a[1] * b[0], a[1] * b[1], a[2] * b[0] + a[0] * b[2],
      a[2] * b[1] + a[1] * b[2], a[2] * b[2];
  return v;
}

// Steps 1-4 of Zhang's method: the closed-form start. Returns false with out filled on failure.
bool ClosedForm(const CameraProblem& p, DistortionModel model, Intrinsics* intr,
                std::vector<Isometry3>* poses, CameraCalibration* out) {
  auto fail = [&](Termination t, const std::string& m) {
    out->termination = t;
    out->message = m;
    return false;
  };
  const std::size_t nv = p.views.size();
  // Pre-normalisation of the pixel frame: centred on the image (or the points' mean), scaled
  // by its extent.
  Vec2 c0(0, 0);
  double extent = 0;
  if (p.width > 0 && p.height > 0) {
    c0 = Vec2(p.width / 2.0, p.height / 2.0);
    extent = std::max(p.width, p.height);
  } else {
    Vec2 lo = p.views[0][0], hi = lo;
    for (const auto& view : p.views) {
      for (const auto& uv : view) {
        c0 += uv;
        lo = lo.cwiseMin(uv);
        hi = hi.cwiseMax(uv);
      }
    }
    c0 /= static_cast<double>(nv * p.model.size());
    extent = (hi - lo).maxCoeff();
  }
  if (!(extent > 0)) return fail(Termination::kDegenerate, "all image points coincide");
  Eigen::Matrix3d N;
  N << 1 / extent, 0, -c0.x() / extent, 0, 1 / extent, -c0.y() / extent, 0, 0, 1;
  const Points2 xy = ModelXY(p.model);
  std::vector<Eigen::Matrix3d> H(nv);
  Eigen::MatrixXd V(2 * nv, 6);
  for (std::size_t v = 0; v < nv; ++v) {
    if (!Homography(xy, p.views[v], &H[v]))
      return fail(
          Termination::kDegenerate,
          "view " + std::to_string(v) + ": no homography (model or image points collinear)");
    Eigen::Matrix3d Hn = N * H[v];
    Hn /= Hn.norm();
    V.row(2 * v) = Vij(Hn, 0, 1);
    V.row(2 * v + 1) = Vij(Hn, 0, 0) - Vij(Hn, 1, 1);
  }
  Eigen::Matrix<double, 6, 1> b;
  if (model == DistortionModel::kBrown) {
    // Skew fixed at zero: B12 = 0, solve for the other five.
    Eigen::MatrixXd V5(2 * nv, 5);
    V5 << V.col(0), V.col(2), V.col(3), V.col(4), V.col(5);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(V5, Eigen::ComputeFullV);
    const auto& s = svd.singularValues();
    if (!(s[3] > 1e-10 * s[0]))
      return fail(Termination::kDegenerate,
                  "the views constrain the intrinsics in fewer than 4 "
                  "ways (target planes parallel?)");
    const Eigen::VectorXd b5 = svd.matrixV().col(4);
    b << b5[0], 0, b5[1], b5[2], b5[3], b5[4];
  } else {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(V, Eigen::ComputeFullV);
    const auto& s = svd.singularValues();
    if (!(s[4] > 1e-10 * s[0]))
      return fail(Termination::kDegenerate,
                  "the views constrain the intrinsics in fewer than 5 "
                  "ways (target planes parallel?)");
    b = svd.matrixV().col(5);
  }
  if (b[0] < 0) b = -b;
  const double B11 = b[0], B12 = b[1], B22 = b[2], B13 = b[3], B23 = b[4], B33 = b[5];
  const double den = B11 * B22 - B12 * B12;
  if (!(B11 > 0 && den > 0))
    return fail(Termination::kDegenerate, "B = K^-T K^-1 is not positive definite");
  const double v0 = (B12 * B13 - B11 * B23) / den;
  const double lambda = B33 - (B13 * B13 + v0 * (B12 * B13 - B11 * B23)) / B11;
  if (!(lambda / B11 > 0))
    return fail(Termination::kDegenerate, "B = K^-T K^-1 is not positive definite");
  const double alpha = std::sqrt(lambda / B11);
  const double beta = std::sqrt(lambda * B11 / den);
  const double gamma = -B12 * alpha * alpha * beta / lambda;
  const double u0 = gamma * v0 / beta - B13 * alpha * alpha / lambda;
  Eigen::Matrix3d Kn;
  Kn << alpha, gamma, u0, 0, beta, v0, 0, 0, 1;
  const Eigen::Matrix3d K = N.inverse() * Kn;
  if (!K.allFinite() || !(K(0, 0) > 0 && K(1, 1) > 0))
    return fail(Termination::kDegenerate, "closed-form focal lengths not positive");
  intr->model = model;
  intr->p.fill(0);
  intr->p[kFx] = K(0, 0);
  intr->p[kFy] = K(1, 1);
  intr->p[kSkew] = model == DistortionModel::kBrown ? 0.0 : K(0, 1);
  intr->p[kCx] = K(0, 2);
  intr->p[kCy] = K(1, 2);
  const Eigen::Matrix3d Kinv = intr->K().inverse();
  poses->assign(nv, Isometry3::Identity());
  for (std::size_t v = 0; v < nv; ++v) {
    if (!PoseFromHomography(Kinv * H[v], &(*poses)[v]))
      return fail(Termination::kDegenerate, "view " + std::to_string(v) + ": singular homography");
  }
  // Parallel target planes (all normals within 1 degree) leave the intrinsics undetermined.
  double max_angle = 0;
  for (std::size_t a = 0; a < nv; ++a) {
    for (std::size_t c = a + 1; c < nv; ++c) {
      const double d = (*poses)[a].linear().col(2).dot((*poses)[c].linear().col(2));
      max_angle = std::max(max_angle, std::acos(std::clamp(d, -1.0, 1.0)));
    }
  }
  if (max_angle < kPi / 180)
    return fail(Termination::kDegenerate,
                "the target planes of all views are parallel within 1 "
                "degree: the intrinsics are not determined");
  // Radial distortion by linear least squares (eq. 13, written with the skew):
  //   u - u_ideal = (alpha x + gamma y)(k1 r^2 + k2 r^4),  v - v_ideal = beta y (k1 r^2 + k2 r^4)
  Eigen::Matrix2d AtA = Eigen::Matrix2d::Zero();
  Vec2 Atb(0, 0);
  for (std::size_t v = 0; v < nv; ++v) {
    for (std::size_t i = 0; i < p.model.size(); ++i) {
      const Vec3 Pc = (*poses)[v] * p.model[i];
      const double x = Pc.x() / Pc.z(), y = Pc.y() / Pc.z(), r2 = x * x + y * y;
      const double du = intr->p[kFx] * x + intr->p[kSkew] * y, dv = intr->p[kFy] * y;
      const Vec2 ideal(du + intr->p[kCx], dv + intr->p[kCy]);
      const Vec2 e = p.views[v][i] - ideal;
      const Eigen::Matrix2d A =
          (Eigen::Matrix2d() << du * r2, du * r2 * r2, dv * r2, dv * r2 * r2).finished();
      AtA += A.transpose() * A;
      Atb += A.transpose() * e;
    }
  }
  const Vec2 k = AtA.ldlt().solve(Atb);
  if (k.allFinite() && std::abs(AtA.determinant()) > 0) {
    intr->p[kK1] = k[0];
    intr->p[kK2] = k[1];
  }
  return true;
}

}  // namespace

bool CameraOptions::IsValid(std::string* why) const {
  if (max_iterations < 0) {
    *why = "max_iterations must be >= 0";
    return false;
  }
  if (!(tolerance >= 0) || !std::isfinite(tolerance)) {
    *why = "tolerance must be finite and >= 0";
    return false;
  }
  if (std::isnan(pixel_sigma) || std::isinf(pixel_sigma)) {
    *why = "pixel_sigma must be finite";
    return false;
  }
  return true;
}

bool IsFree(DistortionModel model, int index) {
  if (model == DistortionModel::kZhang) return index <= kK2;
  return index != kSkew;
}

std::string ToString(DistortionModel model) {
  return model == DistortionModel::kZhang ? "zhang" : "brown";
}

bool ParseDistortionModel(const std::string& text, DistortionModel* model) {
  if (text == "zhang") {
    *model = DistortionModel::kZhang;
  } else if (text == "brown") {
    *model = DistortionModel::kBrown;
  } else {
    return false;
  }
  return true;
}

bool Homography(const Points2& src, const Points2& dst, Eigen::Matrix3d* H) {
  const std::size_t n = src.size();
  if (n < 4 || dst.size() != n) return false;
  // Hartley normalisation of each set: centroid at 0, mean distance sqrt 2.
  auto normaliser = [](const Points2& P, Eigen::Matrix3d* T) {
    Vec2 c(0, 0);
    for (const auto& x : P) c += x;
    c /= static_cast<double>(P.size());
    double d = 0;
    for (const auto& x : P) d += (x - c).norm();
    d /= static_cast<double>(P.size());
    if (!(d > 0) || !std::isfinite(d)) return false;
    const double s = std::sqrt(2.0) / d;
    *T << s, 0, -s * c.x(), 0, s, -s * c.y(), 0, 0, 1;
    return true;
  };
  Eigen::Matrix3d Ts, Td;
  if (!normaliser(src, &Ts) || !normaliser(dst, &Td)) return false;
  Eigen::MatrixXd A(2 * n, 9);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 a = Ts * src[i].homogeneous();
    const Vec3 b = Td * dst[i].homogeneous();
    const double x = a.x(), y = a.y(), u = b.x(), v = b.y();
    A.row(2 * i) << -x, -y, -1, 0, 0, 0, u * x, u * y, u;
    A.row(2 * i + 1) << 0, 0, 0, -x, -y, -1, v * x, v * y, v;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  if (!(s[7] > 1e-9 * s[0])) return false;  // rank < 8: collinear or coincident points
  const Eigen::VectorXd h = svd.matrixV().col(8);
  Eigen::Matrix3d Hn;
  Hn << h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7], h[8];
  Eigen::Matrix3d R = Td.inverse() * Hn * Ts;
  if (std::abs(R(2, 2)) > 1e-12 * R.norm()) {
    R /= R(2, 2);
  } else {
    R /= R.norm();
  }
  if (!R.allFinite()) return false;
  *H = R;
  return true;
}

double ReprojectionRms(const Intrinsics& intrinsics, const Isometry3& T_camera_target,
                       const Points3& model, const Points2& image) {
  if (model.empty() || model.size() != image.size()) return -1;
  double ss = 0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    ss += (Project(intrinsics, T_camera_target * model[i]) - image[i]).squaredNorm();
  }
  return std::sqrt(ss / static_cast<double>(model.size()));
}

bool UndistortToNormalised(const Intrinsics& in, const Vec2& pixel, Vec2* xy) {
  const double* q = in.p.data();
  if (!(q[kFx] != 0 && q[kFy] != 0) || !pixel.allFinite()) return false;
  const double yd = (pixel.y() - q[kCy]) / q[kFy];
  const double xd = (pixel.x() - q[kCx] - q[kSkew] * yd) / q[kFx];
  double x = xd, y = yd;
  for (int it = 0; it < 100; ++it) {
    const double r2 = x * x + y * y;
    const double radial = 1 + q[kK1] * r2 + q[kK2] * r2 * r2 + q[kK3] * r2 * r2 * r2;
    const double dr = q[kK1] + 2 * q[kK2] * r2 + 3 * q[kK3] * r2 * r2;  // d radial / d r2
    double fx_, fy_;
    Distort(q, x, y, &fx_, &fy_);
    const double ex = fx_ - xd, ey = fy_ - yd;
    Eigen::Matrix2d J;
    J(0, 0) = radial + 2 * x * x * dr + 2 * q[kP1] * y + 6 * q[kP2] * x;
    J(0, 1) = 2 * x * y * dr + 2 * q[kP1] * x + 2 * q[kP2] * y;
    J(1, 0) = 2 * x * y * dr + 2 * q[kP1] * x + 2 * q[kP2] * y;
    J(1, 1) = radial + 2 * y * y * dr + 6 * q[kP1] * y + 2 * q[kP2] * x;
    const double det = J.determinant();
    if (!(std::abs(det) > 1e-12)) return false;
    const Vec2 step = J.inverse() * Vec2(ex, ey);
    x -= step.x();
    y -= step.y();
    if (!std::isfinite(x) || !std::isfinite(y)) return false;
    if (step.norm() < 1e-15 * (1 + std::hypot(x, y))) break;
  }
  double fx_, fy_;
  Distort(q, x, y, &fx_, &fy_);
  if (!(std::hypot(fx_ - xd, fy_ - yd) < 1e-10 * (1 + std::hypot(xd, yd)))) return false;
  *xy = Vec2(x, y);
  return true;
}

PlanarPose SolvePlanarPnP(const Intrinsics& intrinsics, const Points3& model,
                          const Points2& image) {
  PlanarPose r;
  auto fail = [&](Termination t, const std::string& m) {
    r.termination = t;
    r.message = m;
    return r;
  };
  if (model.size() != image.size())
    return fail(Termination::kInvalidInput, std::to_string(image.size()) + " image points for " +
                                                std::to_string(model.size()) + " model points");
  if (!AllFinite(model) || !AllFinite(image))
    return fail(Termination::kInvalidInput, "non-finite point");
  bool intr_ok = true;
  for (double v : intrinsics.p) intr_ok = intr_ok && std::isfinite(v);
  if (!intr_ok || !(intrinsics.fx() > 0 && intrinsics.fy() > 0))
    return fail(Termination::kInvalidInput, "intrinsics not finite or focal length not positive");
  if (model.size() < 4)
    return fail(Termination::kDegenerate,
                std::to_string(model.size()) + " points (a planar pose needs at least 4)");
  std::string why;
  if (!ModelIsPlanar(model, &why)) return fail(Termination::kInvalidInput, why);
  Points2 xy(image.size());
  for (std::size_t i = 0; i < image.size(); ++i) {
    if (!UndistortToNormalised(intrinsics, image[i], &xy[i]))
      return fail(Termination::kDegenerate,
                  "image point " + std::to_string(i) + " cannot be undistorted");
  }
  Eigen::Matrix3d H;
  if (!Homography(ModelXY(model), xy, &H))
    return fail(Termination::kDegenerate, "no homography (points collinear)");
  Isometry3 T;
  if (!PoseFromHomography(H, &T)) return fail(Termination::kDegenerate, "singular homography");
  double pose[6];
  PoseToParams(T, pose);
  double intr[kIntrinsicsSize];
  std::copy(intrinsics.p.begin(), intrinsics.p.end(), intr);
  ceres::Problem problem;
  for (std::size_t i = 0; i < model.size(); ++i) {
    problem.AddResidualBlock(ReprojectionCost::Create(model[i], image[i]), nullptr, intr, pose);
  }
  problem.SetParameterBlockConstant(intr);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 100;
  so.function_tolerance = 1e-15;
  so.parameter_tolerance = 1e-15;
  so.gradient_tolerance = 1e-16;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (!summary.IsSolutionUsable()) return fail(Termination::kFailed, summary.message);
  r.T_camera_target = ParamsToPose(pose);
  r.rms_px = ReprojectionRms(intrinsics, r.T_camera_target, model, image);
  r.termination = FromCeres(summary);
  if (!std::isfinite(r.rms_px) || !r.T_camera_target.matrix().allFinite())
    return fail(Termination::kFailed, "non-finite pose");
  return r;
}

CameraCalibration CalibrateCamera(const CameraProblem& p, DistortionModel model,
                                  const CameraOptions& options) {
  CameraCalibration out;
  Stopwatch watch;
  std::string why;
  if (!options.IsValid(&why)) {
    out.termination = Termination::kInvalidInput;
    out.message = why;
    return out;
  }
  if (!CheckProblem(p, model, &out)) return out;
  Intrinsics intr;
  std::vector<Isometry3> poses;
  if (!ClosedForm(p, model, &intr, &poses, &out)) {
    out.seconds = watch.Seconds();
    return out;
  }
  const std::size_t nv = p.views.size();
  out.termination = Termination::kFeasible;  // the closed form alone
  out.iterations = 0;
  if (options.refine) {
    double q[kIntrinsicsSize];
    std::copy(intr.p.begin(), intr.p.end(), q);
    std::vector<double> pose(6 * nv);
    for (std::size_t v = 0; v < nv; ++v) PoseToParams(poses[v], &pose[6 * v]);
    ceres::Problem problem;
    for (std::size_t v = 0; v < nv; ++v) {
      for (std::size_t i = 0; i < p.model.size(); ++i) {
        problem.AddResidualBlock(ReprojectionCost::Create(p.model[i], p.views[v][i]), nullptr, q,
                                 &pose[6 * v]);
      }
    }
    problem.SetManifold(q, new ceres::SubsetManifold(kIntrinsicsSize, FixedIndices(model)));
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_SCHUR;
    so.max_num_iterations = options.max_iterations;
    so.function_tolerance = options.tolerance;
    so.parameter_tolerance = options.tolerance;
    so.gradient_tolerance = 1e-20;
    so.logging_type = ceres::SILENT;
    so.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    if (!summary.IsSolutionUsable()) {
      out.termination = Termination::kFailed;
      out.message = "LM: " + summary.message;
      out.seconds = watch.Seconds();
      return out;
    }
    out.termination = FromCeres(summary);
    out.iterations = static_cast<int>(summary.iterations.size()) - 1;
    std::copy(q, q + kIntrinsicsSize, intr.p.begin());
    for (std::size_t v = 0; v < nv; ++v) poses[v] = ParamsToPose(&pose[6 * v]);
    if (options.covariance) {
      int free_intr = 0;
      for (int k = 0; k < kIntrinsicsSize; ++k) free_intr += IsFree(model, k) ? 1 : 0;
      const double m = 2.0 * static_cast<double>(nv * p.model.size());
      const double dof = m - free_intr - 6.0 * static_cast<double>(nv);
      double sigma2 = options.pixel_sigma * options.pixel_sigma;
      if (!(options.pixel_sigma > 0)) sigma2 = dof > 0 ? 2 * summary.final_cost / dof : 0;
      ceres::Covariance::Options co;
      co.algorithm_type = ceres::SPARSE_QR;
      co.null_space_rank = 0;  // rank deficient: Compute fails (no silent pseudo-inverse)
      co.min_reciprocal_condition_number = 1e-14;
      co.num_threads = 1;
      ceres::Covariance cov(co);
      std::vector<std::pair<const double*, const double*>> blocks = {{q, q}};
      double c[kIntrinsicsSize * kIntrinsicsSize];
      if (cov.Compute(blocks, &problem) && cov.GetCovarianceBlock(q, q, c)) {
        for (int a = 0; a < kIntrinsicsSize; ++a) {
          for (int b = 0; b < kIntrinsicsSize; ++b) {
            out.covariance(a, b) = c[a * kIntrinsicsSize + b] * sigma2;
          }
        }
        out.has_covariance = out.covariance.allFinite();
        for (int k = 0; k < kIntrinsicsSize; ++k) {
          out.stddev[k] = std::sqrt(std::max(0.0, out.covariance(k, k)));
        }
      } else {
        out.message = "covariance: the Jacobian is rank deficient";
      }
    }
  }
  out.intrinsics = intr;
  out.T_camera_target = poses;
  double ss = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    const double e = ReprojectionRms(intr, poses[v], p.model, p.views[v]);
    out.view_rms_px.push_back(e);
    ss += e * e;
  }
  out.rms_px = std::sqrt(ss / static_cast<double>(nv));
  bool finite = std::isfinite(out.rms_px);
  for (double v : intr.p) finite = finite && std::isfinite(v);
  if (!finite) {
    out.termination = Termination::kFailed;
    out.message = "non-finite result";
  }
  out.seconds = watch.Seconds();
  return out;
}

}  // namespace castbench::calibration
