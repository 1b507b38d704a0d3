#include "reports/inspect_report.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "reports/markdown.h"
#include "reports/svg.h"

namespace castbench::reports {

namespace {

std::string Vec(const Vec3& v, int digits) {
  return Fmt(v.x(), digits) + ", " + Fmt(v.y(), digits) + ", " + Fmt(v.z(), digits);
}

// Axes of the view: u, v across the mean hole axis (or base z when there is none).
void ViewAxes(const inspect::Result& r, Vec3* u, Vec3* v) {
  Vec3 a = Vec3::Zero();
  for (const auto& h : r.holes) a += h.axis;
  a = a.norm() > 1e-9 ? a.normalized() : Vec3::UnitZ();
  *u = a.unitOrthogonal();
  *v = a.cross(*u);
}

}  // namespace

std::string InspectMarkdown(const inspect::Result& r, const std::vector<std::string>& files,
                            const std::string& figure) {
  std::ostringstream o;
  o << "# Inspection\n\n";
  o << r.holes.size() << " holes from " << r.summary.detections << " detections in "
    << r.registration.size() << " scans; " << Fmt(r.summary.seconds, 2) << " s (registration "
    << Fmt(r.summary.seconds_registration, 2) << " s, holes " << Fmt(r.summary.seconds_holes, 2)
    << " s, plan " << Fmt(r.summary.seconds_plan, 3) << " s).\n\n";
  if (!r.summary.message.empty()) o << "Note: " << r.summary.message << "\n\n";
  o << "## Registration (" << r.summary.registration_termination << ")\n\n";
  Table reg(
      {"scan", "holes", "rms (mm)", "iterations", "moved from the prior (mm)", "turned (deg)"});
  for (std::size_t i = 0; i < r.registration.size(); ++i) {
    const auto& s = r.registration[i];
    const Isometry3 d = s.T_base_camera * s.T_base_camera_prior.inverse();
    const double ang = Eigen::AngleAxisd(d.linear()).angle() * 180 / 3.14159265358979323846;
    reg.Row({i < files.size() ? files[i] : std::to_string(i), std::to_string(s.holes),
             Fmt(s.rms, 4, true), std::to_string(s.iterations),
             Fmt((s.T_base_camera.translation() - s.T_base_camera_prior.translation()).norm(), 3),
             Fmt(ang, 4)});
  }
  o << reg.Markdown() << "\n";
  o << "## Holes (base frame)\n\n";
  Table t({"#", "centre (mm)", "axis", "diameter", "kind", "views", "sd x, y, z (mm)",
           "axis sd (deg)"});
  for (std::size_t k = 0; k < r.holes.size(); ++k) {
    const auto& h = r.holes[k];
    std::string views;
    for (int v : h.views) {
      if (!views.empty()) views += ' ';
      views += std::to_string(v);
    }
    const Vec3 sd = h.covariance.diagonal().cwiseMax(0).cwiseSqrt();
    t.Row({std::to_string(k), Vec(h.center, 3), Vec(h.axis, 4), Fmt(h.diameter, 3),
           holes::ToString(h.kind), views, Vec(sd, 3), Fmt(h.axis_sd_deg, 3)});
  }
  o << t.Markdown() << "\n";
  if (!r.cylinders.empty()) {
    o << "## Cylinders (base frame, from the splice)\n\n";
    Table c({"#", "axis point (mm)", "axis", "radius (mm)", "kind", "points", "arc (deg)",
             "rms (mm)", "sd x, y, z (mm)", "axis sd (deg)", "radius sd (mm)"});
    for (std::size_t k = 0; k < r.cylinders.size(); ++k) {
      const auto& y = r.cylinders[k];
      const Vec3 sd = y.covariance.diagonal().cwiseMax(0).cwiseSqrt();
      c.Row({std::to_string(k), Vec(y.point, 3), Vec(y.axis, 4), Fmt(y.radius, 3),
             y.inner ? "inner" : "outer", std::to_string(y.points), Fmt(y.arc_deg, 0),
             Fmt(y.rms, 4), Vec(sd, 3), Fmt(y.axis_sd_deg, 4), Fmt(y.radius_sd, 4)});
    }
    o << c.Markdown() << "\n";
  }
  o << "## Plan\n\n";
  o << "Method " << r.plan.method << ", length " << Fmt(r.plan.length, 1) << " mm, "
    << (r.plan.optimal ? "proven optimal" : "not proven optimal") << "; start "
    << Vec(r.plan.start, 2) << ".\n\n";
  Table p({"step", "hole", "tool point (mm)", "flange position (mm)"});
  for (std::size_t k = 0; k < r.plan.poses.size(); ++k) {
    const auto& pp = r.plan.poses[k];
    p.Row({std::to_string(k + 1), std::to_string(pp.feature), Vec(pp.tool_point, 3),
           Vec(pp.T_base_flange.translation(), 3)});
  }
  o << p.Markdown() << "\n";
  if (!figure.empty()) o << "![The plan](" << figure << ")\n";
  return o.str();
}

std::string PlanSvg(const inspect::Result& r) {
  Vec3 u, v;
  ViewAxes(r, &u, &v);
  auto uv = [&](const Vec3& p) { return Eigen::Vector2d(u.dot(p), v.dot(p)); };
  std::vector<Eigen::Vector2d> path = {uv(r.plan.start)};
  for (const auto& pp : r.plan.poses) path.push_back(uv(pp.tool_point));
  // The ellipses are enlarged so that the largest 1-sigma semi-axis is 1/40 of the extent.
  Eigen::Vector2d lo = path[0], hi = path[0];
  for (const auto& q : path) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double extent = std::max((hi - lo).maxCoeff(), 1.0);
  double max_sd = 0;
  std::vector<Eigen::Matrix2d> cov;
  for (const auto& pp : r.plan.poses) {
    const auto& h = r.holes[static_cast<std::size_t>(pp.feature)];
    Eigen::Matrix2d C;
    C << u.dot(h.covariance * u), u.dot(h.covariance * v), v.dot(h.covariance * u),
        v.dot(h.covariance * v);
    cov.push_back(C);
    max_sd = std::max(max_sd, std::sqrt(std::max(C.trace(), 0.0)));
  }
  const double k = max_sd > 0 ? extent / 40 / max_sd : 0;
  svg::Canvas c("Inspection path, seen along the mean hole axis", 640, 520);
  c.Polyline(path, "#1f77b4", 1.5, false, true);
  c.Marker(path[0], "#d62728", 8);
  c.Label(path[0], "start");
  for (std::size_t i = 0; i < r.plan.poses.size(); ++i) {
    const Eigen::Vector2d& q = path[i + 1];
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov[i]);
    const double a = std::sqrt(std::max(es.eigenvalues()(1), 0.0)) * k;
    const double b = std::sqrt(std::max(es.eigenvalues()(0), 0.0)) * k;
    const Eigen::Vector2d e = es.eigenvectors().col(1);
    if (a > 0) c.Ellipse(q, a, b, std::atan2(e.y(), e.x()), "#2ca02c");
    c.Marker(q, "#000000", 4);
    c.Label(q, std::to_string(r.plan.poses[i].feature));
  }
  c.ScaleBar("mm");
  c.Caption("path " + Fmt(r.plan.length, 1) + " mm (" + r.plan.method +
            (r.plan.optimal ? ", optimal" : "") + "); ellipses: 1 sigma x " + Fmt(k, 0));
  return c.Render();
}

}  // namespace castbench::reports
