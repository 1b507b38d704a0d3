#include "algorithms/inspect/inspect.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <memory>

#include "algorithms/calibration/chain.h"
#include "algorithms/core/timer.h"
#include "algorithms/cylinder/fitter.h"
#include "algorithms/cylinder/least_squares.h"
#include "algorithms/filter/filter.h"
#include "algorithms/tour/instance.h"
#include "algorithms/tour/problem.h"

namespace castbench::inspect {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

Eigen::Matrix3d Skew(const Vec3& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Twist about a -> twist about c: (w, u_a) -> (w, u_a + w x (c - a)).
Matrix6 Shift(const Vec3& a, const Vec3& c) {
  Matrix6 M = Matrix6::Identity();
  M.block<3, 3>(3, 0) = -Skew(c - a);
  return M;
}

bool IsRigid(const Isometry3& T) {
  const Eigen::Matrix3d R = T.linear();
  return T.matrix().allFinite() &&
         (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0 &&
         T.matrix().row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
}

// One hole as one scan saw it, in the base frame.
struct Detection {
  int view = 0;
  Vec3 center, axis;
  double diameter = 0, axis_sd = 0;  // axis_sd in radians
  Eigen::Matrix3d cov;               // recognition, base frame
  holes::HoleKind kind = holes::HoleKind::kUnknown;
  double depth = -1;
};

Detection ToBase(const holes::Hole& h, const Isometry3& T, int view) {
  Detection d;
  d.view = view;
  d.center = T * h.center;
  d.axis = (T.linear() * h.axis).normalized();
  d.diameter = h.diameter;
  d.kind = h.kind;
  d.depth = h.depth;
  Eigen::Matrix3d c = h.center_covariance;
  double sd = h.axis_sd_deg * kDeg;
  if (!(h.axis_sd_deg >= 0) || !c.allFinite() || c.trace() <= 0) {
    // A pipeline without its own bound (pcl_peer): the rim's RMS over its points.
    const double n = static_cast<double>(std::max<std::size_t>(h.rim.size(), 3));
    const double s2 = std::max(h.rms * h.rms, 1e-6);
    c = (2 * s2 / n) * (Eigen::Matrix3d::Identity() - h.axis * h.axis.transpose()) +
        (s2 / n) * h.axis * h.axis.transpose();
    sd = 1 * kDeg;
  }
  d.cov = T.linear() * c * T.linear().transpose();
  d.axis_sd = std::max(sd, 1e-6);
  return d;
}

double AngleDeg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(std::abs(a.dot(b)), 0.0, 1.0)) / kDeg;
}

// A hole's recognition covariance in its scan's frame (the pipeline's own, or from the rim's
// RMS for a pipeline without one), never singular.
Eigen::Matrix3d RecognitionCovariance(const holes::Hole& h) {
  Detection d = ToBase(h, Isometry3::Identity(), 0);
  return d.cov + 1e-8 * Eigen::Matrix3d::Identity();
}

// Each detection joins the nearest hole so far that has none from its view, whose centre is
// within half the smaller diameter, axis within `angle_deg` and diameter within 25 %.
std::vector<std::vector<int>> Associate(const std::vector<Detection>& det, double angle_deg) {
  struct Cluster {
    std::vector<int> members;
    Vec3 center = Vec3::Zero();
    double diameter = 0;
    Vec3 axis = Vec3::UnitZ();
  };
  std::vector<Cluster> clusters;
  for (int k = 0; k < static_cast<int>(det.size()); ++k) {
    const Detection& d = det[static_cast<std::size_t>(k)];
    int best = -1;
    double best_dist = 0;
    for (int c = 0; c < static_cast<int>(clusters.size()); ++c) {
      const Cluster& cl = clusters[static_cast<std::size_t>(c)];
      bool same_view = false;
      for (int m : cl.members)
        same_view = same_view || det[static_cast<std::size_t>(m)].view == d.view;
      if (same_view) continue;
      const double dist = (cl.center - d.center).norm();
      if (dist >= 0.5 * std::min(cl.diameter, d.diameter)) continue;
      if (AngleDeg(cl.axis, d.axis) > angle_deg) continue;
      if (std::abs(cl.diameter - d.diameter) > 0.25 * std::max(cl.diameter, d.diameter)) continue;
      if (best < 0 || dist < best_dist) {
        best = c;
        best_dist = dist;
      }
    }
    if (best < 0) {
      clusters.push_back(Cluster{{k}, d.center, d.diameter, d.axis});
      continue;
    }
    Cluster& cl = clusters[static_cast<std::size_t>(best)];
    cl.members.push_back(k);
    const double m = static_cast<double>(cl.members.size());
    cl.center += (d.center - cl.center) / m;
    cl.diameter += (d.diameter - cl.diameter) / m;
    cl.axis = (cl.axis + (cl.axis.dot(d.axis) < 0 ? -d.axis : d.axis) / m).normalized();
  }
  std::vector<std::vector<int>> out;
  for (auto& c : clusters) out.push_back(std::move(c.members));
  return out;
}

}  // namespace

bool Options::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(std::isfinite(robot_sigma_mm) && robot_sigma_mm >= 0 && std::isfinite(robot_sigma_deg) &&
        robot_sigma_deg >= 0))
    return fail("robot sigmas must be finite and non-negative");
  if (!(robot_correlation >= 0 && robot_correlation <= 1))
    return fail("robot_correlation must be in [0, 1]");
  if (!std::isfinite(standoff)) return fail("standoff must be finite");
  if (!std::isfinite(registration_voxel)) return fail("registration_voxel must be finite");
  if (start && !start->allFinite()) return fail("start must be finite");
  if (!(merge_angle_deg > 0 && merge_angle_deg < 90))
    return fail("merge_angle_deg must be in (0, 90)");
  std::string w;
  if (!holes.IsValid(&w)) return fail("holes: " + w);
  if (!segment_options.IsValid(&w)) return fail("segment: " + w);
  if (!tour_options.IsValid(&w)) return fail("tour: " + w);
  return true;
}

PlacementRule RuleOf(const std::string& method) {
  const registration::Registrar& r = registration::Registrars().Get(method);
  if (!r.RegistersData()) return PlacementRule::kPerView;
  return r.WeighsPriors() ? PlacementRule::kPriorAverage : PlacementRule::kReference;
}

Vector6 TwistAbout(const Isometry3& T_error, const Vec3& c) {
  const Eigen::AngleAxisd aa(T_error.linear());
  Vector6 g;
  g.head<3>() = aa.angle() * aa.axis();
  g.tail<3>() = T_error * c - c;
  return g;
}

void PriorSigmas(const Options& options, const Calibration& calibration, double* sigma_mm,
                 double* sigma_deg) {
  const double lever = calibration.T_flange_camera.translation().norm();
  const double rot = options.robot_sigma_deg * kDeg;
  *sigma_mm =
      std::sqrt(options.robot_sigma_mm * options.robot_sigma_mm + (rot * lever) * (rot * lever));
  *sigma_deg = options.robot_sigma_deg;
  if (!(*sigma_mm > 0)) *sigma_mm = 1e-6;
  if (!(*sigma_deg > 0)) *sigma_deg = 1e-7;
}

Vec3 Displace(const Vector6& g, const Vec3& c, const Vec3& x) {
  return g.head<3>().cross(x - c) + g.tail<3>();
}

std::vector<Matrix6> PlacementWeights(const std::vector<Isometry3>& T_base_camera, const Vec3& c,
                                      double sigma_mm, double sigma_deg, PlacementRule rule,
                                      int reference, const std::vector<int>& seen) {
  const std::size_t n = T_base_camera.size();
  std::vector<Matrix6> A(n, Matrix6::Zero());
  if (n == 0) return A;
  if (rule == PlacementRule::kReference) {
    A[static_cast<std::size_t>(std::clamp(reference, 0, static_cast<int>(n) - 1))] =
        Matrix6::Identity();
    return A;
  }
  if (rule == PlacementRule::kPerView) {
    for (int v : seen) A[static_cast<std::size_t>(v)] = Matrix6::Identity() / seen.size();
    return A;
  }
  // The weighted mean: g = (sum W_i)^-1 sum W_i e_i, each prior's information W about its
  // camera centre moved to c.
  const double sr = std::max(sigma_deg * kDeg, 1e-12), st = std::max(sigma_mm, 1e-12);
  Matrix6 W = Matrix6::Zero();
  W.diagonal() << 1 / (sr * sr), 1 / (sr * sr), 1 / (sr * sr), 1 / (st * st), 1 / (st * st),
      1 / (st * st);
  std::vector<Matrix6> Wc(n);
  Matrix6 sum = Matrix6::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Matrix6 Minv = Shift(c, T_base_camera[i].translation());  // about c -> about camera
    Wc[i] = Minv.transpose() * W * Minv;
    sum += Wc[i];
  }
  const Matrix6 inv = sum.inverse();
  for (std::size_t i = 0; i < n; ++i) A[i] = inv * Wc[i];
  return A;
}

Eigen::Matrix3d ClosestWithZ(const Eigen::Matrix3d& R_prev, const Vec3& z) {
  const Vec3 z0 = R_prev.col(2);
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(z0, z.normalized());
  Eigen::Matrix3d R = q.toRotationMatrix() * R_prev;
  // Re-orthonormalise (FromTwoVectors is exact to rounding).
  const Eigen::Quaterniond qr(R);
  return qr.normalized().toRotationMatrix();
}

// The scan's finite points: the scan's own vector when all are (no copy), else a copy in
// `storage` without the others.
const Points3& FinitePoints(const Points3& points, Points3* storage) {
  if (std::all_of(points.begin(), points.end(), [](const Vec3& p) { return p.allFinite(); }))
    return points;
  storage->clear();
  storage->reserve(points.size());
  for (const auto& p : points)
    if (p.allFinite()) storage->push_back(p);
  return *storage;
}

Points3 RegistrationPoints(const Points3& points, const Options& options) {
  if (options.registration_voxel < 0) return points;
  filter::Options fo;
  fo.voxel = options.registration_voxel;
  fo.threads = options.threads;
  const filter::Result fr = filter::Filters().Get("voxel_grid").Apply(points, fo);
  if (!IsUsable(fr.summary.termination) || fr.summary.kept < 100) return points;
  Points3 kept;
  kept.reserve(fr.summary.kept);
  for (std::size_t k = 0; k < points.size(); ++k)
    if (fr.keep[k]) kept.push_back(points[k]);
  return kept;
}

ViewRadius RadiusFromViews(const cylinder::Cylinder& splice_fit,
                           const std::vector<Points3>& by_view) {
  ViewRadius out;
  double info = 0, info_r = 0;
  for (const Points3& pts : by_view) {
    if (pts.size() < kMinViewRadiusPoints) continue;
    cylinder::Cylinder cv = splice_fit;
    cylinder::Options co;
    co.max_iterations = 50;
    const cylinder::RefineReport rep = cylinder::RefineLeastSquares(pts, nullptr, co, &cv);
    if (!IsUsable(rep.termination) || !(cv.radius > 0) ||
        cylinder::AxisAngle(cv.axis, splice_fit.axis) > 2 * kDeg ||
        std::abs(cv.radius - splice_fit.radius) > std::max(0.5, 0.05 * splice_fit.radius))
      continue;
    const cylinder::FitBound fb = cylinder::Bound(cv, pts, cylinder::Rms(cv, pts));
    if (!(fb.radius_sd_mm > 0)) continue;
    const double w = 1 / (fb.radius_sd_mm * fb.radius_sd_mm);
    info += w;
    info_r += w * cv.radius;
    ++out.views;
  }
  if (out.views > 0) {
    out.radius = info_r / info;
    out.sd = 1 / std::sqrt(info);
  }
  return out;
}

std::vector<std::vector<holes::Hole>> DetectPerScan(const std::vector<Scan>& scans,
                                                    const Options& options) {
  const holes::Pipeline& pipeline = holes::Pipelines().Get(options.holes_pipeline);
  std::vector<std::vector<holes::Hole>> out(scans.size());
  for (std::size_t i = 0; i < scans.size(); ++i) {
    Points3 storage;
    const Points3& pts = FinitePoints(scans[i].points, &storage);
    if (pts.empty()) continue;
    holes::Options ho = options.holes;
    ho.viewpoint = Vec3::Zero();
    ho.threads = options.threads;
    holes::Result hr = pipeline.Detect(pts, ho);
    if (IsUsable(hr.summary.termination)) out[i] = std::move(hr.holes);
  }
  return out;
}

Result Inspect(const std::vector<Scan>& scans, const Calibration& calibration,
               const Options& options, const std::vector<std::vector<holes::Hole>>* detections) {
  Stopwatch watch;
  Result r;
  auto fail = [&](Termination t, const std::string& m) {
    r.summary.termination = t;
    r.summary.message = m;
    r.summary.seconds = watch.Seconds();
    return r;
  };
  std::string why;
  if (!options.IsValid(&why)) return fail(Termination::kInvalidInput, why);
  if (scans.empty()) return fail(Termination::kInvalidInput, "no scans");
  if (!IsRigid(calibration.T_flange_camera))
    return fail(Termination::kInvalidInput, "T_flange_camera is not a rigid transform");
  if (calibration.t_flange_tcp && !calibration.t_flange_tcp->allFinite())
    return fail(Termination::kInvalidInput, "t_flange_tcp is not finite");
  for (const auto& s : scans) {
    if (!IsRigid(s.T_base_flange))
      return fail(Termination::kInvalidInput, s.name + ": T_base_flange is not a rigid transform");
  }
  const registration::Registrar& registrar = registration::Registrars().Get(options.registration);
  holes::Pipelines().Get(options.holes_pipeline);  // unknown names throw before any work
  const tour::Solver& solver = tour::Solvers().Get(options.tour);
  if (!options.cylinders.empty()) segment::Segmenters().Get(options.cylinders);
  const Vec3 tcp = calibration.t_flange_tcp.value_or(Vec3::Zero());
  const std::size_t n = scans.size();

  // 1. Holes in every scan, in its camera's coordinates.
  const Stopwatch holes_watch;
  if (detections && detections->size() != n)
    return fail(Termination::kInvalidInput, "detections: one list per scan expected");
  const std::vector<std::vector<holes::Hole>> found =
      detections ? std::vector<std::vector<holes::Hole>>() : DetectPerScan(scans, options);
  const auto& per_scan = detections ? *detections : found;
  r.summary.seconds_holes = holes_watch.Seconds();

  // 2. The priors; the holes associated across the views at the priors' placement (the
  // robot's error is a fraction of a millimetre, the merge distance half a diameter).
  std::vector<registration::View> views(n);
  const double rot = options.robot_sigma_deg * kDeg;
  registration::Options ro = options.registration_options;
  PriorSigmas(options, calibration, &ro.prior_sigma_mm, &ro.prior_sigma_deg);
  ro.threads = options.threads;
  std::vector<Detection> det;
  std::vector<std::pair<int, int>> source;  // (scan, hole) of each detection
  for (std::size_t i = 0; i < n; ++i) {
    Points3 storage;
    const Points3& finite = FinitePoints(scans[i].points, &storage);
    if (finite.empty())
      return fail(Termination::kInvalidInput, scans[i].name + ": no finite points");
    views[i].points = RegistrationPoints(finite, options);
    views[i].T_base_camera_prior =
        calibration::BaseFromCamera(scans[i].T_base_flange, calibration.T_flange_camera);
    for (std::size_t k = 0; k < per_scan[i].size(); ++k) {
      det.push_back(ToBase(per_scan[i][k], views[i].T_base_camera_prior, static_cast<int>(i)));
      source.emplace_back(static_cast<int>(i), static_cast<int>(k));
    }
  }
  r.summary.detections = det.size();
  const std::vector<std::vector<int>> clusters = Associate(det, options.merge_angle_deg);

  // 3. Registration, with every hole that two views saw as a landmark (joint_ceres uses them:
  // they fix what a plate's surface leaves free, its in-plane pose).
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (clusters[c].size() < 2) continue;
    for (int m : clusters[c]) {
      const auto [i, k] = source[static_cast<std::size_t>(m)];
      const holes::Hole& h = per_scan[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
      registration::Landmark l;
      l.id = static_cast<int>(c);
      l.point = h.center;
      l.covariance = RecognitionCovariance(h);
      views[static_cast<std::size_t>(i)].landmarks.push_back(l);
    }
  }
  const Stopwatch reg_watch;
  const registration::Result reg = registrar.Register(views, ro);
  r.summary.seconds_registration = reg_watch.Seconds();
  r.summary.registration_termination = std::string(ToString(reg.summary.termination));
  std::vector<Isometry3> T(n);
  const bool reg_ok = IsUsable(reg.summary.termination) && reg.T_base_camera.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    T[i] = reg_ok ? reg.T_base_camera[i] : views[i].T_base_camera_prior;
    RegisteredScan rs;
    rs.T_base_camera = T[i];
    rs.T_base_camera_prior = views[i].T_base_camera_prior;
    if (reg_ok && i < reg.summary.views.size()) {
      rs.rms = reg.summary.views[i].rms;
      rs.iterations = reg.summary.views[i].iterations;
    }
    rs.holes = per_scan[i].size();
    r.registration.push_back(rs);
  }
  // A failed registration keeps the priors and says so; one scan needs none.
  const PlacementRule rule =
      reg_ok && n > 1 ? RuleOf(options.registration) : PlacementRule::kPerView;
  r.placement = rule;
  if (!reg_ok) {
    r.summary.message = "registration " + options.registration + " " +
                        r.summary.registration_termination + " (" + reg.summary.message +
                        "): the robot's poses are used as they are";
  }
  // The detections at the registered poses.
  for (std::size_t m = 0; m < det.size(); ++m) {
    const auto [i, k] = source[m];
    det[m] = ToBase(per_scan[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)],
                    T[static_cast<std::size_t>(i)], i);
  }
  struct Cluster {
    std::vector<int> members;
    Vec3 axis = Vec3::UnitZ();
  };
  std::vector<Cluster> fused;
  for (const auto& members : clusters) {
    Cluster cl;
    cl.members = members;
    cl.axis = det[static_cast<std::size_t>(members[0])].axis;
    fused.push_back(cl);
  }

  // 4. One feature per cluster, with its uncertainty.
  const Matrix6 D = [&] {
    Matrix6 m = Matrix6::Zero();
    m.diagonal() << rot * rot, rot * rot, rot * rot,
        options.robot_sigma_mm * options.robot_sigma_mm,
        options.robot_sigma_mm * options.robot_sigma_mm,
        options.robot_sigma_mm * options.robot_sigma_mm;
    return m;
  }();
  const int reference = ro.reference;
  // The placement's error at a point c seen by the views `seen`, from the robot and the
  // hand-eye: the point's 3x3 parts and the variance of a direction `axis` at c (per axis
  // across it, rad^2).
  struct PlacementError {
    Eigen::Matrix3d robot, hand_eye;
    double axis_var = 0;
  };
  auto placement_error = [&](const Vec3& c, const Vec3& axis, const std::vector<int>& seen) {
    // Twists about c (rotation, then translation).
    Matrix6 cov_robot = Matrix6::Zero(), cov_he = Matrix6::Zero();
    const std::vector<Matrix6> A =
        PlacementWeights(T, c, ro.prior_sigma_mm, ro.prior_sigma_deg, rule, reference, seen);
    Matrix6 B = Matrix6::Zero();  // hand-eye twist (flange frame) -> placement twist about c
    std::vector<Matrix6> N(n);
    for (std::size_t i = 0; i < n; ++i) {
      // Flange error about the flange origin -> about c.
      N[i] = Shift(scans[i].T_base_flange.translation(), c);
      // The hand-eye's left perturbation turns the camera about its own origin (R = exp(w)
      // R_hat, t unchanged): in the base frame about the camera's position, rotated by the
      // flange's orientation.
      const Matrix6 Nh =
          Shift(scans[i].T_base_flange * calibration.T_flange_camera.translation(), c);
      Matrix6 Rb = Matrix6::Zero();
      Rb.block<3, 3>(0, 0) = Rb.block<3, 3>(3, 3) = scans[i].T_base_flange.linear();
      B += A[i] * Nh * Rb;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (A[i].isZero()) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (A[j].isZero()) continue;
        const double rho = i == j ? 1.0 : options.robot_correlation;
        if (rho == 0) continue;
        cov_robot += rho * A[i] * N[i] * D * N[j].transpose() * A[j].transpose();
      }
    }
    if (calibration.covariance) cov_he = B * *calibration.covariance * B.transpose();
    PlacementError e;
    e.robot = cov_robot.block<3, 3>(3, 3);
    e.hand_eye = cov_he.block<3, 3>(3, 3);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - axis * axis.transpose();
    e.axis_var = (P * (cov_robot + cov_he).block<3, 3>(0, 0) * P).trace() / 2;
    return e;
  };
  for (const Cluster& cl : fused) {
    HoleFeature f;
    Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
    Vec3 info_x = Vec3::Zero();
    double axis_info = 0;
    Vec3 axis_sum = Vec3::Zero();
    double dia = 0;
    int votes_through = 0, votes_blind = 0;
    double depth_sum = 0;
    int depth_n = 0;
    // The axis sign by the information-weighted majority.
    double sign_vote = 0;
    for (int m : cl.members) {
      const Detection& d = det[static_cast<std::size_t>(m)];
      sign_vote += (d.axis.dot(cl.axis) >= 0 ? 1 : -1) / (d.axis_sd * d.axis_sd);
    }
    const Vec3 ref_axis = sign_vote >= 0 ? cl.axis : Vec3(-cl.axis);
    for (int m : cl.members) {
      const Detection& d = det[static_cast<std::size_t>(m)];
      const Eigen::Matrix3d Ci = (d.cov + 1e-8 * Eigen::Matrix3d::Identity()).inverse();
      info += Ci;
      info_x += Ci * d.center;
      const double wa = 1 / (d.axis_sd * d.axis_sd);
      axis_info += wa;
      axis_sum += wa * (d.axis.dot(ref_axis) < 0 ? -d.axis : d.axis);
      dia += d.diameter;
      votes_through += d.kind == holes::HoleKind::kThrough;
      votes_blind += d.kind == holes::HoleKind::kBlind;
      if (d.depth >= 0) {
        depth_sum += d.depth;
        ++depth_n;
      }
      f.views.push_back(d.view);
      f.view_centers.push_back(d.center);
    }
    f.covariance_recognition = info.inverse();
    f.center = f.covariance_recognition * info_x;
    f.axis = axis_sum.normalized();
    f.diameter = dia / static_cast<double>(cl.members.size());
    f.kind = votes_through > votes_blind   ? holes::HoleKind::kThrough
             : votes_blind > votes_through ? holes::HoleKind::kBlind
                                           : holes::HoleKind::kUnknown;
    f.depth = depth_n > 0 && f.kind == holes::HoleKind::kBlind ? depth_sum / depth_n : -1;
    // The placement's error at the centre, from the robot and the hand-eye.
    const PlacementError pe = placement_error(f.center, f.axis, f.views);
    f.covariance_robot = pe.robot;
    f.covariance_hand_eye = pe.hand_eye;
    f.covariance = f.covariance_recognition + f.covariance_robot + f.covariance_hand_eye;
    f.axis_sd_deg = std::sqrt(1 / axis_info + pe.axis_var) / kDeg;
    r.holes.push_back(std::move(f));
  }

  // 5. Cylinders on the splice (of the registration's voxel samples).
  if (!options.cylinders.empty()) {
    const Stopwatch cyl_watch;
    Points3 splice;
    std::size_t total = 0;
    for (const auto& v : views) total += v.points.size();
    splice.reserve(total);
    std::vector<std::size_t> first(n + 1,
                                   0);  // the splice's points of view i: [first[i], first[i+1])
    for (std::size_t i = 0; i < n; ++i) {
      first[i] = splice.size();
      for (const auto& p : views[i].points) splice.push_back(T[i] * p);
    }
    first[n] = splice.size();
    segment::Options so = options.segment_options;
    so.threads = options.threads;
    const segment::Result sr =
        segment::Segmenters().Get(options.cylinders).Segment(splice, nullptr, so);
    if (IsUsable(sr.summary.termination)) {
      for (const auto& region : sr.regions) {
        if (region.type != segment::PrimitiveType::kCylinder) continue;
        CylinderFeature c;
        c.point = region.cylinder.point;
        c.axis = region.cylinder.axis;
        c.radius = region.cylinder.radius;
        c.inner = region.inner;
        c.arc_deg = region.arc_deg;
        c.rms = region.rms;
        c.points = region.indices.size();
        Points3 held;
        held.reserve(region.indices.size());
        std::vector<Points3> by_view(n);
        for (const auto k : region.indices) {
          const auto idx = static_cast<std::size_t>(k);
          held.push_back(splice[idx]);
          const auto v = std::upper_bound(first.begin(), first.end(), idx) - first.begin() - 1;
          by_view[static_cast<std::size_t>(v)].push_back(splice[idx]);
        }
        for (std::size_t i = 0; i < n; ++i)
          if (!by_view[i].empty()) c.views.push_back(static_cast<int>(i));
        const cylinder::FitBound fb = cylinder::Bound(region.cylinder, held, region.rms);
        c.point = fb.point;
        c.covariance_recognition = fb.PointCovariance();
        c.radius_sd = fb.radius_sd_mm;
        const ViewRadius vr = RadiusFromViews(region.cylinder, by_view);
        if (vr.views > 0) {
          c.radius = vr.radius;
          c.radius_sd = vr.sd;
        }
        const PlacementError pe = placement_error(c.point, c.axis, c.views);
        c.covariance_robot = pe.robot;
        c.covariance_hand_eye = pe.hand_eye;
        c.covariance = c.covariance_recognition + c.covariance_robot + c.covariance_hand_eye;
        const double fit_rad = fb.axis_sd_deg * kDeg;                           // both axes
        c.axis_sd_deg = std::sqrt(fit_rad * fit_rad / 2 + pe.axis_var) / kDeg;  // per axis
        r.cylinders.push_back(c);
      }
    }
    r.summary.seconds_cylinders = cyl_watch.Seconds();
  }

  // 6. The plan: the tool points from the start, then one flange pose per hole.
  const Stopwatch plan_watch;
  Plan& plan = r.plan;
  plan.start = options.start.value_or(calibration::ToolPoint(scans[0].T_base_flange, tcp));
  if (!r.holes.empty()) {
    Points3 nodes;
    for (const auto& f : r.holes) nodes.push_back(f.center + options.standoff * f.axis);
    nodes.push_back(plan.start);
    tour::Problem problem;
    problem.instance = std::make_shared<tour::Instance>(
        tour::Instance::FromPoints(nodes, tour::Metric::kEuclidean, "inspect"));
    problem.closed = false;
    problem.start = static_cast<int>(r.holes.size());
    if (problem.size() >= 2) {
      const tour::Result tr = solver.Solve(problem, options.tour_options);
      if (!IsUsable(tr.summary.termination)) {
        return fail(tr.summary.termination, "plan: " + options.tour + ": " + tr.summary.message);
      }
      plan.method = tr.summary.method;
      plan.length = tr.length;
      plan.optimal = tr.summary.optimal;
      plan.lower_bound = tr.summary.lower_bound;
      Eigen::Matrix3d R_prev = scans[0].T_base_flange.linear();
      for (int v : tr.order) {
        if (v == problem.start) continue;
        plan.order.push_back(v);
        PlannedPose pp;
        pp.feature = v;
        pp.tool_point = nodes[static_cast<std::size_t>(v)];
        const Eigen::Matrix3d R = ClosestWithZ(R_prev, -r.holes[static_cast<std::size_t>(v)].axis);
        pp.T_base_flange = calibration::FlangeForToolPoint(pp.tool_point, R, tcp);
        plan.poses.push_back(pp);
        R_prev = R;
      }
    }
  }
  r.summary.seconds_plan = plan_watch.Seconds();
  r.summary.termination = Termination::kFeasible;
  if (r.holes.empty() && r.summary.message.empty()) r.summary.message = "no hole found in any scan";
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::inspect
