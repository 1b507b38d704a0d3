#include "reports/svg.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace castbench::reports::svg {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxPx = 1e6;  // pixel coordinates are clamped to this (outside: clipped anyway)
constexpr double kCharPx = 7;   // a rough width of one character at font-size 12
const char* const kDash = "6 4";

// A pixel coordinate, clamped so that far outliers never print as hundreds of digits.
double Px(double v) {
  if (std::isnan(v)) return 0;
  return std::clamp(v, -kMaxPx, kMaxPx);
}

// Fixed-point with `decimals` digits, trailing zeros stripped, "-0" as "0"; locale-independent.
std::string Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "0";
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) return "0";
  std::string s(buf, r.ptr);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

// Short scientific form, e.g. "1e-05" -> "1e-5", "2.5e+07" -> "2.5e7".
std::string Scientific(double v, int digits) {
  if (!std::isfinite(v)) return "0";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, digits);
  if (r.ec != std::errc()) return "0";
  std::string s(buf, r.ptr);
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::string mant = s.substr(0, e), exp = s.substr(e + 1);
  if (mant.find('.') != std::string::npos) {
    while (mant.back() == '0') mant.pop_back();
    if (mant.back() == '.') mant.pop_back();
  }
  std::string sign;
  if (!exp.empty() && (exp[0] == '+' || exp[0] == '-')) {
    if (exp[0] == '-') sign = "-";
    exp = exp.substr(1);
  }
  while (exp.size() > 1 && exp[0] == '0') exp = exp.substr(1);
  return mant + "e" + sign + exp;
}

// A label for a value that is a multiple of `step` (a power of ten times 1, 2 or 5).
std::string TickLabel(double v, double step) {
  if (!std::isfinite(v) || !std::isfinite(step) || step <= 0) return "0";
  if (v == 0) return "0";
  const double mag = std::abs(v);
  if (mag >= 1e7 || step < 1e-6) return Scientific(v, 3);
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 12);
  return Fixed(v, decimals);
}

// A label for m * 10^e (m a small whole number).
std::string PowerLabel(int m, int e) {
  if (e >= -4 && e <= 5) return Fixed(m * std::pow(10.0, e), std::max(0, -e));
  return std::to_string(m) + "e" + std::to_string(e);
}

std::string Attr(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + value + "\"";
}
std::string Attr(const char* name, double value) { return Attr(name, Num(value)); }

std::string StrokeWidth(double w, double fallback) {
  return Num(std::isfinite(w) && w > 0 ? std::min(w, 100.0) : fallback);
}

std::string Open(int width, int height) {
  const std::string w = std::to_string(width), h = std::to_string(height);
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w + "\" height=\"" +
         h + "\" viewBox=\"0 0 " + w + " " + h +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect x=\"0\" y=\"0\" width=\"" + w +
         "\" height=\"" + h + "\" fill=\"white\"/>\n";
}

std::string Text(double x, double y, const std::string& text, const std::string& extra) {
  return "<text" + Attr("x", x) + Attr("y", y) + extra + ">" + Escape(text) + "</text>\n";
}

std::string Title(const std::string& title, int width) {
  if (title.empty()) return "";
  return Text(width / 2.0, 22, title,
              " text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\" class=\"title\"");
}

std::string NoData(double x0, double y0, double x1, double y1) {
  return "<rect class=\"frame\"" + Attr("x", x0) + Attr("y", y0) + Attr("width", x1 - x0) +
         Attr("height", y1 - y0) + " fill=\"none\" stroke=\"#bbbbbb\"/>\n" +
         Text((x0 + x1) / 2, (y0 + y1) / 2, "no data",
              " text-anchor=\"middle\" fill=\"#7f7f7f\" class=\"nodata\"");
}

std::string Line(double x1, double y1, double x2, double y2, const std::string& extra) {
  return "<line" + Attr("x1", Px(x1)) + Attr("y1", Px(y1)) + Attr("x2", Px(x2)) +
         Attr("y2", Px(y2)) + extra + "/>\n";
}

double TextWidth(const std::string& s) { return kCharPx * static_cast<double>(s.size()); }

// ---------------------------------------------------------------------------------------------
// Axes.

struct Scale {
  double lo = 0, hi = 1;
  bool log = false;
  double p0 = 0, p1 = 1;  // pixel positions of lo and hi

  bool Valid(double v) const { return std::isfinite(v) && (!log || v > 0); }
  double F(double v) const { return log ? std::log10(v) : v; }
  double Map(double v) const {
    const double t = (F(v) - F(lo)) / (F(hi) - F(lo));
    return Px(p0 + t * (p1 - p0));
  }
  bool Inside(double v) const {
    const double eps = 1e-9 * (F(hi) - F(lo));
    return Valid(v) && F(v) >= F(lo) - eps && F(v) <= F(hi) + eps;
  }
};

struct Tick {
  double v;
  std::string label;  // empty: unlabelled
  bool major;
};

// Fits [lo, hi] to values already checked with Scale::Valid; a usable fixed range wins.
void FitRange(const std::vector<double>& vals, bool log, double fixed_min, double fixed_max,
              Scale* s) {
  s->log = log;
  if (std::isfinite(fixed_min) && std::isfinite(fixed_max) && fixed_min < fixed_max &&
      std::isfinite(fixed_max - fixed_min) && (!log || fixed_min > 0)) {
    s->lo = fixed_min;
    s->hi = fixed_max;
    return;
  }
  if (log) {
    if (vals.empty()) {
      s->lo = 1;
      s->hi = 10;
      return;
    }
    const auto [mn, mx] = std::minmax_element(vals.begin(), vals.end());
    const double elo = std::clamp(std::floor(std::log10(*mn)), -300.0, 307.0);
    double ehi = std::clamp(std::ceil(std::log10(*mx)), -300.0, 308.0);
    if (ehi <= elo) ehi = elo + 1;
    s->lo = std::pow(10.0, elo);
    s->hi = std::pow(10.0, ehi);
    return;
  }
  if (vals.empty()) {
    s->lo = 0;
    s->hi = 1;
    return;
  }
  const auto [mn, mx] = std::minmax_element(vals.begin(), vals.end());
  double lo = std::max(*mn, -1e306), hi = std::min(*mx, 1e306);
  if (!(hi > lo)) {
    const double d = std::max(std::abs(lo) * 0.1, 0.5);
    lo -= d;
    hi += d;
  } else {
    const double pad = 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
  }
  s->lo = lo;
  s->hi = hi;
}

std::vector<Tick> LinearTicks(double lo, double hi) {
  std::vector<Tick> ticks;
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return ticks;
  const double raw = span / 6;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double n = raw / mag;
  const double step = (n < 1.5 ? 1 : n < 3 ? 2 : n < 7 ? 5 : 10) * mag;
  if (!(step > 0) || !std::isfinite(step)) return ticks;
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  if (!(last - first < 60)) return ticks;
  for (double i = first; i <= last; ++i) {
    double t = i * step;
    if (std::abs(t) < step * 1e-9) t = 0;
    ticks.push_back({t, TickLabel(t, step), true});
  }
  return ticks;
}

std::vector<Tick> LogTicks(double lo, double hi) {
  std::vector<Tick> ticks;
  const double elo = std::log10(lo), ehi = std::log10(hi);
  if (!(ehi > elo) || !std::isfinite(elo) || !std::isfinite(ehi)) return ticks;
  const int e0 = static_cast<int>(std::ceil(elo - 1e-9)),
            e1 = static_cast<int>(std::floor(ehi + 1e-9));
  const int count = e1 - e0 + 1;
  const int stride = std::max(1, (count + 9) / 10);
  for (int e = e0; e <= e1; ++e) {
    const bool labelled = (e - e0) % stride == 0;
    ticks.push_back({std::pow(10.0, e), labelled ? PowerLabel(1, e) : "", true});
  }
  if (ehi - elo <= 4) {
    const bool label_minor = count < 2;
    for (int e = static_cast<int>(std::floor(elo)); e <= static_cast<int>(std::floor(ehi)); ++e) {
      for (int m = 2; m <= 9; ++m) {
        const double v = m * std::pow(10.0, e);
        const double f = std::log10(v);
        if (f < elo - 1e-9 || f > ehi + 1e-9) continue;
        ticks.push_back({v, label_minor ? PowerLabel(m, e) : "", false});
      }
    }
  }
  return ticks;
}

std::vector<Tick> Ticks(const Scale& s) {
  return s.log ? LogTicks(s.lo, s.hi) : LinearTicks(s.lo, s.hi);
}

// Grid lines and tick labels of a horizontal (x) or vertical (y) axis over the plot area.
std::string DrawGrid(const Scale& s, bool horizontal, double x0, double y0, double x1, double y1) {
  std::string out;
  for (const auto& t : Ticks(s)) {
    const double p = s.Map(t.v);
    const std::string style =
        t.major ? " stroke=\"#dddddd\" class=\"grid\"" : " stroke=\"#f0f0f0\" class=\"minor\"";
    if (horizontal) {
      out += Line(p, y0, p, y1, style);
      if (!t.label.empty())
        out += Text(p, y1 + 16, t.label, " text-anchor=\"middle\" class=\"xtick\"");
    } else {
      out += Line(x0, p, x1, p, style);
      if (!t.label.empty())
        out += Text(x0 - 6, p + 4, t.label, " text-anchor=\"end\" class=\"ytick\"");
    }
  }
  return out;
}

std::string Frame(double x0, double y0, double x1, double y1) {
  return "<rect class=\"frame\"" + Attr("x", x0) + Attr("y", y0) + Attr("width", x1 - x0) +
         Attr("height", y1 - y0) + " fill=\"none\" stroke=\"black\"/>\n";
}

std::string AxisLabels(const std::string& xlabel, const std::string& ylabel, double x0, double y0,
                       double x1, double y1, double xlabel_y) {
  std::string out;
  if (!xlabel.empty())
    out += Text((x0 + x1) / 2, xlabel_y, xlabel, " text-anchor=\"middle\" class=\"xlabel\"");
  if (!ylabel.empty()) {
    const double cy = (y0 + y1) / 2;
    out += Text(
        16, cy, ylabel,
        " text-anchor=\"middle\" transform=\"rotate(-90 16 " + Num(cy) + ")\" class=\"ylabel\"");
  }
  return out;
}

// A clip path slightly larger than the plot area (so that markers on the edge show whole). Its id
// names the rectangle, so figures inlined into one page can only share an id for the same clip.
std::string ClipOpen(double x0, double y0, double x1, double y1) {
  const double m = 5;
  const std::string x = Num(x0 - m), y = Num(y0 - m), w = Num(x1 - x0 + 2 * m),
                    h = Num(y1 - y0 + 2 * m);
  const std::string id = "clip-" + x + "_" + y + "_" + w + "_" + h;
  return "<defs><clipPath id=\"" + id + "\"><rect" + Attr("x", x) + Attr("y", y) +
         Attr("width", w) + Attr("height", h) + "/></clipPath></defs>\n<g clip-path=\"url(#" + id +
         ")\">\n";
}

std::string HLines(const std::vector<std::pair<double, std::string>>& hlines, const Scale& ys,
                   double x0, double x1) {
  std::string out;
  for (const auto& [v, label] : hlines) {
    if (!ys.Inside(v)) continue;
    const double y = ys.Map(v);
    out +=
        Line(x0, y, x1, y,
             std::string(" stroke=\"#7f7f7f\" stroke-dasharray=\"") + kDash + "\" class=\"hline\"");
    if (!label.empty())
      out += Text(x1 - 4, y - 4, label, " text-anchor=\"end\" fill=\"#555555\" class=\"hlabel\"");
  }
  return out;
}

// Room for a legend of these names to the right of the plot area (0: none).
double LegendWidth(const std::vector<std::string>& names, int width) {
  double w = 0;
  for (const auto& n : names)
    if (!n.empty()) w = std::max(w, TextWidth(n));
  if (w == 0) return 0;
  return std::clamp(w + 44, 80.0, width / 3.0);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::string Escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') break;
        out += c;
    }
  }
  return out;
}

std::string Num(double v) { return Fixed(v, 2); }

std::string Colour(int k) {
  static const char* const kPalette[] = {"#000000", "#d62728", "#1f77b4", "#2ca02c",
                                         "#9467bd", "#ff7f0e", "#8c564b", "#e377c2",
                                         "#7f7f7f", "#bcbd22", "#17becf"};
  constexpr int n = static_cast<int>(sizeof kPalette / sizeof kPalette[0]);
  return kPalette[((k % n) + n) % n];
}

// ---------------------------------------------------------------------------------------------
// Line plots.

std::string Render(const LinePlot& plot) {
  const int W = std::clamp(plot.width, 200, 20000), H = std::clamp(plot.height, 150, 20000);
  std::vector<std::string> names;
  for (const auto& s : plot.series) names.push_back(s.name);
  const double legend_w = LegendWidth(names, W);
  const double x0 = 70, x1 = W - 20 - legend_w, y0 = plot.title.empty() ? 20 : 36,
               y1 = H - (plot.x.label.empty() ? 34 : 50);

  Scale xs, ys;
  xs.log = plot.x.log;
  ys.log = plot.y.log;
  // The valid points of each series, in data units.
  std::vector<std::vector<std::pair<double, double>>> pts(plot.series.size());
  std::vector<double> xv, yv;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const auto& s = plot.series[i];
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t j = 0; j < n; ++j) {
      if (!xs.Valid(s.x[j]) || !ys.Valid(s.y[j])) continue;
      pts[i].emplace_back(s.x[j], s.y[j]);
      xv.push_back(s.x[j]);
      yv.push_back(s.y[j]);
    }
  }
  std::string out = Open(W, H) + Title(plot.title, W);
  if (xv.empty()) return out + NoData(x0, y0, x1, y1) + "</svg>\n";
  for (const auto& h : plot.hlines)
    if (ys.Valid(h.first)) yv.push_back(h.first);
  FitRange(xv, plot.x.log, plot.x.min, plot.x.max, &xs);
  FitRange(yv, plot.y.log, plot.y.min, plot.y.max, &ys);
  xs.p0 = x0;
  xs.p1 = x1;
  ys.p0 = y1;
  ys.p1 = y0;

  out += DrawGrid(xs, true, x0, y0, x1, y1);
  out += DrawGrid(ys, false, x0, y0, x1, y1);
  out += ClipOpen(x0, y0, x1, y1);
  out += HLines(plot.hlines, ys, x0, x1);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const auto& s = plot.series[i];
    const std::string colour = Escape(s.colour.empty() ? Colour(static_cast<int>(i)) : s.colour);
    if (s.line && pts[i].size() >= 2) {
      std::string d;
      for (const auto& [x, y] : pts[i])
        d += (d.empty() ? "M" : " L") + Num(xs.Map(x)) + "," + Num(ys.Map(y));
      out += "<path class=\"series\"" + Attr("d", d) + " fill=\"none\"" + Attr("stroke", colour) +
             Attr("stroke-width", StrokeWidth(s.width, 1.5)) +
             (s.dashed ? Attr("stroke-dasharray", kDash) : "") + " stroke-linejoin=\"round\"/>\n";
    }
    if (s.markers) {
      for (const auto& [x, y] : pts[i])
        out += "<circle class=\"marker\"" + Attr("cx", xs.Map(x)) + Attr("cy", ys.Map(y)) +
               " r=\"2.5\"" + Attr("fill", colour) + "/>\n";
    }
  }
  out += "</g>\n";
  out += Frame(x0, y0, x1, y1);
  out += AxisLabels(plot.x.label, plot.y.label, x0, y0, x1, y1, H - 12.0);

  // Legend.
  double ly = y0 + 10;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const auto& s = plot.series[i];
    if (s.name.empty()) continue;
    const std::string colour = Escape(s.colour.empty() ? Colour(static_cast<int>(i)) : s.colour);
    const double lx = x1 + 12;
    out += "<g class=\"legend\">\n";
    if (s.line || !s.markers)
      out += Line(lx, ly, lx + 24, ly,
                  Attr("stroke", colour) + Attr("stroke-width", StrokeWidth(s.width, 1.5)) +
                      (s.dashed ? Attr("stroke-dasharray", kDash) : ""));
    if (s.markers)
      out += "<circle" + Attr("cx", lx + 12) + Attr("cy", ly) + " r=\"2.5\"" +
             Attr("fill", colour) + "/>\n";
    out += Text(lx + 30, ly + 4, s.name, "");
    out += "</g>\n";
    ly += 18;
  }
  return out + "</svg>\n";
}

// ---------------------------------------------------------------------------------------------
// Bar charts.

std::string Render(const BarChart& chart) {
  const int W = std::clamp(chart.width, 200, 20000), H = std::clamp(chart.height, 150, 20000);
  const double legend_w = LegendWidth(chart.series, W);
  double longest = 0;
  for (const auto& g : chart.groups) longest = std::max(longest, TextWidth(g.label));
  // Slanted labels when there are many groups or a label is wider than its group.
  const double group_w =
      (W - 20 - legend_w - 70) / static_cast<double>(std::max<std::size_t>(chart.groups.size(), 1));
  const bool rotate = chart.groups.size() > 12 || longest > 0.9 * group_w;
  const double bottom = rotate ? std::clamp(longest * 0.75 + 24, 46.0, H / 2.5) : 40.0;
  const double x0 = 70, x1 = W - 20 - legend_w, y0 = chart.title.empty() ? 20 : 36, y1 = H - bottom;

  Scale ys;
  ys.log = chart.log;
  std::size_t per_group = chart.series.size();
  std::vector<double> vals;
  for (const auto& g : chart.groups) {
    per_group = std::max(per_group, g.values.size());
    for (const double v : g.values)
      if (ys.Valid(v)) vals.push_back(std::clamp(v, -1e306, 1e306));
  }
  std::string out = Open(W, H) + Title(chart.title, W);
  if (vals.empty()) return out + NoData(x0, y0, x1, y1) + "</svg>\n";
  for (const auto& h : chart.hlines)
    if (ys.Valid(h.first)) vals.push_back(std::clamp(h.first, -1e306, 1e306));
  if (chart.log) {
    FitRange(vals, true, 0, 0, &ys);
  } else {
    const auto [mn, mx] = std::minmax_element(vals.begin(), vals.end());
    double lo = std::min(0.0, *mn), hi = std::max(0.0, *mx);
    if (!(hi > lo)) hi = 1;
    const double span = hi - lo;
    if (hi > 0) hi += 0.05 * span;
    if (lo < 0) lo -= 0.05 * span;
    ys.lo = lo;
    ys.hi = hi;
  }
  ys.p0 = y1;
  ys.p1 = y0;

  out += DrawGrid(ys, false, x0, y0, x1, y1);
  out += ClipOpen(x0, y0, x1, y1);
  const double slot = (x1 - x0) / static_cast<double>(chart.groups.size());
  const double bw = slot * 0.8 / static_cast<double>(std::max<std::size_t>(per_group, 1));
  const double base = chart.log ? y1 : ys.Map(0);
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const auto& group = chart.groups[g];
    for (std::size_t k = 0; k < group.values.size(); ++k) {
      const double v = group.values[k];
      if (!ys.Valid(v)) continue;
      const double top = ys.Map(std::clamp(v, -1e306, 1e306));
      const double bx = x0 + static_cast<double>(g) * slot + slot * 0.1 +
                        static_cast<double>(k) * bw + std::min(1.0, bw * 0.1);
      const double w = std::max(bw - std::min(2.0, bw * 0.2), 0.5);
      const std::string name = k < chart.series.size() ? chart.series[k] : "";
      std::string tip = group.label;
      if (!name.empty()) tip += (tip.empty() ? "" : ", ") + name;
      tip +=
          (tip.empty() ? "" : ": ") +
          (std::abs(v) >= 1e7 || (v != 0 && std::abs(v) < 1e-3) ? Scientific(v, 3) : Fixed(v, 4));
      out += "<rect class=\"bar\"" + Attr("x", bx) + Attr("y", std::min(top, base)) +
             Attr("width", w) + Attr("height", std::abs(base - top)) +
             Attr("fill", Colour(static_cast<int>(k))) + "><title>" + Escape(tip) +
             "</title></rect>\n";
    }
  }
  out += HLines(chart.hlines, ys, x0, x1);
  out += "</g>\n";
  if (!chart.log) out += Line(x0, base, x1, base, " stroke=\"black\" class=\"zero\"");
  out += Frame(x0, y0, x1, y1);
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const double cx = x0 + (static_cast<double>(g) + 0.5) * slot;
    if (rotate) {
      out += Text(cx, y1 + 12, chart.groups[g].label,
                  " text-anchor=\"end\" transform=\"rotate(-45 " + Num(cx) + " " + Num(y1 + 12) +
                      ")\" class=\"group\"");
    } else {
      out += Text(cx, y1 + 16, chart.groups[g].label, " text-anchor=\"middle\" class=\"group\"");
    }
  }
  out += AxisLabels("", chart.y_label, x0, y0, x1, y1, 0);
  double ly = y0 + 10;
  for (std::size_t k = 0; k < chart.series.size(); ++k) {
    if (chart.series[k].empty()) continue;
    const double lx = x1 + 12;
    out += "<g class=\"legend\">\n<rect" + Attr("x", lx) + Attr("y", ly - 5) +
           " width=\"18\" height=\"10\"" + Attr("fill", Colour(static_cast<int>(k))) + "/>\n" +
           Text(lx + 24, ly + 4, chart.series[k], "") + "</g>\n";
    ly += 18;
  }
  return out + "</svg>\n";
}

// ---------------------------------------------------------------------------------------------
// Canvas.

namespace {

bool Finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

double PxOr(double v, double fallback, double max = 200) {
  return std::isfinite(v) && v >= 0 ? std::min(v, max) : fallback;
}

std::string Paint(const std::string& colour) { return Escape(colour.empty() ? Colour(0) : colour); }

// The 1-2-5 value nearest (in ratio) to v > 0.
double Nice125(double v) {
  const double e = std::floor(std::log10(v));
  const double mag = std::pow(10.0, e);
  double best = mag, best_err = 1e300;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    const double err = std::abs(std::log(m * mag / v));
    if (err < best_err) {
      best_err = err;
      best = m * mag;
    }
  }
  return best;
}

std::string ValueLabel(double v) {
  if (v >= 1e-4 && v < 1e7) {
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(v) + 1e-9)));
    return Fixed(v, decimals);
  }
  return Scientific(v, 0);
}

}  // namespace

Canvas::Canvas(std::string title, int width, int height)
    : title_(std::move(title)),
      width_(std::clamp(width, 100, 20000)),
      height_(std::clamp(height, 100, 20000)) {}

void Canvas::Extend(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  if (!Finite(lo) || !Finite(hi)) return;
  if (!has_bounds_) {
    lo_ = lo;
    hi_ = hi;
    has_bounds_ = true;
    return;
  }
  lo_ = lo_.cwiseMin(lo);
  hi_ = hi_.cwiseMax(hi);
}

void Canvas::Points(const std::vector<Eigen::Vector2d>& p, const std::string& colour,
                    double radius_px, std::size_t max_points) {
  std::vector<Eigen::Vector2d> finite;
  finite.reserve(p.size());
  for (const auto& q : p)
    if (Finite(q)) finite.push_back(q);
  if (finite.empty()) return;
  for (const auto& q : finite) Extend(q, q);
  Item item;
  item.kind = Kind::kPoints;
  item.colour = colour;
  item.px = PxOr(radius_px, 0.8, 20);
  const std::size_t n = finite.size(), m = std::min(n, max_points);
  if (m == 0) return;
  item.p.reserve(m);
  for (std::size_t i = 0; i < m; ++i) item.p.push_back(finite[n == m ? i : i * n / m]);
  items_.push_back(std::move(item));
}

void Canvas::Circle(const Eigen::Vector2d& centre, double radius, const std::string& colour,
                    double stroke_px, bool dashed) {
  if (!Finite(centre) || !std::isfinite(radius) || radius < 0) return;
  Item item;
  item.kind = Kind::kCircle;
  item.p = {centre};
  item.a = radius;
  item.colour = colour;
  item.px = PxOr(stroke_px, 1.5);
  item.dashed = dashed;
  Extend(centre.array() - radius, centre.array() + radius);
  items_.push_back(std::move(item));
}

void Canvas::Ellipse(const Eigen::Vector2d& centre, double a, double b, double angle_rad,
                     const std::string& colour, double stroke_px) {
  if (!Finite(centre) || !std::isfinite(a) || !std::isfinite(b) || !std::isfinite(angle_rad))
    return;
  Item item;
  item.kind = Kind::kEllipse;
  item.p = {centre};
  item.a = std::abs(a);
  item.b = std::abs(b);
  item.angle = std::remainder(angle_rad, 2 * kPi);
  item.colour = colour;
  item.px = PxOr(stroke_px, 1.0);
  const double c = std::cos(item.angle), s = std::sin(item.angle);
  const Eigen::Vector2d half(std::hypot(item.a * c, item.b * s),
                             std::hypot(item.a * s, item.b * c));
  Extend(centre - half, centre + half);
  items_.push_back(std::move(item));
}

void Canvas::Polyline(const std::vector<Eigen::Vector2d>& p, const std::string& colour,
                      double stroke_px, bool dashed, bool arrows) {
  Item item;
  item.kind = Kind::kPolyline;
  for (const auto& q : p)
    if (Finite(q)) {
      item.p.push_back(q);
      Extend(q, q);
    }
  if (item.p.empty()) return;
  item.colour = colour;
  item.px = PxOr(stroke_px, 1.5);
  item.dashed = dashed;
  item.arrows = arrows;
  items_.push_back(std::move(item));
}

void Canvas::Marker(const Eigen::Vector2d& at, const std::string& colour, double size_px) {
  if (!Finite(at)) return;
  Item item;
  item.kind = Kind::kMarker;
  item.p = {at};
  item.colour = colour;
  item.px = PxOr(size_px, 7);
  Extend(at, at);
  items_.push_back(std::move(item));
}

void Canvas::Label(const Eigen::Vector2d& at, const std::string& text, double dx_px, double dy_px) {
  if (!Finite(at)) return;
  Item item;
  item.kind = Kind::kLabel;
  item.p = {at};
  item.text = text;
  item.dx = std::isfinite(dx_px) ? std::clamp(dx_px, -1000.0, 1000.0) : 0;
  item.dy = std::isfinite(dy_px) ? std::clamp(dy_px, -1000.0, 1000.0) : 0;
  Extend(at, at);
  items_.push_back(std::move(item));
}

void Canvas::Legend(const std::string& name, const std::string& colour) {
  legend_.emplace_back(name, colour);
}

void Canvas::Caption(const std::string& text) { captions_.push_back(text); }

void Canvas::ScaleBar(const std::string& unit) {
  scale_bar_ = true;
  scale_unit_ = unit;
}

std::string Canvas::Render() const {
  const double W = width_, H = height_;
  const double margin = 16;
  const double caption_h = 16.0 * static_cast<double>(captions_.size());
  const double bar_h = scale_bar_ && has_bounds_ ? 28 : 0;
  // The legend sits to the right of the drawing, not over it.
  double legend_w = 0;
  if (!legend_.empty()) {
    for (const auto& [name, colour] : legend_) legend_w = std::max(legend_w, TextWidth(name));
    legend_w = std::min(legend_w + 40, W / 2);
  }
  const double fx0 = margin, fx1 = W - margin - (legend_w > 0 ? legend_w + 10 : 0),
               fy0 = title_.empty() ? margin : 36,
               fy1 = std::max(fy0 + 20, H - margin - caption_h - bar_h);
  std::string out = Open(width_, height_) + Title(title_, width_);
  for (std::size_t i = 0; i < captions_.size(); ++i)
    out += Text(margin, H - margin - caption_h + 16.0 * static_cast<double>(i) + 12, captions_[i],
                " fill=\"#333333\" class=\"caption\"");
  if (!has_bounds_) return out + NoData(fx0, fy0, fx1, fy1) + "</svg>\n";

  // Centre and half-spans of the bounds (halved first: no overflow), then one scale for both.
  const Eigen::Vector2d c = lo_ * 0.5 + hi_ * 0.5;
  double hx = hi_.x() * 0.5 - lo_.x() * 0.5, hy = hi_.y() * 0.5 - lo_.y() * 0.5;
  if (hx < 1e-300 && hy < 1e-300) hx = hy = 0.5;
  const double fw = fx1 - fx0, fh = fy1 - fy0;
  double s = std::min(hx > 0 ? fw / (2 * hx) : 1e300, hy > 0 ? fh / (2 * hy) : 1e300);
  if (!std::isfinite(s) || s <= 0) s = 1;
  const double cxp = (fx0 + fx1) / 2, cyp = (fy0 + fy1) / 2;
  auto X = [&](double x) { return Px(cxp + (x - c.x()) * s); };
  auto Y = [&](double y) { return Px(cyp - (y - c.y()) * s); };
  auto XY = [&](const Eigen::Vector2d& p) { return Num(X(p.x())) + "," + Num(Y(p.y())); };

  for (const auto& it : items_) {
    const std::string colour = Paint(it.colour);
    const std::string dash = it.dashed ? Attr("stroke-dasharray", kDash) : "";
    switch (it.kind) {
      case Kind::kPoints: {
        std::string d;
        d.reserve(it.p.size() * 16);
        for (const auto& q : it.p) d += "M" + XY(q) + "h0";
        out += "<path class=\"points\"" + Attr("d", d) + " fill=\"none\"" + Attr("stroke", colour) +
               Attr("stroke-width", 2 * it.px) + " stroke-linecap=\"round\"/>\n";
        break;
      }
      case Kind::kCircle:
        out += "<circle class=\"circle\"" + Attr("cx", X(it.p[0].x())) +
               Attr("cy", Y(it.p[0].y())) + Attr("r", Px(it.a * s)) + " fill=\"none\"" +
               Attr("stroke", colour) + Attr("stroke-width", it.px) + dash + "/>\n";
        break;
      case Kind::kEllipse: {
        const std::string cx = Num(X(it.p[0].x())), cy = Num(Y(it.p[0].y()));
        out += "<ellipse class=\"ellipse\"" + Attr("cx", cx) + Attr("cy", cy) +
               Attr("rx", Px(it.a * s)) + Attr("ry", Px(it.b * s)) + " transform=\"rotate(" +
               Num(-it.angle * 180 / kPi) + " " + cx + " " + cy + ")\" fill=\"none\"" +
               Attr("stroke", colour) + Attr("stroke-width", it.px) + "/>\n";
        break;
      }
      case Kind::kPolyline: {
        if (it.p.size() < 2) break;
        std::string d;
        for (const auto& q : it.p) d += (d.empty() ? "M" : " L") + XY(q);
        out += "<path class=\"polyline\"" + Attr("d", d) + " fill=\"none\"" +
               Attr("stroke", colour) + Attr("stroke-width", it.px) + dash +
               " stroke-linejoin=\"round\"/>\n";
        if (!it.arrows) break;
        std::string heads;
        const double len = 4 + 2 * it.px, half = 0.45 * len;
        for (std::size_t i = 0; i + 1 < it.p.size(); ++i) {
          const Eigen::Vector2d a(X(it.p[i].x()), Y(it.p[i].y()));
          const Eigen::Vector2d b(X(it.p[i + 1].x()), Y(it.p[i + 1].y()));
          const double l = (b - a).norm();
          if (!(l > 1e-9)) continue;
          const Eigen::Vector2d u = (b - a) / l, n(-u.y(), u.x());
          const Eigen::Vector2d base = b - u * len;
          const Eigen::Vector2d l1 = base + n * half, l2 = base - n * half;
          heads += "M" + Num(b.x()) + "," + Num(b.y()) + "L" + Num(l1.x()) + "," + Num(l1.y()) +
                   "L" + Num(l2.x()) + "," + Num(l2.y()) + "Z";
        }
        if (!heads.empty())
          out += "<path class=\"arrow\"" + Attr("d", heads) + Attr("fill", colour) + "/>\n";
        break;
      }
      case Kind::kMarker:
        out += "<rect class=\"marker\"" + Attr("x", X(it.p[0].x()) - it.px / 2) +
               Attr("y", Y(it.p[0].y()) - it.px / 2) + Attr("width", it.px) +
               Attr("height", it.px) + Attr("fill", colour) + "/>\n";
        break;
      case Kind::kLabel:
        out += Text(X(it.p[0].x()) + it.dx, Y(it.p[0].y()) + it.dy, it.text, " class=\"label\"");
        break;
    }
  }

  if (!legend_.empty()) {
    const double w = legend_w, bx = fx1 + 10, by = fy0;
    out += "<g class=\"legend\">\n<rect" + Attr("x", bx) + Attr("y", by) + Attr("width", w) +
           Attr("height", 18.0 * static_cast<double>(legend_.size()) + 8) +
           " fill=\"white\" stroke=\"#bbbbbb\"/>\n";
    for (std::size_t i = 0; i < legend_.size(); ++i) {
      const double ly = by + 13 + 18.0 * static_cast<double>(i);
      out += Line(bx + 8, ly, bx + 28, ly,
                  Attr("stroke", Paint(legend_[i].second)) + " stroke-width=\"3\"");
      out += Text(bx + 34, ly + 4, legend_[i].first, "");
    }
    out += "</g>\n";
  }

  if (scale_bar_) {
    const double extent = 2 * std::max(hx, hy);
    const double value = Nice125(extent / 5);
    const double len = value * s;
    if (std::isfinite(value) && value > 0 && std::isfinite(len)) {
      const double x0 = fx0 + 4, x1 = Px(x0 + len), y = fy1 + 20;
      std::string label = ValueLabel(value);
      if (!scale_unit_.empty()) label += " " + scale_unit_;
      out += "<g class=\"scalebar\">\n" +
             Line(x0, y, x1, y, " stroke=\"black\" stroke-width=\"2\"") +
             Line(x0, y - 4, x0, y + 4, " stroke=\"black\"") +
             Line(x1, y - 4, x1, y + 4, " stroke=\"black\"") +
             Text(x1 + 6, y + 4, label, " class=\"scalebar-label\"") + "</g>\n";
    }
  }
  return out + "</svg>\n";
}

}  // namespace castbench::reports::svg
