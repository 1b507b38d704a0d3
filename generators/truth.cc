#include "generators/truth.h"

#include <nlohmann/json.hpp>

namespace castbench::generators {

namespace {

using Json = nlohmann::ordered_json;

Json V(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json M(const Isometry3& T) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r) {
    Json row = Json::array();
    for (int c = 0; c < 4; ++c) row.push_back(T.matrix()(r, c));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

std::string TruthJson(const SceneScans& s, const TruthFiles& files) {
  const SceneSetup& st = s.setup;
  const Part& part = st.part;
  Json params = Json::object();
  for (const auto& [k, v] : st.params) params[k] = v;
  Json planes = Json::array(), cylinders = Json::array(), cones = Json::array(),
       holes = Json::array();
  for (const Surface& f : part.surfaces()) {
    if (f.type == Surface::Type::kPlane) {
      Json j = {
          {"surface", f.id}, {"name", f.name}, {"point", V(f.point)}, {"normal", V(f.normal)}};
      if (f.half_u > 0) {
        j["u"] = V(f.u);
        j["v"] = V(f.v);
        j["half_size"] = Json::array({f.half_u, f.half_v});
      } else {
        j["disk_radius"] = f.radius;
      }
      planes.push_back(j);
    } else if (f.type == Surface::Type::kCone) {
      cones.push_back({{"surface", f.id},
                       {"name", f.name},
                       {"kind", f.inner ? "inner" : "outer"},
                       {"apex", V(f.point)},
                       {"axis", V(f.axis)},
                       {"half_angle_deg", f.half_angle * 180 / 3.14159265358979323846},
                       {"radius", f.radius},
                       {"height", f.length}});
    } else {
      cylinders.push_back({{"surface", f.id},
                           {"name", f.name},
                           {"kind", f.inner ? "inner" : "outer"},
                           {"point", V(f.point)},
                           {"axis", V(f.axis)},
                           {"radius", f.radius},
                           {"length", f.length}});
    }
  }
  for (const Hole& h : part.holes()) {
    // The undrilled face the hole is drilled into.
    const Surface& f = part.surfaces().at(h.entry_surface);
    Json face = {{"surface", f.id}, {"name", f.name}};
    if (f.type == Surface::Type::kPlane) {
      face["type"] = "plane";
      face["point"] = V(f.point);
      face["normal"] = V(f.normal);
    } else {
      face["type"] = "cylinder";
      face["kind"] = f.inner ? "inner" : "outer";
      face["point"] = V(f.point);
      face["axis"] = V(f.axis);
      face["radius"] = f.radius;
    }
    holes.push_back({{"id", h.id},
                     {"name", h.name},
                     {"center", V(h.center)},
                     {"axis", V(h.axis)},
                     {"diameter", h.diameter},
                     {"depth", h.depth},
                     {"through", h.through},
                     {"kind", h.through ? "through" : "blind"},
                     {"bottom", h.through           ? Json(nullptr)
                                : h.point_angle > 0 ? Json("drill_point")
                                                    : Json("flat")},
                     {"point_angle", h.point_angle > 0 ? Json(h.point_angle) : Json(nullptr)},
                     {"face", face},
                     {"entry_surface", h.entry_surface},
                     {"wall_surface", h.wall_surface},
                     {"bottom_surface", h.bottom_surface}});
  }
  const CameraModel& cam = st.camera;
  Json camera = {
      {"model", cam.sampling == Sampling::kLineScanner
                    ? "laser line scanner: one profile per row, laser plane y = (row + 0.5 - "
                      "height / 2) * profile_spacing of the sweep frame, fanned along x like a "
                      "pinhole row; its camera at +y baseline"
                    : "pinhole, no distortion; structured light with projector at +x baseline"},
      {"sampling", SamplingName(cam.sampling)},
      {"profile_spacing",
       cam.sampling == Sampling::kLineScanner ? Json(cam.profile_spacing) : Json(nullptr)},
      {"width", cam.K.width},
      {"height", cam.K.height},
      {"fx", cam.K.fx},
      {"fy", cam.K.fy},
      {"cx", cam.K.cx},
      {"cy", cam.K.cy},
      {"working_distance", cam.working_distance},
      {"depth_range", Json::array({cam.z_near, cam.z_far})},
      {"noise_sigma_at_working_distance", cam.noise},
      {"noise_model", "sigma(z) = noise * (z / working_distance)^2 along the ray"},
      {"pixel_rays", cam.sampling == Sampling::kJittered
                         ? "through a uniformly random point of each pixel"
                         : "through each pixel's centre"},
      {"baseline", cam.baseline},
      {"grazing_dropout_deg", Json::array({cam.grazing_start, cam.grazing_max})},
      {"outlier_rate", cam.outlier_rate},
      {"multipath_clusters_per_bore", cam.multipath_clusters},
      {"point_spacing_at_working_distance", cam.working_distance / cam.K.fx}};
  Json scans = Json::array();
  for (std::size_t i = 0; i < s.scans.size(); ++i) {
    const Scan& sc = s.scans[i];
    Json seen = Json::array();
    for (const Hole& h : part.holes()) {
      seen.push_back(RimVisibility(part, cam, st.views[i].T_base_camera, h));
    }
    scans.push_back({{"file", i < files.scans.size() ? files.scans[i] : ""},
                     {"frame", "camera"},
                     {"T_base_camera", M(st.views[i].T_base_camera)},
                     {"T_base_flange", M(st.views[i].T_base_flange)},
                     {"T_base_flange_reported", M(st.views[i].T_base_flange_reported)},
                     {"pixels", sc.xyz.size()},
                     {"valid_points", sc.valid},
                     {"part_points", sc.on_part},
                     {"background_points", sc.background},
                     {"artefact_points", sc.artefacts},
                     {"hole_rim_seen", seen}});
  }
  Json table = nullptr;
  if (st.table.present) {
    table = {{"point", V(st.table.point)}, {"normal", V(st.table.normal)}, {"surface", -1}};
  }
  Json j = {
      {"scene", st.name},
      {"seed", s.seed},
      {"units", "mm, degrees"},
      {"frame",
       "robot base; scans in camera coordinates, T_base_camera = T_base_flange * T_flange_camera"},
      {"params", params},
      {"labels",
       {{"surface", "id of the surface the ray hit; -1 outliers, artefacts, background"},
        {"boundary",
         "1 within one point spacing (depth / fx; line scanner: the larger of that and "
         "profile_spacing) of a hole rim or face border"},
        {"hole_rim_seen",
         "per scan and hole id: fraction of 64 points just outside the rim that the scan sees "
         "(geometry only)"}}},
      {"holes", holes},
      {"cylinders", cylinders},
      {"cones", cones},
      {"planes", planes},
      {"background", table},
      {"camera", camera},
      {"T_flange_camera", M(st.T_flange_camera)},
      {"t_flange_tcp", V(DefaultTcp())},
      {"scans", scans},
      {"spliced", {{"file", files.spliced}, {"frame", "base"}}}};
  return j.dump(2) + "\n";
}

}  // namespace castbench::generators
