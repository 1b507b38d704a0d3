#include "benchmarks/segmentation_accuracy.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <unordered_map>

#include "algorithms/circle/fit3d.h"
#include "algorithms/core/timer.h"
#include "algorithms/cylinder/robust_least_squares.h"
#include "algorithms/normals/normals.h"
#include "algorithms/plane/fitter.h"
#include "benchmarks/cylinder_accuracy.h"
#include "datasets/fit4cad.h"
#include "generators/depth_camera.h"
#include "generators/scenes.h"

namespace castbench::bench {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double AngleDeg(const Vec3& a, const Vec3& b) {
  const double c = std::min(1.0, std::fabs(a.normalized().dot(b.normalized())));
  return std::acos(c) * 180 / kPi;
}

// The Cramer-Rao bound (degrees) of a plane normal fitted to pts, at sigma = their RMS
// distance from the true plane t: the tilt's covariance sigma^2 (sum q q^T)^-1, q the points'
// in-plane offsets from their centroid, and the angle's bound the root of its trace. -1 for
// fewer than 3 points, collinear points or no residual.
double PlaneNormalBoundDeg(const Points3& pts, const TruthPrimitive& t) {
  if (pts.size() < 3) return -1;
  Vec3 mean = Vec3::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Vec3 u, v;
  circle::PlaneBasis(t.normal, &u, &v);
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  double ss2 = 0;
  for (const auto& p : pts) {
    const Eigen::Vector2d q(u.dot(p - mean), v.dot(p - mean));
    M += q * q.transpose();
    const double e = t.normal.dot(p - t.point);
    ss2 += e * e;
  }
  const double sigma2 = ss2 / static_cast<double>(pts.size());
  const double det = M.determinant();  // trace(M^-1) = trace(M) / det(M) for a 2x2 matrix
  if (!(det > 1e-12 * M.trace() * M.trace()) || !(sigma2 > 0)) return -1;
  return std::sqrt(sigma2 * M.trace() / det) * 180 / kPi;
}

double Choose2(double n) { return n * (n - 1) / 2; }

cylinder::Cylinder TruthCylinder(const TruthPrimitive& t) {
  return cylinder::Cylinder{t.point, t.axis.normalized(), t.radius};
}

std::vector<LabelledCloud> SceneClouds(const std::string& scene,
                                       const std::vector<std::pair<std::string, std::string>>& p,
                                       std::uint64_t seed, bool views, bool splice) {
  const generators::SceneInfo* info = generators::FindScene(scene);
  const auto params = generators::ResolveParams(*info, p);
  const auto scans = generators::GenerateScene(generators::BuildScene(scene, params, seed), seed);
  std::vector<TruthPrimitive> truth;
  for (const auto& s : scans.setup.part.surfaces()) {
    TruthPrimitive t;
    t.id = s.id;
    t.cylinder = s.type == generators::Surface::Type::kCylinder;
    t.inner = s.inner;
    t.point = s.point;
    t.normal = s.normal;
    t.axis = s.axis;
    t.radius = s.radius;
    truth.push_back(t);
  }
  std::vector<LabelledCloud> out;
  LabelledCloud all;
  all.name = scene + "_splice";
  all.truth = truth;
  for (std::size_t v = 0; v < scans.scans.size(); ++v) {
    const auto& sc = scans.scans[v];
    LabelledCloud c;
    c.name = scene + "_view" + std::to_string(v);
    c.truth = truth;
    for (std::size_t i = 0; i < sc.xyz.size(); ++i) {
      if (!std::isfinite(sc.xyz[i].z())) continue;
      c.points.push_back(sc.T_base_camera * sc.xyz[i].cast<double>());
      c.labels.push_back(sc.surface[i]);
    }
    normals::Options no;
    no.viewpoint = sc.T_base_camera.translation();
    c.normals = normals::EstimateNormals(c.points, no).normals;
    if (splice) {
      all.points.insert(all.points.end(), c.points.begin(), c.points.end());
      all.labels.insert(all.labels.end(), c.labels.begin(), c.labels.end());
      all.normals.insert(all.normals.end(), c.normals.begin(), c.normals.end());
    }
    if (views) out.push_back(std::move(c));
  }
  if (splice) out.push_back(std::move(all));
  return out;
}

}  // namespace

double AdjustedRandIndex(const std::vector<int>& a, const std::vector<int>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n < 2) return 1;
  std::map<std::pair<int, int>, double> nij;
  std::map<int, double> ai, bj;
  for (std::size_t i = 0; i < n; ++i) {
    nij[{a[i], b[i]}] += 1;
    ai[a[i]] += 1;
    bj[b[i]] += 1;
  }
  double sij = 0, sa = 0, sb = 0;
  for (const auto& [k, v] : nij) sij += Choose2(v);
  for (const auto& [k, v] : ai) sa += Choose2(v);
  for (const auto& [k, v] : bj) sb += Choose2(v);
  const double expected = sa * sb / Choose2(static_cast<double>(n));
  const double max_index = 0.5 * (sa + sb);
  if (max_index == expected) return 1;
  return (sij - expected) / (max_index - expected);
}

SegmentationScore ScoreSegmentation(const LabelledCloud& cloud, const segment::Result& result,
                                    std::size_t min_points, bool crb) {
  SegmentationScore s;
  const std::size_t n = cloud.points.size();
  std::vector<int> pred(n, -1);
  if (result.labels.size() == n) pred = result.labels;
  s.ari = AdjustedRandIndex(cloud.labels, pred);
  const std::size_t R = result.regions.size();
  // Contingency: per true label, per region.
  std::map<int, std::size_t> tsize;
  std::map<int, std::map<int, std::size_t>> inter;  // truth -> region -> count
  std::vector<std::size_t> rsize(R, 0), rback(R, 0);
  std::vector<std::map<int, std::size_t>> rtruth(R);
  for (std::size_t i = 0; i < n; ++i) {
    const int t = cloud.labels[i], r = pred[i];
    ++tsize[t];
    if (r >= 0) {
      ++rsize[r];
      if (t < 0) ++rback[r];
      ++rtruth[r][t];
      if (t >= 0) ++inter[t][r];
    }
  }
  std::vector<char> is_match(R, 0);
  double iou_sum = 0;
  double ratio_ss = 0, truth_ss = 0;  // sums of squared CRB ratios, and their counts
  int ratio_n = 0, truth_n = 0;
  double plane_ss = 0, plane_truth_ss = 0;  // the same for plane normals
  int plane_n = 0;
  for (const TruthPrimitive& tp : cloud.truth) {
    const auto ts = tsize.find(tp.id);
    if (ts == tsize.end() || ts->second < min_points) continue;
    SurfaceScore ss;
    ss.id = tp.id;
    ss.points = ts->second;
    ++s.true_surfaces;
    int big_parts = 0;
    for (const auto& [r, cnt] : inter[tp.id]) {
      const double iou = static_cast<double>(cnt) / static_cast<double>(ss.points + rsize[r] - cnt);
      if (iou > ss.iou) {
        ss.iou = iou;
        ss.region = r;
      }
      if (static_cast<double>(cnt) >= 0.1 * static_cast<double>(ss.points)) ++big_parts;
    }
    if (big_parts >= 2) ++s.over_segmented;
    ss.recovered = ss.iou >= 0.9;
    if (ss.region >= 0) is_match[ss.region] = 1;
    iou_sum += ss.iou;
    s.iou_min = std::min(s.iou_min, ss.iou);
    if (ss.recovered) {
      ++s.recovered;
      const segment::Region& reg = result.regions[ss.region];
      ss.type_ok = (reg.type == segment::PrimitiveType::kCylinder) == tp.cylinder;
      if (!ss.type_ok) ++s.type_errors;
      if (ss.type_ok && !tp.cylinder) {
        ss.angle_deg = AngleDeg(reg.plane.normal, tp.normal);
        ss.offset_mm = std::fabs(reg.plane.normal.dot(tp.point - reg.plane.point));
        s.plane_deg_max = std::max(s.plane_deg_max, ss.angle_deg);
        s.plane_offset_max = std::max(s.plane_offset_max, ss.offset_mm);
        if (crb) {
          Points3 pts;
          for (std::size_t i = 0; i < n; ++i)
            if (cloud.labels[i] == tp.id) pts.push_back(cloud.points[i]);
          const double bound = PlaneNormalBoundDeg(pts, tp);
          const plane::Result tls = plane::Fitters().Get("least_squares").Fit(pts, {});
          if (bound > 0 && IsUsable(tls.summary.termination)) {
            ss.ratio_angle = ss.angle_deg / bound;
            ss.truth_ratio_angle = AngleDeg(tls.plane.normal, tp.normal) / bound;
            s.plane_ratio_max = std::max(s.plane_ratio_max, ss.ratio_angle);
            plane_ss += ss.ratio_angle * ss.ratio_angle;
            plane_truth_ss += ss.truth_ratio_angle * ss.truth_ratio_angle;
            ++plane_n;
          }
        }
      } else if (ss.type_ok) {
        ss.kind_ok = reg.inner == tp.inner;
        if (!ss.kind_ok) ++s.kind_errors;
        const cylinder::Cylinder truth = TruthCylinder(tp);
        // The truth-labelled points projected onto the true cylinder: the surface of the CRB.
        Points3 surf, raw;
        double ss2 = 0;
        for (std::size_t i = 0; i < n; ++i) {
          if (cloud.labels[i] != tp.id) continue;
          raw.push_back(cloud.points[i]);
          const Vec3 d = cloud.points[i] - truth.point;
          const Vec3 ax = d.dot(truth.axis) * truth.axis;
          const Vec3 rad = d - ax;
          const double rn = rad.norm();
          if (rn > 0) surf.push_back(truth.point + ax + truth.radius * rad / rn);
          const double res = rn - truth.radius;
          ss2 += res * res;
        }
        const CylinderErrors e = CompareCylinders(truth, reg.cylinder, surf);
        ss.angle_deg = e.angle_deg;
        ss.offset_mm = e.axis_dist_mm;
        ss.radius_mm = std::fabs(e.radius_err_mm);
        s.cyl_deg_max = std::max(s.cyl_deg_max, ss.angle_deg);
        s.cyl_axis_max = std::max(s.cyl_axis_max, ss.offset_mm);
        s.cyl_radius_max = std::max(s.cyl_radius_max, ss.radius_mm);
        if (crb && surf.size() >= 6) {
          const double sigma = std::sqrt(ss2 / static_cast<double>(raw.size()));
          const CramerRao b = CylinderCramerRao(truth, surf, sigma);
          auto ratio = [](double err, double bound) { return bound > 0 ? err / bound : -1.0; };
          ss.ratio_angle = ratio(ss.angle_deg, b.angle_deg);
          ss.ratio_offset = ratio(ss.offset_mm, b.axis_dist_mm);
          ss.ratio_radius = ratio(ss.radius_mm, b.radius_mm);
          s.ratio_max = std::max({s.ratio_max, ss.ratio_angle, ss.ratio_offset, ss.ratio_radius});
          for (double q : {ss.ratio_angle, ss.ratio_offset, ss.ratio_radius})
            if (q >= 0) {
              ratio_ss += q * q;
              ++ratio_n;
            }
          const cylinder::Result tf = cylinder::RobustLeastSquares().Fit(raw, nullptr, {});
          if (IsUsable(tf.summary.termination)) {
            const CylinderErrors te = CompareCylinders(truth, tf.cylinder, surf);
            ss.truth_ratio_angle = ratio(te.angle_deg, b.angle_deg);
            ss.truth_ratio_offset = ratio(te.axis_dist_mm, b.axis_dist_mm);
            ss.truth_ratio_radius = ratio(std::fabs(te.radius_err_mm), b.radius_mm);
            s.truth_ratio_max = std::max({s.truth_ratio_max, ss.truth_ratio_angle,
                                          ss.truth_ratio_offset, ss.truth_ratio_radius});
            for (double q : {ss.truth_ratio_angle, ss.truth_ratio_offset, ss.truth_ratio_radius})
              if (q >= 0) {
                truth_ss += q * q;
                ++truth_n;
              }
          }
        }
      }
    }
    s.surfaces.push_back(ss);
  }
  if (s.true_surfaces > 0) s.iou_mean = iou_sum / s.true_surfaces;
  if (ratio_n > 0) s.ratio_rms = std::sqrt(ratio_ss / ratio_n);
  if (truth_n > 0) s.truth_ratio_rms = std::sqrt(truth_ss / truth_n);
  if (plane_n > 0) {
    s.plane_ratio_rms = std::sqrt(plane_ss / plane_n);
    s.plane_truth_ratio_rms = std::sqrt(plane_truth_ss / plane_n);
  }
  for (std::size_t r = 0; r < R; ++r) {
    int big = 0;
    for (const auto& [t, cnt] : rtruth[r]) {
      if (t < 0) continue;
      const auto ts = tsize.find(t);
      if (static_cast<double>(cnt) >= 0.1 * static_cast<double>(ts->second)) ++big;
    }
    if (big >= 2) ++s.under_segmented;
    if (is_match[r]) continue;
    if (2 * rback[r] > rsize[r] && result.regions[r].type == segment::PrimitiveType::kPlane) {
      ++s.background_regions;
      continue;
    }
    // A true surface too small to be scored, found: its majority surface, IoU >= 0.5, the
    // same primitive. Not spurious (a 6 mm bore with 1,900 points in the view is a find).
    {
      int major = -1;
      std::size_t major_cnt = 0;
      for (const auto& [t, cnt] : rtruth[r])
        if (t >= 0 && cnt > major_cnt) {
          major = t;
          major_cnt = cnt;
        }
      const TruthPrimitive* tp = nullptr;
      for (const auto& t : cloud.truth)
        if (t.id == major) tp = &t;
      if (tp != nullptr) {
        const double ts = static_cast<double>(tsize.find(major)->second);
        const double cnt = static_cast<double>(major_cnt);
        const bool same_type =
            (result.regions[r].type == segment::PrimitiveType::kCylinder) == tp->cylinder;
        if (same_type && cnt / (ts + static_cast<double>(rsize[r]) - cnt) >= 0.5) {
          ++s.small_surfaces;
          continue;
        }
      }
    }
    ++s.spurious;
    s.spurious_max_points = std::max(s.spurious_max_points, rsize[r]);
  }
  return s;
}

std::vector<LabelledCloud> CastingClouds(
    const std::vector<std::pair<std::string, std::string>>& params, std::uint64_t seed, bool views,
    bool splice) {
  return SceneClouds("casting", params, seed, views, splice);
}

std::vector<LabelledCloud> PaperCylinderClouds(
    const std::vector<std::pair<std::string, std::string>>& params, std::uint64_t seed) {
  return SceneClouds("paper-cylinders", params, seed, true, false);
}

Record SegmentationRecord(const std::string& method, const std::string& dataset, std::uint64_t seed,
                          long long instance, const segment::Result& result,
                          const SegmentationScore& s) {
  Record rec;
  rec.family = "segment";
  rec.method = method;
  rec.dataset = dataset;
  rec.seed = seed;
  rec.instance = instance;
  rec.termination = std::string(ToString(result.summary.termination));
  rec.seconds = result.summary.seconds;
  auto& m = rec.metrics;
  m["points"] = static_cast<double>(result.summary.input_points);
  m["regions"] = static_cast<double>(result.regions.size());
  m["true_surfaces"] = s.true_surfaces;
  m["recovered"] = s.recovered;
  m["over_segmented"] = s.over_segmented;
  m["under_segmented"] = s.under_segmented;
  m["spurious"] = s.spurious;
  m["small_surfaces"] = s.small_surfaces;
  m["spurious_max_points"] = static_cast<double>(s.spurious_max_points);
  m["background_regions"] = s.background_regions;
  m["kind_errors"] = s.kind_errors;
  m["type_errors"] = s.type_errors;
  m["ari"] = s.ari;
  m["iou_min"] = s.iou_min;
  m["iou_mean"] = s.iou_mean;
  m["plane_deg_max"] = s.plane_deg_max;
  m["plane_offset_max"] = s.plane_offset_max;
  m["cyl_deg_max"] = s.cyl_deg_max;
  m["cyl_axis_max"] = s.cyl_axis_max;
  m["cyl_radius_max"] = s.cyl_radius_max;
  m["crb_ratio_max"] = s.ratio_max;
  m["truth_crb_ratio_max"] = s.truth_ratio_max;
  m["plane_crb_ratio_max"] = s.plane_ratio_max;
  m["plane_crb_ratio_rms"] = s.plane_ratio_rms;
  m["truth_plane_crb_ratio_rms"] = s.plane_truth_ratio_rms;
  m["crb_ratio_rms"] = s.ratio_rms;
  m["truth_crb_ratio_rms"] = s.truth_ratio_rms;
  m["noise"] = result.summary.noise;
  m["epsilon"] = result.summary.epsilon;
  return rec;
}

std::vector<Record> RunSegmentationSuite(const SegmentationSuiteOptions& o,
                                         std::ostream* progress) {
  std::vector<std::string> methods = o.methods;
  if (methods.empty()) methods = segment::Segmenters().Names();
  std::vector<Record> out;
  long long instance = 0;
  for (std::uint64_t seed : o.seeds)
    for (double placement : o.placements)
      for (double angle : o.view_angles)
        for (double noise : o.noises)
          for (double spacing : o.spacings)
            for (int sampling : o.samplings) {
              if (!o.shard.Take(instance)) {
                ++instance;
                continue;
              }
              const auto clouds = CastingClouds({{"placement", Fmt(placement)},
                                                 {"view_angle", Fmt(angle)},
                                                 {"noise", Fmt(noise)},
                                                 {"spacing", Fmt(spacing)},
                                                 {"sampling", std::to_string(sampling)}},
                                                seed, true, o.splice);
              for (const auto& c : clouds) {
                const std::string ds = c.name + "_p" + Fmt(placement) + "_a" + Fmt(angle) + "_n" +
                                       Fmt(noise) + "_s" + Fmt(spacing) +
                                       generators::SamplingSuffix(static_cast<generators::Sampling>(
                                           std::clamp(sampling, 0, 2)));
                for (const auto& m : methods) {
                  segment::Options so;
                  so.seed = seed;
                  const segment::Result r = segment::Segmenters().Get(m).Segment(
                      c.points, c.normals.empty() ? nullptr : &c.normals, so);
                  const SegmentationScore s = ScoreSegmentation(c, r, o.min_points);
                  out.push_back(SegmentationRecord(m, ds, seed, instance, r, s));
                  out.back().case_index = instance;
                  if (progress)
                    *progress << m << " " << ds << ": " << s.recovered << "/" << s.true_surfaces
                              << " recovered, spurious " << s.spurious << " (max "
                              << s.spurious_max_points << "), small surfaces found "
                              << s.small_surfaces << ", ari " << s.ari << ", " << r.summary.seconds
                              << " s\n";
                  // The surfaces missed: the best IoU any region reached, and that region.
                  if (progress)
                    for (const auto& ss : s.surfaces)
                      if (ss.points >= o.min_points && !ss.recovered)
                        *progress << "  surface " << ss.id << " (" << ss.points
                                  << " points) not recovered: IoU " << ss.iou << " with region "
                                  << ss.region << "\n";
                }
              }
              ++instance;
            }
  SetCases(&out, instance);
  return out;
}

// --- Fit4CAD --------------------------------------------------------------------------------

LabelledCloud ReadFit4Cad(const std::string& dir, const std::string& name) {
  const datasets::Fit4CadCloud f = datasets::ReadFit4Cad(dir, name);
  LabelledCloud c;
  c.name = name;
  c.points = f.points;
  c.labels = f.label;
  for (std::size_t k = 0; k < f.primitives.size(); ++k) {
    const auto& p = f.primitives[k];
    if (p.type != "Plane" && p.type != "Cylinder") continue;
    TruthPrimitive t;
    t.id = static_cast<int>(k);
    t.cylinder = p.type == "Cylinder";
    t.point = p.point;
    t.normal = p.normal;
    t.axis = p.axis;
    t.radius = p.radius;
    c.truth.push_back(t);
  }
  return c;
}

std::vector<std::string> Fit4CadClouds(const std::string& dir) {
  return datasets::ListFit4Cad(dir);
}

segment::Options Fit4CadOptions(const LabelledCloud& cloud) {
  segment::Options o;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& p : cloud.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  o.epsilon = cloud.points.empty() ? 0 : 1e-3 * (hi - lo).norm();
  o.min_points = std::max<std::size_t>(20, cloud.points.size() / 100);
  // Fit4CAD's primitives are the CAD model's faces: coplanar faces are separate primitives
  // (PC36 has four such pairs), so regions that do not touch stay apart.
  o.merge_disjoint = false;
  return o;
}

Fit4CadScore ScoreFit4Cad(const LabelledCloud& cloud, const segment::Result& result) {
  Fit4CadScore s;
  const std::size_t n = cloud.points.size();
  const double min_share = 0.02 * static_cast<double>(n);
  std::map<int, std::size_t> tsize;
  for (int l : cloud.labels) ++tsize[l];
  std::vector<std::map<int, std::size_t>> inter(result.regions.size());
  for (std::size_t i = 0; i < n && i < result.labels.size(); ++i)
    if (result.labels[i] >= 0) ++inter[result.labels[i]][cloud.labels[i]];
  std::vector<char> real(result.regions.size(), 0);
  for (const TruthPrimitive& tp : cloud.truth) {
    const double ts = static_cast<double>(tsize[tp.id]);
    if (ts < min_share) continue;
    ++s.truth;
    bool ok = false;
    for (std::size_t r = 0; r < result.regions.size() && !ok; ++r) {
      const auto it = inter[r].find(tp.id);
      if (it == inter[r].end()) continue;
      const double cnt = static_cast<double>(it->second);
      const double iou = cnt / (ts + static_cast<double>(result.regions[r].indices.size()) - cnt);
      if (iou < 0.5) continue;
      const segment::Region& reg = result.regions[r];
      if ((reg.type == segment::PrimitiveType::kCylinder) != tp.cylinder) continue;
      const double ang = tp.cylinder ? AngleDeg(reg.cylinder.axis, tp.axis)
                                     : AngleDeg(reg.plane.normal, tp.normal);
      const double rel = tp.cylinder ? std::fabs(reg.cylinder.radius - tp.radius) / tp.radius : 0;
      if (ang <= 0.5 && rel <= 0.005) {
        ok = true;
        real[r] = 1;
        s.angle_deg_max = std::max(s.angle_deg_max, ang);
        s.radius_rel_max = std::max(s.radius_rel_max, rel);
      }
    }
    if (ok) ++s.recovered;
  }
  for (std::size_t r = 0; r < result.regions.size(); ++r) {
    if (static_cast<double>(result.regions[r].indices.size()) < min_share) continue;
    ++s.reported;
    if (real[r]) ++s.real;
  }
  s.recall = s.truth > 0 ? static_cast<double>(s.recovered) / s.truth : 1;
  s.precision = s.reported > 0 ? static_cast<double>(s.real) / s.reported : 1;
  return s;
}

std::vector<Record> RunFit4CadSuite(const std::string& dir, const std::vector<std::string>& ms,
                                    std::ostream* progress, const Shard& shard) {
  std::vector<std::string> methods = ms;
  if (methods.empty()) methods = segment::Segmenters().Names();
  std::vector<Record> out;
  long long instance = 0;
  for (const std::string& name : Fit4CadClouds(dir)) {
    if (!shard.Take(instance)) {
      ++instance;
      continue;
    }
    const LabelledCloud c = ReadFit4Cad(dir, name);
    for (const auto& m : methods) {
      const segment::Options so = Fit4CadOptions(c);
      const segment::Result r = segment::Segmenters().Get(m).Segment(c.points, nullptr, so);
      const Fit4CadScore f = ScoreFit4Cad(c, r);
      Record rec;
      rec.family = "segment";
      rec.method = m;
      rec.dataset = "fit4cad_" + name;
      rec.instance = instance;
      rec.case_index = instance;
      rec.termination = std::string(ToString(r.summary.termination));
      rec.seconds = r.summary.seconds;
      rec.metrics["points"] = static_cast<double>(c.points.size());
      rec.metrics["truth"] = f.truth;
      rec.metrics["recovered"] = f.recovered;
      rec.metrics["reported"] = f.reported;
      rec.metrics["real"] = f.real;
      rec.metrics["recall"] = f.recall;
      rec.metrics["precision"] = f.precision;
      rec.metrics["angle_deg_max"] = f.angle_deg_max;
      rec.metrics["radius_rel_max"] = f.radius_rel_max;
      out.push_back(rec);
      if (progress)
        *progress << m << " " << name << ": recall " << f.recovered << "/" << f.truth
                  << ", precision " << f.real << "/" << f.reported << ", " << r.summary.seconds
                  << " s\n";
    }
    ++instance;
  }
  SetCases(&out, instance);
  return out;
}

}  // namespace castbench::bench
