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
  md += "Per hole (`" + holes::Options{}.boundary +
        "`, the default; the paper's Figure 17 gives the deviations of its "
        "nine holes from d = 8 mm: mean 0.002 mm, maximum 0.02 mm):\n\n" +
        h.Markdown() + "\n";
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

}  // namespace castbench::reports
