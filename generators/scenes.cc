#include "generators/scenes.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "algorithms/core/rng.h"

namespace castbench::generators {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::vector<SceneParam> CommonParams(double view_angle, int views) {
  return {
      {"spacing", 0.15, 0.01, 5, false,
       "point spacing at the working distance, mm (sets the focal length)"},
      {"noise", 0.02, 0, 5, false, "depth noise sigma at the working distance, mm (grows as z^2)"},
      {"outliers", 1e-4, 0, 0.5, false, "fraction of valid pixels replaced by isolated outliers"},
      {"multipath", 2, 0, 100, false, "expected multiple-reflection clusters per bore per scan"},
      {"working_distance", 400, 100, 3000, false, "camera-to-target distance, mm"},
      {"view_angle", view_angle, -80, 80, false, "tilt of the viewing direction, degrees"},
      {"views", static_cast<double>(views), 1, 36, true, "number of robot poses (scans)"},
      {"width", 1280, 8, 8192, true, "image width, pixels"},
      {"height", 1024, 8, 8192, true, "image height, pixels (line scanner: profiles)"},
      {"sampling", 0, 0, 2, true,
       "0 pixel lattice, 1 jittered (each ray through a random point of its pixel), 2 laser line "
       "scanner (one profile per row, swept along camera y)"},
      {"profile_spacing", 0.3, 0.005, 10, false,
       "line scanner: mm between profiles (along-line spacing is `spacing`)"},
      {"robot_accuracy_mm", 0, 0, 10, false,
       "reported flange poses (poses.json): absolute-accuracy error, per-axis RMS, mm"},
      {"robot_accuracy_deg", 0, 0, 10, false, "the same, rotation, degrees"},
      {"robot_repeatability_mm", 0, 0, 10, false,
       "reported flange poses: repeatability noise, per-axis sigma, mm"},
      {"robot_repeatability_deg", 0, 0, 10, false, "the same, rotation, degrees"},
  };
}

void SetDefault(SceneInfo& info, const std::string& key, double value) {
  for (auto& p : info.params) {
    if (p.key == key) {
      p.value = value;
      return;
    }
  }
  throw std::logic_error("no parameter " + key);
}

std::vector<SceneInfo> MakeScenes() {
  std::vector<SceneInfo> s;
  {
    SceneInfo i{
        "paper-specimen",
        "plate with 9 through-holes of 8 mm, 3 x 3 over Table 1's area (Figure 16; ~920k points)",
        CommonParams(0, 1)};
    i.params.push_back({"hole_diameter", 8, 0.5, 30, false, "through-hole diameter, mm"});
    i.params.push_back({"holes", 9, 0, 49, true, "number of holes (in a grid)"});
    i.params.push_back({"thickness", 12, 1, 100, false, "plate thickness, mm"});
    i.params.push_back({"placement", 0, 0, 20, false,
                        "seeded placement error on the table: up to this many mm and degrees"});
    s.push_back(i);
  }
  {
    SceneInfo i{"paper-cylinders",
                "Table 2's theoretical cylinder (r 156.734) scanned 5 times: partial arcs",
                CommonParams(0, 5)};
    i.params.push_back(
        {"arc_span", 60, 0, 180, false, "angle around the axis spanned by the views, degrees"});
    i.params.push_back({"length", 300, 20, 2000, false, "cylinder length, mm"});
    s.push_back(i);
  }
  {
    SceneInfo i{"casting",
                "flange and cylindrical body with deep narrow bores, outer cylinders, holes on "
                "planar and curved faces",
                CommonParams(45, 4)};
    i.params.push_back(
        {"hole_diameter", 10, 1, 30, false, "diameter of the flange and radial holes, mm"});
    i.params.push_back({"holes", 4, 0, 24, true, "number of through-holes in the flange"});
    i.params.push_back(
        {"radial_holes", 3, 0, 8, true, "number of blind holes in the body's curved face"});
    i.params.push_back(
        {"bores", 4, 0, 8, true, "number of deep narrow bores in the body's top face"});
    i.params.push_back({"bore_diameter", 12, 2, 30, false, "bore diameter, mm"});
    i.params.push_back(
        {"bore_depth", 100, 5, 110, false, "bore depth, mm (the bores stay in the body)"});
    i.params.push_back({"placement", 5, 0, 20, false,
                        "seeded placement error on the table: up to this many mm and degrees"});
    i.params.push_back(
        {"jitter", 0.5, 0, 1.5, false, "seeded shift of every hole and bore along its face, mm"});
    s.push_back(i);
  }
  {
    SceneInfo i{"tilted-plate",
                "drilled plate on the table, random through and blind holes of 3-20 mm, seen at a "
                "tilt (bore walls visible), 0.3 % outliers, random rigid placement",
                CommonParams(30, 1)};
    SetDefault(i, "outliers", 0.003);
    SetDefault(i, "multipath", 0);
    i.params.push_back({"holes", 8, 0, 40, true, "number of holes"});
    i.params.push_back({"min_diameter", 3, 0.5, 60, false, "smallest hole diameter, mm"});
    i.params.push_back({"max_diameter", 20, 0.5, 60, false, "largest hole diameter, mm"});
    i.params.push_back({"thickness", 10, 1, 100, false, "plate thickness, mm"});
    i.params.push_back({"plate_size", 100, 20, 1000, false, "plate length, mm (width 0.8 x)"});
    i.params.push_back({"blind_fraction", 0.5, 0, 1, false, "probability that a hole is blind"});
    i.params.push_back({"blind_depth", 0, 0, 100, false,
                        "blind hole depth to the flat bottom or the drill point's shoulder, mm "
                        "(0: random in 0.3-0.8 x thickness per hole)"});
    i.params.push_back({"drill_point", 0.5, 0, 1, false,
                        "probability that a blind hole ends in a drill point (else flat; flat "
                        "too where the tip would leave < 0.5 mm of material)"});
    i.params.push_back({"point_angle", 118, 60, 170, false, "drill point angle, degrees"});
    i.params.push_back({"hole_tilt", 0, 0, 40, false,
                        "oblique holes: every hole's axis leans this far from the face normal, "
                        "degrees, all toward one seeded azimuth (drilled in one fixture); the "
                        "mouth is an ellipse"});
    i.params.push_back({"placement", 1, 0, 1, true,
                        "1: seeded rigid placement (the rig anywhere in base coordinates, the "
                        "plate turned under the camera, the view's azimuth and aim point random); "
                        "0: the drawing's pose"});
    s.push_back(i);
  }
  {
    SceneInfo i{"curved-holes",
                "tube of random radius 30-80 mm lying on the table, random radial blind and "
                "through holes of 4-12 mm in its curved face, seen head-on or off",
                CommonParams(0, 1)};
    SetDefault(i, "multipath", 0);
    i.params.push_back(
        {"radius", 0, 0, 1000, false, "outer radius, mm (0: random in [radius_min, radius_max])"});
    i.params.push_back({"radius_min", 30, 5, 1000, false, "smallest random radius, mm"});
    i.params.push_back({"radius_max", 80, 5, 1000, false, "largest random radius, mm"});
    i.params.push_back(
        {"wall", 0, 0, 1000, false, "wall thickness, mm (0: random in 0.2-0.4 x radius)"});
    i.params.push_back({"length", 140, 20, 2000, false, "tube length, mm"});
    i.params.push_back({"holes", 6, 0, 40, true, "number of radial holes"});
    i.params.push_back({"min_diameter", 4, 0.5, 60, false, "smallest hole diameter, mm"});
    i.params.push_back({"max_diameter", 12, 0.5, 60, false, "largest hole diameter, mm"});
    i.params.push_back(
        {"blind_fraction", 0.7, 0, 1, false,
         "probability that a hole is blind (holes too deep for the wall go through)"});
    i.params.push_back({"hole_spread", 35, 0, 90, false,
                        "holes lie within this angle of the tube's top line, degrees"});
    i.params.push_back({"view_azimuth", 0, -180, 180, false,
                        "direction of the view tilt: 0 around the tube's axis, 90 along it, deg"});
    i.params.push_back({"placement", 1, 0, 1, true,
                        "1: seeded rigid placement of the rig in base coordinates and of the aim "
                        "point along the tube; 0: the drawing's pose"});
    s.push_back(i);
  }
  return s;
}

double Get(const SceneParams& p, const std::string& key) {
  auto it = p.find(key);
  if (it == p.end()) throw std::invalid_argument("missing scene parameter '" + key + "'");
  return it->second;
}

CameraModel CameraFrom(const SceneParams& p) {
  CameraModel cam;
  const double wd = Get(p, "working_distance");
  cam.K.width = static_cast<int>(Get(p, "width"));
  cam.K.height = static_cast<int>(Get(p, "height"));
  cam.K.fx = cam.K.fy = wd / Get(p, "spacing");
  cam.K.cx = cam.K.width / 2.0;
  cam.K.cy = cam.K.height / 2.0;
  cam.working_distance = wd;
  cam.z_near = 0.6 * wd;
  cam.z_far = 1.6 * wd;
  cam.noise = Get(p, "noise");
  cam.outlier_rate = Get(p, "outliers");
  cam.multipath_clusters = Get(p, "multipath");
  cam.baseline = 0.2 * wd;
  cam.sampling = static_cast<Sampling>(static_cast<int>(Get(p, "sampling")));
  cam.profile_spacing = Get(p, "profile_spacing");
  return cam;
}

// The centroid of Table 1's theoretical hole centres (robot base coordinates, mm). The nine
// centres themselves are not a usable layout on one plate: holes 3/7 and 5/8 lie 6.2 and
// 6.8 mm apart (8 mm holes would merge) at heights 5-8 mm apart, so the specimen is a regular
// 3 x 3 pattern over the same area, centred there.
const Vec3 kTable1Centroid(-193.047, -1340.946, 680.0);

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<std::string> BoxFaces(const std::string& n) {
  return {n + "/-x", n + "/+x", n + "/-y", n + "/+y", n + "/bottom", n + "/top"};
}

void BuildSpecimen(SceneSetup& s, std::uint64_t seed) {
  const auto& p = s.params;
  // The plate: 165 x 128 x 12 mm, top face at z = 680 under Table 1's centroid.
  Vec3 c = kTable1Centroid;
  const double top = c.z(), th = Get(p, "thickness");
  const double hx = 82.5, hy = 64.0;
  c.z() = top - th / 2;
  // Placed by hand (placement > 0): moved on the table by up to `placement` mm and turned
  // about the vertical through its centre by up to `placement` degrees. At 0 nothing is drawn
  // and nothing moves (the paper's geometry, byte for byte).
  const double place = Get(p, "placement");
  Eigen::Matrix3d Rz = Eigen::Matrix3d::Identity();
  Vec3 shift = Vec3::Zero();
  if (place > 0) {
    Rng rng(DeriveSeed(seed, "paper-specimen/geometry"));
    shift = Vec3(rng.Uniform(-place, place), rng.Uniform(-place, place), 0);
    Rz = Eigen::AngleAxisd(rng.Uniform(-place, place) * kDeg, Vec3::UnitZ()).toRotationMatrix();
  }
  auto P = [&](const Vec3& x) { return place > 0 ? Vec3(c + shift + Rz * (x - c)) : x; };
  s.part.AddSolid(Primitive::Box(P(c), Rz, Vec3(hx, hy, th / 2)), BoxFaces("plate"));
  const int top_face = s.part.SurfaceOf(0, 5);
  const int n = static_cast<int>(Get(p, "holes"));
  const double dia = Get(p, "hole_diameter");
  std::vector<Vec3> centers;
  if (n > 0) {
    // A grid of `n` holes, 12 mm margin to the plate's edges.
    const int cols = static_cast<int>(std::ceil(std::sqrt(n)));
    const int rows = (n + cols - 1) / cols;
    const double px = 2 * (hx - 12) / cols, py = 2 * (hy - 12) / rows;
    if (px < dia + 2 || py < dia + 2) {
      throw std::invalid_argument("holes=" + std::to_string(n) + " of diameter " + Fmt(dia) +
                                  " mm do not fit on the 165 x 128 mm plate");
    }
    for (int k = 0; k < n; ++k) {
      centers.emplace_back(c.x() - hx + 12 + (k % cols + 0.5) * px,
                           c.y() + hy - 12 - (k / cols + 0.5) * py, top);
    }
  }
  for (std::size_t k = 0; k < centers.size(); ++k) {
    s.part.AddHole("hole" + std::to_string(k + 1), P(centers[k]), Vec3::UnitZ(), dia, th, true,
                   top_face);
  }
  s.table.present = true;
  s.table.point = Vec3(c.x(), c.y(), top - th);
  s.table.normal = Vec3::UnitZ();
  const double wd = Get(p, "working_distance"), a = Get(p, "view_angle") * kDeg;
  const Vec3 target(c.x(), c.y(), top);
  const int views = static_cast<int>(Get(p, "views"));
  for (int k = 0; k < views; ++k) {
    const double az = 2 * kPi * k / views;
    const Vec3 dir(std::sin(a) * std::cos(az), std::sin(a) * std::sin(az), std::cos(a));
    s.views.push_back(
        ViewFromCamera(LookAt(target + wd * dir, target, -Vec3::UnitY()), s.T_flange_camera));
  }
}

void BuildCylinders(SceneSetup& s) {
  const auto& p = s.params;
  const Vec3 point(-47.6108, 28.2363, 434.6591);
  const Vec3 axis = Vec3(59.6430, -158.7892, -985.2741).normalized();
  const double r = 156.734, len = Get(p, "length");
  s.part.AddSolid(Primitive::Cylinder(point - len / 2 * axis, axis, r, len),
                  {"cylinder/outer", "cylinder/end0", "cylinder/end1"});
  s.table.present = false;
  const Eigen::Matrix3d F = FrameFromZ(axis);
  const double wd = Get(p, "working_distance"), span = Get(p, "arc_span") * kDeg;
  const double elev = Get(p, "view_angle") * kDeg;
  const int views = static_cast<int>(Get(p, "views"));
  for (int k = 0; k < views; ++k) {
    const double phi = -kPi / 2 + (views == 1 ? 0.0 : (double(k) / (views - 1) - 0.5) * span);
    const Vec3 radial = std::cos(phi) * F.col(0) + std::sin(phi) * F.col(1);
    const Vec3 target = point + r * radial;
    const Vec3 dir = std::cos(elev) * radial + std::sin(elev) * axis;
    s.views.push_back(ViewFromCamera(LookAt(target + wd * dir, target, axis), s.T_flange_camera));
  }
}

void BuildCasting(SceneSetup& s, std::uint64_t seed) {
  const auto& p = s.params;
  // The casting lies on the machine table near (600, -150, 0), placed by hand: the seed moves
  // it by up to `placement` mm and turns it by up to `placement` degrees about the vertical,
  // and shifts every hole and bore by up to `jitter` mm along its face (as cast, not as drawn).
  Rng rng(DeriveSeed(seed, "casting/geometry"));
  const double place = Get(p, "placement"), jitter = Get(p, "jitter");
  const Vec3 O_nominal(600, -150, 0);
  const Vec3 O = O_nominal + Vec3(rng.Uniform(-place, place), rng.Uniform(-place, place), 0);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(rng.Uniform(-place, place) * kDeg, Vec3::UnitZ()).toRotationMatrix();
  auto P = [&](const Vec3& local) { return Vec3(O + R * local); };
  auto D = [&](const Vec3& local) { return Vec3(R * local); };
  auto J = [&] { return rng.Uniform(-jitter, jitter); };
  Part& part = s.part;
  // Flange 240 x 180 x 25 on the table; body r 60 up to z 140; boss r 25 along +x at z 90.
  const int flange = part.AddSolid(Primitive::Box(P(Vec3(0, 0, 12.5)), R, Vec3(120, 90, 12.5)),
                                   BoxFaces("flange"));
  const int body = part.AddSolid(Primitive::Cylinder(P(Vec3(0, 0, 10)), D(Vec3::UnitZ()), 60, 130),
                                 {"body/outer", "", "body/top"});
  const int boss = part.AddSolid(Primitive::Cylinder(P(Vec3(40, 0, 90)), D(Vec3::UnitX()), 25, 70),
                                 {"boss/outer", "", "boss/end"});
  const double dia = Get(p, "hole_diameter");
  const int holes = static_cast<int>(Get(p, "holes"));
  if (holes > 0 && 2 * kPi * 80 / holes < dia + 3 + 2 * jitter) {
    throw std::invalid_argument(std::to_string(holes) + " flange holes of diameter " + Fmt(dia) +
                                " mm do not fit");
  }
  if (dia > 18) throw std::invalid_argument("hole_diameter > 18 mm does not fit the flange");
  for (int k = 0; k < holes; ++k) {
    const double a = kPi / 4 + 2 * kPi * k / holes;
    part.AddHole("flange_hole" + std::to_string(k + 1),
                 P(Vec3(80 * std::cos(a) + J(), 80 * std::sin(a) + J(), 25)), D(Vec3::UnitZ()), dia,
                 25, true, part.SurfaceOf(flange, 5));
  }
  const int radial = static_cast<int>(Get(p, "radial_holes"));
  for (int k = 0; k < radial; ++k) {
    const double a = (120.0 + 240.0 * (k + 0.5) / radial - 120.0 / radial) * kDeg + J() / 60;
    const Vec3 dir(std::cos(a), std::sin(a), 0);
    part.AddHole("radial_hole" + std::to_string(k + 1), P(Vec3(0, 0, 80 + J()) + 60 * dir), D(dir),
                 dia, 15, false, part.SurfaceOf(body, 0));
  }
  part.AddHole("boss_hole", P(Vec3(110, J(), 90 + J())), D(Vec3::UnitX()), std::min(dia, 20.0), 30,
               false, part.SurfaceOf(boss, 2));
  const int bores = static_cast<int>(Get(p, "bores"));
  const double bd = Get(p, "bore_diameter"), depth = Get(p, "bore_depth");
  const double ring =
      bores <= 1 ? 0.0 : std::max(bd * 0.9, (bd + 4 + 2 * jitter) / (2 * std::sin(kPi / bores)));
  if (ring + bd / 2 + jitter > 55) throw std::invalid_argument("bores do not fit in the body");
  for (int k = 0; k < bores; ++k) {
    const double a = kPi / 4 + 2 * kPi * k / bores;
    part.AddHole("bore" + std::to_string(k + 1),
                 P(Vec3(ring * std::cos(a) + J(), ring * std::sin(a) + J(), 140)), D(Vec3::UnitZ()),
                 bd, depth, false, part.SurfaceOf(body, 2));
  }
  // The robot's poses aim at the drawing's position, not at where the casting really lies.
  const Vec3& O_views = O_nominal;
  s.table.present = true;
  s.table.point = O;
  s.table.normal = Vec3::UnitZ();
  const double wd = Get(p, "working_distance"), tilt = Get(p, "view_angle") * kDeg;
  const int views = static_cast<int>(Get(p, "views"));
  for (int k = 0; k < views; ++k) {
    Vec3 target = O_views + Vec3(0, 0, 140), dir = Vec3::UnitZ();
    if (k > 0) {
      const double az = 2 * kPi * (k - 1) / std::max(1, views - 1);
      target = O_views + Vec3(0, 0, 90);
      dir = Vec3(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
    }
    const Vec3 down = std::abs(dir.z()) > 0.99 ? Vec3(-Vec3::UnitY()) : Vec3(-Vec3::UnitZ());
    s.views.push_back(ViewFromCamera(LookAt(target + wd * dir, target, down), s.T_flange_camera));
  }
}

// Uniformly random rotation from a uniformly random unit quaternion (Shoemake 1992,
// "Uniform random rotations", Graphics Gems III).
Eigen::Matrix3d RandomRotation(Rng& rng) {
  const double u1 = rng.Uniform(), u2 = 2 * kPi * rng.Uniform(), u3 = 2 * kPi * rng.Uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2),
                             b * std::sin(u3));
  return q.normalized().toRotationMatrix();
}

// A scene drawn in its own "rig" frame (part, table, camera poses) and placed rigidly in base
// coordinates: T_base_rig, identity for the drawing's pose.
struct Rig {
  Isometry3 T = Isometry3::Identity();
  Vec3 P(const Vec3& local) const { return T * local; }
  Vec3 D(const Vec3& local) const { return T.linear() * local; }
  Eigen::Matrix3d R(const Eigen::Matrix3d& local) const { return T.linear() * local; }
};

Rig RandomRig(Rng& rng) {
  Rig rig;
  rig.T.linear() = RandomRotation(rng);
  rig.T.translation() =
      Vec3(rng.Uniform(-300, 300), rng.Uniform(-300, 300), rng.Uniform(-300, 300));
  return rig;
}

// The camera `wd` from `target` along the unit `dir` (rig frame), placed by the rig.
RobotView RigView(const Rig& rig, const Vec3& target, const Vec3& dir, double wd,
                  const Isometry3& T_flange_camera) {
  const Vec3 down = std::abs(dir.z()) > 0.99 ? Vec3(-Vec3::UnitY()) : Vec3(-Vec3::UnitZ());
  return ViewFromCamera(rig.T * LookAt(target + wd * dir, target, down), T_flange_camera);
}

// A drilled plate on the machine table (rig frame: top face z = 0, centre at the origin),
// turned about its normal, with random holes: diameters uniform in [min, max], through or
// blind (flat bottom), at least 3 mm apart and 4 mm from the plate's edges. The camera looks
// at the top face at `view_angle` from the normal, so the tilt reveals the bore walls; the
// table is seen through the through-holes.
void BuildTiltedPlate(SceneSetup& s, std::uint64_t seed) {
  const auto& p = s.params;
  Rng rng(DeriveSeed(seed, "tilted-plate/geometry"));
  const bool random = Get(p, "placement") > 0;
  const Rig rig = random ? RandomRig(rng) : Rig{};
  const double th = Get(p, "thickness"), L = Get(p, "plate_size");
  const double hx = L / 2, hy = 0.4 * L;
  const double dmin = Get(p, "min_diameter"), dmax = Get(p, "max_diameter");
  const double blind_fraction = Get(p, "blind_fraction"), blind_depth = Get(p, "blind_depth");
  const double point_angle = Get(p, "point_angle");
  const int n = static_cast<int>(Get(p, "holes"));
  if (dmin > dmax) {
    throw std::invalid_argument("min_diameter=" + Fmt(dmin) + " exceeds max_diameter=" + Fmt(dmax));
  }
  if (blind_depth > 0 && blind_depth > th - 0.5) {
    throw std::invalid_argument("blind_depth=" + Fmt(blind_depth) +
                                " mm leaves less than 0.5 mm under the bottom of a " + Fmt(th) +
                                " mm plate");
  }
  // Oblique holes lean toward one azimuth in the plate's frame (parallel bores: their walls
  // never meet under the face), drawn from a stream of its own so that the scenes without a
  // tilt are unchanged. cos(t) = 1 there, so the placement below draws as before.
  const double tilt = Get(p, "hole_tilt") * kDeg;
  Vec3 hole_axis = Vec3::UnitZ();
  if (tilt > 0) {
    Rng trng(DeriveSeed(seed, "tilted-plate/hole-tilt"));
    const double az = trng.Uniform(0, 2 * kPi);
    hole_axis = Vec3(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
  }
  const double cos_t = std::cos(tilt), sin_t = std::sin(tilt);
  if (n > 0 && (hx - dmax / 2 / cos_t - 4 <= 0 || hy - dmax / 2 / cos_t - 4 <= 0)) {
    throw std::invalid_argument("holes of " + Fmt(dmax) + " mm do not fit on a " + Fmt(2 * hx) +
                                " x " + Fmt(2 * hy) + " mm plate");
  }
  const double yaw = random ? rng.Uniform(0, 2 * kPi) : 0.0;
  const Eigen::Matrix3d Rp = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  const int plate =
      s.part.AddSolid(Primitive::Box(rig.P(Vec3(0, 0, -th / 2)), rig.R(Rp), Vec3(hx, hy, th / 2)),
                      BoxFaces("plate"));
  const int top = s.part.SurfaceOf(plate, 5);
  struct Drawn {
    Eigen::Vector2d c;
    double d;
  };
  std::vector<Drawn> placed;
  for (int k = 0; k < n; ++k) {
    bool found = false;
    Drawn h{};
    h.d = rng.Uniform(dmin, dmax);  // drawn once: crowding must not bias the diameters
    for (int attempt = 0; attempt < 5000 && !found; ++attempt) {
      // A mouth spans d / cos(t) along the tilt: the spacing and the margins hold for that.
      const double mouth = h.d / cos_t;
      h.c = Eigen::Vector2d(rng.Uniform(-1, 1) * (hx - mouth / 2 - 4),
                            rng.Uniform(-1, 1) * (hy - mouth / 2 - 4));
      found = true;
      for (const Drawn& q : placed) {
        if ((q.c - h.c).norm() < (q.d + h.d) / 2 / cos_t + 3) found = false;
      }
    }
    if (!found) {
      throw std::invalid_argument(std::to_string(n) + " holes of " + Fmt(dmin) + "-" + Fmt(dmax) +
                                  " mm do not fit on a " + Fmt(2 * hx) + " x " + Fmt(2 * hy) +
                                  " mm plate (placed " + std::to_string(k) + ")");
    }
    placed.push_back(h);
    const bool through = rng.Uniform() >= blind_fraction;
    const double u_depth = rng.Uniform();
    bool pointed = !through && rng.Uniform() < Get(p, "drill_point");
    double depth = through ? th : blind_depth > 0 ? blind_depth : (0.3 + 0.5 * u_depth) * th;
    // A drill point's tip must leave 0.5 mm of material: a random depth is shortened to make
    // room (down to 0.2 x thickness), else (or at a given blind_depth) the bottom stays flat.
    const double tip = h.d / 2 / std::tan(point_angle / 2 * kDeg);
    if (pointed && depth + tip > th - 0.5) {
      if (blind_depth == 0 && th - 0.5 - tip >= 0.2 * th) {
        depth = th - 0.5 - tip;
      } else {
        pointed = false;
      }
    }
    if (tilt > 0) {
      // Depths are along the axis. A through cutter spans the plate across its whole width
      // (its margin beyond the exit face is 5 mm along the axis). A blind hole's lowest point
      // lies (depth + tip) cos t + (d / 2) sin t under the mouth's centre; where that leaves
      // under 0.5 mm of material a random depth is shortened (the drill point kept down to
      // 0.2 x thickness, as without a tilt), a given one is an error.
      if (through) {
        depth = th / cos_t + h.d / 2 * sin_t / cos_t;
      } else {
        const double room = th - 0.5 - h.d / 2 * sin_t;  // for (depth + tip) cos t
        if (pointed && (depth + tip) * cos_t > room) {
          if (blind_depth == 0 && room / cos_t - tip >= 0.2 * th) {
            depth = room / cos_t - tip;
          } else {
            pointed = false;
          }
        }
        if (!pointed && depth * cos_t > room) {
          if (blind_depth > 0) {
            throw std::invalid_argument("blind_depth=" + Fmt(blind_depth) + " mm at hole_tilt=" +
                                        Fmt(tilt / kDeg) + " leaves less than 0.5 mm under a " +
                                        Fmt(h.d) + " mm hole in a " + Fmt(th) + " mm plate");
          }
          depth = room / cos_t;
        }
        if (!(depth > 0.5)) {
          throw std::invalid_argument("hole_tilt=" + Fmt(tilt / kDeg) + " leaves no room for a " +
                                      Fmt(h.d) + " mm blind hole in a " + Fmt(th) + " mm plate");
        }
      }
    }
    const Vec3 c = rig.P(Rp * Vec3(h.c.x(), h.c.y(), 0));
    s.part.AddHole("hole" + std::to_string(k + 1), c, rig.D(Rp * hole_axis), h.d, depth, through,
                   top, 5.0, pointed ? point_angle : 0.0);
  }
  s.table.present = true;
  s.table.point = rig.P(Vec3(0, 0, -th));
  s.table.normal = rig.D(Vec3::UnitZ());
  const double wd = Get(p, "working_distance"), a = Get(p, "view_angle") * kDeg;
  const double az0 = random ? rng.Uniform(0, 2 * kPi) : 0.0;
  const Vec3 aim =
      random ? Vec3(rng.Uniform(-0.1, 0.1) * L, rng.Uniform(-0.1, 0.1) * L, 0) : Vec3(Vec3::Zero());
  const int views = static_cast<int>(Get(p, "views"));
  for (int k = 0; k < views; ++k) {
    const double az = az0 + 2 * kPi * k / views;
    const Vec3 dir(std::sin(a) * std::cos(az), std::sin(a) * std::sin(az), std::cos(a));
    s.views.push_back(RigView(rig, aim, dir, wd, s.T_flange_camera));
  }
}

// A tube lying on the machine table (rig frame: axis along x through the origin, table at
// z = -radius) with random radial holes in its outer face within `hole_spread` of the top
// line: blind (flat bottom, depth 0.4-1.2 x diameter, kept inside the wall) or through into
// the bore where the wall allows. The camera looks at the top line, tilted by `view_angle`
// towards `view_azimuth` (0: around the axis, 90: along it).
void BuildCurvedHoles(SceneSetup& s, std::uint64_t seed) {
  const auto& p = s.params;
  Rng rng(DeriveSeed(seed, "curved-holes/geometry"));
  const bool random = Get(p, "placement") > 0;
  const Rig rig = random ? RandomRig(rng) : Rig{};
  const double rmin = Get(p, "radius_min"), rmax = Get(p, "radius_max");
  if (rmin > rmax) {
    throw std::invalid_argument("radius_min=" + Fmt(rmin) + " exceeds radius_max=" + Fmt(rmax));
  }
  const double u_radius = rng.Uniform(), u_wall = rng.Uniform();
  const double R = Get(p, "radius") > 0 ? Get(p, "radius") : rmin + (rmax - rmin) * u_radius;
  if (R < 5) throw std::invalid_argument("radius=" + Fmt(R) + " mm is below 5 mm");
  const double wall = Get(p, "wall") > 0 ? Get(p, "wall") : (0.2 + 0.2 * u_wall) * R;
  const bool solid = wall >= R;
  const double r_in = solid ? 0.0 : R - wall;
  const double L = Get(p, "length");
  const double dmin = Get(p, "min_diameter"), dmax = Get(p, "max_diameter");
  const double blind_fraction = Get(p, "blind_fraction"), spread = Get(p, "hole_spread") * kDeg;
  const int n = static_cast<int>(Get(p, "holes"));
  if (dmin > dmax) {
    throw std::invalid_argument("min_diameter=" + Fmt(dmin) + " exceeds max_diameter=" + Fmt(dmax));
  }
  if (n > 0 && dmax > R) {
    throw std::invalid_argument("radial holes of " + Fmt(dmax) + " mm exceed the radius " + Fmt(R) +
                                " mm");
  }
  if (n > 0 && L / 2 - dmax / 2 - 6 <= 0) {
    throw std::invalid_argument("holes of " + Fmt(dmax) + " mm do not fit on a tube " + Fmt(L) +
                                " mm long");
  }
  Part& part = s.part;
  const Vec3 x = Vec3::UnitX();
  const int body = part.AddSolid(Primitive::Cylinder(rig.P(-L / 2 * x), rig.D(x), R, L),
                                 {"tube/outer", "tube/end0", "tube/end1"});
  if (!solid) {
    part.AddCut(Primitive::Cylinder(rig.P(-(L / 2 + 5) * x), rig.D(x), r_in, L + 10),
                {"tube/inner", "", ""});
  }
  const int outer = part.SurfaceOf(body, 0);
  struct Drawn {
    Vec3 c, dir;
    double d;
    bool through;
  };
  std::vector<Drawn> placed;
  for (int k = 0; k < n; ++k) {
    bool found = false;
    Drawn h{};
    // Diameter, kind and depth are drawn once (crowding must not bias them), the position
    // until it fits.
    h.d = rng.Uniform(dmin, dmax);
    const bool want_through = rng.Uniform() >= blind_fraction;
    const double u_depth = rng.Uniform();
    const double r = h.d / 2;
    // Blind: the flat bottom lies wholly under the saddle-shaped mouth (its sagitta) and at
    // least 1.5 mm above the bore (1 mm inside a solid body's axis).
    const double sagitta = R - std::sqrt(R * R - r * r);
    const double lo = std::max(0.4 * h.d, sagitta + 1);
    const double hi = std::min(1.2 * h.d, solid ? R - 1 : wall - 1.5);
    // Through: the cutter (5 mm beyond the bore wall) must end inside the bore's void.
    const bool can_through = !solid && h.d < r_in && r * r < 10 * r_in - 25;
    const bool can_blind = lo <= hi;
    if (!can_through && !can_blind) {
      throw std::invalid_argument("a radial hole of " + Fmt(h.d) + " mm fits neither blind nor " +
                                  "through in a wall of " + Fmt(wall) + " mm (radius " + Fmt(R) +
                                  " mm)");
    }
    h.through = want_through ? can_through : !can_blind;
    const double depth = h.through ? wall : lo + (hi - lo) * u_depth;
    for (int attempt = 0; attempt < 5000 && !found; ++attempt) {
      const double theta = rng.Uniform(-spread, spread);
      const double along = rng.Uniform(-1, 1) * (L / 2 - h.d / 2 - 6);
      h.dir = Vec3(0, std::sin(theta), std::cos(theta));
      h.c = along * x + R * h.dir;
      found = true;
      for (const Drawn& q : placed) {
        // Apart by 3 mm on the outer face and, for two through-holes, on the bore too.
        const double scale = h.through && q.through ? R / r_in : 1.0;
        if ((q.c - h.c).norm() < ((q.d + h.d) / 2 + 3) * scale) found = false;
      }
    }
    if (!found) {
      throw std::invalid_argument(std::to_string(n) + " holes of " + Fmt(dmin) + "-" + Fmt(dmax) +
                                  " mm do not fit within " + Fmt(spread / kDeg) +
                                  " deg of the top of the tube (placed " + std::to_string(k) + ")");
    }
    placed.push_back(h);
    part.AddHole("radial_hole" + std::to_string(k + 1), rig.P(h.c), rig.D(h.dir), h.d, depth,
                 h.through, outer);
  }
  s.table.present = true;
  s.table.point = rig.P(Vec3(0, 0, -R));
  s.table.normal = rig.D(Vec3::UnitZ());
  const double wd = Get(p, "working_distance"), a = Get(p, "view_angle") * kDeg;
  const double az = Get(p, "view_azimuth") * kDeg;
  const double aim = random ? rng.Uniform(-0.1, 0.1) * L : 0.0;
  const int views = static_cast<int>(Get(p, "views"));
  for (int k = 0; k < views; ++k) {
    // Several views: the tilt turns about the tube's axis, views spread evenly in angle.
    const double ak = views == 1 ? a : a * (2.0 * k / (views - 1) - 1);
    const Vec3 side = std::cos(az) * Vec3::UnitY() + std::sin(az) * x;
    const Vec3 dir = std::cos(ak) * Vec3::UnitZ() + std::sin(ak) * side;
    s.views.push_back(RigView(rig, Vec3(aim, 0, R), dir, wd, s.T_flange_camera));
  }
}

}  // namespace

const std::vector<SceneInfo>& Scenes() {
  static const std::vector<SceneInfo> scenes = MakeScenes();
  return scenes;
}

const SceneInfo* FindScene(const std::string& name) {
  for (const auto& s : Scenes()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

SceneParams ResolveParams(const SceneInfo& scene,
                          const std::vector<std::pair<std::string, std::string>>& overrides) {
  SceneParams out;
  for (const auto& p : scene.params) out[p.key] = p.value;
  for (const auto& [key, text] : overrides) {
    const SceneParam* info = nullptr;
    for (const auto& p : scene.params) {
      if (p.key == key) info = &p;
    }
    if (!info) {
      std::string known;
      for (const auto& p : scene.params) known += (known.empty() ? "" : ", ") + p.key;
      throw std::invalid_argument("unknown parameter '" + key + "' for scene " + scene.name +
                                  " (known: " + known + ")");
    }
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v)) {
      throw std::invalid_argument("parameter " + key + " expects a number, found '" + text + "'");
    }
    if (info->integer && v != std::floor(v)) {
      throw std::invalid_argument("parameter " + key + " expects an integer, found '" + text + "'");
    }
    if (v < info->min || v > info->max) {
      throw std::invalid_argument("parameter " + key + "=" + text + " is outside [" +
                                  Fmt(info->min) + ", " + Fmt(info->max) + "]");
    }
    out[key] = v;
  }
  return out;
}

SceneSetup BuildScene(const std::string& name, const SceneParams& params, std::uint64_t seed) {
  SceneSetup s;
  s.name = name;
  s.params = params;
  s.camera = CameraFrom(params);
  s.T_flange_camera = DefaultHandEye();
  if (name == "paper-specimen") {
    BuildSpecimen(s, seed);
  } else if (name == "paper-cylinders") {
    BuildCylinders(s);
  } else if (name == "casting") {
    BuildCasting(s, seed);
  } else if (name == "tilted-plate") {
    BuildTiltedPlate(s, seed);
  } else if (name == "curved-holes") {
    BuildCurvedHoles(s, seed);
  } else {
    std::string known;
    for (const auto& sc : Scenes()) known += (known.empty() ? "" : ", ") + sc.name;
    throw std::invalid_argument("unknown scene '" + name + "' (known: " + known + ")");
  }
  // What the robot reports at each view (exact unless the robot_* parameters say otherwise).
  const RobotAccuracy acc{Get(params, "robot_accuracy_mm"), Get(params, "robot_accuracy_deg"),
                          Get(params, "robot_repeatability_mm"),
                          Get(params, "robot_repeatability_deg")};
  const RobotErrorModel robot(acc, DeriveSeed(seed, "robot/accuracy"));
  for (std::size_t i = 0; i < s.views.size(); ++i) {
    Rng rng(DeriveSeed(seed, "robot/view", i));
    s.views[i].T_base_flange_reported = robot.Reported(s.views[i].T_base_flange, rng);
  }
  return s;
}

SceneScans GenerateScene(SceneSetup setup, std::uint64_t seed, int threads) {
  SceneScans out;
  out.seed = seed;
  for (std::size_t i = 0; i < setup.views.size(); ++i) {
    out.scans.push_back(ScanPart(setup.part, setup.table, setup.camera,
                                 setup.views[i].T_base_camera, DeriveSeed(seed, setup.name, i),
                                 threads));
  }
  out.setup = std::move(setup);
  return out;
}

Spliced Splice(const SceneScans& s) {
  Spliced out;
  std::size_t n = 0;
  for (const auto& sc : s.scans) n += sc.valid;
  out.points.reserve(n);
  out.surface.reserve(n);
  out.boundary.reserve(n);
  out.frame.reserve(n);
  for (const auto& sc : s.scans) {
    for (std::size_t i = 0; i < sc.xyz.size(); ++i) {
      if (!std::isfinite(sc.xyz[i].z())) continue;
      out.points.push_back(sc.T_base_camera * sc.xyz[i].cast<double>());
      out.surface.push_back(sc.surface[i]);
      out.boundary.push_back(sc.boundary[i]);
      const int col = static_cast<int>(i % static_cast<std::size_t>(sc.width));
      const int row = static_cast<int>(i / static_cast<std::size_t>(sc.width));
      out.frame.push_back(std::min({col, row, sc.width - 1 - col, sc.height - 1 - row}));
    }
  }
  return out;
}

}  // namespace castbench::generators
