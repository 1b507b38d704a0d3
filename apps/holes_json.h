// JSON of recognised holes, shared by detect-holes and detect-features (DESIGN.md contract:
// centre where the axis pierces the undrilled face, axis out of the material).
#pragma once

#include <cmath>
#include <vector>

#include "algorithms/holes/holes.h"
#include "apps/cli.h"

namespace castbench::cli {

inline Json HoleJson(const holes::Hole& h) {
  Json o;
  o["center"] = ToJson(h.center);
  o["axis"] = ToJson(h.axis);
  o["diameter"] = h.diameter;
  o["diameter_uncorrected"] = h.diameter_uncorrected;
  if (h.diameter_area > 0) o["diameter_area"] = h.diameter_area;
  o["kind"] = holes::ToString(h.kind);
  if (h.depth >= 0)
    o["depth"] = h.depth;
  else
    o["depth"] = nullptr;
  o["bottom"] = h.bottom.empty() ? Json(nullptr) : Json(h.bottom);
  if (h.point_angle_deg > 0) o["point_angle"] = h.point_angle_deg;
  Json face;
  if (h.face == holes::FaceKind::kPlane) {
    face["type"] = "plane";
    face["point"] = ToJson(h.face_point);
    face["normal"] = ToJson(h.face_normal);
  } else {
    face["type"] = "cylinder";
    face["point"] = ToJson(h.face_point);
    face["axis"] = ToJson(h.face_normal);
    face["radius"] = h.face_radius;
  }
  face["rms"] = h.face_rms;
  o["face"] = face;
  o["axis_source"] = h.axis_source;
  o["wall_points"] = h.wall_points;
  o["rim_points"] = h.rim.size();
  o["rms"] = h.rms;
  o["alpha"] = h.alpha;
  o["spacing"] = h.spacing;
  if (std::isfinite(h.rim_bias_measured)) o["rim_bias_measured"] = h.rim_bias_measured;
  if (h.axis_sd_deg >= 0) {
    Json c = Json::array();
    for (int i = 0; i < 9; ++i) c.push_back(h.center_covariance(i / 3, i % 3));
    o["covariance"] = c;
    o["axis_sd_deg"] = h.axis_sd_deg;
  }
  return o;
}

inline Json HolesJson(const std::vector<holes::Hole>& holes) {
  Json a = Json::array();
  for (const auto& h : holes) a.push_back(HoleJson(h));
  return a;
}

}  // namespace castbench::cli
