#include "reports/inspect_suite_tables.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "benchmarks/inspect_accuracy.h"
#include "reports/markdown.h"

namespace castbench::reports {

namespace {

struct Acc {
  int runs = 0, holes_true = 0, matched = 0, duplicates = 0, spurious = 0, kind_ok = 0,
      kind_unknown = 0, holes_seen = 0, matched_seen = 0;
  double center = 0, center_max = 0, limit = 0, distance = 0, seconds = 0;
  int limit_n = 0, distance_n = 0;
  std::vector<double> nees;
  std::vector<int> nees_n;
  // Cylinders: found, matched, spurious; sums of the per-run means weighted by the matches.
  int cyl_found = 0, cyl_matched = 0, cyl_spurious = 0;
  double cyl_point = 0, cyl_radius = 0, cyl_angle = 0;
  std::vector<double> cyl_np, cyl_nr, cyl_na;
  std::vector<int> cyl_n;
  void Add(const bench::Record& r) {
    ++runs;
    cyl_found += static_cast<int>(r.Metric("cylinders_found", 0));
    cyl_spurious += static_cast<int>(r.Metric("cylinders_spurious", 0));
    const int cm = static_cast<int>(r.Metric("cylinders_matched", 0));
    cyl_matched += cm;
    if (cm > 0) {
      cyl_point += cm * r.Metric("cyl_point_mean", 0);
      cyl_radius += cm * r.Metric("cyl_radius_mean", 0);
      cyl_angle += cm * r.Metric("cyl_angle_mean", 0);
      cyl_np.push_back(r.Metric("cyl_nees_point", std::nan("")));
      cyl_nr.push_back(r.Metric("cyl_nees_radius", std::nan("")));
      cyl_na.push_back(r.Metric("cyl_nees_axis", std::nan("")));
      cyl_n.push_back(cm);
    }
    seconds += r.seconds;
    holes_true += static_cast<int>(r.Metric("holes_true", 0));
    holes_seen += static_cast<int>(r.Metric("holes_seen", 0));
    matched_seen += static_cast<int>(r.Metric("matched_seen", 0));
    const int m = static_cast<int>(r.Metric("matched", 0));
    matched += m;
    duplicates += static_cast<int>(r.Metric("duplicates", 0));
    spurious += static_cast<int>(r.Metric("spurious", 0));
    kind_ok += static_cast<int>(r.Metric("kind_correct", 0));
    kind_unknown += static_cast<int>(r.Metric("kind_unknown", 0));
    if (m > 0) {
      center += m * r.Metric("center_mean", 0);
      center_max = std::max(center_max, r.Metric("center_max", 0));
      limit += m * r.Metric("limit_mean", 0);
      ++limit_n;
      nees.push_back(r.Metric("nees", std::nan("")));
      nees_n.push_back(static_cast<int>(r.Metric("nees_n", 0)));
    }
    const double d = r.Metric("distance_mean", std::nan(""));
    if (std::isfinite(d)) {
      distance += d;
      ++distance_n;
    }
  }
};

}  // namespace

std::string InspectSuiteSection(const std::vector<bench::Record>& records) {
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, Acc> acc;
  for (const auto& r : records) {
    if (r.family != "inspect") continue;
    const auto key = std::make_pair(r.dataset, r.method);
    if (!acc.count(key)) order.push_back(key);
    acc[key].Add(r);
  }
  if (order.empty()) return "No `inspect` records.\n";
  Table t({"case", "registration", "runs", "found", "of seen whole", "dup", "spurious",
           "kind ok / ?", "centre mean", "centre max", "limit", "ratio", "hole-to-hole", "NEES",
           "NEES 95 %", "pooled p", "s/run"});
  for (const auto& key : order) {
    const Acc& a = acc.at(key);
    const double c = a.matched ? a.center / a.matched : std::nan("");
    const double l = a.matched ? a.limit / a.matched : std::nan("");
    const bench::NeesConsistency n = bench::NeesOverRuns(a.nees, a.nees_n);
    t.Row({key.first, key.second, std::to_string(a.runs),
           std::to_string(a.matched) + "/" + std::to_string(a.holes_true),
           std::to_string(a.matched_seen) + "/" + std::to_string(a.holes_seen),
           std::to_string(a.duplicates), std::to_string(a.spurious),
           std::to_string(a.kind_ok) + " / " + std::to_string(a.kind_unknown), Fmt(c, 4, true),
           Fmt(a.matched ? a.center_max : std::nan(""), 4, true), Fmt(l, 4, true),
           l > 0.05 ? Fmt(c / l, 2) : "—",
           Fmt(a.distance_n ? a.distance / a.distance_n : std::nan(""), 4, true),
           Fmt(n.runs ? n.mean : std::nan(""), 2, true),
           n.runs >= 2 ? Fmt(n.ci_low, 2) + "–" + Fmt(n.ci_high, 2) : "—",
           n.runs ? Fmt(n.pooled_p, 3) : "—", Fmt(a.seconds / a.runs, 1)});
  }
  // The cylinders of the splices, where any was found.
  Table ct({"case", "registration", "runs", "cylinders matched / found", "spurious",
            "axis point error (mm)", "|dr| (mm)", "axis (deg)", "NEES point", "NEES axis",
            "NEES radius"});
  bool any_cylinder = false;
  for (const auto& key : order) {
    const Acc& a = acc.at(key);
    if (a.cyl_found == 0) continue;
    any_cylinder = true;
    const double k = a.cyl_matched;
    auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return v.empty() ? std::nan("") : s / static_cast<double>(v.size());
    };
    ct.Row({key.first, key.second, std::to_string(a.runs),
            std::to_string(a.cyl_matched) + " / " + std::to_string(a.cyl_found),
            std::to_string(a.cyl_spurious), Fmt(k ? a.cyl_point / k : std::nan(""), 4, true),
            Fmt(k ? a.cyl_radius / k : std::nan(""), 4, true),
            Fmt(k ? a.cyl_angle / k : std::nan(""), 4, true), Fmt(mean(a.cyl_np), 2, true),
            Fmt(mean(a.cyl_na), 2, true), Fmt(mean(a.cyl_nr), 2, true)});
  }
  const std::string cylinders =
      any_cylinder
          ? "\nCylinders of the splices (region growing on the registration's samples) against "
            "the part's cylinders (radius within 5 % and 0.5 mm, axis within 2 deg, axis point "
            "within 1 mm): errors across the true axis, of the radius and of the direction, "
            "and their NEES against the reported covariance (the runs' mean of each run's "
            "mean; 1 when calibrated).\n\n" +
                ct.Markdown()
          : std::string();
  return t.Markdown() + cylinders +
         "\n*found*: holes matched / the part's holes; *of seen whole*: the same for the "
         "holes whose rim at least one view sees whole (in view, unblocked, not grazing: "
         "the generator's geometry). *kind ok / ?*: matched holes whose through or blind is "
         "right / not told. "
         "Centres in mm in the robot base; *limit*: what the pose priors allow (the "
         "registration's placement rule applied to the injected errors), *ratio* = centre "
         "mean / limit where the limit exceeds 0.05 mm. *NEES*: the runs' mean of e^T C^-1 e "
         "/ 3 over matched holes, 1 when the reported covariance is calibrated; its 95 % "
         "interval is Student's over the runs (independent seeds). *pooled p*: the two-sided "
         "chi-square test of all holes as if independent (holes of one run share the "
         "placement error, so it is only a guide).\n";
}

}  // namespace castbench::reports
