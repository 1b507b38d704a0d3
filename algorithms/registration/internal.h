// The registration family's shared machinery (not a public header): the prepared views, the
// voxel subsample, nearest-neighbour matching between views, the point-to-plane splice score
// and the degeneracy test. No PCL or Ceres here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "algorithms/registration/registration.h"
#include "algorithms/spatial/grid.h"

namespace castbench::registration {

struct PreparedView {
  Points3 points;                 // the finite points, camera frame
  Normals3 normals;               // one per point: unit, or zero where none (camera frame)
  // 1 for a point on the border of the view's data (its neighbours within 2.5 spacings lie to
  // one side in the tangent plane: the edge of the field, a shadow, a crease) or without a
  // normal: never a sample, never a match (Turk & Levoy 1994: pairs on a border bias the fit).
  std::vector<std::uint8_t> border;
  Isometry3 prior = Isometry3::Identity();
  std::vector<Landmark> landmarks;  // finite, with a positive definite covariance
  double spacing = 0;             // median nearest-neighbour distance, mm
  double depth = 0;               // median distance of the points from the camera, mm
  std::vector<int> sample;        // indices into points: the voxel subsample (with a normal)
  Vec3 sample_centroid = Vec3::Zero();
  double sample_radius = 1;       // RMS distance of the samples from their centroid, mm
};

struct Prepared {
  std::vector<PreparedView> views;
  // One grid per view over its points (camera frame), cell = final_correspondence_mm; the
  // grids point into views[i].points, so `views` must not change once they are built.
  std::vector<std::unique_ptr<spatial::Grid>> grids;
  double sample_mm = 0;
  double max_correspondence_mm = 0;    // the starting distance
  double final_correspondence_mm = 0;  // the distance the methods end at
  int threads = 1;
};

// A match: sample `src` of view i (index into its points) and its nearest point `tgt` of view j
// within the distance, with compatible normals (angle below 20 degrees).
struct Match {
  int src = 0, tgt = 0;
};

// Indices of one point per occupied voxel of edge `voxel` (the point nearest the voxel's
// centre; points with mask[i] == 0 skipped), in increasing index order. Deterministic.
std::vector<int> VoxelSample(const Points3& points, double voxel,
                             const std::vector<std::uint8_t>* mask = nullptr);

// Matches of view i's samples in view j, with T_j_i mapping camera i into camera j; the
// nearest point within `distance` (capped at the grid cell: final_correspondence_mm x 2...).
// Parallel over the samples, the same result for any thread count.
std::vector<Match> FindMatches(const Prepared& in, int i, int j, const Isometry3& T_j_i,
                               double distance);

// The point-to-plane residuals of `matches` (mm): n_j . (T_j_i x - y).
std::vector<double> PlaneResiduals(const Prepared& in, int i, int j, const Isometry3& T_j_i,
                                   const std::vector<Match>& matches);

// 1.4826 x the median absolute value: a robust sigma (0 for none).
double RobustSigma(std::vector<double> r);

// Fills r->summary.views[*].rms / correspondences / unconstrained and r->summary.rms from the
// poses in r->T_base_camera (the same score for every method), and returns the message naming
// the views with unconstrained directions (empty if none).
std::string ScoreSplice(const Prepared& in, Result* r);

// Shared by the pairwise methods: every view but the reference aligned to the reference
// (point clouds in the reference's camera frame at the prior relative pose). `align` gets the
// source (view i's samples moved into the reference frame), the view index, and returns the
// correction D (reference frame) with T_ref_i = D * T_ref_i_prior, the iterations and a
// message; a failure Termination for one view keeps its prior and fails the whole run.
// The samples of `view` that overlap the reference at the prior relative pose: a match within
// the start distance (the source the pairwise methods get, so the parts of a view the
// reference never saw do not pull it).
struct PairInput {
  const Prepared* in = nullptr;
  int view = 0, reference = 0;
  Isometry3 T_ref_view = Isometry3::Identity();  // the prior relative pose
  Points3 source, source_normals;                // view's samples in the reference frame
  double start_distance = 0, final_distance = 0;
  int max_iterations = 50;
  double tolerance = 1e-7;
};
struct PairOutput {
  Isometry3 correction = Isometry3::Identity();
  int iterations = 0;
  std::string message;
};
using AlignFn = Termination (*)(const PairInput& input, PairOutput* out);
Termination RegisterToReference(const Prepared& in, const Options& options, AlignFn align,
                                Result* r);

// Marks pv->border (needs points, normals, spacing and the view's grid).
void MarkBorder(const spatial::Grid& grid, int threads, PreparedView* pv);

// The reference view's points as a target: a voxel subsample of edge `voxel` (0: every point)
// with normals, as indices into its points.
std::vector<int> TargetIndices(const PreparedView& v, double voxel);

}  // namespace castbench::registration
