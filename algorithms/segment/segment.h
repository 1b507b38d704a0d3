// The segmentation family (DESIGN.md, "One method family"): a whole scan split into labelled
// regions, each a plane or a cylinder, without ground-truth labels (issue 10).
//
// Every method shares one frame (segment.cc):
// 1. Working set: at most options.max_working_points points, a seeded subsample of the input
//    when it is larger, spread evenly over the surface (at most K points per cell of a few
//    working spacings, not a uniform draw, which follows the input's density: a splice's
//    overlaps hold every view's samples, a bore seen by one view at a slant a fraction of
//    that); each working point's weight, the input points it stands for (its cell's count
//    over those taken); normals (given, or algorithms/normals PCA, oriented toward
//    options.viewpoint when set) and the point spacing and noise of the working set.
// 2. The method proper proposes regions on the working set (index lists, with the primitive
//    type when the method knows it). A proposal standing for fewer than half of
//    options.min_points input points (the sum of its weights) is not refitted.
// 3. Completion, the same for every method: each proposal is refitted with our own fitters
//    (plane: total least squares, cylinder: robust_least_squares; an untyped proposal takes
//    the model that fits within the noise, the plane when both do); then EVERY input point is
//    labelled: a point takes the region, among those of its working neighbours within two
//    working spacings, whose primitive it lies closest to, if within options.epsilon (auto:
//    4 noise sigmas); each region is refitted on all its points; regions with fewer than
//    options.min_points points are dropped (their points unlabelled), and so are cylinders
//    that a cone fits with less than half their RMS (a strip of a cone within the tolerance
//    of a cylinder: Fit4CAD's cones gave such strips). With options.merge_disjoint, regions
//    of one primitive are then merged, adjacent or not (a face parted by a boss or a groove
//    is one plane): SamePrimitive, and their joint refit's RMS within 1.25 times the larger
//    of theirs and the noise; and a plane whose points lie on a cylinder (a strip of a
//    bore's wall) joins it when the union's cylinder fits no worse than the worse part.
//    Last, when the working set is a subsample, each cylinder takes in the free points within
//    epsilon of it that are reached from its points in steps of four working spacings (a
//    piece of a narrow wall too small for a region of its own); on a full working set only
//    cylinders made of plane strips do. Finally each plane is refitted without its points
//    that lie within epsilon of another region's primitive too (both sides of an edge alike:
//    the other face's samples nearest the edge tilt the plane).
//
// A cylinder's kind is `inner` when most of its points' normals point toward the axis (the
// scanner sees the wall from the void: a bore), `outer` otherwise; its arc is 360 degrees
// minus the largest empty angular gap of its points about the axis (1-degree bins).
// Degenerate input (fewer than options.min_points points, a line) is Termination::kDegenerate
// with no region; non-finite input or bad options kInvalidInput; never NaN.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"
#include "algorithms/cylinder/fitter.h"
#include "algorithms/plane/fitter.h"

namespace castbench::segment {

enum class PrimitiveType { kPlane, kCylinder };

struct Region {
  PrimitiveType type = PrimitiveType::kPlane;
  plane::Plane plane;           // kPlane: point (centroid of the region) and unit normal
  cylinder::Cylinder cylinder;  // kCylinder: axis point (closest to the centroid), axis, radius
  bool inner = false;           // kCylinder: a bore wall (normals toward the axis)
  double arc_deg = 0;           // kCylinder: angular extent covered by the points
  double rms = 0;               // orthogonal distance RMS over the region's points (mm)
  std::vector<int> indices;     // input points of the region, ascending
};

struct Options {
  std::uint64_t seed = 0;
  std::size_t max_working_points = 150000;  // larger inputs are subsampled (evenly, step 1)
  int normals_k = 16;
  std::optional<Vec3> viewpoint;  // orients estimated normals (a single scan's camera)
  double epsilon = 0;             // mm, point-to-primitive tolerance; <= 0: 4 noise sigmas
  double normal_angle_deg = 20;   // normal deviation from the primitive's allowed in a region
  std::size_t min_points = 500;   // smallest region reported (input points)
  double min_radius = 0.5, max_radius = 1000;  // mm, cylinders outside are rejected
  // Regions of one primitive that do not touch are merged (a face parted by a boss or a
  // groove is one plane, as the generator labels it); false keeps each connected face apart
  // (a B-rep's faces, as Fit4CAD labels them: coplanar faces are separate primitives).
  bool merge_disjoint = true;
  int threads = 0;  // 0: all cores
  bool IsValid(std::string* why) const;
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  double seconds = 0;
  std::size_t input_points = 0, working_points = 0, labelled_points = 0;
  std::size_t proposals = 0;  // regions the method proposed before completion
  double spacing = 0;         // working-set point spacing (mm)
  double noise = 0;           // estimated noise sigma (mm)
  double epsilon = 0;         // tolerance used (mm)
};

struct Result {
  std::vector<Region> regions;  // largest first; valid iff IsUsable(summary.termination)
  std::vector<int> labels;      // per input point: index into regions, -1 unlabelled
  Summary summary;
};

class Segmenter {
 public:
  virtual ~Segmenter() = default;
  // const and thread-safe. N (unit normals, one per point) may be null.
  [[nodiscard]] virtual Result Segment(const Points3& P, const Normals3* N,
                                       const Options& options) const = 0;
};

const Registry<Segmenter>& Segmenters();

inline constexpr const char* kDefaultMethod = "region_growing";

std::string_view ToString(PrimitiveType t);

// --- the shared frame (used by every method) -----------------------------------------------

// The working set of step 1.
struct WorkingSet {
  Points3 points;
  Normals3 normals;
  std::vector<double> curvature;  // surface variation, lambda_min / sum
  std::vector<int> source;        // input index of each working point
  int k = 0;                      // neighbours per point
  std::vector<int> nbr;           // nbr[i * k + j]: j-th nearest of i (itself excluded), -1: none
  double spacing = 0, noise = 0, epsilon = 0;
  // Input points each working point stands for: its cell's count over the points taken from
  // it (1 without subsampling). An even subsample thins dense patches more than sparse ones,
  // so a region's working count alone misjudges its size in the input.
  std::vector<float> weight;
  // options.min_points scaled by the mean ratio working / input: the count handed to the
  // library methods, whose minimum is a plain count.
  std::size_t min_points = 0;
};

// Input points that the working points idx stand for (the sum of their weights).
double Represented(const WorkingSet& w, const std::vector<int>& idx);

// A method's proposal: working-set indices and, if known, the primitive.
struct Proposal {
  std::vector<int> indices;
  std::optional<PrimitiveType> type;
};

// Step 1. False (and *failed filled) for bad options, non-finite or degenerate input.
bool Prepare(const Points3& P, const Normals3* N, const Options& options, WorkingSet* w,
             Result* failed);

// Step 3, filling result->regions and labels from the proposals.
void Complete(const Points3& P, const WorkingSet& w, const std::vector<Proposal>& proposals,
              const Options& options, Result* result);

// Our refit of points[idx] as `type` (plane LS or robust LS cylinder); false if it fails.
// For a cylinder, normals (same size as points, may be null) set `inner`.
bool FitPrimitive(const Points3& points, const Normals3* normals, const std::vector<int>& idx,
                  PrimitiveType type, const Options& options, Region* out);
// Model selection: the plane if its RMS is within 1.5 noise sigmas, else the cylinder if its
// RMS is below 0.9 times the plane's, else the plane. False if neither fits.
bool FitBest(const Points3& points, const Normals3* normals, const std::vector<int>& idx,
             double noise, const Options& options, Region* out);

// A candidate pair for merging: the same type, normals or axes within 2 degrees, and for
// cylinders radii and axes within 5 % of the radius (offsets are left to a joint refit).
bool SamePrimitive(const Region& a, const Region& b);
// Orthogonal distance of x to the region's primitive.
double Distance(const Region& r, const Vec3& x);
// Unit surface normal of the primitive at x (sign arbitrary).
Vec3 SurfaceNormal(const Region& r, const Vec3& x);
// 360 degrees minus the largest empty gap of the points about the axis (1-degree bins).
double ArcDegrees(const cylinder::Cylinder& c, const Points3& points, const std::vector<int>& idx);

}  // namespace castbench::segment
