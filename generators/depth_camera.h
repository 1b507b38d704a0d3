// A structured-light depth camera of the class the paper uses (RVC X-mini: two 2D cameras and
// a projector, ~1.3 MP, a few hundred millimetres working distance). Pinhole intrinsics (Zhang
// 2000 without distortion); every pixel's ray is cast against the exact part geometry. A pixel
// is valid only if the camera and the projector (offset by a baseline) both see the point,
// it lies in the depth range, and neither ray grazes the surface; depth noise is Gaussian
// along the ray with sigma growing as z^2 (triangulation); invalid pixels stay NaN in the
// organised cloud. Artefacts: isolated outliers and clusters of multiple-reflection points
// floating inside bores. The machine table is a background plane (label -1).
//
// Samplings (CameraModel::sampling): the pixel lattice (each ray through its pixel's centre);
// jittered (each ray through a uniformly random point inside its pixel, so the samples form no
// lattice); and a laser line scanner: image row r is one profile, the laser plane
// y = (r + 0.5 - height / 2) * profile_spacing of the sweep frame (the view's camera frame,
// swept along its y axis), fanned along x with the lattice's angular step (along-line spacing
// depth / fx, profile spacing fixed in mm); the scanner's camera rides `baseline` mm along +y
// of the laser and must see the lit point (occlusion by the laser AND the camera), as in
// Curless & Levoy 1995, "Better optical triangulation through spacetime analysis". Depth noise
// is along the laser ray with the same z^2 law.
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

enum class Sampling { kLattice = 0, kJittered = 1, kLineScanner = 2 };
const char* SamplingName(Sampling s);
// The suffix of a dataset scanned with s: "" for the lattice (whose names came first),
// "_jittered", "_line".
const char* SamplingSuffix(Sampling s);

struct CameraModel {
  Intrinsics K;
  Sampling sampling = Sampling::kLattice;
  double profile_spacing = 0.3;      // line scanner: mm between laser planes
  double working_distance = 400;     // mm, where `noise` applies
  double z_near = 240, z_far = 640;  // valid depth range, mm
  double noise = 0.02;               // depth sigma at the working distance, mm
  double baseline = 80;  // mm: projector along camera x; line scanner: camera along sweep y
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

// The point spacing at depth z (the larger of the two for the line scanner): the distance
// within which a sample is labelled `boundary`.
double PointSpacing(const CameraModel& cam, double z);

// A multiple-reflection cluster: a sphere inside a bore's void.
struct MultipathCluster {
  Vec3 center = Vec3::Zero();
  double radius = 0;
};
// Clusters for one scan, drawn from `seed` (inside every hole at least as deep as wide).
std::vector<MultipathCluster> DrawMultipathClusters(const Part& part, const CameraModel& cam,
                                                    std::uint64_t seed);

// Scans the part from T_base_camera (the line scanner: the sweep frame). Rows are spread over
// `threads` threads (0: hardware); row r draws from Rng(DeriveSeed(seed, "row", r)), so the
// output does not depend on them. The lattice draws exactly the variates it always drew.
Scan ScanPart(const Part& part, const Background& table, const CameraModel& cam,
              const Isometry3& T_base_camera, std::uint64_t seed, int threads = 0);

// The fraction of hole `h`'s mouth that a scan from T_base_camera sees: 64 points 0.3 mm
// outside the rim on the entry face, each counted when it falls in the image (the line
// scanner: in the sweep and the fan), lies in the depth range, and both the camera's (laser's)
// and the projector's (scanner camera's) rays reach it unblocked and not grazing. Geometry
// only: dropout, noise and artefacts are ignored. Truth for recall ("was the hole in view").
double RimVisibility(const Part& part, const CameraModel& cam, const Isometry3& T_base_camera,
                     const Hole& h);

}  // namespace castbench::generators
