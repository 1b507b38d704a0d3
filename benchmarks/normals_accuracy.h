// Accuracy runs of the normals family (suite `normals`): every method on generated scans whose
// true normals are known from the labelled surface of every point (Part::Normal at the point:
// planes, outer cylinders, bore walls; out of the material). One record per (method,
// configuration, instance).
//
// Scenes (one camera view each, the camera passed as the viewpoint; a field of about 36 mm):
//   plate   the paper-specimen plate around its centre hole (8 mm, through), seen at a tilt of
//           `tilt` degrees: the tilt reveals the bore wall, so the rim is a face/wall crease
//   curved  a cylindrical body of radius `radius` (30-80 mm) with a blind radial hole of 8 mm,
//           seen at `tilt` degrees about the body's axis from the hole's axis
// over spacing x noise x tilt (x radius), seeds derived from the suite's seed.
//
// Points are classed by their distance d to the nearest crease of their own surface (its
// edges and rims: Part::BorderDistance) in point spacings h, and scored only at least 4 pixels
// from the image's edge (where the sampled patch, not the surface, ends):
//   crease1 d <= 1 h;  crease2 1 h < d <= 2 h;  crease4 2 h < d <= 4 h   (any surface)
//   flat    d > 4 h on a plane;  curved  d > 4 h on an outer cylinder;  bore  d > 4 h on a
//           hole's wall
// Metrics per class C (degrees, the angle between the lines, sign-free):
//   C_mean, C_p95, C_max, C_n (points scored)
// and over all scored points: invalid (fraction without a normal), flipped (fraction pointing
// away from the camera, i.e. against the true normal), points, spacing.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "algorithms/core/types.h"
#include "benchmarks/records.h"

namespace castbench::generators {
struct SceneScans;
}

namespace castbench::bench {

struct NormalsScan {
  std::string scene;  // "plate" or "curved"
  Points3 points;
  Normals3 truth;                  // unit, out of the material; zero where unknown (label -1)
  std::vector<double> crease;      // distance to the nearest crease, mm (inf where unknown)
  std::vector<std::uint8_t> kind;  // 0 plane, 1 outer cylinder, 2 hole wall (inner cylinder)
  std::vector<std::uint8_t> scored;
  Vec3 camera = Vec3::Zero();
  double spacing = 0;
};

struct NormalsCase {
  std::string scene = "plate";
  double spacing = 0.15, noise = 0.02, tilt = 30, radius = 50;
  double field = 36;  // mm across the image at the working distance
  std::uint64_t seed = 1;
  std::string Name() const;  // e.g. plate_h0.15_n0.02_t30
};

NormalsScan GenerateNormalsScan(const NormalsCase& c);
// The spliced points of generated scans with their truth (camera: the first view's).
NormalsScan ScanTruth(const generators::SceneScans& scans, double spacing);
// The points with keep[i] != 0 (a filter's mask), truth kept along.
NormalsScan SelectPoints(const NormalsScan& scan, const std::vector<std::uint8_t>& keep);

struct ClassError {
  double mean = 0, p95 = 0, max = 0;
  std::size_t n = 0;
};

struct NormalsEvaluation {
  ClassError flat, curved, bore, crease1, crease2, crease4;
  double invalid = 0, flipped = 0;
  std::size_t scored = 0;
};

NormalsEvaluation EvaluateNormals(const NormalsScan& scan, const Normals3& normals,
                                  const std::vector<std::uint8_t>& valid);

struct NormalsSuiteOptions {
  std::vector<double> spacings = {0.15, 0.3};
  std::vector<double> noises = {0.01, 0.03};
  std::vector<double> tilts = {0, 30, 60};
  std::vector<double> radii = {30, 50, 80};  // curved scene
  std::vector<double> curved_tilts = {0, 30};
  std::vector<std::string> methods;  // empty: every registered one
  int instances = 1;
  std::uint64_t seed = 1;
  Shard shard;  // cases: the scans (NormalsSuiteCases, then instance)
};

std::vector<NormalsCase> NormalsSuiteCases(const NormalsSuiteOptions& options);

std::vector<Record> RunNormalsSuite(const NormalsSuiteOptions& options, std::ostream* progress);

}  // namespace castbench::bench
