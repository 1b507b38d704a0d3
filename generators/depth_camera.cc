#include "generators/depth_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "algorithms/core/rng.h"
#include "algorithms/core/threads.h"

namespace castbench::generators {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Dropout probability for an incidence angle with cosine c.
double GrazingDrop(const CameraModel& cam, double c) {
  const double a = std::acos(std::clamp(c, -1.0, 1.0)) / kDeg;
  if (a <= cam.grazing_start) return 0;
  if (a >= cam.grazing_max) return 1;
  return (a - cam.grazing_start) / (cam.grazing_max - cam.grazing_start);
}

struct RowContext {
  const Part* part;
  const Background* table;
  const CameraModel* cam;
  const std::vector<MultipathCluster>* clusters;
  Isometry3 T;
  Vec3 projector;
  std::uint64_t seed;
  Scan* scan;
};

void ScanRow(const RowContext& c, int row) {
  const CameraModel& cam = *c.cam;
  const Part& part = *c.part;
  Rng rng(DeriveSeed(c.seed, "row", static_cast<std::uint64_t>(row)));
  const bool line = cam.sampling == Sampling::kLineScanner;
  const bool jittered = cam.sampling == Sampling::kJittered;
  // The line scanner's laser origin for this profile (sweep frame) and its camera.
  const Vec3 laser(0, (row + 0.5 - cam.K.height / 2.0) * cam.profile_spacing, 0);
  const Vec3 o = line ? Vec3(c.T * laser) : Vec3(c.T.translation());
  const Vec3 checker = line ? Vec3(c.T * Vec3(laser + Vec3(0, cam.baseline, 0))) : c.projector;
  const Eigen::Matrix3d R = c.T.linear();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double footprint = 1.0 / cam.K.fx;  // point spacing per mm of depth
  for (int col = 0; col < cam.K.width; ++col) {
    const std::size_t idx = static_cast<std::size_t>(row) * cam.K.width + col;
    // Every pixel draws the same number of variates, so streams never depend on geometry.
    const double u_drop = rng.Uniform(), u_drop_p = rng.Uniform(), u_out = rng.Uniform();
    const double u_out_t = rng.Uniform(), u_mp = rng.Uniform(), u_mp_t = rng.Uniform();
    const double gauss = rng.Normal();
    double px = col + 0.5, py = row + 0.5;
    if (jittered) px = col + rng.Uniform(), py = row + rng.Uniform();
    const Vec3 dir_cam((px - cam.K.cx) / cam.K.fx, line ? 0.0 : (py - cam.K.cy) / cam.K.fy, 1.0);
    const double dir_len = dir_cam.norm();
    const Vec3 d = R * (dir_cam / dir_len);
    const double tmax = cam.z_far * dir_len * 1.5;
    Hit hit;
    double t = std::numeric_limits<double>::infinity();
    bool on_part = part.RayCast(o, d, 0.0, tmax, &hit);
    if (on_part) t = hit.t;
    Vec3 n = Vec3::Zero();
    if (c.table->present) {
      const double dn = d.dot(c.table->normal);
      if (dn < 0) {
        const double tt = (c.table->point - o).dot(c.table->normal) / dn;
        if (tt > 0 && tt < t) {
          t = tt;
          on_part = false;
          n = c.table->normal;
        }
      }
    }
    float x = nan, y = nan, z = nan;
    std::int32_t label = -1;
    std::uint8_t border = 0;
    bool valid = std::isfinite(t);
    double depth = t / dir_len;
    Vec3 p = o + t * d;
    if (valid) valid = depth >= cam.z_near && depth <= cam.z_far;
    // A face that is not a surface (a cutter's cap outside the material) is never reported.
    if (valid && on_part && hit.surface < 0) valid = false;
    if (valid && on_part) n = part.Normal(hit, p);
    if (valid) valid = u_drop >= GrazingDrop(cam, -d.dot(n));
    if (valid) {
      // The projector must light the point (the line scanner's camera must see it): not
      // shadowed, not grazing.
      const Vec3 q = p - checker;
      const double L = q.norm();
      const Vec3 dp = q / L;
      valid = u_drop_p >= GrazingDrop(cam, -dp.dot(n));
      Hit block;
      if (valid && part.RayCast(checker, dp, 0.0, L - 1e-3, &block)) valid = false;
    }
    PointKind kind = PointKind::kInvalid;
    if (valid) {
      kind = on_part ? PointKind::kPart : PointKind::kBackground;
      if (on_part) {
        label = hit.surface;
        const double spacing =
            line ? std::max(depth * footprint, cam.profile_spacing) : depth * footprint;
        border = part.BorderDistance(hit, p) <= spacing ? 1 : 0;
      }
      double zn = depth + DepthSigma(cam, depth) * gauss;
      if (u_out < cam.outlier_rate) {
        zn = depth + (2 * u_out_t - 1) * cam.outlier_range;
        label = -1;
        border = 0;
        kind = PointKind::kOutlier;
      }
      Vec3 pc = dir_cam * zn;
      if (line) pc += laser;
      x = static_cast<float>(pc.x()), y = static_cast<float>(pc.y()),
      z = static_cast<float>(pc.z());
    }
    // Multiple reflections inside bores: the pixel reports a point floating in the void.
    for (const auto& m : *c.clusters) {
      const Vec3 oc = m.center - o;
      const double tc = oc.dot(d);
      const double miss2 = oc.squaredNorm() - tc * tc;
      if (tc <= 0 || miss2 >= m.radius * m.radius || tc > t) continue;
      if (u_mp >= cam.multipath_fill) break;
      const double half = std::sqrt(m.radius * m.radius - miss2);
      const double tm = tc + (2 * u_mp_t - 1) * half;
      if (tm / dir_len < cam.z_near || tm / dir_len > cam.z_far) break;
      Vec3 pc = dir_cam * (tm / dir_len);
      if (line) pc += laser;
      x = static_cast<float>(pc.x()), y = static_cast<float>(pc.y()),
      z = static_cast<float>(pc.z());
      label = -1;
      border = 0;
      kind = PointKind::kMultipath;
      break;
    }
    Scan& s = *c.scan;
    s.xyz[idx] = Eigen::Vector3f(x, y, z);
    s.surface[idx] = label;
    s.boundary[idx] = border;
    s.kind[idx] = kind;
  }
}

}  // namespace

const char* SamplingName(Sampling s) {
  switch (s) {
    case Sampling::kLattice:
      return "lattice";
    case Sampling::kJittered:
      return "jittered";
    case Sampling::kLineScanner:
      return "line_scanner";
  }
  return "?";
}

const char* SamplingSuffix(Sampling s) {
  switch (s) {
    case Sampling::kLattice:
      return "";
    case Sampling::kJittered:
      return "_jittered";
    case Sampling::kLineScanner:
      return "_line";
  }
  return "?";
}

double PointSpacing(const CameraModel& cam, double z) {
  const double along = z / cam.K.fx;
  return cam.sampling == Sampling::kLineScanner ? std::max(along, cam.profile_spacing) : along;
}

double DepthSigma(const CameraModel& cam, double z) {
  const double r = z / cam.working_distance;
  return cam.noise * r * r;
}

std::vector<MultipathCluster> DrawMultipathClusters(const Part& part, const CameraModel& cam,
                                                    std::uint64_t seed) {
  std::vector<MultipathCluster> out;
  if (cam.multipath_clusters <= 0) return out;
  Rng rng(seed);
  for (const Hole& h : part.holes()) {
    if (h.depth < h.diameter) continue;
    const double whole = std::floor(cam.multipath_clusters);
    const int count = static_cast<int>(whole) + (rng.Uniform() < cam.multipath_clusters - whole);
    const double r = h.diameter / 2;
    const Eigen::Matrix3d F = FrameFromZ(h.axis);
    for (int k = 0; k < count; ++k) {
      const double along = rng.Uniform(0.25, 0.85) * h.depth;
      const double rho = 0.5 * r * std::sqrt(rng.Uniform());
      const double phi = rng.Uniform(0, 2 * 3.14159265358979323846);
      MultipathCluster m;
      m.center =
          h.center - along * h.axis + rho * (std::cos(phi) * F.col(0) + std::sin(phi) * F.col(1));
      m.radius = std::min(cam.multipath_radius, 0.3 * r);
      out.push_back(m);
    }
  }
  return out;
}

double RimVisibility(const Part& part, const CameraModel& cam, const Isometry3& T, const Hole& h) {
  const Surface& entry = part.surfaces().at(h.entry_surface);
  const Eigen::Matrix3d F = FrameFromZ(h.axis);
  const Isometry3 Tinv = T.inverse();
  const bool line = cam.sampling == Sampling::kLineScanner;
  constexpr int kSamples = 64;
  int seen = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double phi = 2 * 3.14159265358979323846 * k / kSamples;
    const Vec3 q0 =
        h.center + (h.diameter / 2 + 0.3) * (std::cos(phi) * F.col(0) + std::sin(phi) * F.col(1));
    // Onto the entry face along the hole's axis.
    double s = 0;
    if (entry.type == Surface::Type::kPlane) {
      const double an = h.axis.dot(entry.normal);
      if (std::abs(an) < 1e-9) continue;
      s = -(q0 - entry.point).dot(entry.normal) / an;
    } else {
      Vec3 w = q0 - entry.point, a = h.axis;
      w -= w.dot(entry.axis) * entry.axis;
      a -= a.dot(entry.axis) * entry.axis;
      const double A = a.squaredNorm(), B = w.dot(a),
                   C = w.squaredNorm() - entry.radius * entry.radius;
      const double disc = B * B - A * C;
      if (A < 1e-12 || disc < 0) continue;
      const double s1 = (-B - std::sqrt(disc)) / A, s2 = (-B + std::sqrt(disc)) / A;
      s = std::abs(s1) < std::abs(s2) ? s1 : s2;
    }
    const Vec3 q = q0 + s * h.axis;
    const Vec3 qc = Tinv * q;
    if (qc.z() < cam.z_near || qc.z() > cam.z_far) continue;
    const double u = cam.K.fx * qc.x() / qc.z() + cam.K.cx;
    if (u < 0 || u >= cam.K.width) continue;
    Vec3 o_local = Vec3::Zero(), check_local(cam.baseline, 0, 0);
    if (line) {
      const double row = qc.y() / cam.profile_spacing + cam.K.height / 2.0;
      if (row < 0 || row >= cam.K.height) continue;
      o_local = Vec3(0, qc.y(), 0);
      check_local = o_local + Vec3(0, cam.baseline, 0);
    } else {
      const double v = cam.K.fy * qc.y() / qc.z() + cam.K.cy;
      if (v < 0 || v >= cam.K.height) continue;
    }
    const Vec3 n = part.SurfaceNormal(h.entry_surface, q);
    bool ok = true;
    for (const Vec3& from : {Vec3(T * o_local), Vec3(T * check_local)}) {
      const Vec3 r = q - from;
      const double L = r.norm();
      const Vec3 d = r / L;
      if (std::acos(std::clamp(-d.dot(n), -1.0, 1.0)) / kDeg >= cam.grazing_max) ok = false;
      Hit hit;
      if (ok && part.RayCast(from, d, 0.0, L - 0.05, &hit)) ok = false;
      if (!ok) break;
    }
    seen += ok;
  }
  return static_cast<double>(seen) / kSamples;
}

Scan ScanPart(const Part& part, const Background& table, const CameraModel& cam,
              const Isometry3& T_base_camera, std::uint64_t seed, int threads) {
  Scan scan;
  scan.width = cam.K.width;
  scan.height = cam.K.height;
  scan.T_base_camera = T_base_camera;
  const std::size_t n = static_cast<std::size_t>(scan.width) * scan.height;
  scan.xyz.resize(n);
  scan.surface.assign(n, -1);
  scan.boundary.assign(n, 0);
  scan.kind.assign(n, PointKind::kInvalid);
  const auto clusters = DrawMultipathClusters(part, cam, DeriveSeed(seed, "multipath"));
  RowContext ctx{&part,     &table,        &cam,
                 &clusters, T_base_camera, T_base_camera * Vec3(cam.baseline, 0, 0),
                 seed,      &scan};
  threads = ResolveThreads(threads);  // 0: $CASTBENCH_THREADS or the cores
  threads = std::min(threads, scan.height);
  auto work = [&](int k) {
    for (int row = k; row < scan.height; row += threads) ScanRow(ctx, row);
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work, k);
  work(0);
  for (auto& th : pool) th.join();
  for (PointKind k : scan.kind) {
    scan.valid += k != PointKind::kInvalid;
    scan.on_part += k == PointKind::kPart;
    scan.background += k == PointKind::kBackground;
    scan.artefacts += k == PointKind::kOutlier || k == PointKind::kMultipath;
  }
  return scan;
}

}  // namespace castbench::generators
