#include "reports/hole_tables.h"

#include <cmath>

#include "algorithms/boundary/boundary.h"
#include "algorithms/core/timer.h"
#include "algorithms/filter/filter.h"
#include "algorithms/holes/holes.h"
#include "benchmarks/holes_accuracy.h"
#include "reports/markdown.h"

namespace castbench::reports {

std::string PaperHolesSection(const HolesSectionOptions& options) {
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
           "boundary F1", "seconds"});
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
           Fmt(e.f1, 3), Fmt(sec, 2)});
    if (method == "sweep_rolling_circle") {
      best = e;
      best_result = r;
    }
  }
  t.Row(
      {"published (paper)", "37,392", "9", "-", "0.002", "0.02", "0.107", "0.266", "-", "-", "-"});
  md += t.Markdown() + "\n";
  if (!options.include_paper_method)
    md +=
        "`paper_rolling_circle` is not run on the full specimen (O(k^2) per point, k about "
        "560 within 2 alpha); `sweep_rolling_circle` gives its answer point for point "
        "(tests/test_boundary.cc, SweepRollingCircle.*), so its row stands for both.\n\n";
  md +=
      "The rolling circle with alpha = 1 mm marks only the samples its disc can touch, "
      "about one in four along a rim on the camera's grid; the generator labels every "
      "sample within one spacing of an edge, hence the low recall and F1 of the exact "
      "method against the labels, while the hole fits do not suffer.\n\n";
  // Per-hole table (Figure 17).
  Table h({"hole", "true centre (mm)", "found centre (mm)", "position error (mm)",
           "D plain fit (mm)", "D corrected (mm)", "dD (mm)", "KCR sd D (mm)", "|dD| / KCR",
           "KCR sd centre (mm)", "position / KCR", "rim points"});
  double raw = 0;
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
  }
  md +=
      "Per hole (`sweep_rolling_circle`; the paper's Figure 17 gives the deviations of its "
      "nine holes from d = 8 mm: mean 0.002 mm, maximum 0.02 mm):\n\n" +
      h.Markdown() + "\n";
  if (best.matched > 0) raw /= best.matched;
  md +=
      "**Rim bias.** A detected rim sample is the outermost sample of the material, behind "
      "the true edge, so the plain circle fit overestimates the diameter: here by " +
      Fmt(raw - 8.0, 4) + " mm on average (" + Fmt(best.bias_fraction, 3) +
      " local spacings in radius). The correction subtracts f(h) h_local from the radius, "
      "h_local = sqrt(annulus area / annulus points) around each hole, f(h) = 0.19 + 0.52 "
      "h / alpha, a least-squares line through the mean f measured with `evaluate --suite "
      "holes` at seven spacings 0.1-0.3 mm (0.263 0.260 0.250 0.253 0.314 0.306 0.362; the "
      "same within 0.005 for noise 0.01-0.05 mm). The scatter of f between holes and "
      "spacings (about +-0.03 in the mean, more per hole, from the phase of "
      "the pixel lattice against each rim) is what limits the corrected diameters, not the "
      "noise: the |dD| / KCR ratios above are well above 1 for that reason.\n\n"
      "`pcl_angle` marks samples deeper behind the edge (about two rows): its f measured "
      "0.562-0.571 at every spacing and noise, so its rows use the constant 0.564. Both "
      "calibrations were measured on the same generated plates the suite evaluates "
      "(seed 1), so the corrected diameters there are in-sample; the specimen here uses "
      "another seed (the pixel lattice, which sets the bias, is the same).\n\n"
      "KCR: the Kanatani-Cramer-Rao bound (algorithms/circle/kcr.h) of each hole's rim "
      "points (their directions from the true centre in the fitted face plane) at their "
      "measured radial scatter.\n\n";
  return md;
}

}  // namespace castbench::reports
