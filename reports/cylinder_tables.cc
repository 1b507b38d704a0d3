#include "reports/cylinder_tables.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "algorithms/core/rng.h"
#include "algorithms/cylinder/fitter.h"
#include "algorithms/segment/segment.h"
#include "benchmarks/cylinder_accuracy.h"
#include "benchmarks/segmentation_accuracy.h"
#include "generators/scenes.h"
#include "reports/markdown.h"
#include "reports/svg.h"

namespace castbench::reports {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The paper's Table 2: the five "calibration" fits and the theoretical model.
struct PublishedFit {
  Vec3 point, direction;
  double radius;
};
const PublishedFit kPublished[5] = {
    {{-47.5874, 28.4006, 434.9910}, {59.4505, -158.6750, -985.5390}, 156.735},
    {{-47.9466, 28.7008, 434.4420}, {59.4614, -158.6250, -985.5480}, 156.733},
    {{-47.6714, 28.6181, 434.3143}, {59.4898, -158.8620, -985.1580}, 156.692},
    {{-47.2678, 28.9466, 434.2687}, {59.3765, -158.4440, -985.1930}, 156.716},
    {{-47.3197, 28.7073, 434.0594}, {59.8625, -158.3250, -985.4530}, 156.697}};
const PublishedFit kTheoretical = {
    {-47.6108, 28.2363, 434.6591}, {59.6430, -158.7892, -985.2741}, 156.734};

cylinder::Cylinder TheoreticalCylinder() {
  return {kTheoretical.point, kTheoretical.direction.normalized(), kTheoretical.radius};
}

struct Row {
  Vec3 point, direction;  // point: foot of the theoretical point; direction: |d| as printed
  double radius, angle_deg, radius_err, distance;
};

// A fit expressed as the paper prints it: the axis point nearest the theoretical axis point,
// the direction at the theoretical direction's length and sign; angle to the theoretical
// axis, radius error, and the distance of the theoretical axis point from the fitted axis.
Row MakeRow(const Vec3& point, const Vec3& direction, double radius) {
  // (The published directions are not unit vectors: about 1000 long.)
  const cylinder::Cylinder t = TheoreticalCylinder();
  Vec3 d = direction.normalized();
  if (d.dot(t.axis) < 0) d = -d;
  const cylinder::Cylinder fit = cylinder::Canonical({point, d, radius}, t.point);
  Row r;
  r.point = fit.point;
  r.direction = kTheoretical.direction.norm() * d;  // printed at the theoretical's length
  r.radius = radius;
  r.angle_deg = cylinder::AxisAngle(d, t.axis) / kDeg;
  r.radius_err = radius - t.radius;
  r.distance = cylinder::DistanceToAxis(fit, t.point);
  return r;
}

std::string V3(const Vec3& v, int digits) {
  return Fmt(v.x(), digits) + ", " + Fmt(v.y(), digits) + ", " + Fmt(v.z(), digits);
}

// The five scans of the scanner-model scene `paper-cylinders` (the theoretical cylinder in
// base coordinates, as the camera on the robot sees it), each as base-coordinate points: the
// points the camera put on the cylinder (segmented by the truth labels, as the paper
// segmented its scans before fitting) plus, with `keep_outliers`, the isolated outliers the
// camera model adds; background points are dropped. Every `stride`-th point is kept so each
// scan has about `points` points.
std::vector<Points3> PaperCylinderScans(std::uint64_t seed, int points, double outlier_rate,
                                        bool keep_outliers) {
  const auto* info = generators::FindScene("paper-cylinders");
  std::vector<std::pair<std::string, std::string>> overrides;
  if (outlier_rate >= 0) overrides.push_back({"outliers", std::to_string(outlier_rate)});
  const auto params = generators::ResolveParams(*info, overrides);
  const auto scans =
      generators::GenerateScene(generators::BuildScene("paper-cylinders", params, seed), seed);
  std::vector<Points3> out;
  for (const auto& sc : scans.scans) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < sc.xyz.size(); ++i) {
      const auto k = sc.kind[i];
      if (k == generators::PointKind::kPart ||
          (keep_outliers && k == generators::PointKind::kOutlier))
        idx.push_back(i);
    }
    const std::size_t stride = std::max<std::size_t>(1, idx.size() / std::max(1, points));
    Points3 pts;
    for (std::size_t k = 0; k < idx.size(); k += stride) {
      pts.push_back(sc.T_base_camera * sc.xyz[idx[k]].cast<double>());
    }
    out.push_back(std::move(pts));
  }
  return out;
}

// The scans projected on the plane across the theoretical axis (its point at the origin), one
// colour per scan, and the theoretical circle.
std::string CylinderScansSvg(const std::vector<Points3>& scans) {
  const cylinder::Cylinder t = TheoreticalCylinder();
  Vec3 u = Vec3::UnitX() - t.axis * t.axis.x();
  u.normalize();
  const Vec3 v = t.axis.cross(u);
  svg::Canvas c("Figure 8: the five scans of paper-cylinders across the theoretical axis");
  for (std::size_t s = 0; s < scans.size(); ++s) {
    std::vector<Eigen::Vector2d> p;
    for (const auto& x : scans[s]) p.emplace_back(u.dot(x - t.point), v.dot(x - t.point));
    c.Points(p, svg::Colour(static_cast<int>(s) + 1), 0.6, 4000);
    c.Legend("scan " + std::to_string(s + 1), svg::Colour(static_cast<int>(s) + 1));
  }
  c.Circle(Eigen::Vector2d::Zero(), t.radius, "#000000", 1.0, true);
  c.Marker(Eigen::Vector2d::Zero(), "#000000", 5);
  c.Label(Eigen::Vector2d::Zero(), "theoretical axis");
  c.Legend("theoretical circle r = 156.734 (dashed)", "#000000");
  c.ScaleBar("mm");
  return c.Render();
}

}  // namespace

std::string PaperTable2Section(const Table2Options& o, std::vector<Figure>* figures) {
  std::ostringstream md;
  md << "## Table 2 — cylinder fitting (section 4.1, Figure 8)\n\n"
     << "The paper scanned five \"theoretical cylindrical models\" with an RVC X mini depth "
        "camera and printed each fit beside the theoretical model (axis point (−47.6108, "
        "28.2363, 434.6591), direction (59.6430, −158.7892, −985.2741), radius 156.734 mm). "
        "Its scans are not published. Here: the five scans of the scanner-model scene "
        "`paper-cylinders` (castbench generate --scene paper-cylinders, seed "
     << o.seed
     << "; the camera on the robot sees a partial arc from five poses, depth noise growing "
        "with range, grazing dropout; generators/README.md), each reduced to about "
     << o.points
     << " points of the cylinder by a fixed stride (segmented by the truth "
        "labels, as the paper segmented its scans before fitting). Each method gets points "
        "only (methods that need normals estimate them).\n\n"
     << "Columns as in the paper: the fitted axis point (here the one nearest the theoretical "
        "point), the direction scaled to the theoretical direction's length (999.77), the radius; "
        "then the angle to the "
        "theoretical axis, the radius error and the distance of the theoretical axis point from "
        "the fitted axis. The published rows are the paper's five fits with the same three "
        "figures computed from its printed numbers.\n\n";
  struct Acc {
    double angle = 0, dr = 0, dist = 0, worst_angle = 0;
    int ok = 0, failed = 0;
  };
  // The main run's scans and each method's errors per scan, for the figures.
  std::vector<Points3> shown;
  std::map<std::string, std::vector<double>> fig_angle, fig_dr;
  // Runs the five scans with `outliers`; fills the detail table if given, returns the summary.
  auto run = [&](double outliers, Table* t) {
    std::map<std::string, Acc> acc;
    std::vector<std::string> order;
    auto add = [&](const std::string& name, const Row& row) {
      Acc& a = acc[name];
      a.angle += row.angle_deg;
      a.dr += std::fabs(row.radius_err);
      a.dist += row.distance;
      a.worst_angle = std::max(a.worst_angle, row.angle_deg);
      ++a.ok;
      if (t) {
        fig_angle[name].push_back(row.angle_deg);
        fig_dr[name].push_back(std::fabs(row.radius_err));
      }
    };
    order.push_back("*published*");
    for (const auto& name : cylinder::Fitters().Names()) order.push_back(name);
    const std::vector<Points3> scans =
        PaperCylinderScans(o.seed, o.points, outliers > 0 ? outliers : -1, outliers > 0);
    if (t) shown = scans;
    for (int scan = 0; scan < static_cast<int>(scans.size()) && scan < 5; ++scan) {
      struct {
        const Points3& points;
      } s{scans[scan]};
      const std::string label = std::to_string(scan + 1);
      const Row pub =
          MakeRow(kPublished[scan].point, kPublished[scan].direction, kPublished[scan].radius);
      if (t)
        t->Row({label, "*published*", V3(kPublished[scan].point, 4),
                V3(kPublished[scan].direction, 4), Fmt(pub.radius, 3), Fmt(pub.angle_deg, 4),
                Fmt(pub.radius_err, 3), Fmt(pub.distance, 4)});
      add("*published*", pub);
      for (const auto& name : cylinder::Fitters().Names()) {
        cylinder::Options opt;
        opt.seed = o.seed;
        const cylinder::Result r = cylinder::Fitters().Get(name).Fit(s.points, nullptr, opt);
        if (!IsUsable(r.summary.termination)) {
          if (t)
            t->Row({label, name, std::string(ToString(r.summary.termination)), r.summary.message,
                    "", "", "", ""});
          ++acc[name].failed;
          continue;
        }
        const Row row = MakeRow(r.cylinder.point, r.cylinder.axis, r.cylinder.radius);
        if (t)
          t->Row({label, name, V3(row.point, 4), V3(row.direction, 4), Fmt(row.radius, 3),
                  Fmt(row.angle_deg, 4), Fmt(row.radius_err, 3), Fmt(row.distance, 4)});
        add(name, row);
      }
    }
    Table sum({"method", "fits", "mean angle (°)", "worst angle (°)", "mean |Δr| (mm)",
               "mean axis distance (mm)"});
    for (const auto& name : order) {
      const Acc& a = acc[name];
      const double k = std::max(a.ok, 1);
      sum.Row({name, std::to_string(a.ok) + "/" + std::to_string(a.ok + a.failed),
               Fmt(a.angle / k, 4), Fmt(a.worst_angle, 4), Fmt(a.dr / k, 4), Fmt(a.dist / k, 4)});
    }
    return std::make_pair(sum.Markdown(), acc["*published*"]);
  };
  Table t({"scan", "method", "x, y, z (mm)", "dx, dy, dz", "r (mm)", "angle (°)", "Δr (mm)",
           "axis distance (mm)"});
  const auto [summary, published] = run(o.outliers, &t);
  md << t.Markdown() << "\n"
     << "Summary over the five scans (the paper's claim: radius error below 0.04 mm, angle "
        "between the axes below 0.4°):\n\n"
     << summary << "\n"
     << "The published fits are within " << Fmt(published.worst_angle, 3)
     << "° of the theoretical axis, their axis points " << Fmt(published.dist / 5, 2)
     << " mm from it on average. The scans are synthetic, so the recomputed rows show "
        "what each method does on data of known truth, not a re-measurement of the paper's "
        "scans.\n\n";
  if (figures) {
    md << AddFigure(figures, {"figure8_cylinder_scans.svg",
                              "Figure 8: the five cylinder scans in cross-section (along the "
                              "theoretical axis) with the theoretical circle",
                              CylinderScansSvg(shown)});
    for (const bool angle : {true, false}) {
      svg::BarChart b;
      b.title = angle ? "Table 2: angle between the fitted and the theoretical axis"
                      : "Table 2: radius error |r - 156.734|";
      b.y_label = angle ? "degrees (log)" : "mm (log)";
      b.log = true;
      for (int s = 0; s < 5; ++s) b.series.push_back("scan " + std::to_string(s + 1));
      auto& src = angle ? fig_angle : fig_dr;
      std::vector<std::string> names = {"*published*"};
      for (const auto& n : cylinder::Fitters().Names()) names.push_back(n);
      for (const auto& n : names)
        if (src.count(n)) b.groups.push_back({n == "*published*" ? "published" : n, src[n]});
      b.hlines = {
          {angle ? 0.4 : 0.04, angle ? "paper's claim: < 0.4 deg" : "paper's claim: < 0.04 mm"}};
      md << AddFigure(
          figures, {angle ? "table2_angle.svg" : "table2_radius.svg",
                    angle ? "Table 2: each method's axis angle per scan, the published fits first"
                          : "Table 2: each method's radius error per scan, the published fits "
                            "first",
                    svg::Render(b)});
    }
  }
  if (o.robustness_outliers > 0) {
    md << "The same five scans with the camera's outlier rate at "
       << Fmt(100 * o.robustness_outliers, 1)
       << " % and its outliers left in (the paper removes them first, section 2.1 formula 1): "
          "least_squares, ceres_lm and paper_gauss_newton have no outlier rejection, and "
          "nlopt_minimum_zone must by definition hold every point in its band.\n\n"
       << run(o.robustness_outliers, nullptr).first << "\n";
  }
  return md.str();
}

namespace {

// Error against noise per method at one arc, without outliers: the RMS over instances of
// `metric` (absolute), and the mean of `bound` as the Cramér–Rao line.
std::string ErrorVsNoiseSvg(const std::vector<bench::Record>& records,
                            const std::vector<std::string>& methods, double arc,
                            const std::string& metric, const std::string& bound,
                            const std::string& title, const std::string& unit) {
  svg::LinePlot plot;
  plot.title = title + " against noise, " + Fmt(arc, 0) + " deg arcs, no outliers";
  plot.x = {"depth noise sigma (mm, log)", true};
  plot.y = {unit + " (RMS over instances, log)", true};
  std::map<double, std::pair<double, int>> crb;
  for (std::size_t k = 0; k < methods.size(); ++k) {
    std::map<double, std::pair<double, int>> acc;  // sigma -> (sum of squares, count)
    for (const auto& r : records) {
      if (r.family != "cylinder" || r.method != methods[k] || r.Metric("outliers") != 0 ||
          r.Metric("arc_deg") != arc)
        continue;
      const double e = r.Metric(metric, std::nan("")), s = r.Metric("sigma_mm");
      if (k == 0) {
        crb[s].first += r.Metric(bound);
        ++crb[s].second;
      }
      if (!std::isfinite(e)) continue;
      acc[s].first += e * e;
      ++acc[s].second;
    }
    svg::Series line;
    line.name = methods[k];
    line.colour = svg::Colour(static_cast<int>(k) + 1);
    line.dashed = methods[k].rfind("pcl_", 0) == 0 || methods[k].rfind("cgal_", 0) == 0;
    for (const auto& [s, a] : acc) {
      line.x.push_back(s);
      line.y.push_back(std::sqrt(a.first / a.second));
    }
    plot.series.push_back(line);
  }
  svg::Series c;
  c.name = "Cramer-Rao bound";
  c.colour = "#000000";
  c.width = 3;
  c.markers = false;
  for (const auto& [s, a] : crb) {
    c.x.push_back(s);
    c.y.push_back(a.first / a.second);
  }
  plot.series.insert(plot.series.begin(), c);
  return svg::Render(plot);
}

}  // namespace

std::string CylinderArcsSection(const std::vector<bench::Record>& records,
                                std::vector<Figure>* figures) {
  std::vector<std::string> methods;
  std::set<double> arcs;
  for (const auto& r : records) {
    if (r.family != "cylinder") continue;
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
      methods.push_back(r.method);
    arcs.insert(r.Metric("arc_deg"));
  }
  if (methods.empty()) return "";
  auto table = [&](bool clean) {
    std::map<std::pair<std::string, double>, std::vector<const bench::Record*>> groups;
    for (const auto& r : records)
      if (r.family == "cylinder" && (r.Metric("outliers") == 0) == clean)
        groups[{r.method, r.Metric("arc_deg")}].push_back(&r);
    std::vector<std::string> header = {"method"};
    for (double a : arcs) header.push_back(Fmt(a, 0) + "° angle / radius");
    Table t(header);
    for (const auto& m : methods) {
      std::vector<std::string> row = {m};
      for (double a : arcs) {
        double sa = 0, sr = 0;
        int ok = 0, n = 0;
        for (const auto* r : groups[{m, a}]) {
          ++n;
          const double ra = r->Metric("ratio_angle", std::nan("")),
                       rr = r->Metric("ratio_radius", std::nan(""));
          if (!std::isfinite(ra) || !std::isfinite(rr)) continue;
          sa += ra * ra;
          sr += rr * rr;
          ++ok;
        }
        std::string cell =
            ok ? Fmt(std::sqrt(sa / ok), 1) + " / " + Fmt(std::sqrt(sr / ok), 1) : std::string("—");
        if (ok < n) cell += " (" + std::to_string(n - ok) + " failed)";
        row.push_back(cell);
      }
      t.Row(row);
    }
    return t.Markdown();
  };
  std::string md =
      "## Cylinder fits against the Cramér–Rao bound (suite cylinder_arcs)\n\n"
      "RMS over instances (all noise levels) of |error| / CRB standard deviation, for the "
      "axis angle and the radius; 1 is the bound.\n\n### Without outliers\n\n" +
      table(true) + "\n### With outliers (2 % and 5 %)\n\n" + table(false) + "\n";
  if (figures) {
    // The half cylinder if the suite has it, else its widest arc.
    const double arc = arcs.count(180) ? 180 : *arcs.rbegin();
    md += AddFigure(figures, {"cylinder_angle_vs_noise.svg",
                              "Cylinder axis-angle error against noise per method (" + Fmt(arc, 0) +
                                  " deg arcs), with the Cramer-Rao bound",
                              ErrorVsNoiseSvg(records, methods, arc, "angle_deg", "crb_angle_deg",
                                              "Axis angle error", "degrees")});
    md += AddFigure(figures, {"cylinder_radius_vs_noise.svg",
                              "Cylinder radius error against noise per method (" + Fmt(arc, 0) +
                                  " deg arcs), with the Cramer-Rao bound",
                              ErrorVsNoiseSvg(records, methods, arc, "radius_err_mm",
                                              "crb_radius_mm", "Radius error", "mm")});
  }
  return md;
}

}  // namespace castbench::reports

namespace castbench::reports {

std::string Table2SegmentationSection(std::uint64_t seed) {
  std::ostringstream md;
  md << "## Table 2 from automatic segmentation (issue 10)\n\n"
     << "The same scene (paper-cylinders, seed " << seed
     << "), but each scan whole: every valid point (the cylinder, the machine table behind it, "
        "the camera's outliers), segmented without labels by each segmentation method "
        "(castbench detect-features); the largest cylinder region is the fit. `truth labels` "
        "is robust_least_squares on the points the generator's labels put on the cylinder (all "
        "of them, not the stride of the table above). IoU: the region against those points.\n\n";
  const auto clouds = bench::PaperCylinderClouds({}, seed);
  Table t({"scan", "method", "points", "IoU", "r (mm)", "angle (°)", "Δr (mm)",
           "axis distance (mm)", "seconds"});
  for (std::size_t s = 0; s < clouds.size(); ++s) {
    const auto& c = clouds[s];
    const std::string label = std::to_string(s + 1);
    int cyl = -1;
    for (const auto& tp : c.truth)
      if (tp.cylinder) cyl = tp.id;
    Points3 labelled;
    for (std::size_t i = 0; i < c.points.size(); ++i)
      if (c.labels[i] == cyl) labelled.push_back(c.points[i]);
    const cylinder::Result tf =
        cylinder::Fitters().Get("robust_least_squares").Fit(labelled, nullptr, {});
    if (IsUsable(tf.summary.termination)) {
      const Row row = MakeRow(tf.cylinder.point, tf.cylinder.axis, tf.cylinder.radius);
      t.Row({label, "truth labels", std::to_string(labelled.size()), "1", Fmt(row.radius, 3),
             Fmt(row.angle_deg, 4), Fmt(row.radius_err, 3), Fmt(row.distance, 4),
             Fmt(tf.summary.seconds, 2)});
    }
    for (const auto& name : segment::Segmenters().Names()) {
      segment::Options so;
      so.seed = seed;
      const segment::Result r = segment::Segmenters().Get(name).Segment(c.points, &c.normals, so);
      int best = -1;
      for (std::size_t g = 0; g < r.regions.size(); ++g)
        if (r.regions[g].type == segment::PrimitiveType::kCylinder &&
            (best < 0 || r.regions[g].indices.size() > r.regions[best].indices.size()))
          best = static_cast<int>(g);
      if (best < 0) {
        t.Row({label, name, "no cylinder", std::string(ToString(r.summary.termination)), "", "", "",
               "", Fmt(r.summary.seconds, 2)});
        continue;
      }
      const segment::Region& g = r.regions[best];
      std::size_t inter = 0;
      for (int i : g.indices) inter += c.labels[i] == cyl;
      const double iou = static_cast<double>(inter) /
                         static_cast<double>(labelled.size() + g.indices.size() - inter);
      const Row row = MakeRow(g.cylinder.point, g.cylinder.axis, g.cylinder.radius);
      t.Row({label, name, std::to_string(g.indices.size()), Fmt(iou, 4), Fmt(row.radius, 3),
             Fmt(row.angle_deg, 4), Fmt(row.radius_err, 3), Fmt(row.distance, 4),
             Fmt(r.summary.seconds, 2)});
    }
  }
  md << t.Markdown() << "\n";
  // The casting: every view, each cylinder with >= 2000 points, default method vs truth labels.
  md << "### The casting's cylinders (scene casting, seed " << seed
     << ", every view, default method " << segment::kDefaultMethod << ")\n\n"
     << "Per true cylinder with at least 2,000 points in the view: the matched region's IoU "
        "and its errors, beside the truth-label fit (robust_least_squares on the labelled "
        "points); errors as ratios to the Cramér–Rao bound (angle / axis / radius).\n\n";
  Table ct({"view", "cylinder", "kind", "r (mm)", "points", "IoU", "kind found",
            "segmented: Δr (mm)", "angle (°)", "CRB ratios", "truth labels: CRB ratios"});
  const auto cast = bench::CastingClouds({}, seed, true, false);
  for (const auto& c : cast) {
    segment::Options so;
    so.seed = seed;
    const segment::Result r =
        segment::Segmenters().Get(segment::kDefaultMethod).Segment(c.points, &c.normals, so);
    const bench::SegmentationScore sc = bench::ScoreSegmentation(c, r, 2000, true);
    for (const auto& ss : sc.surfaces) {
      const bench::TruthPrimitive* tp = nullptr;
      for (const auto& t2 : c.truth)
        if (t2.id == ss.id) tp = &t2;
      if (tp == nullptr || !tp->cylinder) continue;
      const bool have = ss.recovered && ss.type_ok;
      ct.Row({c.name, std::to_string(ss.id), tp->inner ? "inner" : "outer", Fmt(tp->radius, 3),
              std::to_string(ss.points), Fmt(ss.iou, 4),
              have ? (r.regions[ss.region].inner ? "inner" : "outer") : "—",
              have ? Fmt(ss.radius_mm, 4) : "—", have ? Fmt(ss.angle_deg, 4) : "—",
              have ? Fmt(ss.ratio_angle, 2) + " / " + Fmt(ss.ratio_offset, 2) + " / " +
                         Fmt(ss.ratio_radius, 2)
                   : "—",
              have ? Fmt(ss.truth_ratio_angle, 2) + " / " + Fmt(ss.truth_ratio_offset, 2) + " / " +
                         Fmt(ss.truth_ratio_radius, 2)
                   : "—"});
    }
  }
  md << ct.Markdown() << "\n";
  return md.str();
}

}  // namespace castbench::reports
