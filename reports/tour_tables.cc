#include "reports/tour_tables.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "algorithms/tour/enumerate.h"
#include "datasets/catalogue.h"
#include "reports/markdown.h"
#include "reports/svg.h"

namespace castbench::reports {

namespace {

struct Published {
  int features;
  double d_min, d_max, efficiency;  // efficiency in %
};
constexpr Published kTable3[] = {
    {3, 1127.1, 1210.9, 6.9}, {4, 1933.5, 2184.7, 11.5}, {5, 2274.3, 2638.6, 13.8}};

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

std::string PaperTable3Section(const Table3Options& options, std::vector<Figure>* figures) {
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
  md +=
      "O = (0, 0, 0), A = (250, 200, 0), B = (600, 150, 0), C = (300, 450, 0) mm; open path "
      "from O (formulas 9-10), all 3! = 6 orders enumerated (`enumerate`).\n\n";
  md += orders.Markdown() + "\n";
  Table t({"quantity", "published", "recomputed", "check"});
  t.Row({"d_min (mm)", Fmt(1127.1, 1), Fmt(st.shortest, 1), Flag(1127.1, st.shortest, 0.05)});
  t.Row({"d_max (mm)", Fmt(1210.9, 1), Fmt(st.longest, 1), Flag(1210.9, st.longest, 0.05)});
  t.Row({"efficiency (d_max − d_min)/d_max", "6.9 %", Percent(eff), Flag(6.9, 100 * eff, 0.05)});
  t.Row({"shortest order", "A → B → C", OrderName(st.shortest_order),
         OrderName(st.shortest_order) == "A → B → C" ? "agrees" : "**disagrees**"});
  t.Row({"saving against a random order (mean − d_min)/mean", "—", Percent(saving), ""});
  md += t.Markdown() + "\n";
  md +=
      "The published d_min, d_max and order do not follow from the published coordinates "
      "under the paper's own distance (formulas 9-10, planar Euclidean); the figures above "
      "are what those coordinates give. (As a closed tour back to O the 6 orders give "
      "1617.8 to 1767.8 mm, which does not match either.)\n\n";
  if (figures) {
    svg::Canvas c("Table 3: the 3-feature example, every order enumerated");
    auto path = [&](const std::vector<int>& order) {
      std::vector<Eigen::Vector2d> q;
      for (int i : order)
        q.emplace_back(pts[static_cast<std::size_t>(i)].x(), pts[static_cast<std::size_t>(i)].y());
      return q;
    };
    c.Polyline(path(st.longest_order), "#d62728", 1.5, true, true);
    c.Polyline(path(st.shortest_order), "#1f77b4", 2.5, false, true);
    static const char* kNames[] = {"O", "A", "B", "C"};
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d at(pts[i].x(), pts[i].y());
      c.Marker(at, i == 0 ? "#000000" : "#2ca02c", 8);
      c.Label(at, kNames[i]);
    }
    c.Legend("shortest: " + OrderName(st.shortest_order) + ", " + Fmt(st.shortest, 1) + " mm",
             "#1f77b4");
    c.Legend("longest: " + OrderName(st.longest_order) + ", " + Fmt(st.longest, 1) + " mm",
             "#d62728");
    c.ScaleBar("mm");
    c.Caption("open paths from O (formulas 9-10); efficiency (d_max - d_min) / d_max = " +
              Percent(eff));
    md += AddFigure(figures, {"table3_paths.svg",
                              "Table 3: the worked example's shortest (solid) and longest "
                              "(dashed) inspection paths from O",
                              c.Render()});
  }

  // 4- and 5-feature rows: no coordinates published; seeded layouts instead.
  md += "### Generated layouts (the paper gives no coordinates for 4 and 5 features)\n\n";
  md +=
      "Features uniform in the 600 × 450 mm field of view of the example, start O at the "
      "origin, " +
      std::to_string(options.layouts) +
      " layouts per row (catalogue "
      "`uniform_fov`, seed " +
      std::to_string(options.seed) +
      "), every order enumerated. "
      "Both ratios are scale-free: scaling the field of view with O at its corner changes "
      "nothing, so to be of comparable scale each published row is also run with O moved "
      "away until the median d_min equals the published one. "
      "Efficiency is the paper's (d_max − d_min)/d_max, the best case against the worst "
      "order; the saving against a random order, (mean − d_min)/mean, is what planning "
      "gains over an unplanned visit and is the fairer figure.\n\n";
  const auto& ds = datasets::FindTourDataset("uniform_fov");
  // Statistics of `layouts` layouts with n features and the start O at `offset` (mm) from
  // the field of view's corner, along the diagonal away from it.
  struct RowStats {
    std::vector<double> effs, savs, mins, maxs;
  };
  auto run = [&](int n, double offset, int layouts) {
    RowStats acc;
    for (int i = 0; i < layouts; ++i) {
      tour::Problem prob = datasets::MakeTourProblem(ds, n, options.seed, i);
      if (offset > 0) {
        Points3 moved = prob.instance->points();
        moved[0] = Vec3(-0.8 * offset, -0.6 * offset, 0.0);
        prob.instance = std::make_shared<tour::Instance>(
            tour::Instance::FromPoints(std::move(moved), tour::Metric::kEuclidean));
      }
      const auto s = tour::EnumerateAllOrders(prob);
      acc.effs.push_back((s.longest - s.shortest) / s.longest);
      acc.savs.push_back((s.mean - s.shortest) / s.mean);
      acc.mins.push_back(s.shortest);
      acc.maxs.push_back(s.longest);
    }
    return acc;
  };
  auto dist = [](const std::vector<double>& v) {
    return Percent(Mean(v)) + " (" + Percent(Quantile(v, 0.1)) + "–" + Percent(Quantile(v, 0.9)) +
           ")";
  };
  Table g({"features", "start O", "published d_min / d_max (mm)", "median d_min / d_max (mm)",
           "published efficiency", "efficiency mean (p10–p90)", "saving vs random mean (p10–p90)"});
  std::vector<double> corner_35, offset_35;
  for (int n = 3; n <= options.max_features; ++n) {
    const Published* pub = nullptr;
    for (const auto& row : kTable3)
      if (row.features == n) pub = &row;
    std::vector<std::pair<std::string, double>> starts = {{"at the corner", 0.0}};
    if (pub) {
      // The offset at which the median shortest path equals the published d_min (bisection
      // on 200 layouts; d_min grows monotonically with the offset).
      double lo = 0, hi = 20000;
      for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        (Quantile(run(n, mid, 200).mins, 0.5) < pub->d_min ? lo : hi) = mid;
      }
      starts.push_back(
          {Fmt(0.5 * (lo + hi), 0) + " mm away (matches published d_min)", 0.5 * (lo + hi)});
    }
    for (const auto& [label, offset] : starts) {
      const RowStats rs = run(n, offset, options.layouts);
      if (n <= 5) (offset > 0 ? offset_35 : corner_35).push_back(Mean(rs.effs));
      g.Row({std::to_string(n), label, pub ? Fmt(pub->d_min, 1) + " / " + Fmt(pub->d_max, 1) : "—",
             Fmt(Quantile(rs.mins, 0.5), 1) + " / " + Fmt(Quantile(rs.maxs, 0.5), 1),
             pub ? Fmt(pub->efficiency, 1) + " %" : "—", dist(rs.effs), dist(rs.savs)});
    }
  }
  md += g.Markdown() + "\n";
  md += "Average efficiency over 3, 4 and 5 features: published 10.7 %; generated layouts " +
        Percent(Mean(corner_35)) + " with O at the corner of the field of view, " +
        Percent(Mean(offset_35)) +
        " with O as far away as the published d_min implies. "
        "Moving O away lowers the efficiency (the common approach leg weighs on every order) "
        "but uniform layouts still give about twice the published figures: the published "
        "rows imply d_max / d_min of only 1.07–1.16, layouts in which every order is nearly "
        "as long as the best. Without the paper's coordinates for 4 and 5 features this "
        "cannot be checked further; the saving against a random order is the figure to "
        "quote.\n\n";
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
    // Generated layouts group by (layout, features); TSPLIB instances by (name, nodes).
    const std::string set = r.labels.count("layout") ? r.labels.at("layout") : r.dataset;
    const double size = r.Metric("features", r.Metric("n"));
    auto& a = groups[{set, static_cast<int>(size)}][r.method];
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
  Table t({"dataset", "features (layouts) / nodes (TSPLIB)", "method", "ran", "mean length",
           "mean gap", "max gap", "proven optimal", "mean time (s)", "reference"});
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
             std::to_string(a.optimal) + "/" + std::to_string(a.count), Fmt(Mean(a.sec), 4), ref});
    }
  }
  md += t.Markdown();
  return md;
}

}  // namespace castbench::reports
