#include "reports/tour_tables.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "algorithms/tour/enumerate.h"
#include "datasets/catalogue.h"
#include "reports/markdown.h"

namespace castbench::reports {

namespace {

struct Published {
  int features;
  double d_min, d_max, efficiency;  // efficiency in %
};
constexpr Published kTable3[] = {{3, 1127.1, 1210.9, 6.9}, {4, 1933.5, 2184.7, 11.5},
                                 {5, 2274.3, 2638.6, 13.8}};

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? std::nan("") : s / static_cast<double>(v.size());
}

std::string Flag(double published, double recomputed, double tolerance) {
  return std::fabs(published - recomputed) <= tolerance ? "agrees" : "**disagrees**";
}

std::string OrderName(const std::vector<int>& order) {
  static const char* kNames = "OABCDEFGHIJ";
  std::string s;
  for (std::size_t i = 1; i < order.size(); ++i) {
    if (i > 1) s += " → ";
    s += kNames[order[i]];
  }
  return s;
}

}  // namespace

std::string PaperTable3Section(const Table3Options& options) {
  std::string md = "## Table 3 — detection efficiency of the inspection path (section 4.2)\n\n";
  // The worked example: O = (0, 0, 0), A, B, C as printed in section 4.2.
  Points3 pts = {Vec3(0, 0, 0), Vec3(250, 200, 0), Vec3(600, 150, 0), Vec3(300, 450, 0)};
  tour::Problem p;
  p.instance = std::make_shared<tour::Instance>(
      tour::Instance::FromPoints(pts, tour::Metric::kEuclidean, "paper_4_2"));
  p.closed = false;
  p.start = 0;
  Table orders({"order (from O)", "length (mm)"});
  tour::EnumerateAllOrders(p, [&](const std::vector<int>& o, double len) {
    orders.Row({OrderName(o), Fmt(len, 2)});
  });
  const tour::EnumerationStats st = tour::EnumerateAllOrders(p);
  const double eff = (st.longest - st.shortest) / st.longest;
  const double saving = (st.mean - st.shortest) / st.mean;
  md += "### The paper's 3-feature example, recomputed from its coordinates\n\n";
  md += "O = (0, 0, 0), A = (250, 200, 0), B = (600, 150, 0), C = (300, 450, 0) mm; open path "
        "from O (formulas 9-10), all 3! = 6 orders enumerated (`enumerate`).\n\n";
  md += orders.Markdown() + "\n";
  Table t({"quantity", "published", "recomputed", "check"});
  t.Row({"d_min (mm)", Fmt(1127.1, 1), Fmt(st.shortest, 1), Flag(1127.1, st.shortest, 0.05)});
  t.Row({"d_max (mm)", Fmt(1210.9, 1), Fmt(st.longest, 1), Flag(1210.9, st.longest, 0.05)});
  t.Row({"efficiency (d_max − d_min)/d_max", "6.9 %", Percent(eff),
         Flag(6.9, 100 * eff, 0.05)});
  t.Row({"shortest order", "A → B → C", OrderName(st.shortest_order),
         OrderName(st.shortest_order) == "A → B → C" ? "agrees" : "**disagrees**"});
  t.Row({"saving against a random order (mean − d_min)/mean", "—", Percent(saving), ""});
  md += t.Markdown() + "\n";
  md += "The published d_min, d_max and order do not follow from the published coordinates "
        "under the paper's own distance (formulas 9-10, planar Euclidean); the figures above "
        "are what those coordinates give. (As a closed tour back to O the 6 orders give "
        "1617.8 to 1767.8 mm, which does not match either.)\n\n";

  // 4- and 5-feature rows: no coordinates published; seeded layouts instead.
  md += "### Generated layouts (the paper gives no coordinates for 4 and 5 features)\n\n";
  md += "Features uniform in the 600 × 450 mm field of view of the example, start O at the "
        "origin, " + std::to_string(options.layouts) + " layouts per row (catalogue "
        "`uniform_fov`, seed " + std::to_string(options.seed) + "), every order enumerated. "
        "Both ratios are scale-free, so the size of the field of view does not change them. "
        "Efficiency is the paper's (d_max − d_min)/d_max, the best case against the worst "
        "order; the saving against a random order, (mean − d_min)/mean, is what planning "
        "gains over an unplanned visit and is the fairer figure.\n\n";
  Table g({"features", "published d_min / d_max (mm)", "median d_min / d_max (mm)",
           "published efficiency", "efficiency mean (p10–p90)",
           "saving vs random mean (p10–p90)"});
  const auto& ds = datasets::FindTourDataset("uniform_fov");
  std::vector<double> mean_eff_35;
  for (int n = 3; n <= options.max_features; ++n) {
    std::vector<double> effs, savs, mins, maxs;
    for (int i = 0; i < options.layouts; ++i) {
      const tour::Problem prob = datasets::MakeTourProblem(ds, n, options.seed, i);
      const auto s = tour::EnumerateAllOrders(prob);
      effs.push_back((s.longest - s.shortest) / s.longest);
      savs.push_back((s.mean - s.shortest) / s.mean);
      mins.push_back(s.shortest);
      maxs.push_back(s.longest);
    }
    std::string pub_len = "—", pub_eff = "—";
    for (const auto& row : kTable3) {
      if (row.features == n) {
        pub_len = Fmt(row.d_min, 1) + " / " + Fmt(row.d_max, 1);
        pub_eff = Fmt(row.efficiency, 1) + " %";
      }
    }
    if (n <= 5) mean_eff_35.push_back(Mean(effs));
    g.Row({std::to_string(n), pub_len,
           Fmt(Quantile(mins, 0.5), 1) + " / " + Fmt(Quantile(maxs, 0.5), 1), pub_eff,
           Percent(Mean(effs)) + " (" + Percent(Quantile(effs, 0.1)) + "–" +
               Percent(Quantile(effs, 0.9)) + ")",
           Percent(Mean(savs)) + " (" + Percent(Quantile(savs, 0.1)) + "–" +
               Percent(Quantile(savs, 0.9)) + ")"});
  }
  md += g.Markdown() + "\n";
  md += "Average efficiency over 3, 4 and 5 features: published 10.7 %, generated layouts " +
        Percent(Mean(mean_eff_35)) + ".\n\n";
  return md;
}

std::string TourComparisonSection(const std::vector<bench::Record>& records) {
  // Group generated-layout records by (dataset, method) in size order.
  struct Acc {
    std::vector<double> len, gap, sec;
    int optimal = 0, usable = 0, count = 0;
    std::set<std::string> ran, ref, term;
  };
  std::map<std::pair<std::string, int>, std::map<std::string, Acc>> groups;
  std::vector<std::string> method_order;
  for (const auto& r : records) {
    if (r.family != "tour") continue;
    if (std::find(method_order.begin(), method_order.end(), r.method) == method_order.end())
      method_order.push_back(r.method);
    auto& a = groups[{r.dataset, static_cast<int>(r.Metric("n"))}][r.method];
    ++a.count;
    a.term.insert(r.termination);
    const double len = r.Metric("length");
    if (std::isfinite(len)) {
      ++a.usable;
      a.len.push_back(len);
      a.gap.push_back(r.Metric("gap"));
      a.sec.push_back(r.seconds);
      if (r.Metric("optimal") == 1) ++a.optimal;
    }
    if (r.labels.count("ran")) a.ran.insert(r.labels.at("ran"));
    if (r.labels.count("reference")) a.ref.insert(r.labels.at("reference"));
  }
  std::string md;
  Table t({"dataset", "n", "method", "ran", "mean length", "mean gap", "max gap", "proven optimal",
           "mean time (s)", "reference"});
  for (const auto& [key, by_method] : groups) {
    for (const auto& m : method_order) {
      auto it = by_method.find(m);
      if (it == by_method.end()) continue;
      const Acc& a = it->second;
      std::string ran, ref;
      for (const auto& s : a.ran) ran += (ran.empty() ? "" : ", ") + s;
      for (const auto& s : a.ref) ref += (ref.empty() ? "" : ", ") + s;
      if (a.usable == 0) {
        std::string term;
        for (const auto& s : a.term) term += (term.empty() ? "" : ", ") + s;
        t.Row({key.first, std::to_string(key.second), m, ran, "—", "—", "—", "—", "—", term});
        continue;
      }
      t.Row({key.first, std::to_string(key.second), m, ran, Fmt(Mean(a.len), 1),
             Percent(Mean(a.gap), 2), Percent(*std::max_element(a.gap.begin(), a.gap.end()), 2),
             std::to_string(a.optimal) + "/" + std::to_string(a.count), Fmt(Mean(a.sec), 4),
             ref});
    }
  }
  md += t.Markdown();
  return md;
}

}  // namespace castbench::reports
