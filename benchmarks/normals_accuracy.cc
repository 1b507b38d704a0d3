#include "benchmarks/normals_accuracy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"
#include "algorithms/normals/normals.h"
#include "generators/scenes.h"

namespace castbench::bench {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kFrameMargin = 4;  // pixels from the image's edge

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Truth from the part: every point labelled with a surface gets that surface's normal at the
// point (out of the material) and its distance to the surface's nearest border.
void FillTruth(const generators::Part& part, const generators::Spliced& sp, double spacing,
               NormalsScan* out) {
  out->points = sp.points;
  out->spacing = spacing;
  const std::size_t n = sp.points.size();
  out->truth.assign(n, Vec3::Zero());
  out->crease.assign(n, std::numeric_limits<double>::infinity());
  out->scored.assign(n, 0);
  out->kind.assign(n, 0);
  const auto& surfaces = part.surfaces();
  for (std::size_t i = 0; i < n; ++i) {
    const int id = sp.surface[i];
    if (id < 0 || id >= static_cast<int>(surfaces.size())) continue;
    const generators::Surface& s = surfaces[static_cast<std::size_t>(id)];
    generators::Hit hit;
    hit.primitive = s.primitive;
    hit.face = s.face;
    hit.surface = s.id;
    out->truth[i] = part.Normal(hit, sp.points[i]).normalized();
    out->crease[i] = part.BorderDistance(hit, sp.points[i]);
    out->kind[i] = s.type == generators::Surface::Type::kPlane ? 0 : s.inner ? 2 : 1;
    out->scored[i] = sp.frame[i] >= kFrameMargin && out->truth[i].allFinite() ? 1 : 0;
  }
}

NormalsScan Plate(const NormalsCase& c) {
  const generators::SceneInfo* info = generators::FindScene("paper-specimen");
  const int px = static_cast<int>(std::ceil(c.field / c.spacing));
  const auto params = generators::ResolveParams(*info, {{"spacing", Fmt(c.spacing)},
                                                        {"noise", Fmt(c.noise)},
                                                        {"view_angle", Fmt(c.tilt)},
                                                        {"width", std::to_string(px)},
                                                        {"height", std::to_string(px)}});
  const auto scans =
      generators::GenerateScene(generators::BuildScene("paper-specimen", params, c.seed), c.seed);
  NormalsScan out;
  out.scene = "plate";
  FillTruth(scans.setup.part, generators::Splice(scans), c.spacing, &out);
  out.camera = scans.setup.views.at(0).T_base_camera.translation();
  return out;
}

// A body of radius c.radius along x, a blind radial hole of 8 mm (10 deep) on top, seen from
// the working distance at c.tilt degrees about the body's axis.
NormalsScan Curved(const NormalsCase& c) {
  generators::SceneScans ss;
  ss.seed = c.seed;
  generators::SceneSetup& s = ss.setup;
  s.name = "normals-curved";
  const Vec3 base(-40, 25, 300);
  const int body =
      s.part.AddSolid(generators::Primitive::Cylinder(base, Vec3::UnitX(), c.radius, 80),
                      {"body/outer", "body/end0", "body/end1"});
  const Vec3 top = base + Vec3(40, 0, c.radius);
  s.part.AddHole("radial", top, Vec3::UnitZ(), 8, 10, false, s.part.SurfaceOf(body, 0));
  s.table.present = false;
  generators::CameraModel& cam = s.camera;
  const double wd = 400;
  const int px = static_cast<int>(std::ceil(c.field / c.spacing));
  cam.K.width = cam.K.height = px;
  cam.K.fx = cam.K.fy = wd / c.spacing;
  cam.K.cx = cam.K.cy = px / 2.0;
  cam.working_distance = wd;
  cam.z_near = 0.6 * wd;
  cam.z_far = 1.6 * wd;
  cam.noise = c.noise;
  cam.baseline = 0.2 * wd;
  const double t = c.tilt * kPi / 180;
  const Vec3 dir(0, std::sin(t), std::cos(t));
  const Isometry3 T_base_camera = generators::LookAt(top + wd * dir, top, -Vec3::UnitX());
  s.views.push_back(generators::ViewFromCamera(T_base_camera, s.T_flange_camera));
  ss.scans.push_back(generators::ScanPart(s.part, s.table, cam, T_base_camera,
                                          DeriveSeed(c.seed, "normals/curved", 0)));
  NormalsScan out;
  out.scene = "curved";
  FillTruth(s.part, generators::Splice(ss), c.spacing, &out);
  out.camera = T_base_camera.translation();
  return out;
}

ClassError Summarise(std::vector<double>& a) {
  ClassError e;
  e.n = a.size();
  if (a.empty()) return e;
  for (double x : a) e.mean += x;
  e.mean /= static_cast<double>(a.size());
  std::sort(a.begin(), a.end());
  e.p95 = a[std::min(a.size() - 1, a.size() * 95 / 100)];
  e.max = a.back();
  return e;
}

void Put(Record* r, const std::string& name, const ClassError& e) {
  r->metrics[name + "_mean"] = e.mean;
  r->metrics[name + "_p95"] = e.p95;
  r->metrics[name + "_max"] = e.max;
  r->metrics[name + "_n"] = static_cast<double>(e.n);
}

}  // namespace

std::string NormalsCase::Name() const {
  std::string s = scene + "_h" + Fmt(spacing) + "_n" + Fmt(noise) + "_t" + Fmt(tilt);
  if (scene == "curved") s += "_r" + Fmt(radius);
  return s;
}

NormalsScan ScanTruth(const generators::SceneScans& scans, double spacing) {
  NormalsScan out;
  out.scene = scans.setup.name;
  FillTruth(scans.setup.part, generators::Splice(scans), spacing, &out);
  if (!scans.scans.empty()) out.camera = scans.scans[0].T_base_camera.translation();
  return out;
}

NormalsScan SelectPoints(const NormalsScan& scan, const std::vector<std::uint8_t>& keep) {
  NormalsScan out;
  out.scene = scan.scene;
  out.camera = scan.camera;
  out.spacing = scan.spacing;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (!keep[i]) continue;
    out.points.push_back(scan.points[i]);
    out.truth.push_back(scan.truth[i]);
    out.crease.push_back(scan.crease[i]);
    out.kind.push_back(scan.kind[i]);
    out.scored.push_back(scan.scored[i]);
  }
  return out;
}

NormalsScan GenerateNormalsScan(const NormalsCase& c) {
  return c.scene == "curved" ? Curved(c) : Plate(c);
}

NormalsEvaluation EvaluateNormals(const NormalsScan& scan, const Normals3& normals,
                                  const std::vector<std::uint8_t>& valid) {
  NormalsEvaluation e;
  std::vector<double> flat, curved, bore, c1, c2, c4;
  std::size_t invalid = 0, flipped = 0;
  const double h = scan.spacing;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (!scan.scored[i]) continue;
    ++e.scored;
    if (!valid[i]) {
      ++invalid;
      continue;
    }
    const double a = normals::AngleDeg(normals[i], scan.truth[i], true);
    if (normals[i].dot(scan.truth[i]) < 0) ++flipped;
    const double d = scan.crease[i] / h;
    if (d <= 1)
      c1.push_back(a);
    else if (d <= 2)
      c2.push_back(a);
    else if (d <= 4)
      c4.push_back(a);
    else if (scan.kind[i] == 0)
      flat.push_back(a);
    else if (scan.kind[i] == 1)
      curved.push_back(a);
    else
      bore.push_back(a);
  }
  e.flat = Summarise(flat);
  e.curved = Summarise(curved);
  e.bore = Summarise(bore);
  e.crease1 = Summarise(c1);
  e.crease2 = Summarise(c2);
  e.crease4 = Summarise(c4);
  if (e.scored > 0) {
    e.invalid = static_cast<double>(invalid) / static_cast<double>(e.scored);
    e.flipped = static_cast<double>(flipped) / static_cast<double>(e.scored);
  }
  return e;
}

std::vector<NormalsCase> NormalsSuiteCases(const NormalsSuiteOptions& o) {
  std::vector<NormalsCase> cases;
  for (double h : o.spacings)
    for (double noise : o.noises) {
      for (double t : o.tilts) {
        NormalsCase c;
        c.scene = "plate";
        c.spacing = h;
        c.noise = noise;
        c.tilt = t;
        cases.push_back(c);
      }
      for (double r : o.radii)
        for (double t : o.curved_tilts) {
          NormalsCase c;
          c.scene = "curved";
          c.spacing = h;
          c.noise = noise;
          c.tilt = t;
          c.radius = r;
          cases.push_back(c);
        }
    }
  return cases;
}

std::vector<Record> RunNormalsSuite(const NormalsSuiteOptions& options, std::ostream* progress) {
  std::vector<std::string> methods = options.methods;
  if (methods.empty()) methods = normals::Estimators().Names();
  std::vector<Record> out;
  long long cases = 0;
  for (NormalsCase c : NormalsSuiteCases(options)) {
    for (int inst = 0; inst < options.instances; ++inst) {
      const long long case_index = cases++;
      if (!options.shard.Take(case_index)) continue;
      c.seed = DeriveSeed(options.seed, c.Name(), static_cast<std::uint64_t>(inst));
      const NormalsScan scan = GenerateNormalsScan(c);
      for (const auto& m : methods) {
        normals::Options no;
        no.viewpoint = scan.camera;
        const Stopwatch w;
        const normals::Result r = normals::Estimators().Get(m).Estimate(scan.points, no);
        const double seconds = w.Seconds();
        Record rec;
        rec.family = "normals";
        rec.method = m;
        rec.dataset = c.Name();
        rec.seed = c.seed;
        rec.instance = inst;
        rec.case_index = case_index;
        rec.termination = std::string(ToString(r.summary.termination));
        rec.seconds = seconds;
        rec.labels["scene"] = c.scene;
        rec.metrics["spacing"] = c.spacing;
        rec.metrics["noise"] = c.noise;
        rec.metrics["tilt"] = c.tilt;
        if (c.scene == "curved") rec.metrics["radius"] = c.radius;
        rec.metrics["points"] = static_cast<double>(scan.points.size());
        if (IsUsable(r.summary.termination)) {
          const NormalsEvaluation e = EvaluateNormals(scan, r.normals, r.valid);
          Put(&rec, "flat", e.flat);
          Put(&rec, "curved", e.curved);
          Put(&rec, "bore", e.bore);
          Put(&rec, "crease1", e.crease1);
          Put(&rec, "crease2", e.crease2);
          Put(&rec, "crease4", e.crease4);
          rec.metrics["invalid"] = e.invalid;
          rec.metrics["flipped"] = e.flipped;
          rec.metrics["scored"] = static_cast<double>(e.scored);
        }
        out.push_back(rec);
        if (progress) {
          *progress << "normals " << m << " " << c.Name() << " #" << inst << ": " << rec.termination
                    << " flat " << rec.Metric("flat_mean") << " curved "
                    << rec.Metric("curved_mean") << " crease1 " << rec.Metric("crease1_mean")
                    << " deg, " << seconds << " s\n";
        }
      }
    }
  }
  SetCases(&out, cases);
  return out;
}

}  // namespace castbench::bench
