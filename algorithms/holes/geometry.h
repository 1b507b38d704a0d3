// Internal to the hole family: the local face a hole is drilled into (plane or cylinder, chosen
// by residual), the cutter cylinder fitted to rim samples on that face (the rim of a radial
// hole in a cylinder is a saddle curve, not a circle: the cutter is the cylinder along the
// face normal at the pierce point), and the free cylinder fitted to bore-wall samples.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/core/types.h"
#include "algorithms/cylinder/fitter.h"
#include "algorithms/spatial/grid.h"

namespace castbench::holes::internal {

// Median of v (the upper one for an even count); 0 for none.
double Median(std::vector<double> v);

// The amplitude of the second harmonic of `v` over the angles `phi` (radians), by least squares
// v = c0 + a cos 2 phi + b sin 2 phi, plus one standard error from the fit's residuals:
// how much a quantity sampled around a mouth stretches it one way more than across. 0 under 6
// samples or for a degenerate spread of angles.
double SecondHarmonic(const std::vector<double>& phi, const std::vector<double>& v);

// Fraction of `nbins` angular bins about the axis (c, axis) that `pts` occupy.
double Coverage(const Points3& pts, const Vec3& c, const Vec3& axis, int nbins = 36);

// The gaps between angularly consecutive `pts` about the axis (c, axis) whose chord is longer
// than `link`, as [from, to] angles in radians of atan2(v.p, u.p) in PlaneBasis(axis) (to may
// exceed pi for the gap that wraps). The rolling circle marks consecutive samples of an edge
// within 2 alpha of each other (they share an empty disc), so a closed rim sampled sparsely
// (a steep view's near edge) has no such gap however few of Coverage's bins it fills; an open
// arc has one as wide as its opening.
std::vector<std::pair<double, double>> OpenGaps(const Points3& pts, const Vec3& c, const Vec3& axis,
                                                double link);

// The widest turn (radians) between angularly consecutive `angles` (radians, any range mod
// 2 pi), the wrap included: 2 pi for none or one.
double WidestGap(std::vector<double> angles);

enum class FaceType { kPlane, kCylinder };

struct Face {
  FaceType type = FaceType::kPlane;
  Vec3 point = Vec3::Zero();    // plane: a point on it; cylinder: unused
  Vec3 normal = Vec3::UnitZ();  // plane: unit normal, oriented like the reference
  cylinder::Cylinder body;      // cylinder face: its axis and radius
  double sign = 1;              // cylinder: +1 if the oriented normal points away from the axis
  double rms = 0;               // residual RMS of the fit (mm)
  std::size_t points = 0;

  // Unit normal of the face at (the foot of) x, oriented like the reference normal.
  Vec3 NormalAt(const Vec3& x) const;
  // Signed distance from the face along the oriented normal.
  double Offset(const Vec3& x) const;
  // The point of the face nearest x.
  Vec3 Project(const Vec3& x) const;
  // Where the line (o, d) pierces the face nearest o; false if it misses.
  bool Pierce(const Vec3& o, const Vec3& d, Vec3* x) const;
};

// Plane (least squares) and, from 30 points on and where a quadric height field over the
// plane fits below `cylinder_gain` times the plane's RMS (curvature shows), a cylinder
// (robust_least_squares) through `points`, refitted by least squares from the quadric's
// principal curvature where its RMS is over twice the quadric's (a wrong minimum on a shallow
// patch), the lower RMS kept; the cylinder is taken when its RMS is below
// `cylinder_gain` times the plane's and its radius is within [min_radius, max_radius]. The
// quadric test is linear least squares, a small part of the cylinder fit's cost (the holes
// stage of the 1.3 M-point specimen: 0.37 s with the cylinder tried on every face, 0.14 s with
// the test). Not gated on a noise estimate: the cloud's (holes' sigma) is one for the whole
// scan, and on a body of radius 72 mm seen at 30 degrees with 0.05 mm depth noise it was
// 0.075 mm where the faces about the holes fit cylinders to 0.023 - 0.048 mm; a gate at twice
// it kept all six flat, five of their centres 0.11 - 0.18 mm deep. The normal is oriented to
// agree with `reference`. False if no plane fits.
bool FitFace(const Points3& points, const Vec3& reference, double min_radius, double max_radius,
             Face* face, double cylinder_gain = 0.7);

// Dense Levenberg-Marquardt with forward-difference Jacobian: minimises |r(x)|^2,
// residuals(x, r) fills r (size m). Returns the iterations used, -1 on failure.
int LevenbergMarquardt(const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd*)>& r,
                       int m, Eigen::VectorXd* x, int max_iterations = 50);

// The cutter on the face: the line through the face point c along the face normal there, and
// its radius, fitted to rim samples by least squares of | |(x - c) x n| - r |. Start: c0 near
// the face, r0. On a plane this is the in-plane circle fit.
struct Cutter {
  Vec3 center = Vec3::Zero();  // on the face
  Vec3 axis = Vec3::UnitZ();   // the face normal at center (oriented like the face)
  double radius = 0;
  double rms = 0;
  bool ok = false;
};
Cutter FitCutter(const Face& face, const Points3& rim, const Vec3& c0, double r0);

// A free cylinder (axis through p along a, radius r) fitted to bore-wall samples, started at
// (p0, a0, r0), with residuals beyond `cutoff` robust scales (1.4826 MAD) dropped between
// rounds. rms over the kept points; ok false if it diverges.
struct Wall {
  Vec3 point = Vec3::Zero(), axis = Vec3::UnitZ();
  double radius = 0, rms = 0;
  std::size_t used = 0;
  Points3 inliers;  // the points of the final fit (`used` of them)
  bool ok = false;
};
Wall FitWall(const Points3& pts, const Vec3& p0, const Vec3& a0, double r0, double cutoff = 3.5);

// The ellipse of a planar section of an oblique cutter: a cylinder of radius r whose axis
// leans t from the face normal cuts the face in an ellipse of semi-axes r and r / cos t, the
// major one along the lean. Direct least-squares ellipse fit (Fitzgibbon, Pilu and Fisher
// 1999, in Halir and Flusser's numerically stable form, 1998) of 2-D points, on coordinates
// centred and scaled first, then refined geometrically as that cutter's section (distance
// from its axis less r). major >= minor > 0; `direction` is the unit major axis. ok false
// for fewer than 6 points or a conic that is not an ellipse.
struct Ellipse {
  Vec2 center = Vec2::Zero(), direction = Vec2::UnitX();
  double major = 0, minor = 0;
  bool ok = false;
};
Ellipse FitEllipse(const Points2& q);
// The residual FitEllipse refines on: the distance of x from the cutter's axis less its
// radius, in the cutter's cross section (along the major axis x shrinks by cos t =
// minor / major, seen along either lean).
double SectionResidual(const Ellipse& e, const Vec2& x);

// Whether the plane through `point` with unit normal `normal` holds, farther than `away` from
// the line through `point` along `normal`, a connected patch of more than `min_points` points
// of `grid` within `tol` of it whose normals N lie within 25.8 degrees of `normal`
// (|n.normal| >= 0.9): a surface that continues far beyond a hole's bottom. Patch points link
// within `link`, by cells of that edge (the candidates of one cell join together; pass a grid
// of cell `link`, else one is built); the patch must also extend in both directions of the plane:
// the standard deviation of its points along its narrower principal direction at least `min_extent`
// (a curved face crosses the plane in a narrow strip). A point without a normal (zero) or for which
// `skip` is true does not qualify. The search stops at the first patch that qualifies.
bool PlaneExtendsBeyond(const spatial::Grid& grid, const std::vector<Vec3>& N, const Vec3& point,
                        const Vec3& normal, double tol, double away, double link, double min_points,
                        double min_extent, const std::function<bool(const Vec3&)>& skip);

// The Gauss-Newton (Cramer-Rao) bound of a wall cylinder fit at unit residual variance, for
// the hole's centre where the axis pierces the face: parameters the axis's crossing of the
// plane through `center` normal to `axis` (2, along u and v), its tilt (2) and the radius.
// `across` is the 2x2 block of the crossing (in u, v), `tilt` the 2x2 block of the tilt
// (radians). A wall seen over part of its circle bounds the centre far worse across the arc's
// chord than the full circle's 2 sigma^2 / n. False when the normal matrix is singular.
struct WallBound {
  Eigen::Matrix2d across = Eigen::Matrix2d::Zero(), tilt = Eigen::Matrix2d::Zero();
  bool valid = false;
};
WallBound WallCenterBound(const Points3& wall, const Vec3& center, const Vec3& axis, const Vec3& u,
                          const Vec3& v);

// The wall's axis and the face's normal nf fused, when they agree: in the tangent plane of
// `axis` (unit u, v across it; a tilt x gives axis + x(0) u + x(1) v, normalised), the wall
// fit's tilt covariance Cw (radians^2) and the face normal's variance var_f on each axis.
// A wall seen over part of its circle fixes its tilt worse in one direction than the other
// (2.4 times in variance on a 120-degree arc of radius 3 and depth 4), and a test on the
// mean variance refused faces well within the weak direction's spread. The test takes Cw
// with each principal variance at least the mean of the two: the weak direction's own, and
// no less than the mean in the strong one. The fits' tilt errors ran larger than the bound
// in both directions: on 19 square holes' walls of three holes_anywhere scenes (curved
// and tilted 30 degrees at 0.2 mm, tilted 60 degrees at 0.3 mm with 0.05 mm noise) the face
// normal's mean Mahalanobis square was about 3.5 against the chi-square's 2, and three of the
// 60-degree walls lay 2.1-3.1 sigmas off along the strong direction. Agreeing: nf's tilt
// within the 99 % chi-square (2 dof) of that covariance plus var_f I. Then *fused is the
// inverse-covariance mean and *sd the per-axis standard deviation of its tilt (radians,
// sqrt(trace / 2) of its covariance). False (outputs untouched) when they disagree, nf is
// not on axis's side, or Cw is not finite.
bool FuseAxis(const Vec3& axis, const Vec3& u, const Vec3& v, const Eigen::Matrix2d& Cw,
              const Vec3& nf, double var_f, Vec3* fused, double* sd);

}  // namespace castbench::holes::internal
