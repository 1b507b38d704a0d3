#include "reports/calibration_tables.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "reports/markdown.h"
#include "reports/svg.h"

namespace castbench::reports {

namespace {

struct Acc {
  int n = 0, failed = 0;
  double rot2 = 0, t2 = 0, crb_rot2 = 0, crb_t2 = 0, rot_max = 0, fx2 = 0, cx2 = 0;
  int crb_n = 0, fx_n = 0;
  bool camera = false;
  double seconds = 0;
  void Add(const bench::Record& r) {
    ++n;
    seconds += r.seconds;
    const double rot = r.Metric("rot_err_deg", std::nan("")),
                 t = r.Metric("trans_err_mm", std::nan(""));
    if (r.family == "handeye" && !(std::isfinite(rot) && std::isfinite(t))) {
      ++failed;
    } else if (r.family == "handeye") {
      rot2 += rot * rot;
      t2 += t * t;
      rot_max = std::max(rot_max, rot);
    }
    if (r.family == "camera") {
      camera = true;
      if (!std::isfinite(r.Metric("fx_err", std::nan("")))) ++failed;
    }
    const double cr = r.Metric("crb_rot_deg", std::nan("")),
                 ct = r.Metric("crb_trans_mm", std::nan(""));
    if (std::isfinite(cr) && std::isfinite(ct)) {
      crb_rot2 += cr * cr;
      crb_t2 += ct * ct;
      ++crb_n;
    }
    const double fx = r.Metric("fx_err", std::nan("")), cx = r.Metric("cx_err", std::nan(""));
    if (std::isfinite(fx) && std::isfinite(cx)) {
      fx2 += fx * fx;
      cx2 += cx * cx;
      ++fx_n;
    }
  }
  int ok() const { return n - failed; }
  double RmsRot() const { return ok() ? std::sqrt(rot2 / ok()) : std::nan(""); }
  double RmsT() const { return ok() ? std::sqrt(t2 / ok()) : std::nan(""); }
  double CrbRot() const { return crb_n ? std::sqrt(crb_rot2 / crb_n) : std::nan(""); }
  double CrbT() const { return crb_n ? std::sqrt(crb_t2 / crb_n) : std::nan(""); }
  double RmsFx() const { return fx_n ? std::sqrt(fx2 / fx_n) : std::nan(""); }
  double RmsCx() const { return fx_n ? std::sqrt(cx2 / fx_n) : std::nan(""); }
};

// target, views, pixel sigma, robot sigma
using Cell = std::tuple<std::string, int, double, double>;

std::string TargetOf(const bench::Record& r) {
  const auto it = r.labels.find("target");
  return it == r.labels.end() ? "chessboard" : it->second;
}

}  // namespace

std::string CalibrationSection(const std::vector<bench::Record>& records) {
  std::map<Cell, std::map<std::string, Acc>> cells;
  std::vector<std::string> order;
  std::set<std::string> seen;
  for (const auto& r : records) {
    if (r.family != "handeye" && r.family != "camera") continue;
    const Cell c{TargetOf(r), int(r.Metric("views")), r.Metric("pixel_sigma"),
                 r.Metric("robot_sigma_mm")};
    cells[c][r.method].Add(r);
    if (seen.insert(r.method).second) order.push_back(r.method);
  }
  std::ostringstream out;
  out << "Errors of T_flange_camera against the truth, RMS over the sessions of a cell "
         "(rotation in degrees, translation in mm); CRB: the Cramer-Rao bound on the same RMS "
         "(sqrt of the trace of ml's covariance blocks, averaged in quadrature); ratio: RMS "
         "error / CRB; fx, cx: RMS intrinsics errors (px) where the method uses or estimates "
         "intrinsics (closed forms: Zhang's). Failed: sessions without a usable answer.\n\n";
  for (const auto& [cell, methods] : cells) {
    const auto& [target, views, px, robot] = cell;
    out << "### " << views << " views, " << Fmt(px, 2) << " px, robot " << Fmt(robot, 2) << " mm"
        << (target == "chessboard" ? "" : ", " + target) << "\n\n";
    Table t({"method", "sessions", "failed", "rot RMS (deg)", "rot max (deg)", "trans RMS (mm)",
             "CRB rot", "CRB trans", "ratio rot", "ratio trans", "fx RMS", "cx RMS", "ms mean"});
    for (const auto& m : order) {
      const auto it = methods.find(m);
      if (it == methods.end()) continue;
      const Acc& a = it->second;
      const bool cam = a.camera;
      t.Row({m, std::to_string(a.n), std::to_string(a.failed), cam ? "—" : Fmt(a.RmsRot(), 4),
             cam ? "—" : Fmt(a.rot_max, 4), cam ? "—" : Fmt(a.RmsT(), 3), Fmt(a.CrbRot(), 4),
             Fmt(a.CrbT(), 3), cam ? "—" : Fmt(a.RmsRot() / a.CrbRot(), 2),
             cam ? "—" : Fmt(a.RmsT() / a.CrbT(), 2), Fmt(a.RmsFx(), 3), Fmt(a.RmsCx(), 3),
             Fmt(1000 * a.seconds / std::max(1, a.n), 2)});
    }
    out << t.Markdown() << "\n";
  }

  // The targets.
  out << "### Targets\n\n";
  const Cell target{"chessboard", 15, 0.2, 0.06};
  const auto tc = cells.find(target);
  if (tc == cells.end() || !tc->second.count("ml")) {
    out << "The target cell (15 views, 0.2 px, 0.06 mm) is not in these records.\n\n";
  } else {
    const auto& ms = tc->second;
    const Acc& ml = ms.at("ml");
    out << "- ml within 1.1x the Cramer-Rao bound (15 views, 0.2 px, 0.06 mm, " << ml.n
        << " sessions): rotation " << Fmt(ml.RmsRot() / ml.CrbRot(), 3) << "x, translation "
        << Fmt(ml.RmsT() / ml.CrbT(), 3) << "x"
        << (ml.n >= 100 ? "" : " (fewer than the 100 sessions the target asks)") << ".\n";
    std::string best;
    double best_t = std::nan("");
    for (const auto& [m, a] : ms) {
      if (m.rfind("opencv_", 0) != 0 || m == "opencv_calibrate_camera") continue;
      if (a.failed == 0 && (!std::isfinite(best_t) || a.RmsT() < best_t)) {
        best = m;
        best_t = a.RmsT();
      }
    }
    if (!best.empty()) {
      const Acc& b = ms.at(best);
      out << "- ml translation RMS " << Fmt(ml.RmsT(), 4) << " mm against OpenCV's best (" << best
          << ", no failure) " << Fmt(b.RmsT(), 4) << " mm: ratio " << Fmt(ml.RmsT() / b.RmsT(), 3)
          << " (target <= 0.5); rotation " << Fmt(ml.RmsRot(), 5) << " against "
          << Fmt(b.RmsRot(), 5) << " deg (target: no worse).\n";
    }
    if (ms.count("opencv_calibrate_camera")) {
      const Acc& c = ms.at("opencv_calibrate_camera");
      out << "- intrinsics: ml fx RMS " << Fmt(ml.RmsFx(), 4) << " px, cx " << Fmt(ml.RmsCx(), 4)
          << " px; cv::calibrateCamera fx " << Fmt(c.RmsFx(), 4) << ", cx " << Fmt(c.RmsCx(), 4)
          << " px.\n";
    }
  }
  double worst = 0;
  std::string worst_m, worst_cell;
  for (const auto& [cell, methods] : cells) {
    if (std::get<1>(cell) < 15) continue;
    for (const auto& [m, a] : methods) {
      if (a.rot_max > worst) {
        worst = a.rot_max;
        worst_m = m;
        std::ostringstream c;
        c << std::get<1>(cell) << " views, " << std::get<2>(cell) << " px, " << std::get<3>(cell)
          << " mm" << (std::get<0>(cell) == "chessboard" ? "" : ", " + std::get<0>(cell));
        worst_cell = c.str();
      }
    }
  }
  out << "- worst rotation error of any method on sessions of 15 views or more: " << Fmt(worst, 4)
      << " deg" << (worst_m.empty() ? "" : " (" + worst_m + ", " + worst_cell + ")")
      << " (target: never above 1 deg).\n\n";
  return out.str();
}

std::string CalibrationErrorPlotSvg(const std::vector<bench::Record>& records, int views,
                                    double robot_sigma_mm) {
  // method -> pixel sigma -> accumulated errors
  std::map<std::string, std::map<double, Acc>> lines;
  std::vector<std::string> order;
  for (const auto& r : records) {
    if (r.family != "handeye" || TargetOf(r) != "chessboard" || int(r.Metric("views")) != views ||
        std::abs(r.Metric("robot_sigma_mm") - robot_sigma_mm) > 1e-12) {
      continue;
    }
    if (!lines.count(r.method)) order.push_back(r.method);
    lines[r.method][r.Metric("pixel_sigma")].Add(r);
  }
  std::ostringstream title;
  title << "T_flange_camera translation error (RMS, mm) vs pixel noise; " << views
        << " views, robot " << robot_sigma_mm << " mm";
  svg::LinePlot plot;
  plot.title = title.str();
  plot.x = {"pixel noise (px, log)", true};
  plot.y = {"RMS translation error (mm, log)", true};
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::string& m = order[k];
    svg::Series line;
    line.name = m;
    line.colour = svg::Colour(static_cast<int>(k));
    line.dashed = m.rfind("opencv_", 0) == 0;
    line.width = m == "ml" ? 3 : 1.5;
    for (const auto& [x, a] : lines[m]) {
      if (!(a.ok() > 0) || !(a.RmsT() > 0)) continue;
      line.x.push_back(x);
      line.y.push_back(a.RmsT());
    }
    plot.series.push_back(line);
  }
  return svg::Render(plot);
}

}  // namespace castbench::reports
