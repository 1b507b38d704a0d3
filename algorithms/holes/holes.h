// Hole recognition (paper section 2.1 and 4.1, Figures 16-17): filter -> tangent normals ->
// boundary points -> rims -> one circle per hole, each stage an interchangeable method of its
// family (by registry name).
//
// Rims: boundary points linked at max(`link_factor` point spacings, 2 alpha), connected
// components (the rolling circle marks only the points its disc can touch: sparse along a rim
// on a grid sampling, but consecutive ones share an empty disc, so lie within 2 alpha). A rim
// is a hole rim if it (1) has at least `min_rim_points` points, (2) fits a 3D circle (plane,
// then geometric circle) with a diameter in range and an RMS within `max_rms_spacings`
// spacings, (3) is closed (at least `min_coverage` of 36 angular bins occupied), and (4) has
// material outside and none inside in its plane: in a slab of +-max(4h, 0.5 mm) about the
// rim's plane, the annulus from r + 2h to r + 2h + min(max(r, 1), 3) mm holds at least 0.3
// points per h^2 and the disc of radius 0.7 r at most 5 % of the annulus density. Outer
// borders fail (2) or (3); the background seen through a hole (the table) has material inside
// and none outside in its plane, so fails (4).
//
// Each hole: the face plane is the least-squares plane of the annulus points (thousands of
// points, so the axis is well determined); the rim points are projected onto it and fitted
// with the 2D geometric circle; the centre lies on the face. The axis points out of the
// material: toward `viewpoint` if given, else away from the side where points are seen
// through the hole (hole walls, the background), else the largest component positive.
//
// Rim bias: a detected rim point is the outermost sample of the material, on the material
// side of the true edge, so the plain fit overestimates the radius. The correction subtracts
// f x h_local from the radius, h_local = sqrt(annulus area / annulus points) (the local
// spacing), f = bias_fraction if set, else the calibration measured on generated plates
// (holes.cc): f(h) = 0.522 + 0.031 h / alpha for sweep_rolling_band (the default), 0.19 +
// 0.52 h / alpha for the rolling-circle methods (sweep, paper, cgal), f = 0.564 for
// pcl_angle, whose rims lie deeper; diameter_uncorrected keeps the plain fit.
//
// The default boundary method is sweep_rolling_band, not the rolling circle: on holes of 4 mm
// at spacing >= 0.15 mm the rolling circle touches too few rim samples (about one in three of
// the outermost row) for a rim of min_rim_points, and finds none of them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/boundary/boundary.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"
#include "algorithms/filter/filter.h"
#include "algorithms/normals/normals.h"

namespace castbench::holes {

double DefaultBiasFraction();  // f at h -> 0 (the calibration's intercept)

struct Options {
  std::string filter = "grid_radius";
  std::string boundary = "sweep_rolling_band";
  std::string circle = "geometric";  // the 2D circle method for the rim fit
  // The normals method (algorithms/normals) and its options (cell 0: 3 x the spacing;
  // threads and viewpoint are set from the fields below).
  std::string normals = castbench::normals::kDefaultHoles;
  castbench::normals::Options normals_options;
  filter::Options filter_options;
  boundary::Options boundary_options;  // alpha = 1 mm
  int threads = 0;
  std::optional<Vec3> viewpoint;  // camera position, if known (orients normals and axes)
  double link_factor = 2.5;       // rim linking distance, spacings
  int min_rim_points = 24;
  double min_diameter = 1.0, max_diameter = 60.0;  // mm
  double max_rms_spacings = 1.5;
  double min_coverage = 0.9;
  bool correct_bias = true;
  double bias_fraction = -1;  // < 0: the calibrated f(h)
  bool IsValid(std::string* why) const;
};

struct Hole {
  Vec3 center = Vec3::Zero();  // on the entry face
  Vec3 axis = Vec3::UnitZ();   // unit, out of the material
  double diameter = 0;         // bias-corrected
  double diameter_uncorrected = 0;
  double rms = 0;                // rim points' radial RMS about the fitted circle (mm)
  double spacing = 0;            // local spacing h_local (mm)
  double coverage = 0;           // fraction of angular bins occupied
  std::vector<std::size_t> rim;  // indices (into the input cloud) of the rim points
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;  // when no hole is found: why
  double seconds_filter = 0, seconds_normals = 0, seconds_boundary = 0, seconds_holes = 0;
  std::size_t input_points = 0, kept_points = 0, boundary_points = 0, rims = 0;
  std::size_t rejected_small = 0, rejected_fit = 0, rejected_open = 0, rejected_material = 0;
  double spacing = 0;  // estimated global spacing (mm)
};

struct Result {
  std::vector<Hole> holes;             // valid iff IsUsable(summary.termination)
  std::vector<std::uint8_t> keep;      // filter mask over the input
  std::vector<std::uint8_t> boundary;  // boundary flags over the input
  Summary summary;
};

// The whole pipeline. Never throws for bad data (NaN points are dropped by every filter; an
// empty or degenerate cloud is a kDegenerate summary); throws UnknownNameError for an unknown
// method name and std::invalid_argument for invalid options.
Result DetectHoles(const Points3& points, const Options& options = {});

// The last stage alone: rims from given boundary flags over `points` (finite), spacing h.
std::vector<Hole> ExtractHoles(const Points3& points, const std::vector<std::uint8_t>& boundary,
                               double h, const Options& options, Summary* summary);

}  // namespace castbench::holes
