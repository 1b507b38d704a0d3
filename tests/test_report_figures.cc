// The reports' figures: each section that draws one links it from its Markdown, names its file,
// and gives a complete SVG of the data it was given.
#include <gtest/gtest.h>

#include "benchmarks/cylinder_accuracy.h"
#include "reports/cylinder_tables.h"
#include "reports/figures.h"
#include "reports/hole_tables.h"
#include "reports/tour_tables.h"

namespace castbench::reports {
namespace {

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// Linked from the text, a whole SVG document, no non-finite number.
void ExpectFigure(const std::string& md, const Figure& f) {
  EXPECT_NE(md.find("](" + f.file + ")"), std::string::npos) << f.file;
  EXPECT_EQ(f.svg.rfind("<svg", 0), 0u) << f.file;
  EXPECT_EQ(f.svg.substr(f.svg.size() - 7), "</svg>\n") << f.file;
  EXPECT_EQ(f.svg.find("nan"), std::string::npos) << f.file;
  EXPECT_EQ(f.svg.find("inf"), std::string::npos) << f.file;
  EXPECT_FALSE(f.caption.empty());
}

TEST(ReportFigures, CylinderErrorAgainstNoiseHasALinePerMethodAndTheBound) {
  bench::CylinderSuiteOptions o;
  o.arcs = {180};
  o.sigmas = {0.01, 0.05};
  o.outliers = {0};
  o.instances = 2;
  o.points = 300;
  o.methods = {"least_squares", "ceres_lm"};
  const auto recs = bench::RunCylinderArcs(o, nullptr);
  std::vector<Figure> figures;
  const std::string md = CylinderArcsSection(recs, &figures);
  ASSERT_EQ(figures.size(), 2u);
  EXPECT_EQ(figures[0].file, "cylinder_angle_vs_noise.svg");
  EXPECT_EQ(figures[1].file, "cylinder_radius_vs_noise.svg");
  for (const auto& f : figures) {
    ExpectFigure(md, f);
    for (const char* name : {"least_squares", "ceres_lm", "Cramer-Rao bound"})
      EXPECT_NE(f.svg.find(name), std::string::npos) << name;
  }
  // Without a list, no figure and no link.
  EXPECT_EQ(CylinderArcsSection(recs).find(".svg"), std::string::npos);
}

TEST(ReportFigures, HolesSuiteTableAndFigures) {
  std::vector<bench::Record> recs;
  for (const char* m : {"sweep_rolling_band", "pcl_angle"})
    for (double noise : {0.01, 0.03}) {
      bench::Record r;
      r.family = "holes";
      r.method = m;
      r.dataset = "plate";
      r.metrics = {{"noise", noise},
                   {"matched", 9},
                   {"expected", 9},
                   {"false_holes", 0},
                   {"center_err_mean", 0.005 + noise / 10},
                   {"diam_err_mean", 0.012},
                   {"ratio_diameter", 1.1}};
      recs.push_back(r);
    }
  bench::Record specimen = recs[0];
  specimen.dataset = "specimen";  // a case of its own, not in the sweep's means
  specimen.metrics["center_err_mean"] = 99;
  recs.push_back(specimen);
  std::vector<Figure> figures;
  const std::string md = HolesSuiteSection(recs, &figures);
  ASSERT_EQ(figures.size(), 2u);
  for (const auto& f : figures) ExpectFigure(md, f);
  EXPECT_EQ(Count(md, "| `sweep_rolling_band` |"), 2u);
  EXPECT_NE(md.find("| 0.0060 |"), std::string::npos) << md;  // 0.005 + 0.01 / 10
  EXPECT_EQ(md.find("99"), std::string::npos);
  EXPECT_NE(HolesSuiteSection({}).find("No sweep-plate records"), std::string::npos);
}

// The holes_anywhere section pools a view tilt's records over samplings, weighting each
// record's mean errors by the holes it matched, and keeps the bore leans apart.
TEST(ReportFigures, HolesAnywhereByViewTiltAndLean) {
  std::vector<bench::Record> recs;
  auto add = [&](double lean, double tilt, int sampling, double matched, double centre) {
    bench::Record r;
    r.family = "holes_anywhere";
    r.method = "sweep_rolling_band";
    r.labels["scene"] = "tilted-plate";
    r.metrics = {{"tilt", tilt},          {"sampling", sampling}, {"matched", matched},
                 {"expected", 8},         {"false_holes", 0},     {"center_err_mean", centre},
                 {"diam_err_mean", 0.01}, {"axis_deg_max", 0.1},  {"axis_from_wall", 2}};
    if (lean > 0) {
      r.metrics["hole_tilt"] = lean;
      r.metrics["axis_from_rim"] = 3;
    }
    recs.push_back(r);
  };
  add(0, 30, 0, 8, 0.01);
  add(0, 30, 1, 4, 0.04);  // pooled with the line above: (8 x 0.01 + 4 x 0.04) / 12 = 0.02
  add(20, 30, 0, 6, 0.05);
  add(20, 0, 0, 7, 0.03);
  std::vector<Figure> figures;
  const std::string md = HolesAnywhereSection(recs, &figures);
  ASSERT_EQ(figures.size(), 2u);
  for (const auto& f : figures) ExpectFigure(md, f);
  EXPECT_NE(md.find("| tilted-plate | 0 | `sweep_rolling_band` | 30 | 2 | 12 / 16 | 0 | 0.0200 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| tilted-plate | 20 | `sweep_rolling_band` | 0 | 1 | 7 / 8 |"),
            std::string::npos);
  EXPECT_NE(md.find("| 2 / 3 |"), std::string::npos);  // the axes from the wall / the rim
  EXPECT_TRUE(HolesAnywhereSection({}, nullptr).empty());
}

TEST(ReportFigures, Table3DrawsTheShortestAndLongestPaths) {
  Table3Options o;
  o.layouts = 5;
  o.max_features = 3;
  std::vector<Figure> figures;
  const std::string md = PaperTable3Section(o, &figures);
  ASSERT_EQ(figures.size(), 1u);
  ExpectFigure(md, figures[0]);
  // O, A, B, C and both orders: two paths of three legs each, with their arrowheads.
  EXPECT_EQ(Count(figures[0].svg, "class=\"polyline\""), 2u);
  for (const char* label : {">O<", ">A<", ">B<", ">C<"})
    EXPECT_NE(figures[0].svg.find(label), std::string::npos) << label;
}

TEST(ReportFigures, HtmlPageShowsEachFigureEscaped) {
  const std::vector<Figure> figures = {{"a.svg", "x < y & z", "<svg/>"}, {"b.svg", "b", "<svg/>"}};
  const std::string html = FiguresHtml("T & t", "paper.md", figures);
  EXPECT_EQ(Count(html, "<img src="), 2u);
  EXPECT_NE(html.find("x &lt; y &amp; z"), std::string::npos);
  EXPECT_NE(html.find("<title>T &amp; t</title>"), std::string::npos);
  EXPECT_NE(html.find("href=\"paper.md\""), std::string::npos);
}

}  // namespace
}  // namespace castbench::reports
