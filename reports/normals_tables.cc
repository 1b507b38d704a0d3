#include "reports/normals_tables.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "reports/markdown.h"

namespace castbench::reports {

namespace {

// Mean of metric `key` over the records that have it (>= 0, and a non-empty class).
double MeanOf(const std::vector<const bench::Record*>& recs, const std::string& key,
              const std::string& count_key = "") {
  double s = 0;
  int n = 0;
  for (const auto* r : recs) {
    const double v = r->Metric(key);
    if (v < 0) continue;
    if (!count_key.empty() && r->Metric(count_key, 0) <= 0) continue;
    s += v;
    ++n;
  }
  return n > 0 ? s / n : -1;
}

double MaxOf(const std::vector<const bench::Record*>& recs, const std::string& key,
             const std::string& count_key) {
  double m = -1;
  for (const auto* r : recs)
    if (r->Metric(count_key, 0) > 0) m = std::max(m, r->Metric(key));
  return m;
}

}  // namespace

std::string NormalsSection(const std::vector<bench::Record>& records) {
  std::vector<std::string> methods;
  std::map<std::string, std::vector<const bench::Record*>> by_method;
  std::set<double> tilts;
  std::size_t failed = 0;
  for (const auto& r : records) {
    if (r.family != "normals") continue;
    if (!by_method.count(r.method)) methods.push_back(r.method);
    if (r.termination != "feasible") {
      ++failed;
      by_method[r.method];
      continue;
    }
    by_method[r.method].push_back(&r);
    tilts.insert(r.Metric("tilt"));
  }
  std::ostringstream out;
  if (methods.empty()) return "No normals records.\n";
  out << "Angle between the estimated and the true normal (degrees, sign-free), mean over the "
         "configurations of each class's per-scan mean, p95 and max. Classes by the distance d "
         "to the nearest crease of the point's own surface in point spacings h: crease1 d <= 1, "
         "crease2 1 < d <= 2, crease4 2 < d <= 4; beyond 4 h: flat (planes), curved (outer "
         "cylinders r 30-80 mm), wall (hole walls, r 4 mm). invalid: points without a normal; "
         "flipped: pointing away from the camera (the viewpoint is given). "
      << records.size() << " records";
  if (failed) out << ", " << failed << " not feasible";
  out << ".\n\n";
  Table t({"method", "flat mean", "flat p95", "flat max", "curved mean", "curved p95",
           "crease1 mean", "crease1 p95", "crease2 mean", "crease4 mean", "wall mean", "invalid",
           "flipped", "seconds", "runs"});
  for (const auto& m : methods) {
    const auto& rs = by_method[m];
    double sec = 0;
    for (const auto* r : rs) sec += r->seconds;
    t.Row({m, Fmt(MeanOf(rs, "flat_mean", "flat_n"), 3, true),
           Fmt(MeanOf(rs, "flat_p95", "flat_n"), 3, true),
           Fmt(MaxOf(rs, "flat_max", "flat_n"), 2, true),
           Fmt(MeanOf(rs, "curved_mean", "curved_n"), 3, true),
           Fmt(MeanOf(rs, "curved_p95", "curved_n"), 3, true),
           Fmt(MeanOf(rs, "crease1_mean", "crease1_n"), 2, true),
           Fmt(MeanOf(rs, "crease1_p95", "crease1_n"), 2, true),
           Fmt(MeanOf(rs, "crease2_mean", "crease2_n"), 2, true),
           Fmt(MeanOf(rs, "crease4_mean", "crease4_n"), 2, true),
           Fmt(MeanOf(rs, "bore_mean", "bore_n"), 2, true), Percent(MeanOf(rs, "invalid"), 2),
           Percent(MeanOf(rs, "flipped"), 2),
           Fmt(rs.empty() ? -1 : sec / static_cast<double>(rs.size()), 3, true),
           std::to_string(rs.size())});
  }
  out << t.Markdown() << "\n";
  // Near the crease by tilt: the tilt is what reveals the wall.
  std::vector<std::string> header = {"method"};
  for (double tl : tilts) header.push_back("crease1 @ " + Fmt(tl, 0) + " deg");
  for (double tl : tilts) header.push_back("crease2 @ " + Fmt(tl, 0) + " deg");
  Table bt(header);
  for (const auto& m : methods) {
    std::vector<std::string> row = {m};
    for (const char* cls : {"crease1", "crease2"})
      for (double tl : tilts) {
        std::vector<const bench::Record*> sel;
        for (const auto* r : by_method[m])
          if (r->Metric("tilt") == tl) sel.push_back(r);
        row.push_back(
            Fmt(MeanOf(sel, std::string(cls) + "_mean", std::string(cls) + "_n"), 2, true));
      }
    bt.Row(row);
  }
  out << "Mean error near creases by view tilt (degrees):\n\n" << bt.Markdown();
  return out.str();
}

}  // namespace castbench::reports
