// Hole recognition (paper section 2.1 and 4.1, Figures 16-17): filter -> tangent normals ->
// boundary points -> rims -> one circle per hole, each stage an interchangeable method of its
// family (by registry name).
//
// Rims: boundary points linked at max(`link_factor` point spacings, 2 alpha), connected
// components (the rolling circle marks only the points its disc can touch: sparse along a rim
// on a grid sampling, but consecutive ones share an empty disc, so lie within 2 alpha). A rim
// is a hole rim if it (1) has at least `min_rim_points` points, (2) fits a 3D circle (plane,
// then geometric circle) with a diameter in range and an RMS within `max_rms_spacings`
// spacings (a sample may sit outside the edge by its outward gap, the distance to the next
// face sample outward: about h head-on, h / cos(tilt) across a steep view's rows), (3) is
// closed: the boundary points on the circle (outward within the band plus twice the typical
// gap) leave gaps longer than the link over at most 1 - `min_coverage` of the turn, a gap of
// at most two links counting as closed where the face has samples beyond it and none within
// it (a dropout or an outlier at the jump edge); an open arc first gathers the boundary points
// of the other rims near its circle (a steep view splits a rim: the far edge's samples carry
// the wall's normals, the near edge's the face's) and takes the union if that closes, else
// the wall below the face places it (the cylinder of the samples there whose normals lie
// across the face normal, seen over min_wall_arc_deg) and the boundary points on the wall's
// circle close it, a gap of any length counting as closed sector by sector on the same face
// test; a rim whose circle leans past face_normal_deg from the face about it is first refitted
// in that face to its samples on it (a steep view's far crease and the lower edge of the wall
// seen below it make one component); a rim that fails (2) or (3) as a circle may be the
// mouth of a bore leaning t (kSquareDeg .. max_oblique_deg) from a plane face, an ellipse of
// semi-axes r and r / cos t that a circle's band holds only in part: the ellipse of its
// samples on the face (the plane RANSAC finds in the component) closes it about the lean's
// axis, a gap counting as closed bin by bin where a face sample lies just beyond the ellipse
// and none within it (a blind bore shallower than r tan t, whose bottom cuts its mouth short
// at one end, has the face within the ellipse past a chord there: where every face sample
// within lies at one end, past half the major semi-axis, it counts as face), and the hole then
// stands only where the oblique branch takes its lean (from a flat bottom, the bore's
// contents or the wall); and (4) has
// material outside and none inside in its plane: in a slab of +-max(4h, 0.5 mm) about the
// rim's plane, the annulus from r + 2h to r + 2h + min(max(r, 1), 3) mm holds at least
// min_density of the density of the ring beyond it and the ring at least that of the
// annulus (the denser capped at 1 / h^2) and the disc
// of radius 0.7 r at most 5 % of the annulus density, and no quarter turn about the axis
// without a face sample in the annulus, a rim sample or a bore-wall sample (the rim is closed
// in its face). Outer
// borders fail (2) or (3), a notch in one (4); the background seen through a hole (the table)
// has material inside and none outside in its plane, so fails (4).
//
// Each hole: the face plane is the least-squares plane of the annulus points (thousands of
// points, so the axis is well determined); the rim points are projected onto it and fitted
// with the 2D geometric circle; the centre lies on the face. The axis points out of the
// material: toward `viewpoint` if given, else away from the side where points are seen
// through the hole (hole walls, the background), else the largest component positive.
//
// Rim bias: a detected rim point is the outermost sample of the material, on the material
// side of the true edge, so the plain fit overestimates the radius by an amount that depends
// on the sampling: its spacing, its pattern (lattice, jittered, scan lines spread apart) and
// its noise. Two estimates of it, and Options::rim_bias chooses:
// - calibrated: f x h_local, h_local = sqrt(annulus area / annulus points) (the local
//   spacing), f = bias_fraction if set, else the calibration measured on generated lattice
//   plates (holes.cc): f(h) = 0.522 + 0.031 h / alpha for sweep_rolling_band (the default),
//   0.19 + 0.52 h / alpha for the rolling-circle methods (sweep, paper, cgal), f = 0.564 for
//   pcl_angle, whose rims lie deeper.
// - measured on the hole's own sampling: virtual holes coaxial with the cutter, 3, 5 and 7
//   local spacings wider, are cut out of the face's own samples, their rims marked by the
//   same boundary method and fitted the same way; what their radii exceed the cuts by, over
//   h_local, is the hole's measured fraction. Its departure from the calibrated f is pooled
//   over every hole measured in the cloud (weighted by h_local: the sampling's pattern
//   belongs to the scan, and one hole's measurement scatters by about 0.01 mm of diameter).
// kAuto (the default) keeps the calibration unless at least 3 holes are measured (one hole's
// virtual rims share its phase on the sampling) and the cloud's pooled departure d exceeds
// what the calibration's own residual s_cal (its fit's RMS per plate), the virtual rims' own
// systematic error s_meas (0.02, holes.cc) and the departure's standard error se allow: the
// departure taken is w d, w = max(0, 1 - (s_cal^2 + s_meas^2 + se^2) / d^2) (the positive-part
// James-Stein shrinkage toward the calibration). On the lattice the calibration was fitted
// on, w is 0 and the diameters are the calibrated ones; on jittered samples or a line
// scanner, which the lattice's calibration over-corrects by about 0.01 - 0.02 mm of diameter
// at 0.2 mm spacing, w was 0.46 - 0.52 (tests), and 0.67 - 0.86 on uniformly random samples.
// kMeasured takes w = 1, kCalibrated w = 0 (no virtual holes are cut). The measurement changes
// diameters only, at the end (every test that finds a hole reads the calibrated radius), and
// only of holes sized by their rim circle in a face; where no virtual hole can be measured
// (the face ends or is hidden within its reach) the calibrated value stays.
// diameter_uncorrected keeps the plain fit. Either correction is at most 3 times the rim
// samples' RMS about their circle (samples spread evenly outward from the edge lie about
// sqrt(3) RMS off on average): a sampling with samples on the edge itself, as a CAD model's
// mesh vertices, has a rim that fits its circle closely and no bias.
//
// Coarse sampling (Options::coarse_levels): alpha is the user's, but where the sampling is too
// sparse for it (a disc of radius alpha holds fewer than min_disc_samples samples, as at a
// steep view, through dropouts or from a sparse scanner) the rolling circle falls through the
// sampling's own gaps and the face breaks up into boundary points. Where the first pass marked
// boundary there, the boundary test and the rims run again at alpha sqrt(2)^k, on those cells
// and a margin; each hole keeps the alpha it was found at (Hole::alpha).
//
// The default boundary method is sweep_rolling_band, not the rolling circle: on holes of 4 mm
// at spacing >= 0.15 mm the rolling circle touches too few rim samples (about one in three of
// the outermost row) for a rim of min_rim_points, and finds none of them.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/boundary/boundary.h"
#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"
#include "algorithms/filter/filter.h"
#include "algorithms/normals/normals.h"
#include "algorithms/spatial/grid.h"

namespace castbench::holes {

double DefaultBiasFraction();  // f at h -> 0 (the calibration's intercept)

// Options::rim_bias (see the rim bias above). Names: "auto", "calibrated", "measured".
enum class RimBiasMode { kAuto, kCalibrated, kMeasured };
const char* ToString(RimBiasMode m);
std::optional<RimBiasMode> ParseRimBiasMode(const std::string& name);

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
  // The rim of the narrowest hole min_diameter_spacings allows (5 of its face's spacings
  // across) is about pi x 5 spacings long, about 16 samples at one per spacing: a rim of fewer
  // would be a hole too narrow for its sampling. (It was 24: at a 70 degree view of
  // holes_anywhere's plates at 0.3 mm, rows 0.88 mm apart, the rims of 3-6 mm holes came in
  // smaller components, a 3.18 mm hole's in two of 19 and 14 samples.)
  int min_rim_points = 16;
  double min_diameter = 1.0, max_diameter = 60.0;  // mm
  // A hole spans at least this many of its face's spacings (h_local, Hole::spacing): a gap of
  // a few missing samples in a sparse sampling (a line scanner's profiles at a steep view,
  // dropouts) is rimmed like a hole of 3-4 spacings; the true holes found over the
  // holes_anywhere scenes at 0.2 mm spanned at least 9.8, and those sized within 0.1 mm in the
  // steep 0.3 mm cases looked at, at least 7.9. A narrower one stands where samples lie under
  // its edge on one side of the face and nothing beyond the bore on that side (a far wall
  // seen at a steep view; a gap has nothing under it, and a gap beside a crease has the face
  // across the crease both under its edge and beyond).
  double min_diameter_spacings = 5;
  double max_rms_spacings = 1.5;
  double min_coverage = 0.9;  // the closed fraction of the turn, (3) above
  bool correct_bias = true;
  double bias_fraction = -1;  // >= 0: this f, never measured; < 0: rim_bias's choice
  // How the rim bias is corrected (above): measured on virtual holes where the cloud departs
  // from the calibration (kAuto), always (kMeasured), or never (kCalibrated).
  RimBiasMode rim_bias = RimBiasMode::kAuto;
  // Same-surface tests across creases (a face and the bore wall below its rim):
  double link_normal_deg = 30;  // rim points link only if their normals agree this well
  double face_normal_deg = 30;  // face points: normal within this of the rim's axis
  // rim: its circle's axis within this of the normal of the face fitted around it (a face
  // rim, not the edge of a bore wall, which does not lie in the face)
  double rim_normal_deg = 45;
  // boundary test: neighbours off p's tangent plane by more than tan(deg) t + sigmas x the
  // estimated noise are another surface (boundary::Options::same_surface_*); 0: off
  double same_surface_deg = 20, same_surface_sigmas = 4;
  double min_face_radius = 20;  // mm: the most curved face the annulus slab allows for
  // material around the rim: the annulus and the ring beyond it each at least this fraction
  // as dense as the denser of the two (or as a lattice of spacing h seen head-on, if sparser)
  double min_density = 0.15;
  double max_depth = 50;          // mm: how far behind the face to look for wall and bottom
  int min_wall_points = 60;       // bore wall used for axis and diameter if seen over
  double min_wall_arc_deg = 90;   // this arc,
  double max_wall_tilt_deg = 15;  // and its axis within this of the face normal,
  // or, for an oblique hole, within this of it when the wall, gathered again about the wall
  // fit's own axis (the first gathering, about the face normal, holds only the wall's top
  // where the bore leans), gives that axis again
  double max_oblique_deg = 45;
  // Coarse sampling (a steep view, dropouts, a sparse scanner). A disc of radius alpha that
  // holds m samples on average is empty by chance with probability about e^-m (Poisson
  // sampling; a lattice needs fewer), so where m < min_disc_samples the sampling's own gaps
  // let the rolling circle through and a face breaks up into boundary points. There, after
  // the pass at alpha, the boundary test and the rims run again at alpha_k = alpha 2^(k/2),
  // k = 1 .. coarse_levels, on the points where the first pass marked boundary and whose
  // level (the smallest k with m 2^k >= min_disc_samples, m counted in the disc of 2 alpha)
  // is at least k - 1, plus a margin; a hole found there is added if its rim has a sample
  // every alpha_k of its turn and its mouth overlaps no hole already found. coarse_levels 0:
  // off.
  double min_disc_samples = 16;
  int coarse_levels = 4;
  bool IsValid(std::string* why) const;
};

enum class HoleKind { kUnknown, kThrough, kBlind };
const char* ToString(HoleKind k);
enum class FaceKind { kPlane, kCylinder };

struct Hole {
  Vec3 center = Vec3::Zero();       // where the axis pierces the undrilled face
  Vec3 axis = Vec3::UnitZ();        // unit, out of the material
  double diameter = 0;              // from the wall if seen (axis_source "wall..."), else the rim
                                    // fit, bias-corrected
  double diameter_uncorrected = 0;  // the plain rim fit
  double diameter_area = 0;         // from the face's sample count about the axis (0: not measured)
  // The rim bias (mm, on the radius) its virtual holes measured, their mean; NaN where not
  // measured (Options::rim_bias kCalibrated, the hole sized from its wall or an ellipse, no
  // virtual hole found). See Summary::rim_bias_* for what was applied.
  double rim_bias_measured = std::numeric_limits<double>::quiet_NaN();
  HoleKind kind = HoleKind::kUnknown;
  double depth = -1;            // blind: depth of the bottom below the face (mm); -1 unseen
  double bottom_depth = -1;     // depth of a layer seen along the axis (bottom or background);
                                // for a drill point's cone, of its apex
  std::string bottom;           // blind: "flat" or "cone" (a drill point); else empty
  double point_angle_deg = -1;  // cone: the drill's point angle (118 for a standard drill)
  FaceKind face = FaceKind::kPlane;
  Vec3 face_point = Vec3::Zero();    // plane: a point; cylinder: a point on its axis
  Vec3 face_normal = Vec3::UnitZ();  // plane: unit normal; cylinder: its axis
  double face_radius = 0;            // cylinder face radius
  double face_rms = 0;
  // "wall", "face", or "wall+face": the wall's axis fused with the face's normal (they agree
  // within their uncertainties, as for a hole drilled square to its face), or "rim": an
  // oblique hole's axis from its elliptic mouth (the lean from the axes' ratio, its side from
  // a flat bottom, the bore's contents or a wall seen at a graze), diameter the minor axis;
  // or "wall+rim": an oblique hole's axis from its wall seen at a graze (a fit that found the
  // lean the mouth's ellipse gave, or a weak ellipse's side), its centre and diameter from the
  // rim samples seen along that axis, where they lie on the cutter's circle.
  // An elliptic mouth whose side nothing shows keeps "face", with the minor axis for the
  // diameter and the lean in axis_sd_deg (a mouth no circle closes is then not reported).
  // Where the bore's contents and the wall disagree on the side, the wall decides if its fit
  // is the only one on min_wall_points samples that found its lean (a through bore seen at a
  // tilt shows what lies beyond it along the line of sight, not the axis).
  std::string axis_source = "face";
  std::size_t wall_points = 0;
  double wall_rms = 0, wall_arc_deg = 0;
  double rms = 0;                // rim points' radial RMS about the fitted circle (mm)
  double spacing = 0;            // local spacing h_local (mm)
  double alpha = 0;              // the rolling-circle radius its rim was found at (mm)
  double coverage = 0;           // fraction of angular bins occupied
  std::vector<std::size_t> rim;  // indices (into the input cloud) of the rim points
  // The recognition's own bound, in the input frame (see ExtractHoles): the covariance of the
  // centre (mm^2) and the standard deviation of the axis direction (degrees, per axis across
  // it). First-order, from the residuals of the fits that made the hole; it knows nothing of
  // a remaining rim bias.
  Eigen::Matrix3d center_covariance = Eigen::Matrix3d::Zero();
  double axis_sd_deg = -1;
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;  // when no hole is found: why
  double seconds_filter = 0, seconds_normals = 0, seconds_boundary = 0, seconds_holes = 0;
  // boundary_points, rims and the rejections: the pass at alpha (not the coarse passes)
  std::size_t input_points = 0, kept_points = 0, boundary_points = 0, rims = 0;
  std::size_t rejected_small = 0, rejected_fit = 0, rejected_open = 0, rejected_material = 0;
  double spacing = 0;  // estimated global spacing (mm)
  // Coarse sampling: points whose disc of radius alpha holds too few samples, and the passes
  // at a larger alpha run over them (see Options::coarse_levels).
  std::size_t coarse_points = 0;
  int coarse_passes = 0;
  double noise = 0;  // estimated noise sigma normal to the surface (mm)
  // The rim bias (Options::rim_bias): holes measured, the pooled departure of their measured
  // fraction from the calibrated one (bias / h_local), its standard error (infinite under 2
  // holes), and the weight w taken of the departure (0: the calibrated diameters). NaN where
  // no hole was measured.
  int rim_bias_holes = 0;
  double rim_bias_departure = std::numeric_limits<double>::quiet_NaN();
  double rim_bias_se = std::numeric_limits<double>::quiet_NaN();
  double rim_bias_weight = 0;
  // Set when the cloud's spacing is out of scale with the rolling circle: under alpha / 100
  // (coordinates in metres, say: alpha and the diameter limits are in the cloud's units, mm;
  // the run is then refused, kRefused, before its cost grows as (alpha / h)^2 per point), or
  // over half the largest alpha the coarse passes try (the circle falls through the sampling
  // everywhere). Empty otherwise.
  std::string warning;
};

struct Result {
  std::vector<Hole> holes;             // valid iff IsUsable(summary.termination)
  std::vector<std::uint8_t> keep;      // filter mask over the input
  std::vector<std::uint8_t> boundary;  // boundary flags over the input (the pass at alpha)
  Summary summary;
};

// The whole pipeline. Never throws for bad data (NaN points are dropped by every filter; an
// empty or degenerate cloud is a kDegenerate summary); throws UnknownNameError for an unknown
// method name and std::invalid_argument for invalid options.
Result DetectHoles(const Points3& points, const Options& options = {});

// The PCL-only peer pipeline (pcl_peer.cc): PCL's statistical filter, normals, boundary
// estimation, Euclidean clustering and a RANSAC circle per cluster. Uses options.viewpoint,
// threads, min/max_diameter, min_rim_points and min_coverage.
Result PclPeerDetect(const Points3& points, const Options& options);

// Whole pipelines by name, so benchmarks and the CLI run them side by side:
//   castbench  DetectHoles (filter, normals, boundary method, rims, face/cutter/wall fits)
//   pcl_peer   PclPeerDetect
class Pipeline {
 public:
  virtual ~Pipeline() = default;
  [[nodiscard]] virtual Result Detect(const Points3& points, const Options& options) const = 0;
};
const Registry<Pipeline>& Pipelines();

// The last stage alone: rims from given boundary flags over `points` (finite; 1 or 2, see
// boundary::Result: both link and close a rim, the cutter is sized on the 1s if enough) with unit
// normals `normals` (zero: none), spacing h; summary->noise is the noise sigma.
// Each hole's covariance: across the axis, the KCR bound of the circle through its rim points
// (circle/kcr.h) at their observed radial RMS, inflated by the residuals' correlation along
// the rim (n / tau independent samples, tau from their autocorrelation by angle), or, for a centre
// from the bore wall, the wall fit's (2 rms^2 / n for its axis point, plus the axis tilt's lever to
// the face); along the axis, the face fit's rms^2 / n. The axis: the face plane's tilt, rms /
// (sqrt(n) rho_rms) over the annulus, or the wall axis's, rms / (sqrt(n / 2) depth_sd).
// `grid3h` (optional): a spatial::Grid of `points` with cell 3 h, when the caller has one.
// A hole's rim holds at least `min_rim_density` samples per unit of its turn (pi x diameter),
// else it is rejected as small before its samples are taken. `around` (optional): a grid of a
// cloud that holds `points` and what lies about them, in the same frame, read for the face all
// round a rim (the coarse passes run over a part of the cloud); else `points` are.
std::vector<Hole> ExtractHoles(const Points3& points, const Normals3& normals,
                               const std::vector<std::uint8_t>& boundary, double h,
                               const Options& options, Summary* summary,
                               const spatial::Grid* grid3h = nullptr, double min_rim_density = 0,
                               const spatial::Grid* around = nullptr);

// Noise sigma normal to the surface: the median over up to `samples` strided points of the
// RMS distance of their neighbours within 3h from their least-squares plane, times the
// small-sample factor; 0 if nothing can be estimated. The second form searches `grid3h`, a
// spatial::Grid of the points with cell 3 h.
double EstimateNoise(const Points3& points, double h, int samples = 2048);
double EstimateNoise(const spatial::Grid& grid3h, double h, int samples = 2048);

}  // namespace castbench::holes
