#include "generators/calibration_session.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "algorithms/core/rng.h"

namespace castbench::generators {

namespace {

using Json = nlohmann::ordered_json;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

Json TransformJson(const Isometry3& T) {
  Json a = Json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) a.push_back(T.matrix()(r, c));
  }
  return a;
}

// The centre of the image of the circle (centre m, radius rho, target plane) in normalised
// coordinates: the conic C' = H^-T C H^-1 with H = [r1 r2 t].
Vec2 EllipseCentre(const Isometry3& T_camera_target, const Vec3& m, double rho) {
  Eigen::Matrix3d H;
  H.col(0) = T_camera_target.linear().col(0);
  H.col(1) = T_camera_target.linear().col(1);
  H.col(2) = T_camera_target.translation();
  Eigen::Matrix3d C;
  C << 1, 0, -m.x(), 0, 1, -m.y(), -m.x(), -m.y(), m.x() * m.x() + m.y() * m.y() - rho * rho;
  const Eigen::Matrix3d Hi = H.inverse();
  const Eigen::Matrix3d Ci = Hi.transpose() * C * Hi;
  return Ci.topLeftCorner<2, 2>().ldlt().solve(-Ci.topRightCorner<2, 1>());
}

}  // namespace

calibration::Intrinsics CalibrationSessionSpec::DefaultIntrinsics(
    calibration::DistortionModel model) {
  using calibration::DistortionModel;
  using namespace calibration;  // the parameter indices
  calibration::Intrinsics in;
  in.model = model;
  in.p.fill(0);
  in.p[kFx] = 1500.0;
  in.p[kFy] = 1498.5;
  in.p[kCx] = 643.2;
  in.p[kCy] = 508.7;
  in.p[kK1] = -0.12;
  in.p[kK2] = 0.09;
  if (model == DistortionModel::kBrown) {
    in.p[kP1] = 4e-4;
    in.p[kP2] = -3e-4;
    in.p[kK3] = -0.02;
  } else {
    in.p[kSkew] = 0.35;
  }
  return in;
}

void CalibrationSessionSpec::Validate() const {
  auto bad = [](const std::string& m) { throw std::invalid_argument(m); };
  if (views < 3 || views > 1000) bad("views must be in [3, 1000]");
  if (cols < 2 || rows < 2 || cols * rows < 4) bad("cols and rows must be >= 2 (>= 4 points)");
  if (!(pitch > 0)) bad("pitch must be > 0");
  if (target == CalibrationTarget::kCircleGrid && !(circle_diameter > 0 && circle_diameter < pitch))
    bad("circle_diameter must be in (0, pitch)");
  if (width < 8 || height < 8) bad("width and height must be >= 8 pixels");
  if (!(working_distance > 0)) bad("working_distance must be > 0");
  if (!(min_tilt_deg >= 0 && min_tilt_deg <= max_tilt_deg && max_tilt_deg < 80))
    bad("tilts: 0 <= min_tilt <= max_tilt < 80 degrees");
  if (!(max_roll_deg >= 0 && max_roll_deg <= 180)) bad("max_roll must be in [0, 180] degrees");
  for (double v : {pixel_sigma, repeatability_mm, repeatability_deg, accuracy_mm, accuracy_deg,
                   placement, margin_px}) {
    if (!(v >= 0) || !std::isfinite(v)) bad("noise levels, placement and margin must be >= 0");
  }
  for (double v : intrinsics.p) {
    if (!std::isfinite(v)) bad("intrinsics must be finite");
  }
  if (!(intrinsics.fx() > 0 && intrinsics.fy() > 0)) bad("focal lengths must be > 0");
}

CalibrationSessionData GenerateCalibrationSession(const CalibrationSessionSpec& spec,
                                                  std::uint64_t seed) {
  spec.Validate();
  CalibrationSessionData s;
  s.spec = spec;
  s.seed = seed;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) s.model.emplace_back(c * spec.pitch, r * spec.pitch, 0);
  }
  const Vec3 board_centre((spec.cols - 1) * spec.pitch / 2, (spec.rows - 1) * spec.pitch / 2, 0);
  const double board_size = std::max(spec.cols - 1, spec.rows - 1) * spec.pitch;
  // The target on the table in front of the robot, target z up.
  Rng place(DeriveSeed(seed, "calibration-session/placement"));
  s.T_base_target = Isometry3::Identity();
  s.T_base_target.linear() =
      Eigen::AngleAxisd(place.Uniform(-spec.placement, spec.placement) * kDeg, Vec3::UnitZ())
          .toRotationMatrix();
  s.T_base_target.translation() = Vec3(800 + place.Uniform(-spec.placement, spec.placement),
                                       place.Uniform(-spec.placement, spec.placement), 0) -
                                  s.T_base_target.linear() * board_centre;
  const RobotErrorModel robot({spec.accuracy_mm, spec.accuracy_deg, spec.repeatability_mm,
                               spec.repeatability_deg},
                              DeriveSeed(seed, "calibration-session/accuracy"));
  const calibration::Intrinsics& K = spec.intrinsics;
  for (int k = 0; k < spec.views; ++k) {
    Rng rng(DeriveSeed(seed, "calibration-session/view", static_cast<std::uint64_t>(k)));
    bool ok = false;
    for (int attempt = 0; attempt < 200 && !ok; ++attempt) {
      const double az = 2 * kPi * (k + rng.Uniform()) / spec.views;
      const double tilt = rng.Uniform(spec.min_tilt_deg, spec.max_tilt_deg) * kDeg;
      const double dist = spec.working_distance * rng.Uniform(0.85, 1.15);
      const Vec3 aim = board_centre + Vec3(rng.Uniform(-0.1, 0.1) * board_size,
                                           rng.Uniform(-0.1, 0.1) * board_size, 0);
      const Vec3 dir(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
      const double roll = rng.Uniform(-spec.max_roll_deg, spec.max_roll_deg) * kDeg;
      const Vec3 down = Eigen::AngleAxisd(roll, dir) * Vec3(0, 1, 0);
      const Isometry3 T_target_camera = LookAt(aim + dist * dir, aim, down);
      const Isometry3 T_camera_target = T_target_camera.inverse();
      Points2 exact;
      bool inside = true;
      for (const auto& X : s.model) {
        const Vec3 Xc = T_camera_target * X;
        if (!(Xc.z() > 0)) {
          inside = false;
          break;
        }
        Vec2 uv;
        if (spec.target == CalibrationTarget::kCircleGrid) {
          const Vec2 xy = EllipseCentre(T_camera_target, X, spec.circle_diameter / 2);
          uv = calibration::Project(K, Vec3(xy.x(), xy.y(), 1));
        } else {
          uv = calibration::Project(K, Xc);
        }
        if (!(uv.x() >= spec.margin_px && uv.y() >= spec.margin_px &&
              uv.x() <= spec.width - 1 - spec.margin_px &&
              uv.y() <= spec.height - 1 - spec.margin_px)) {
          inside = false;
          break;
        }
        exact.push_back(uv);
      }
      if (!inside) continue;
      ok = true;
      Points2 noisy = exact;
      for (auto& uv : noisy) uv += spec.pixel_sigma * Vec2(rng.Normal(), rng.Normal());
      const Isometry3 T_base_camera = s.T_base_target * T_target_camera;
      const Isometry3 T_true = T_base_camera * spec.T_flange_camera.inverse();
      const Isometry3 T_rep = robot.Reported(T_true, rng);
      s.image.push_back(noisy);
      s.image_exact.push_back(exact);
      s.T_camera_target.push_back(T_camera_target);
      s.T_base_flange_true.push_back(T_true);
      s.T_base_flange.push_back(T_rep);
    }
    if (!ok)
      throw std::invalid_argument(
          "view " + std::to_string(k) +
          ": the target does not fit in the image from any drawn pose (increase "
          "working_distance or the image size, or reduce the tilts)");
  }
  return s;
}

std::string CalibrationTruthJson(const CalibrationSessionData& s) {
  using namespace calibration;
  using calibration::Intrinsics;
  const auto& sp = s.spec;
  Json j;
  j["scene"] = kCalibrationSessionScene;
  j["seed"] = s.seed;
  j["target"] = sp.target == CalibrationTarget::kChessboard ? "chessboard" : "circle_grid";
  j["cols"] = sp.cols;
  j["rows"] = sp.rows;
  j["pitch"] = sp.pitch;
  if (sp.target == CalibrationTarget::kCircleGrid) j["circle_diameter"] = sp.circle_diameter;
  j["image_size"] = {sp.width, sp.height};
  j["pixel_sigma"] = sp.pixel_sigma;
  j["repeatability_mm"] = sp.repeatability_mm;
  j["repeatability_deg"] = sp.repeatability_deg;
  j["accuracy_mm"] = sp.accuracy_mm;
  j["accuracy_deg"] = sp.accuracy_deg;
  const auto& in = sp.intrinsics;
  Json intr;
  intr["model"] = in.model == DistortionModel::kZhang ? "zhang" : "brown";
  const Eigen::Matrix3d Km = in.K();
  intr["K"] = Json::array();
  for (int r = 0; r < 3; ++r) intr["K"].push_back({Km(r, 0), Km(r, 1), Km(r, 2)});
  intr["distortion"] = {in.p[kK1], in.p[kK2], in.p[kP1], in.p[kP2], in.p[kK3]};
  intr["parameters"] = Json::array();
  for (double v : in.p) intr["parameters"].push_back(v);
  intr["layout"] = "fx fy skew cx cy k1 k2 p1 p2 k3";
  j["intrinsics"] = intr;
  j["T_flange_camera"] = TransformJson(sp.T_flange_camera);
  j["T_base_target"] = TransformJson(s.T_base_target);
  Json views = Json::array();
  for (std::size_t k = 0; k < s.T_base_flange.size(); ++k) {
    views.push_back({{"T_base_flange_true", TransformJson(s.T_base_flange_true[k])},
                     {"T_base_flange_reported", TransformJson(s.T_base_flange[k])},
                     {"T_camera_target", TransformJson(s.T_camera_target[k])}});
  }
  j["views"] = views;
  return j.dump(1) + "\n";
}

const SceneInfo& CalibrationSessionScene() {
  static const SceneInfo info{
      kCalibrationSessionScene,
      "a chessboard (or circle grid) on the table, eye-in-hand camera, N robot poses: "
      "session.json + truth.json",
      {
          {"views", 15, 3, 1000, true, "number of robot poses"},
          {"cols", 11, 2, 100, true, "target points per row"},
          {"rows", 8, 2, 100, true, "target points per column"},
          {"pitch", 20, 0.1, 1000, false, "distance between neighbouring points, mm"},
          {"circles", 0, 0, 1, true, "1: a circle grid (ellipse centres), 0: chessboard corners"},
          {"circle_diameter", 10, 0.01, 1000, false, "circle diameter (circle grid), mm"},
          {"zhang_model", 0, 0, 1, true,
           "1: Zhang's distortion (skew, k1 k2), 0: Brown's (k1 k2 p1 p2 k3)"},
          {"width", 1280, 8, 8192, true, "image width, pixels"},
          {"height", 1024, 8, 8192, true, "image height, pixels"},
          {"working_distance", 500, 50, 5000, false, "camera-to-target distance, mm"},
          {"min_tilt", 10, 0, 79, false, "smallest view tilt from the table normal, degrees"},
          {"max_tilt", 40, 0, 79, false, "largest view tilt from the table normal, degrees"},
          {"max_roll", 30, 0, 180, false, "largest roll about the optical axis, degrees"},
          {"pixel_sigma", 0.2, 0, 10, false, "image noise per coordinate, pixels"},
          {"repeatability_mm", 0.06, 0, 10, false, "flange repeatability, per-axis sigma, mm"},
          {"repeatability_deg", 0.005, 0, 10, false, "flange repeatability, per-axis, degrees"},
          {"accuracy_mm", 0.3, 0, 10, false, "absolute accuracy error, per-axis RMS, mm"},
          {"accuracy_deg", 0.03, 0, 10, false, "absolute accuracy error, per-axis RMS, degrees"},
      }};
  return info;
}

CalibrationSessionSpec CalibrationSpecFromParams(const SceneParams& p) {
  auto get = [&](const std::string& k) {
    auto it = p.find(k);
    if (it == p.end()) throw std::invalid_argument("missing scene parameter '" + k + "'");
    return it->second;
  };
  CalibrationSessionSpec s;
  s.views = static_cast<int>(get("views"));
  s.cols = static_cast<int>(get("cols"));
  s.rows = static_cast<int>(get("rows"));
  s.pitch = get("pitch");
  s.target = get("circles") > 0.5 ? CalibrationTarget::kCircleGrid : CalibrationTarget::kChessboard;
  s.circle_diameter = get("circle_diameter");
  s.intrinsics = CalibrationSessionSpec::DefaultIntrinsics(
      get("zhang_model") > 0.5 ? calibration::DistortionModel::kZhang
                               : calibration::DistortionModel::kBrown);
  s.width = static_cast<int>(get("width"));
  s.height = static_cast<int>(get("height"));
  // The default camera is centred in a 1280 x 1024 image: keep the principal point central.
  s.intrinsics.p[calibration::kCx] += (s.width - 1280) / 2.0;
  s.intrinsics.p[calibration::kCy] += (s.height - 1024) / 2.0;
  s.working_distance = get("working_distance");
  s.min_tilt_deg = get("min_tilt");
  s.max_tilt_deg = get("max_tilt");
  s.max_roll_deg = get("max_roll");
  s.pixel_sigma = get("pixel_sigma");
  s.repeatability_mm = get("repeatability_mm");
  s.repeatability_deg = get("repeatability_deg");
  s.accuracy_mm = get("accuracy_mm");
  s.accuracy_deg = get("accuracy_deg");
  return s;
}

}  // namespace castbench::generators
