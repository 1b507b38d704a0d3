// castbench detect-features --input F [--method M] [--json]: every plane, cylinder and hole of
// a whole scan, in the file's coordinates, without labels: a segmentation method (castbench
// list, family segment) for the planes and cylinders, the hole pipeline (as detect-holes, its
// default methods) for the holes. Degenerate scans give empty lists and the termination.
#include <iostream>
#include <memory>
#include <optional>

#include "algorithms/core/timer.h"
#include "algorithms/features/features.h"
#include "apps/cli.h"
#include "apps/holes_json.h"
#include "datasets/point_cloud.h"

namespace castbench::cli {

namespace {

struct DetectFeaturesArgs {
  std::string input, method = segment::kDefaultMethod, viewpoint;
  double epsilon = 0;
  int min_points = 500, threads = 0;
  std::uint64_t seed = 0;
  bool json = false, no_holes = false, connected_faces = false;
};

void RunDetectFeatures(const DetectFeaturesArgs& a) {
  const segment::Segmenter& method = segment::Segmenters().Get(a.method);  // before reading
  segment::Options opt;
  opt.seed = a.seed;
  opt.epsilon = a.epsilon;
  opt.threads = a.threads;
  opt.merge_disjoint = !a.connected_faces;
  if (a.min_points < 6) throw UsageError("--min-points must be >= 6");
  opt.min_points = static_cast<std::size_t>(a.min_points);
  if (!a.viewpoint.empty()) opt.viewpoint = ParseVec3(a.viewpoint, "--viewpoint");
  std::string why;
  if (!opt.IsValid(&why)) throw UsageError(why);
  const Stopwatch watch;
  const datasets::PointCloud cloud = datasets::ReadPointCloud(a.input);
  const double read_seconds = watch.Seconds();
  if (cloud.points.empty()) throw UsageError(a.input + ": no finite points");
  if (cloud.dims != 3) throw UsageError(a.input + ": 3D points expected, found 2 columns");
  std::optional<holes::Options> ho;
  if (!a.no_holes) {
    ho.emplace();
    ho->threads = a.threads;
    ho->viewpoint = opt.viewpoint;
  }
  features::Result fr = features::DetectFeatures(cloud.points, method, opt, ho);
  const segment::Result& seg = fr.segmentation;
  const holes::Result& hr = fr.holes;
  if (seg.summary.termination == Termination::kInvalidInput)
    throw UsageError(a.input + ": " + seg.summary.message);
  const double seconds = watch.Seconds();
  const bool seg_ok = IsUsable(seg.summary.termination);
  const bool holes_ok = IsUsable(hr.summary.termination);
  if (a.json) {
    Json j;
    j["method"] = a.method;
    Json planes = Json::array(), cylinders = Json::array();
    if (seg_ok) {
      for (const auto& r : seg.regions) {
        Json o;
        if (r.type == segment::PrimitiveType::kPlane) {
          o["point"] = ToJson(r.plane.point);
          o["normal"] = ToJson(r.plane.normal);
          o["points"] = r.indices.size();
          o["rms"] = r.rms;
          planes.push_back(o);
        } else {
          o["point"] = ToJson(r.cylinder.point);
          o["axis"] = ToJson(r.cylinder.axis);
          o["radius"] = r.cylinder.radius;
          o["kind"] = r.inner ? "inner" : "outer";
          o["points"] = r.indices.size();
          o["rms"] = r.rms;
          o["arc_deg"] = r.arc_deg;
          cylinders.push_back(o);
        }
      }
    }
    j["planes"] = planes;
    j["cylinders"] = cylinders;
    j["holes"] = holes_ok ? HolesJson(hr.holes) : Json::array();
    j["points"] = cloud.points.size();
    j["labelled_points"] = seg.summary.labelled_points;
    j["proposals"] = seg.summary.proposals;
    j["termination"] = std::string(ToString(seg.summary.termination));
    if (!seg.summary.message.empty()) j["reason"] = seg.summary.message;
    if (!a.no_holes) {
      j["holes_termination"] = std::string(ToString(hr.summary.termination));
      if (hr.holes.empty() && !hr.summary.message.empty()) j["holes_reason"] = hr.summary.message;
    }
    j["spacing"] = seg.summary.spacing;
    j["noise"] = seg.summary.noise;
    j["epsilon"] = seg.summary.epsilon;
    j["seconds"] = seconds;
    j["stage_seconds"] = {
        {"read", read_seconds}, {"segment", fr.segment_seconds}, {"holes", fr.hole_seconds}};
    PrintJson(j);
    return;
  }
  std::cout << "planes, cylinders: " << seg.regions.size() << " regions ("
            << ToString(seg.summary.termination) << ")  holes: " << hr.holes.size()
            << "  seconds: " << seconds << "\n";
  if (!seg.summary.message.empty()) std::cout << "reason: " << seg.summary.message << "\n";
  for (const auto& r : seg.regions) {
    if (r.type == segment::PrimitiveType::kPlane)
      std::cout << "plane     point " << r.plane.point.transpose() << "  normal "
                << r.plane.normal.transpose() << "  points " << r.indices.size() << "\n";
    else
      std::cout << "cylinder  point " << r.cylinder.point.transpose() << "  axis "
                << r.cylinder.axis.transpose() << "  radius " << r.cylinder.radius << "  "
                << (r.inner ? "inner" : "outer") << "  arc " << r.arc_deg << "  points "
                << r.indices.size() << "\n";
  }
  for (const auto& h : hr.holes)
    std::cout << "hole      center " << h.center.transpose() << "  axis " << h.axis.transpose()
              << "  diameter " << h.diameter << "\n";
}

}  // namespace

void AddDetectFeaturesVerb(CLI::App& app) {
  auto a = std::make_shared<DetectFeaturesArgs>();
  auto* cmd =
      app.add_subcommand("detect-features", "Find the planes, cylinders and holes of a whole scan");
  cmd->add_option("--input", a->input, "Point file (.ply .pcd .xyz .txt .csv)")->required();
  cmd->add_option("--method", a->method, "Segmentation method (castbench list)")
      ->default_val(segment::kDefaultMethod);
  cmd->add_option("--viewpoint", a->viewpoint, "Camera position x,y,z (orients the normals)");
  cmd->add_option("--epsilon", a->epsilon, "Point-to-primitive tolerance, mm (0: 4 noise sigmas)")
      ->default_val(0);
  cmd->add_option("--min-points", a->min_points, "Smallest region reported")->default_val(500);
  cmd->add_option("--seed", a->seed, "Seed of the randomised steps")->default_val(0);
  cmd->add_option("--threads", a->threads, "Threads (0: all cores)")->default_val(0);
  cmd->add_flag("--connected-faces", a->connected_faces,
                "Keep regions of one primitive that do not touch apart (a B-rep's faces)");
  cmd->add_flag("--no-holes", a->no_holes, "Skip the hole pipeline");
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->callback([a] { RunDetectFeatures(*a); });
}

}  // namespace castbench::cli
