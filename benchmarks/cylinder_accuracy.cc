#include "benchmarks/cylinder_accuracy.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>
#include <ostream>
#include <sstream>

#include "algorithms/core/rng.h"

namespace castbench::bench {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

void Basis(const Vec3& a, Vec3* e1, Vec3* e2) {
  const Vec3 helper = std::fabs(a.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  *e1 = a.cross(helper).normalized();
  *e2 = a.cross(*e1);
}

Vec3 RandomUnit(Rng& rng) {
  for (;;) {
    const Vec3 v(rng.Normal(), rng.Normal(), rng.Normal());
    if (v.norm() > 1e-6) return v.normalized();
  }
}

}  // namespace

CylinderScan SampleCylinderScan(const CylinderScanSpec& spec, std::uint64_t seed) {
  Rng rng(seed);
  CylinderScan s;
  s.truth = spec.truth;
  s.truth.axis.normalize();
  Vec3 e1, e2;
  Basis(s.truth.axis, &e1, &e2);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int i = 0; i < spec.points; ++i) {
    const double phi = (spec.phi0_deg + rng.Uniform(0, spec.arc_deg)) * kDeg;
    const double z = rng.Uniform(-spec.length / 2, spec.length / 2);
    const Vec3 n = std::cos(phi) * e1 + std::sin(phi) * e2;
    const Vec3 p = s.truth.point + z * s.truth.axis + s.truth.radius * n;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    s.surface.push_back(p);
    s.normals.push_back(n);
    s.points.push_back(p + spec.sigma * Vec3(rng.Normal(), rng.Normal(), rng.Normal()));
  }
  s.inlier.assign(s.points.size(), 1);
  const auto outliers = static_cast<long>(std::lround(spec.outlier_fraction * spec.points));
  for (long k = 0; k < outliers; ++k) {
    std::size_t i;
    do {
      i = static_cast<std::size_t>(rng.Below(static_cast<std::uint64_t>(spec.points)));
    } while (!s.inlier[i]);
    s.inlier[i] = 0;
    s.points[i] = Vec3(rng.Uniform(lo.x() - 5, hi.x() + 5), rng.Uniform(lo.y() - 5, hi.y() + 5),
                       rng.Uniform(lo.z() - 5, hi.z() + 5));
    s.normals[i] = RandomUnit(rng);
  }
  Points3 surface;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (s.inlier[i]) surface.push_back(s.surface[i]);
  s.surface.swap(surface);
  return s;
}

CramerRao CylinderCramerRao(const cylinder::Cylinder& truth, const Points3& surface, double sigma) {
  const cylinder::FitBound fb = cylinder::Bound(truth, surface, sigma);
  CramerRao b;
  b.axis_dist_mm = fb.axis_point_sd_mm;
  b.angle_deg = fb.axis_sd_deg;
  b.radius_mm = fb.radius_sd_mm;
  return b;
}

CylinderErrors CompareCylinders(const cylinder::Cylinder& truth, const cylinder::Cylinder& fit,
                                const Points3& surface) {
  CylinderErrors e;
  const Vec3 a = truth.axis.normalized();
  const Vec3 c = cylinder::Centroid(surface);
  const Vec3 p = truth.point + a * a.dot(c - truth.point);
  e.angle_deg = cylinder::AxisAngle(truth.axis, fit.axis) / kDeg;
  e.axis_dist_mm = cylinder::DistanceToAxis(fit, p);
  e.radius_err_mm = fit.radius - truth.radius;
  return e;
}

std::vector<Record> RunCylinderArcs(const CylinderSuiteOptions& o, std::ostream* progress) {
  std::vector<std::string> methods = o.methods;
  if (methods.empty()) methods = cylinder::Fitters().Names();
  for (const auto& m : methods) cylinder::Fitters().Get(m);  // unknown names fail first
  std::vector<Record> recs;
  long long cases = 0;
  for (double arc : o.arcs) {
    for (double sigma : o.sigmas) {
      for (double out : o.outliers) {
        std::ostringstream name;
        name << "cylinder_arcs/arc" << arc << "_s" << sigma << "_o" << out;
        const std::string dataset = name.str();
        for (int inst = 0; inst < o.instances; ++inst) {
          const long long case_index = cases++;
          if (!o.shard.Take(case_index)) continue;
          Rng rng(DeriveSeed(o.seed, dataset, static_cast<std::uint64_t>(inst)));
          CylinderScanSpec spec;
          spec.truth.radius = 156.734 * rng.Uniform(0.3, 1.5);
          spec.truth.axis = RandomUnit(rng);
          spec.truth.point = RandomUnit(rng) * rng.Uniform(0, 1000);
          spec.arc_deg = arc;
          spec.length = 100;
          spec.phi0_deg = rng.Uniform(0, 360);
          spec.points = o.points;
          spec.sigma = sigma;
          spec.outlier_fraction = out;
          const CylinderScan scan = SampleCylinderScan(spec, rng.NextU64());
          const CramerRao crb = CylinderCramerRao(scan.truth, scan.surface, sigma);
          for (const auto& m : methods) {
            cylinder::Options opt;
            opt.seed = o.seed;
            const cylinder::Result r = cylinder::Fitters().Get(m).Fit(scan.points, nullptr, opt);
            Record rec;
            rec.family = "cylinder";
            rec.method = m;
            rec.dataset = dataset;
            rec.seed = o.seed;
            rec.instance = inst;
            rec.termination = std::string(ToString(r.summary.termination));
            rec.seconds = r.summary.seconds;
            rec.metrics["arc_deg"] = arc;
            rec.metrics["sigma_mm"] = sigma;
            rec.metrics["outliers"] = out;
            rec.metrics["n"] = static_cast<double>(scan.points.size());
            rec.metrics["radius_true"] = scan.truth.radius;
            rec.metrics["offset_mm"] = cylinder::Canonical(scan.truth, Vec3::Zero()).point.norm();
            rec.metrics["crb_angle_deg"] = crb.angle_deg;
            rec.metrics["crb_dist_mm"] = crb.axis_dist_mm;
            rec.metrics["crb_radius_mm"] = crb.radius_mm;
            if (IsUsable(r.summary.termination)) {
              const CylinderErrors e = CompareCylinders(scan.truth, r.cylinder, scan.surface);
              rec.metrics["angle_deg"] = e.angle_deg;
              rec.metrics["axis_dist_mm"] = e.axis_dist_mm;
              rec.metrics["radius_err_mm"] = e.radius_err_mm;
              rec.metrics["rms"] = r.summary.rms;
              rec.metrics["inliers"] = static_cast<double>(r.summary.inliers);
              rec.metrics["ratio_angle"] = e.angle_deg / crb.angle_deg;
              rec.metrics["ratio_dist"] = e.axis_dist_mm / crb.axis_dist_mm;
              rec.metrics["ratio_radius"] = std::fabs(e.radius_err_mm) / crb.radius_mm;
            } else {
              for (const char* k : {"angle_deg", "axis_dist_mm", "radius_err_mm", "rms",
                                    "ratio_angle", "ratio_dist", "ratio_radius"})
                rec.metrics[k] = std::nan("");
              rec.labels["message"] = r.summary.message;
            }
            rec.case_index = case_index;
            recs.push_back(rec);
          }
          if (progress) *progress << dataset << " #" << inst << " done\n";
        }
      }
    }
  }
  SetCases(&recs, cases);
  return recs;
}

}  // namespace castbench::bench
