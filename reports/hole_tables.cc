#include "reports/hole_tables.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>

#include "algorithms/boundary/boundary.h"
#include "algorithms/core/timer.h"
#include "algorithms/filter/filter.h"
#include "algorithms/holes/holes.h"
#include "benchmarks/holes_accuracy.h"
#include "reports/markdown.h"
#include "reports/svg.h"

namespace castbench::reports {

namespace {

// One group's series in the centre-error and the diameter-error plot: one name and style
// (dashed for the PCL and CGAL peers), a point in each per x.
struct ErrorSeries {
  svg::Series centre, diameter;
  ErrorSeries(const std::string& name, int k, const std::string& method) {
    centre.name = diameter.name = name;
    centre.colour = diameter.colour = svg::Colour(k);
    centre.dashed = diameter.dashed = method.rfind("pcl_", 0) == 0 || method.rfind("cgal_", 0) == 0;
  }
  void Point(double x, double centre_err, double diameter_err) {
    centre.x.push_back(x);
    centre.y.push_back(centre_err);
    diameter.x.push_back(x);
    diameter.y.push_back(diameter_err);
  }
  void AddTo(svg::LinePlot* centre_plot, svg::LinePlot* diameter_plot) const {
    centre_plot->series.push_back(centre);
    diameter_plot->series.push_back(diameter);
  }
};

// Figure 16: the specimen seen along its holes' mean axis, a subsample of the cloud, the
// boundary points of the default method, the fitted holes and the true ones.
// The plane across the holes' mean axis: u, v in it and the origin at the mean centre.
struct View {
  Vec3 u, v, origin;
  Eigen::Vector2d operator()(const Vec3& p) const { return {u.dot(p - origin), v.dot(p - origin)}; }
};

View HolesView(const bench::PlateScan& scan) {
  Vec3 axis = Vec3::Zero(), origin = Vec3::Zero();
  for (const auto& t : scan.truth) {
    axis += t.axis;
    origin += t.center;
  }
  if (scan.truth.empty() || !(axis.norm() > 0)) axis = Vec3::UnitZ();
  axis.normalize();
  if (!scan.truth.empty()) origin /= static_cast<double>(scan.truth.size());
  Vec3 u = Vec3::UnitX() - axis * axis.x();
  if (u.norm() < 0.5) u = Vec3::UnitY() - axis * axis.y();
  u.normalize();
  return {u, axis.cross(u), origin};
}

Figure SpecimenFigure(const bench::PlateScan& scan, const holes::Result& r,
                      const std::string& method) {
  const View uv = HolesView(scan);
  std::vector<Eigen::Vector2d> cloud, border;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (!scan.points[i].allFinite()) continue;
    cloud.push_back(uv(scan.points[i]));
    if (i < r.boundary.size() && r.boundary[i] != 0) border.push_back(uv(scan.points[i]));
  }
  svg::Canvas c("Figure 16: the specimen, boundary points (" + method + ") and fitted holes");
  c.Points(cloud, "#c8c8c8", 0.5, 6000);
  c.Points(border, "#1f77b4", 0.7, 30000);
  for (std::size_t k = 0; k < scan.truth.size(); ++k) {
    c.Circle(uv(scan.truth[k].center), scan.truth[k].diameter / 2, "#000000", 1.0, true);
    c.Label(uv(scan.truth[k].center) + Eigen::Vector2d(scan.truth[k].diameter / 2, 0),
            std::to_string(k + 1));
  }
  for (const auto& h : r.holes) c.Circle(uv(h.center), h.diameter / 2, "#d62728", 1.2);
  c.Legend("cloud (subsample)", "#c8c8c8");
  c.Legend("boundary points", "#1f77b4");
  c.Legend("fitted holes", "#d62728");
  c.Legend("true holes (dashed)", "#000000");
  c.ScaleBar("mm");
  c.Caption(std::to_string(scan.points.size()) + " points, " + std::to_string(border.size()) +
            " boundary points, " + std::to_string(r.holes.size()) +
            " holes fitted; seen along the holes' mean axis");
  return {"figure16_specimen.svg",
          "Figure 16: the specimen with its boundary points and fitted holes", c.Render()};
}

// One hole up close: every sample within 0.8 D of its true centre, the boundary points, the
// rim the hole was fitted to, the fitted circle and the true one.
Figure HoleCloseUp(const bench::PlateScan& scan, const holes::Result& r,
                   const bench::HoleEvaluation& e) {
  const View uv = HolesView(scan);
  svg::Canvas c("Figure 16, hole 1 up close");
  const bench::HoleMatch* m = nullptr;
  for (const auto& x : e.matches)
    if (m == nullptr || x.truth < m->truth) m = &x;
  if (m == nullptr) return {"figure16_hole.svg", "Figure 16: no hole found", c.Render()};
  const auto& t = scan.truth[m->truth];
  const auto& h = r.holes[m->found];
  const double reach = 0.8 * t.diameter;
  std::vector<Eigen::Vector2d> near, border, rim;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const Vec3& p = scan.points[i];
    if (!p.allFinite() || (uv(p) - uv(t.center)).norm() > reach) continue;
    near.push_back(uv(p));
    if (i < r.boundary.size() && r.boundary[i] != 0) border.push_back(uv(p));
  }
  for (std::size_t i : h.rim) rim.push_back(uv(scan.points[i]));
  c.Points(near, "#b0b0b0", 0.6, 40000);
  c.Points(border, "#1f77b4", 1.2, 40000);
  c.Points(rim, "#ff7f0e", 1.6, 40000);
  c.Circle(uv(t.center), t.diameter / 2, "#000000", 1.0, true);
  c.Circle(uv(h.center), h.diameter / 2, "#d62728", 1.2);
  c.Legend("samples", "#b0b0b0");
  c.Legend("boundary points", "#1f77b4");
  c.Legend("rim (fitted)", "#ff7f0e");
  c.Legend("fitted circle", "#d62728");
  c.Legend("true circle (dashed)", "#000000");
  c.ScaleBar("mm");
  c.Caption("hole " + std::to_string(m->truth + 1) + ": D " + Fmt(h.diameter, 4) + " mm (true " +
            Fmt(t.diameter, 3) + "), centre error " + Fmt(m->center_err, 4) + " mm, " +
            std::to_string(h.rim.size()) + " rim points");
  return {"figure16_hole.svg",
          "Figure 16, one hole up close: its samples, boundary points and rim, the fitted and "
          "the true circle",
          c.Render()};
}

}  // namespace

std::string PaperHolesSection(const HolesSectionOptions& options, std::vector<Figure>* figures) {
  bench::PlateSpec spec;  // the full-size default specimen
  spec.seed = options.seed;
  const bench::PlateScan scan = bench::GeneratePlate(spec);
  std::string md = "## Figures 16-17: hole recognition on the multi-target specimen\n\n";
  md += "Stand-in for the paper's scan: the generated `paper-specimen` (seed " +
        std::to_string(options.seed) +
        ", spacing 0.15 mm, noise 0.02 mm at 400 mm, 0.01 % "
        "outliers), " +
        std::to_string(scan.points.size()) +
        " points including the machine table (the paper's cloud: 920,688). Pipeline: "
        "`grid_radius` filter, tangent-plane PCA normals, the boundary method of the row, "
        "rims, 3D circle fit, rim-bias correction (holes.h). Published values in the last "
        "row.\n\n";
  // Filters on the specimen.
  {
    Table t({"filter", "kept", "label -1 removed", "part points kept", "boundary points kept",
             "seconds"});
    for (const auto& name : filter::Filters().Names()) {
      const Stopwatch w;
      const auto r = filter::Filters().Get(name).Apply(scan.points, filter::Options{});
      const double sec = w.Seconds();
      const auto m = filter::Evaluate(r.keep, scan.surface, scan.boundary);
      t.Row({"`" + name + "`", std::to_string(r.summary.kept), Percent(m.outliers_removed),
             Percent(m.inliers_kept), Percent(m.boundary_kept), Fmt(sec, 2)});
    }
    md +=
        "Filters (label -1 covers outliers, multiple-reflection artefacts and the table, so "
        "a filter that keeps the table keeps most of them; paper: 424,355 -> 219,066 points "
        "on their scan):\n\n" +
        t.Markdown() + "\n";
  }
  Table t({"boundary method", "boundary points", "holes found", "false", "mean |dD| (mm)",
           "max |dD| (mm)", "mean position (mm)", "max position (mm)", "max axis (deg)",
           "boundary F1", "F1 (part)", "seconds"});
  bench::HoleEvaluation best;
  holes::Result best_result;
  for (const auto& method : boundary::Detectors().Names()) {
    if (method == "paper_rolling_circle" && !options.include_paper_method) continue;
    holes::Options o;
    o.boundary = method;
    const Stopwatch w;
    const holes::Result r = holes::DetectHoles(scan.points, o);
    const double sec = w.Seconds();
    const bench::HoleEvaluation e = bench::EvaluateHoles(scan, r);
    t.Row({"`" + method + "`", std::to_string(r.summary.boundary_points),
           std::to_string(e.matched) + " / " + std::to_string(e.expected),
           std::to_string(e.false_holes), Fmt(e.diam_err_mean, 4), Fmt(e.diam_err_max, 4),
           Fmt(e.center_err_mean, 4), Fmt(e.center_err_max, 4), Fmt(e.axis_deg_max, 3),
           Fmt(e.f1, 3), Fmt(e.f1_part, 3), Fmt(sec, 2)});
    if (method == holes::Options{}.boundary) {
      best = e;
      best_result = r;
    }
  }
  t.Row({"published (paper)", "37,392", "9", "-", "0.002", "0.02", "0.107", "0.266", "-", "-", "-",
         "-"});
  md += t.Markdown() + "\n";
  if (!options.include_paper_method)
    md +=
        "`paper_rolling_circle` is not run here (O(k^2) per point, k about 560 within "
        "2 alpha): on the seed-1 specimen (1,286,692 points after filtering) it took 122 s on a "
        "loaded machine (74 s idle, on the 1,286,643 points an earlier filter kept) and marked "
        "the same 13,600 points as `sweep_rolling_circle` (0.5 s), compared point for point; "
        "tests/test_boundary.cc "
        "(SweepRollingCircle.*) checks the equality on "
        "smaller scans, so the sweep's row stands for both.\n\n";
  md +=
      "Boundary F1 against the generator's labels, which mark every part sample within one "
      "spacing of a face border: *boundary F1* scores every point, so the borders of the "
      "table's visible patch (through the holes, beside the plate), which every method marks "
      "and no label covers, count as false; *F1 (part)* scores the part's points only, away "
      "from the image edge (benchmarks/holes_accuracy.h, ScoredForBoundary). The "
      "rolling circle with alpha = 1 mm marks only the samples its disc can touch: along a "
      "straight border parallel to the pixel rows that is the whole outer row, but around a "
      "hole (which crosses the pixel lattice at every angle) about one sample in three, since "
      "a sample set back from its neighbours by more than the disc's sagitta (about 0.01 mm "
      "at 0.15 mm spacing) cannot be reached. `sweep_rolling_band` (ours, the default) also "
      "marks the samples an empty disc passes within 0.75 spacing of, which the same sweep "
      "decides exactly; it contains the rolling circle's answer.\n\n";
  if (figures) {
    md += AddFigure(figures, SpecimenFigure(scan, best_result, holes::Options{}.boundary));
    md += AddFigure(figures, HoleCloseUp(scan, best_result, best));
  }
  // Per-hole table (Figure 17).
  Table h({"hole", "true centre (mm)", "found centre (mm)", "position error (mm)",
           "D plain fit (mm)", "D corrected (mm)", "dD (mm)", "KCR sd D (mm)", "|dD| / KCR",
           "KCR sd centre (mm)", "position / KCR", "rim points"});
  double raw = 0;
  svg::BarChart fig17;
  fig17.title = "Figure 17: per-hole deviations (" + holes::Options{}.boundary + ")";
  fig17.y_label = "mm";
  fig17.series = {"diameter error dD", "position error", "KCR sd of D"};
  fig17.hlines = {{0.02, "paper: max |dD| 0.02"}, {-0.02, ""}};
  for (const auto& m : best.matches) {
    const auto& f = best_result.holes[m.found];
    const auto& tr = scan.truth[m.truth];
    auto v3 = [](const Vec3& v) {
      return Fmt(v.x(), 3) + ", " + Fmt(v.y(), 3) + ", " + Fmt(v.z(), 3);
    };
    raw += f.diameter_uncorrected;
    h.Row({std::to_string(m.truth + 1), v3(tr.center), v3(f.center), Fmt(m.center_err, 4),
           Fmt(f.diameter_uncorrected, 4), Fmt(f.diameter, 4), Fmt(m.diameter_err, 4),
           Fmt(m.kcr_diameter, 4), Fmt(std::abs(m.diameter_err) / m.kcr_diameter, 2),
           Fmt(m.kcr_center, 4), Fmt(m.center_err / m.kcr_center, 2),
           std::to_string(f.rim.size())});
    fig17.groups.push_back(
        {std::to_string(m.truth + 1), {m.diameter_err, m.center_err, m.kcr_diameter}});
  }
  std::sort(fig17.groups.begin(), fig17.groups.end(),
            [](const auto& a, const auto& b) { return std::stoi(a.label) < std::stoi(b.label); });
  md += "Per hole (`" + holes::Options{}.boundary +
        "`, the default; the paper's Figure 17 gives the deviations of its "
        "nine holes from d = 8 mm: mean 0.002 mm, maximum 0.02 mm):\n\n" +
        h.Markdown() + "\n";
  if (figures)
    md += AddFigure(figures, {"figure17_deviations.svg",
                              "Figure 17: each hole's diameter and position error against the "
                              "truth, with the diameter's KCR bound",
                              svg::Render(fig17)});
  if (best.matched > 0) raw /= best.matched;
  md +=
      "**Rim bias.** A detected rim sample is the outermost sample of the material, behind "
      "the true edge, so the plain circle fit overestimates the diameter: here by " +
      Fmt(raw - 8.0, 4) + " mm on average (" + Fmt(best.bias_fraction, 3) +
      " local spacings in radius). The correction subtracts f(h) h_local from the radius, "
      "h_local = sqrt(annulus area / annulus points) around each hole, with f a line in "
      "h / alpha fitted to the mean f measured by `evaluate --suite holes` on generated "
      "plates (seed 1, noise 0.02 mm, seven spacings 0.1-0.3 mm): for `sweep_rolling_band` "
      "f = 0.522 + 0.031 h / alpha (4, 8 and 12 mm holes, residual RMS 0.014), for the "
      "rolling-circle methods f = 0.19 + 0.52 h / alpha (8 mm holes), for `pcl_angle` the "
      "constant 0.564 (no trend in h). Out of sample (seed 7, 4-16 mm holes, spacing "
      "0.1-0.3 mm) the band's f stays within 0.03 of its line (0.06 for the one 16 mm hole at 0.3 "
      "mm). The scatter of f between "
      "holes and spacings (from the phase of the pixel lattice against each rim) is what "
      "limits the corrected diameters, not the noise: where the table's |dD| / KCR is well "
      "above 1, we attribute the excess to that scatter.\n\n"
      "KCR: the Kanatani-Cramer-Rao bound (algorithms/circle/kcr.h) of each hole's rim "
      "points (their directions from the true centre in the fitted face plane) at their "
      "measured radial scatter.\n\n";
  return md;
}

std::string HolesSuiteSection(const std::vector<bench::Record>& records,
                              std::vector<Figure>* figures) {
  // method -> noise -> the sweep plates' records (the specimen is a case of its own).
  std::vector<std::string> methods;
  std::map<std::string, std::map<double, std::vector<const bench::Record*>>> by;
  for (const auto& r : records) {
    if (r.family != "holes" || r.dataset == "specimen" || r.Metric("noise", -1) < 0) continue;
    if (!by.count(r.method)) methods.push_back(r.method);
    by[r.method][r.Metric("noise")].push_back(&r);
  }
  if (methods.empty())
    return "No sweep-plate records (family holes with a noise metric) in the input.\n";
  struct Cell {
    double found = 0, expected = 0, false_holes = 0, center = 0, diam = 0, ratio_d = 0;
    int n = 0;
  };
  auto cell = [](const std::vector<const bench::Record*>& rs) {
    Cell c;
    for (const auto* r : rs) {
      c.found += r->Metric("matched", 0);
      c.expected += r->Metric("expected", 0);
      c.false_holes += r->Metric("false_holes", 0);
      if (r->Metric("matched", 0) > 0) {
        c.center += r->Metric("center_err_mean", 0);
        c.diam += r->Metric("diam_err_mean", 0);
        c.ratio_d += r->Metric("ratio_diameter", 0);
        ++c.n;
      }
    }
    if (c.n > 0) {
      c.center /= c.n;
      c.diam /= c.n;
      c.ratio_d /= c.n;
    }
    return c;
  };
  Table t({"method", "noise (mm)", "scans", "holes found", "false", "mean centre error (mm)",
           "mean |dD| (mm)", "|dD| / KCR"});
  svg::LinePlot fd, fc;
  fd.title = "Hole diameter error against noise per boundary method (sweep plates)";
  fc.title = "Hole centre error against noise per boundary method (sweep plates)";
  for (auto* f : {&fd, &fc}) f->x = {"depth noise sigma (mm, log)", true};
  fd.y = {"mean |dD| (mm, log)", true};
  fc.y = {"mean centre error (mm, log)", true};
  for (std::size_t k = 0; k < methods.size(); ++k) {
    ErrorSeries es(methods[k], static_cast<int>(k), methods[k]);
    for (const auto& [noise, rs] : by[methods[k]]) {
      const Cell c = cell(rs);
      t.Row({"`" + methods[k] + "`", Fmt(noise, 3), std::to_string(rs.size()),
             Fmt(c.found, 0) + " / " + Fmt(c.expected, 0), Fmt(c.false_holes, 0),
             c.n ? Fmt(c.center, 4) : "—", c.n ? Fmt(c.diam, 4) : "—",
             c.n ? Fmt(c.ratio_d, 2) : "—"});
      if (c.n > 0) es.Point(noise, c.center, c.diam);
    }
    es.AddTo(&fc, &fd);
  }
  std::string md =
      "## Holes on generated plates per boundary method (suite holes)\n\n"
      "Mean over the sweep plates (every spacing and hole size of the run) at each noise "
      "level; errors are means over the holes found, |dD| / KCR the diameter error over its "
      "Kanatani-Cramer-Rao bound.\n\n" +
      t.Markdown() + "\n";
  md += AddFigure(figures,
                  {"holes_diameter_vs_noise.svg",
                   "Hole diameter error against noise per boundary method", svg::Render(fd)});
  md +=
      AddFigure(figures, {"holes_centre_vs_noise.svg",
                          "Hole centre error against noise per boundary method", svg::Render(fc)});
  return md;
}

std::string HolesAnywhereSection(const std::vector<bench::Record>& records,
                                 std::vector<Figure>* figures) {
  // (scene, lean, method) -> view tilt -> records: every sampling, spacing, noise and instance
  // of the run pooled per view tilt.
  struct Key {
    std::string scene;
    double lean = 0;
    std::string method;
    bool operator<(const Key& o) const {
      return std::tie(scene, lean, method) < std::tie(o.scene, o.lean, o.method);
    }
  };
  std::map<Key, std::map<double, std::vector<const bench::Record*>>> by;
  for (const auto& r : records) {
    if (r.family != "holes_anywhere") continue;
    const auto scene = r.labels.find("scene");
    by[{scene == r.labels.end() ? std::string("?") : scene->second, r.Metric("hole_tilt", 0),
        r.method}][r.Metric("tilt", 0)]
        .push_back(&r);
  }
  if (by.empty()) return "";
  Table t({"scene", "bore lean (deg)", "method", "view tilt (deg)", "scans", "holes found", "false",
           "mean centre error (mm)", "mean |dD| (mm)", "axis max (deg)", "axes from wall / rim"});
  svg::LinePlot fc, fd;
  fc.title = "Hole centre error against view tilt (suite holes_anywhere)";
  fd.title = "Hole diameter error against view tilt (suite holes_anywhere)";
  for (auto* f : {&fc, &fd}) f->x = {"view tilt from the face normal (deg)", false};
  fc.y = {"mean centre error (mm, log)", true};
  fd.y = {"mean |dD| (mm, log)", true};
  int k = 0;
  for (const auto& [key, per_tilt] : by) {
    ErrorSeries es(
        key.scene + (key.lean > 0 ? ", lean " + Fmt(key.lean, 0) : "") + ", " + key.method, k++,
        key.method);
    for (const auto& [tilt, rs] : per_tilt) {
      double found = 0, expected = 0, false_holes = 0, centre = 0, diam = 0, axis_max = 0;
      double wall = 0, rim = 0;
      for (const auto* r : rs) {
        const double m = r->Metric("matched", 0);
        found += m;
        expected += r->Metric("expected", 0);
        false_holes += r->Metric("false_holes", 0);
        centre += m * r->Metric("center_err_mean", 0);  // weighted by the holes matched
        diam += m * r->Metric("diam_err_mean", 0);
        axis_max = std::max(axis_max, r->Metric("axis_deg_max", 0));
        wall += r->Metric("axis_from_wall", 0);
        rim += r->Metric("axis_from_rim", 0);
      }
      const bool any = found > 0;
      if (any) {
        centre /= found;
        diam /= found;
      }
      t.Row({key.scene, Fmt(key.lean, 0), "`" + key.method + "`", Fmt(tilt, 0),
             std::to_string(rs.size()), Fmt(found, 0) + " / " + Fmt(expected, 0),
             Fmt(false_holes, 0), any ? Fmt(centre, 4) : "—", any ? Fmt(diam, 4) : "—",
             any ? Fmt(axis_max, 2) : "—", Fmt(wall, 0) + " / " + Fmt(rim, 0)});
      if (any) es.Point(tilt, centre, diam);
    }
    es.AddTo(&fc, &fd);
  }
  std::string md =
      "## Holes on any face, from any view (suite holes_anywhere)\n\n"
      "Tilted plates (a bore lean > 0: oblique holes) and curved faces, per view tilt, every "
      "sampling, spacing and noise of the run pooled. Errors are means over the holes found; "
      "the axis maximum is over them; the last column counts the axes taken from the bore "
      "wall and from an oblique hole's elliptic mouth (the rest are the face's normal).\n\n" +
      t.Markdown() + "\n";
  md += AddFigure(figures, {"holes_anywhere_centre_vs_tilt.svg",
                            "Hole centre error against view tilt", svg::Render(fc)});
  md += AddFigure(figures, {"holes_anywhere_diameter_vs_tilt.svg",
                            "Hole diameter error against view tilt", svg::Render(fd)});
  return md;
}

}  // namespace castbench::reports
