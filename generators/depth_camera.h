// A structured-light depth camera of the class the paper uses (RVC X-mini: two 2D cameras and
// a projector, ~1.3 MP, a few hundred millimetres working distance). Pinhole intrinsics (Zhang
// 2000 without distortion); every pixel's ray is cast against the exact part geometry. A pixel
// is valid only if the camera and the projector (offset by a baseline) both see the point,
// it lies in the depth range, and neither ray grazes the surface; depth noise is Gaussian
// along the ray with sigma growing as z^2 (triangulation); invalid pixels stay NaN in the
// organised cloud. Artefacts: isolated outliers and clusters of multiple-reflection points
// floating inside bores. The machine table is a background plane (label -1).
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/core/types.h"
#include "generators/part.h"

namespace castbench::generators {

struct Intrinsics {
  int width = 1280, height = 1024;
  double fx = 2666.67, fy = 2666.67, cx = 640, cy = 512;
};

struct CameraModel {
  Intrinsics K;
  double working_distance = 400;                // mm, where `noise` applies
  double z_near = 240, z_far = 640;             // valid depth range, mm
  double noise = 0.02;                          // depth sigma at the working distance, mm
  double baseline = 80;                         // projector offset along camera x, mm
  double grazing_start = 65, grazing_max = 80;  // deg: dropout probability ramps 0 -> 1
  double outlier_rate = 1e-4;                   // fraction of valid pixels replaced by an outlier
  double outlier_range = 15;                    // mm along the ray
  double multipath_clusters = 2;                // expected clusters per bore per scan
  double multipath_radius = 1.0;                // mm (at most 0.3 bore radius)
  double multipath_fill = 0.7;  // fraction of pixels through a cluster that report it
};

// A machine table under the part, seen through holes and around it.
struct Background {
  bool present = false;
  Vec3 point = Vec3::Zero(), normal = Vec3::UnitZ();
};

// What a pixel reports (not written to files; the labels there are `surface`, `boundary`).
enum class PointKind : std::uint8_t { kInvalid, kPart, kBackground, kOutlier, kMultipath };

// One organised scan: width x height pixels, row-major, camera coordinates.
struct Scan {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> xyz;    // NaN where the pixel is invalid
  std::vector<std::int32_t> surface;   // part surface id, -1: background, artefact, invalid
  std::vector<std::uint8_t> boundary;  // 1 within one point spacing of a face border
  std::vector<PointKind> kind;
  Isometry3 T_base_camera = Isometry3::Identity();
  std::size_t valid = 0, on_part = 0, background = 0, artefacts = 0;
};

// Depth sigma at depth z.
double DepthSigma(const CameraModel& cam, double z);

// A multiple-reflection cluster: a sphere inside a bore's void.
struct MultipathCluster {
  Vec3 center = Vec3::Zero();
  double radius = 0;
};
// Clusters for one scan, drawn from `seed` (inside every hole at least as deep as wide).
std::vector<MultipathCluster> DrawMultipathClusters(const Part& part, const CameraModel& cam,
                                                    std::uint64_t seed);

// Scans the part from T_base_camera. Rows are spread over `threads` threads (0: hardware);
// row r draws from Rng(DeriveSeed(seed, "row", r)), so the output does not depend on them.
Scan ScanPart(const Part& part, const Background& table, const CameraModel& cam,
              const Isometry3& T_base_camera, std::uint64_t seed, int threads = 0);

}  // namespace castbench::generators
