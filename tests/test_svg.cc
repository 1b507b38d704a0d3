#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "reports/svg.h"

namespace castbench::reports::svg {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// Tags balance (every <name ...> closed by </name> or self-closed), entities are the five XML
// ones, starts with <svg, ends with </svg>\n, and no "nan" / "inf" anywhere.
::testing::AssertionResult WellFormed(const std::string& s) {
  if (s.rfind("<svg", 0) != 0) return ::testing::AssertionFailure() << "does not start with <svg";
  const std::string end = "</svg>\n";
  if (s.size() < end.size() || s.compare(s.size() - end.size(), end.size(), end) != 0)
    return ::testing::AssertionFailure() << "does not end with </svg>\\n";
  std::string lower(s);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("nan") != std::string::npos) return ::testing::AssertionFailure() << "nan";
  if (lower.find("inf") != std::string::npos) return ::testing::AssertionFailure() << "inf";
  std::vector<std::string> stack;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '&') {
      static const char* const kEntities[] = {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"};
      bool ok = false;
      for (const char* e : kEntities) ok = ok || s.compare(i, std::string(e).size(), e) == 0;
      if (!ok) return ::testing::AssertionFailure() << "bare & at " << i;
      ++i;
      continue;
    }
    if (s[i] == '>') return ::testing::AssertionFailure() << "stray > at " << i;
    if (s[i] != '<') {
      ++i;
      continue;
    }
    if (s.compare(i, 5, "<?xml") == 0) {
      const auto e = s.find("?>", i);
      if (e == std::string::npos) return ::testing::AssertionFailure() << "unclosed <?xml";
      i = e + 2;
      continue;
    }
    const auto close = s.find('>', i);
    if (close == std::string::npos) return ::testing::AssertionFailure() << "unclosed tag at " << i;
    const std::string tag = s.substr(i + 1, close - i - 1);
    if (tag.find('<') != std::string::npos)
      return ::testing::AssertionFailure() << "< inside tag at " << i;
    i = close + 1;
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag";
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name)
        return ::testing::AssertionFailure() << "unbalanced </" << name << ">";
      stack.pop_back();
      continue;
    }
    if (tag.back() == '/') continue;
    std::size_t n = 0;
    while (n < tag.size() && !std::isspace(static_cast<unsigned char>(tag[n]))) ++n;
    stack.push_back(tag.substr(0, n));
  }
  if (!stack.empty()) return ::testing::AssertionFailure() << "unclosed <" << stack.back() << ">";
  return ::testing::AssertionSuccess();
}

std::size_t Count(const std::string& s, const std::string& sub) {
  std::size_t n = 0;
  for (auto p = s.find(sub); p != std::string::npos; p = s.find(sub, p + sub.size())) ++n;
  return n;
}

// The start tags `<name ...>` that contain `marker` (e.g. class="bar").
std::vector<std::string> Tags(const std::string& s, const std::string& name,
                              const std::string& marker) {
  std::vector<std::string> out;
  const std::string open = "<" + name + " ";
  for (auto p = s.find(open); p != std::string::npos; p = s.find(open, p + 1)) {
    const std::string tag = s.substr(p, s.find('>', p) - p + 1);
    if (tag.find(marker) != std::string::npos) out.push_back(tag);
  }
  return out;
}

std::string AttrText(const std::string& tag, const std::string& attr) {
  const std::string key = " " + attr + "=\"";
  const auto p = tag.find(key);
  if (p == std::string::npos) return "";
  const auto b = p + key.size();
  return tag.substr(b, tag.find('"', b) - b);
}

double Attr(const std::string& tag, const std::string& attr) {
  const std::string v = AttrText(tag, attr);
  return v.empty() ? kNaN : std::stod(v);
}

// The texts of <text ...> elements with this class.
std::vector<std::string> Texts(const std::string& s, const std::string& cls) {
  std::vector<std::string> out;
  const std::string key = "class=\"" + cls + "\"";
  for (const auto& tag : Tags(s, "text", key)) {
    const auto p = s.find(tag);
    const auto b = p + tag.size();
    out.push_back(s.substr(b, s.find("</text>", b) - b));
  }
  return out;
}

Series Make(const std::vector<double>& x, const std::vector<double>& y, std::string name = "") {
  Series s;
  s.name = std::move(name);
  s.x = x;
  s.y = y;
  return s;
}

TEST(Svg, CheckerRejectsBadOutput) {
  EXPECT_TRUE(WellFormed("<svg a=\"1\"><g><rect/></g><text>&amp;</text></svg>\n"));
  EXPECT_FALSE(WellFormed("<svg><g></svg>\n"));
  EXPECT_FALSE(WellFormed("<svg><rect x=\"NaN\"/></svg>\n"));
  EXPECT_FALSE(WellFormed("<svg><text>-inf</text></svg>\n"));
  EXPECT_FALSE(WellFormed("<svg><text>a & b</text></svg>\n"));
  EXPECT_FALSE(WellFormed("<svg></svg>"));
  EXPECT_FALSE(WellFormed("<g></g><svg></svg>\n"));
}

TEST(Svg, Escape) {
  EXPECT_EQ(Escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  EXPECT_EQ(Escape("plain"), "plain");
  EXPECT_EQ(Escape(std::string("x\x01y")), "xy");
}

TEST(Svg, NumIsFixedAndFinite) {
  EXPECT_EQ(Num(1.234), "1.23");
  EXPECT_EQ(Num(1.5), "1.5");
  EXPECT_EQ(Num(3), "3");
  EXPECT_EQ(Num(-0.001), "0");
  EXPECT_EQ(Num(-2.5), "-2.5");
  EXPECT_EQ(Num(kNaN), "0");
  EXPECT_EQ(Num(-kInf), "0");
}

TEST(Svg, Palette) {
  EXPECT_EQ(Colour(0), "#000000");
  std::set<std::string> first;
  for (int k = 0; k < 9; ++k) first.insert(Colour(k));
  EXPECT_EQ(first.size(), 9u);
  EXPECT_EQ(Colour(11), Colour(0));
  EXPECT_EQ(Colour(-1), Colour(10));
}

TEST(Svg, LinePlotFivePoints) {
  LinePlot plot;
  plot.title = "Error & time";
  plot.x.label = "points";
  plot.y.label = "error";
  plot.series.push_back(Make({1, 2, 3, 4, 5}, {2, 4, 3, 5, 1}, "method <a>"));
  const std::string s = Render(plot);
  EXPECT_TRUE(WellFormed(s));
  const auto paths = Tags(s, "path", "class=\"series\"");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(Count(AttrText(paths[0], "d"), ","), 5u);
  EXPECT_EQ(Count(s, "class=\"marker\""), 5u);
  EXPECT_NE(s.find("method &lt;a&gt;"), std::string::npos);
  EXPECT_NE(s.find("Error &amp; time"), std::string::npos);
  EXPECT_NE(s.find("width=\"760\" height=\"460\" viewBox=\"0 0 760 460\""), std::string::npos);
  EXPECT_GE(Texts(s, "xtick").size(), 4u);
  EXPECT_LE(Texts(s, "xtick").size(), 10u);
}

TEST(Svg, LinePlotSkipsNonFinite) {
  LinePlot plot;
  plot.series.push_back(Make({1, 2, 3, 4, 5}, {2, 4, kNaN, 5, 1}));
  plot.series.push_back(Make({1, kInf, 3}, {1, 2, 3, 4}));  // the extra y is ignored
  plot.hlines = {{kNaN, "bad"}, {3, "limit"}};
  plot.x.min = kNaN;
  plot.x.max = kInf;
  const std::string s = Render(plot);
  EXPECT_TRUE(WellFormed(s));
  const auto paths = Tags(s, "path", "class=\"series\"");
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(Count(AttrText(paths[0], "d"), ","), 4u);
  EXPECT_EQ(Count(AttrText(paths[1], "d"), ","), 2u);
  EXPECT_EQ(Count(s, "class=\"marker\""), 6u);
  EXPECT_EQ(Count(s, "class=\"hline\""), 1u);
  EXPECT_EQ(s.find("bad"), std::string::npos);
}

TEST(Svg, LinePlotLogDecades) {
  LinePlot plot;
  plot.x.log = true;
  plot.y.log = true;
  plot.series.push_back(Make({0.001, 0.01, 0.1, 1, 10, 0, -1}, {0.001, 0.01, 0.1, 1, 10, 1, 1}));
  const std::string s = Render(plot);
  EXPECT_TRUE(WellFormed(s));
  EXPECT_EQ(Count(s, "class=\"marker\""), 5u);  // x = 0 and x = -1 skipped on the log axis
  const auto labels = Texts(s, "xtick");
  const std::set<std::string> decades = {"0.001", "0.01", "0.1", "1", "10"};
  std::size_t found = 0;
  for (const auto& l : labels) found += decades.count(l);
  EXPECT_GE(found, 4u);
  EXPECT_LE(labels.size(), 6u);
  EXPECT_GT(Count(s, "class=\"minor\""), 20u);  // 4 decades: minor grid at 2..9
}

TEST(Svg, LinePlotFixedAxisHonoured) {
  LinePlot plot;
  plot.x.min = 0;
  plot.x.max = 10;
  plot.series.push_back(Make({2, 5, 10}, {1, 2, 3}));
  const std::string s = Render(plot);
  EXPECT_TRUE(WellFormed(s));
  const auto markers = Tags(s, "circle", "class=\"marker\"");
  ASSERT_EQ(markers.size(), 3u);
  double max_grid = -1, min_grid = 1e9;
  for (const auto& g : Tags(s, "line", "class=\"grid\"")) {
    if (Attr(g, "x1") != Attr(g, "x2")) continue;  // vertical grid lines only
    max_grid = std::max(max_grid, Attr(g, "x1"));
    min_grid = std::min(min_grid, Attr(g, "x1"));
  }
  EXPECT_DOUBLE_EQ(Attr(markers[2], "cx"), max_grid);
  const auto frame = Tags(s, "rect", "class=\"frame\"");
  ASSERT_EQ(frame.size(), 1u);
  EXPECT_DOUBLE_EQ(Attr(frame[0], "x") + Attr(frame[0], "width"), max_grid);
  EXPECT_DOUBLE_EQ(Attr(frame[0], "x"), min_grid);
  // A point at x = 5 lands half-way.
  EXPECT_NEAR(Attr(markers[1], "cx"), (min_grid + max_grid) / 2, 0.011);
}

TEST(Svg, Deterministic) {
  LinePlot plot;
  plot.title = "t";
  for (int k = 0; k < 3; ++k) {
    std::vector<double> x, y;
    for (int i = 0; i < 50; ++i) {
      x.push_back(i * 0.37);
      y.push_back(std::sin(i * 0.1 + k) * 1e-3);
    }
    plot.series.push_back(Make(x, y, std::string(1, static_cast<char>('a' + k))));
  }
  plot.series[1].dashed = true;
  const std::string a = Render(plot), b = Render(plot);
  EXPECT_TRUE(WellFormed(a));
  EXPECT_EQ(a, b);
  BarChart chart;
  chart.series = {"a"};
  chart.groups = {{"g", {1.25}}};
  EXPECT_EQ(Render(chart), Render(chart));
}

TEST(Svg, EmptyInputsSayNoData) {
  LinePlot plot;
  plot.title = "empty";
  EXPECT_TRUE(WellFormed(Render(plot)));
  EXPECT_NE(Render(plot).find("no data"), std::string::npos);
  plot.series.push_back(Make({kNaN, 1}, {1, kInf}, "only bad"));
  EXPECT_TRUE(WellFormed(Render(plot)));
  EXPECT_NE(Render(plot).find("no data"), std::string::npos);

  BarChart chart;
  EXPECT_TRUE(WellFormed(Render(chart)));
  EXPECT_NE(Render(chart).find("no data"), std::string::npos);
  chart.series = {"a"};
  chart.groups = {{"g", {kNaN}}};
  EXPECT_TRUE(WellFormed(Render(chart)));
  EXPECT_NE(Render(chart).find("no data"), std::string::npos);

  Canvas canvas("empty");
  canvas.Points({Eigen::Vector2d(kNaN, 0)}, "red");
  canvas.ScaleBar("mm");
  canvas.Caption("a caption");
  EXPECT_TRUE(WellFormed(canvas.Render()));
  EXPECT_NE(canvas.Render().find("no data"), std::string::npos);
}

TEST(Svg, BarChartCountsBars) {
  BarChart chart;
  chart.title = "Runtime";
  chart.y_label = "seconds";
  chart.series = {"ours", "baseline"};
  chart.groups = {{"small", {1, 2}}, {"medium", {3, 4}}, {"large", {5, 6}}};
  chart.hlines = {{4.5, "budget"}};
  const std::string s = Render(chart);
  EXPECT_TRUE(WellFormed(s));
  const auto bars = Tags(s, "rect", "class=\"bar\"");
  EXPECT_EQ(bars.size(), 6u);
  EXPECT_EQ(Texts(s, "group").size(), 3u);
  EXPECT_EQ(Count(s, "class=\"hline\""), 1u);
  // Taller for larger values, all on the zero line.
  const auto zero = Tags(s, "line", "class=\"zero\"");
  ASSERT_EQ(zero.size(), 1u);
  for (std::size_t i = 0; i < bars.size(); ++i) {
    EXPECT_NEAR(Attr(bars[i], "y") + Attr(bars[i], "height"), Attr(zero[0], "y1"), 0.011);
    if (i > 0) {
      EXPECT_GT(Attr(bars[i], "height"), Attr(bars[i - 1], "height"));
    }
  }
}

TEST(Svg, BarChartNegativeBelowZero) {
  BarChart chart;
  chart.series = {"delta"};
  chart.groups = {{"a", {2}}, {"b", {-1}}, {"c", {kNaN}}, {"d", {}}};
  const std::string s = Render(chart);
  EXPECT_TRUE(WellFormed(s));
  const auto bars = Tags(s, "rect", "class=\"bar\"");
  ASSERT_EQ(bars.size(), 2u);
  const auto zero = Tags(s, "line", "class=\"zero\"");
  ASSERT_EQ(zero.size(), 1u);
  const double y0 = Attr(zero[0], "y1");
  EXPECT_NEAR(Attr(bars[0], "y") + Attr(bars[0], "height"), y0, 0.011);  // above
  EXPECT_NEAR(Attr(bars[1], "y"), y0, 0.011);                            // below
  EXPECT_GT(Attr(bars[1], "height"), 0);
  EXPECT_NEAR(Attr(bars[0], "height"), 2 * Attr(bars[1], "height"), 0.05);
}

TEST(Svg, BarChartLogSkipsNonPositive) {
  BarChart chart;
  chart.log = true;
  chart.series = {"a", "b"};
  chart.groups = {{"x", {0.01, 0}}, {"y", {100, -3}}};
  const std::string s = Render(chart);
  EXPECT_TRUE(WellFormed(s));
  EXPECT_EQ(Tags(s, "rect", "class=\"bar\"").size(), 2u);
  EXPECT_EQ(Count(s, "class=\"zero\""), 0u);
  const auto labels = Texts(s, "ytick");
  EXPECT_NE(std::find(labels.begin(), labels.end(), "0.01"), labels.end());
  EXPECT_NE(std::find(labels.begin(), labels.end(), "100"), labels.end());
}

TEST(Svg, BarChartRotatesManyGroups) {
  BarChart chart;
  chart.series = {"v"};
  for (int i = 0; i < 13; ++i) chart.groups.push_back({"group " + std::to_string(i), {1.0 + i}});
  std::string s = Render(chart);
  EXPECT_TRUE(WellFormed(s));
  EXPECT_EQ(Count(s, "rotate(-45"), 13u);
  chart.groups.resize(12);
  for (int i = 0; i < 12; ++i) chart.groups[i].label = std::to_string(i);  // short: upright
  s = Render(chart);
  EXPECT_EQ(Count(s, "rotate(-45"), 0u);
  // A few groups whose labels are wider than the groups: slanted too.
  chart.groups = {{"robust_least_squares_long_name", {1}}, {"paper_gauss_newton_long_name", {2}},
                  {"ceres_lm_cauchy_long_name", {3}},      {"nlopt_minimum_zone_long_name", {4}},
                  {"cgal_ransac_long_name", {5}},          {"pcl_ransac_long_name", {6}}};
  s = Render(chart);
  EXPECT_EQ(Count(s, "rotate(-45"), 6u);
  chart.groups.resize(3);
  for (auto& g : chart.groups) g.label = "abc";
  s = Render(chart);
  EXPECT_EQ(Count(s, "rotate(-45"), 0u);
}

TEST(Svg, CanvasEqualAspectCircles) {
  Canvas c("plan", 640, 300);
  c.Circle({0, 0}, 1, "red");
  c.Circle({10, 0}, 1, "blue", 1.0, true);
  c.Ellipse({5, 0}, 2, 1, 0.5, "green");
  const std::string s = c.Render();
  EXPECT_TRUE(WellFormed(s));
  const auto circles = Tags(s, "circle", "class=\"circle\"");
  ASSERT_EQ(circles.size(), 2u);
  EXPECT_EQ(AttrText(circles[0], "r"), AttrText(circles[1], "r"));
  const double r = Attr(circles[0], "r");
  EXPECT_GT(r, 0);
  // Centres 10 data units apart: 10 radii apart in pixels.
  EXPECT_NEAR(Attr(circles[1], "cx") - Attr(circles[0], "cx"), 10 * r, 0.05);
  EXPECT_NEAR(Attr(circles[1], "cy"), Attr(circles[0], "cy"), 1e-9);
  const auto ellipses = Tags(s, "ellipse", "class=\"ellipse\"");
  ASSERT_EQ(ellipses.size(), 1u);
  EXPECT_NEAR(Attr(ellipses[0], "rx"), 2 * r, 0.05);
  EXPECT_NEAR(Attr(ellipses[0], "ry"), r, 0.05);
  EXPECT_NE(ellipses[0].find("rotate(-28.65 "), std::string::npos);  // ccw in data: y up
}

TEST(Svg, CanvasYUp) {
  Canvas c("y up");
  c.Marker({0, 0}, "red");
  c.Marker({0, 5}, "blue");
  c.Polyline({{0, 0}, {3, 1}, {kNaN, 2}, {0, 5}}, "black", 1.5, false, true);
  c.Label({0, 5}, "top <5>");
  c.Legend("markers & lines", "red");
  const std::string s = c.Render();
  EXPECT_TRUE(WellFormed(s));
  const auto m = Tags(s, "rect", "class=\"marker\"");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_LT(Attr(m[1], "y"), Attr(m[0], "y"));
  EXPECT_DOUBLE_EQ(Attr(m[1], "x"), Attr(m[0], "x"));
  const auto poly = Tags(s, "path", "class=\"polyline\"");
  ASSERT_EQ(poly.size(), 1u);
  EXPECT_EQ(Count(AttrText(poly[0], "d"), ","), 3u);
  const auto arrows = Tags(s, "path", "class=\"arrow\"");
  ASSERT_EQ(arrows.size(), 1u);
  EXPECT_EQ(Count(AttrText(arrows[0], "d"), "Z"), 2u);
  EXPECT_NE(s.find("top &lt;5&gt;"), std::string::npos);
  EXPECT_NE(s.find("markers &amp; lines"), std::string::npos);
}

TEST(Svg, CanvasPointsStrided) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < 1000; ++i) p.emplace_back(i * 0.01, std::cos(i * 0.01));
  Canvas c("cloud");
  c.Points(p, "#1f77b4", 0.8, 100);
  const std::string s = c.Render();
  EXPECT_TRUE(WellFormed(s));
  const auto paths = Tags(s, "path", "class=\"points\"");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(Count(AttrText(paths[0], "d"), "M"), 100u);
  Canvas all("cloud");
  all.Points(p, "#1f77b4");
  EXPECT_EQ(Count(AttrText(Tags(all.Render(), "path", "class=\"points\"")[0], "d"), "M"), 1000u);
  EXPECT_EQ(c.Render(), c.Render());
}

TEST(Svg, CanvasScaleBarIs125) {
  for (const double extent : {0.37, 3.0, 47.0, 120.0, 9000.0}) {
    Canvas c("part");
    c.Points({{0, 0}, {extent, extent * 0.5}}, "black");
    c.ScaleBar("mm");
    const std::string s = c.Render();
    EXPECT_TRUE(WellFormed(s));
    const auto label = Texts(s, "scalebar-label");
    ASSERT_EQ(label.size(), 1u);
    ASSERT_GE(label[0].size(), 4u);
    EXPECT_EQ(label[0].substr(label[0].size() - 3), " mm");
    const double v = std::stod(label[0]);
    const double mant = v / std::pow(10.0, std::floor(std::log10(v) + 1e-9));
    EXPECT_TRUE(std::abs(mant - 1) < 1e-6 || std::abs(mant - 2) < 1e-6 || std::abs(mant - 5) < 1e-6)
        << label[0];
    EXPECT_GT(v, extent / 5 / 2.5) << label[0];
    EXPECT_LT(v, extent / 5 * 2.5) << label[0];
  }
}

TEST(Svg, CanvasDegenerateBounds) {
  Canvas c("one point");
  c.Marker({3, 4}, "red");
  c.ScaleBar("m");
  const std::string s = c.Render();
  EXPECT_TRUE(WellFormed(s));
  EXPECT_EQ(s.find("no data"), std::string::npos);
  EXPECT_EQ(Tags(s, "rect", "class=\"marker\"").size(), 1u);
  EXPECT_EQ(Texts(s, "scalebar-label").size(), 1u);
}

TEST(Svg, ExtremeValuesStayFinite) {
  LinePlot plot;
  plot.series.push_back(Make({-1e308, 0, 1e308}, {1e-320, 5, -1e308}, "huge"));
  plot.hlines = {{1e308, "top"}, {kInf, "inf"}};
  EXPECT_TRUE(WellFormed(Render(plot)));
  plot.x.log = plot.y.log = true;
  EXPECT_TRUE(WellFormed(Render(plot)));
  LinePlot flat;
  flat.series.push_back(Make({2, 2}, {7, 7}));
  EXPECT_TRUE(WellFormed(Render(flat)));
  EXPECT_EQ(Count(Render(flat), "class=\"marker\""), 2u);
  BarChart chart;
  chart.groups = {{"a", {1e308, -1e308, 0}}};
  chart.width = -5;
  EXPECT_TRUE(WellFormed(Render(chart)));
  Canvas c("", 0, 0);
  c.Circle({1e308, 0}, 1e308, "red");
  c.Ellipse({0, 0}, kNaN, 1, 0, "red");
  c.Points({{-1e308, -1e308}}, "", kInf);
  c.Label({0, 0}, "x", kNaN, kInf);
  c.ScaleBar("");
  EXPECT_TRUE(WellFormed(c.Render()));
}

}  // namespace
}  // namespace castbench::reports::svg
