// A small, dependency-free SVG 1.1 chart writer for the report figures: line plots, bar charts
// and plan-view drawings in data units. Output is deterministic (every number goes through Num or
// a fixed-precision tick formatter, independent of the locale), all text is XML-escaped, and
// non-finite input values are skipped silently: the output never contains "nan" or "inf".
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace castbench::reports::svg {

// XML escaping of & < > " ' (usable in text and attribute values). Control characters that XML
// 1.0 does not allow (below 0x20 except tab, newline, carriage return) are dropped.
std::string Escape(const std::string& text);

// Fixed 2-decimal formatting used for every coordinate: trailing zeros and a trailing point are
// stripped ("1.50" -> "1.5", "3.00" -> "3"), "-0.00" prints "0", a non-finite value prints "0".
std::string Num(double v);

// The palette: colour k (cycles; negative k wraps), starting black, red, blue, green, purple,
// orange, brown, pink, grey, olive, cyan.
std::string Colour(int k);

struct Axis {
  std::string label;
  bool log = false;         // log10 axis; non-positive values are skipped on it
  double min = 0, max = 0;  // min < max: fixed limits; else automatic from the data (with a little
                            // padding on linear axes; whole decades on log axes)
};

struct Series {
  std::string name;          // legend entry (empty: not in the legend)
  std::vector<double> x, y;  // same length (extra entries of the longer one are ignored)
  std::string colour;        // empty: Colour(index of the series)
  bool dashed = false;
  double width = 1.5;   // stroke width
  bool markers = true;  // a small circle at each point
  bool line = true;     // join the points in the order given
};

struct LinePlot {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  // Horizontal reference lines (value, label), drawn dashed grey across the plot, label at right
  // end. They are included in an automatic y range.
  std::vector<std::pair<double, std::string>> hlines;
  int width = 760, height = 460;
};
// Ticks: linear axes get "nice" 1-2-5 ticks with grid lines and labels; log axes get a label at
// each decade (plain numbers from 0.0001 to 100000, "1e-5" style beyond) and grid lines, plus an
// unlabelled minor grid at 2..9 when at most 4 decades (labelled when fewer than 2 decades show).
// The legend sits to the right of the plot area, one row per named series.
std::string Render(const LinePlot& plot);

struct BarChart {
  std::string title, y_label;
  std::vector<std::string> series;  // the bars within a group, in the legend
  struct Group {
    std::string label;           // the category under the group
    std::vector<double> values;  // one per series (missing or non-finite: no bar)
  };
  std::vector<Group> groups;
  bool log = false;  // log y axis (bars start at the bottom decade; non-positive values: no bar)
  // Horizontal reference lines, as in LinePlot.
  std::vector<std::pair<double, std::string>> hlines;
  int width = 760, height = 420;
};
// Linear bars start at 0 (negative values go below a zero line; the axis includes 0). Group labels
// under the groups, rotated -45 degrees when there are more than 12 groups.
std::string Render(const BarChart& chart);

// A drawing in data units with equal aspect ratio (a plan view of a part), y up. Items are stored
// and the transform is computed at Render time.
class Canvas {
 public:
  explicit Canvas(std::string title, int width = 760, int height = 520);
  // Many small dots (a point cloud) as one <path>: at most `max_points` drawn, taken as an evenly
  // strided subset of the finite points (deterministic); all finite points count for the bounds.
  void Points(const std::vector<Eigen::Vector2d>& p, const std::string& colour,
              double radius_px = 0.8, std::size_t max_points = 20000);
  void Circle(const Eigen::Vector2d& centre, double radius, const std::string& colour,
              double stroke_px = 1.5, bool dashed = false);  // radius in data units
  // An ellipse with semi-axes a, b in data units, the first along angle_rad (from +x,
  // counter-clockwise in data).
  void Ellipse(const Eigen::Vector2d& centre, double a, double b, double angle_rad,
               const std::string& colour, double stroke_px = 1.0);
  // arrows: a small arrowhead at the end of each segment.
  void Polyline(const std::vector<Eigen::Vector2d>& p, const std::string& colour,
                double stroke_px = 1.5, bool dashed = false, bool arrows = false);
  void Marker(const Eigen::Vector2d& at, const std::string& colour,
              double size_px = 7);  // a filled square
  // Text at a data point, offset in pixels (dy < 0: up on the page).
  void Label(const Eigen::Vector2d& at, const std::string& text, double dx_px = 5,
             double dy_px = -5);
  void Legend(const std::string& name, const std::string& colour);  // a row, top right, white box
  void Caption(const std::string& text);  // a line of text under the drawing (several allowed)
  // Draws a scale bar (e.g. "10 mm") in the bottom-left corner, below the drawing: length a
  // 1-2-5 value near 1/5 of the extent.
  void ScaleBar(const std::string& unit);
  // Fits the bounds of everything added (circles and ellipses by their extent) into the frame with
  // a margin, equal scale on x and y, y up. One point: a span of 1 data unit around it; nothing:
  // "no data".
  std::string Render() const;

 private:
  enum class Kind { kPoints, kCircle, kEllipse, kPolyline, kMarker, kLabel };
  struct Item {
    Kind kind = Kind::kPoints;
    std::vector<Eigen::Vector2d> p;  // points, vertices, or the centre / anchor as p[0]
    double a = 0, b = 0, angle = 0;  // radius (a), semi-axes, angle in radians
    std::string colour, text;
    double px = 1;  // stroke width, dot radius or marker size in pixels
    double dx = 0, dy = 0;
    bool dashed = false, arrows = false;
  };
  void Extend(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

  std::string title_;
  int width_, height_;
  std::vector<Item> items_;
  bool has_bounds_ = false;
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero(), hi_ = Eigen::Vector2d::Zero();
  std::vector<std::pair<std::string, std::string>> legend_;  // (name, colour)
  std::vector<std::string> captions_;
  bool scale_bar_ = false;
  std::string scale_unit_;
};

}  // namespace castbench::reports::svg
