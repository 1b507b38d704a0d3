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
      {"height", 1024, 8, 8192, true, "image height, pixels"},
  };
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

void BuildSpecimen(SceneSetup& s) {
  const auto& p = s.params;
  // The plate: 165 x 128 x 12 mm, top face at z = 680 under Table 1's centroid.
  Vec3 c = kTable1Centroid;
  const double top = c.z(), th = Get(p, "thickness");
  const double hx = 82.5, hy = 64.0;
  c.z() = top - th / 2;
  s.part.AddSolid(Primitive::Box(c, Eigen::Matrix3d::Identity(), Vec3(hx, hy, th / 2)),
                  BoxFaces("plate"));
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
    s.part.AddHole("hole" + std::to_string(k + 1), centers[k], Vec3::UnitZ(), dia, th, true,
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
    BuildSpecimen(s);
  } else if (name == "paper-cylinders") {
    BuildCylinders(s);
  } else if (name == "casting") {
    BuildCasting(s, seed);
  } else {
    std::string known;
    for (const auto& sc : Scenes()) known += (known.empty() ? "" : ", ") + sc.name;
    throw std::invalid_argument("unknown scene '" + name + "' (known: " + known + ")");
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
