#include "benchmarks/fit4cad_holes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "algorithms/core/timer.h"
#include "algorithms/holes/holes.h"
#include "algorithms/normals/normals.h"

namespace castbench::bench {

std::vector<Fit4CadHole> Fit4CadThroughHoles(const datasets::Fit4CadCloud& cloud) {
  std::vector<Fit4CadHole> out;
  for (const auto& p : cloud.primitives) {
    if (p.type != "Cylinder" || p.indices.size() < 20 || !(p.radius > 0)) continue;
    const Vec3 a = p.axis.normalized();
    const Vec3 u = a.unitOrthogonal(), v = a.cross(u);
    double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
    bool sector[36] = {};
    for (int i : p.indices) {
      const Vec3 d = cloud.points[static_cast<std::size_t>(i)] - p.point;
      const double t = a.dot(d);
      t0 = std::min(t0, t);
      t1 = std::max(t1, t);
      const double phi = std::atan2(v.dot(d), u.dot(d)) + 3.141592653589793;
      sector[std::min(35, static_cast<int>(phi / (2 * 3.141592653589793) * 36))] = true;
    }
    if (!std::all_of(std::begin(sector), std::end(sector), [](bool s) { return s; })) continue;
    bool inside = false;
    for (const auto& q : cloud.points) {
      const Vec3 d = q - p.point;
      const double t = a.dot(d);
      if (t >= t0 && t <= t1 && (d - t * a).norm() < 0.9 * p.radius) {
        inside = true;
        break;
      }
    }
    if (inside) continue;
    Fit4CadHole h;
    h.point = p.point + a * 0.5 * (t0 + t1);
    h.axis = a;
    h.radius = p.radius;
    h.length = t1 - t0;
    out.push_back(h);
  }
  return out;
}

std::vector<Record> RunFit4CadHolesSuite(const std::string& dir, const std::vector<std::string>& ps,
                                         const std::vector<std::string>& clouds,
                                         std::ostream* progress, const Shard& shard) {
  std::vector<std::string> pipelines = ps;
  if (pipelines.empty()) pipelines = {"castbench", "pcl_peer"};
  for (const auto& p : pipelines) holes::Pipelines().Get(p);  // unknown names throw first
  const std::vector<std::string> names = clouds.empty() ? datasets::ListFit4Cad(dir) : clouds;
  std::vector<Record> out;
  long long instance = 0;
  for (const std::string& name : names) {
    if (!shard.Take(instance)) {
      ++instance;
      continue;
    }
    const datasets::Fit4CadCloud c = datasets::ReadFit4Cad(dir, name);
    const std::vector<Fit4CadHole> truth = Fit4CadThroughHoles(c);
    for (const auto& pipeline : pipelines) {
      const Stopwatch watch;
      const holes::Result r = holes::Pipelines().Get(pipeline).Detect(c.points, holes::Options{});
      const double seconds = watch.Seconds();
      const std::vector<holes::Hole> none;
      const std::vector<holes::Hole>& reported_holes =
          IsUsable(r.summary.termination) ? r.holes : none;
      std::size_t found = 0, real = 0, from_rim = 0;
      double err_sum = 0, err_max = 0, off_max = 0, axis_max = 0;
      for (const auto& t : truth) {
        const holes::Hole* best = nullptr;
        double best_off = std::numeric_limits<double>::infinity();
        for (const auto& h : reported_holes) {
          const double off = (h.center - t.point).cross(t.axis).norm();
          if (normals::AngleDeg(h.axis, t.axis, true) <= 5 && off <= 0.25 * t.radius &&
              off < best_off) {
            best = &h;
            best_off = off;
          }
        }
        if (!best) continue;
        ++found;
        const double e = std::abs(best->diameter / 2 - t.radius);
        err_sum += e;
        err_max = std::max(err_max, e);
        off_max = std::max(off_max, best_off);
        axis_max = std::max(axis_max, normals::AngleDeg(best->axis, t.axis, true));
        from_rim += best->axis_source == "face";
      }
      const std::size_t reported = reported_holes.size();
      for (const auto& h : reported_holes) {
        const double rh = h.diameter / 2;
        real += std::any_of(c.primitives.begin(), c.primitives.end(), [&](const auto& p) {
          return p.type == "Cylinder" && normals::AngleDeg(h.axis, p.axis, true) <= 5 &&
                 (h.center - p.point).cross(p.axis.normalized()).norm() <= 0.25 * rh &&
                 std::abs(p.radius - rh) <= 0.25 * rh;
        });
      }
      Record rec;
      rec.family = "holes";
      rec.method = pipeline;
      rec.dataset = "fit4cad_" + name;
      rec.instance = instance;
      rec.case_index = instance;
      rec.termination = std::string(ToString(r.summary.termination));
      rec.seconds = seconds;
      rec.metrics["points"] = static_cast<double>(c.points.size());
      rec.metrics["spacing"] = r.summary.spacing;
      rec.metrics["expected"] = static_cast<double>(truth.size());
      rec.metrics["found"] = static_cast<double>(found);
      rec.metrics["reported"] = static_cast<double>(reported);
      rec.metrics["real"] = static_cast<double>(real);
      rec.metrics["recall"] =
          truth.empty() ? 1.0 : static_cast<double>(found) / static_cast<double>(truth.size());
      rec.metrics["precision"] =
          reported == 0 ? 1.0 : static_cast<double>(real) / static_cast<double>(reported);
      rec.metrics["radius_err_mean"] = found ? err_sum / static_cast<double>(found) : 0.0;
      rec.metrics["radius_err_max"] = err_max;
      rec.metrics["center_off_max"] = off_max;
      rec.metrics["axis_deg_max"] = axis_max;
      rec.metrics["from_rim"] = static_cast<double>(from_rim);
      out.push_back(rec);
      if (progress)
        *progress << pipeline << " " << name << ": " << found << "/" << truth.size()
                  << " through holes, " << real << "/" << reported << " real, radius error max "
                  << err_max << " mm, " << seconds << " s\n";
    }
    ++instance;
  }
  SetCases(&out, instance);
  return out;
}

}  // namespace castbench::bench
