// Accuracy runs of the cylinder family (suite `cylinder_arcs`): every registered method on
// generated cylinder patches, arcs 30-360 degrees, noise 0.01-0.1 mm, outliers 0-5 %, at
// random poses up to 1000 mm from the origin. One record per (method, configuration,
// instance) with the errors against the truth and their ratios to the Cramer-Rao bound.
//
// Metrics (all in mm and degrees):
//   angle_deg      angle between the fitted and the true axis (sign-free)
//   axis_dist_mm   distance from the fitted axis of the true axis point nearest the centroid
//                  of the surface points (where the data pins the axis down)
//   radius_err_mm  fitted minus true radius;  rms  the method's Summary::rms
//   crb_*          the Cramer-Rao standard deviations of the same three quantities
//   ratio_*        |error| / crb_*  (about 1 for an efficient unbiased estimator; its RMS over
//                  instances tends to 1)
//
// The Cramer-Rao bound: the observation model is x_i = s_i + e_i with s_i on the cylinder and
// e_i ~ N(0, sigma^2 I); to first order only the normal component of e_i moves the orthogonal
// distance rho_i = |(x_i - p) x a| - r, so the Fisher information of the five cylinder
// parameters theta = (point shift in the plane perpendicular to the axis (2), axis tilt about
// the inlier centroid (2), radius) is F = (1/sigma^2) sum_i J_i^T J_i with
// J_i = d rho_i / d theta at the true parameters and the true surface points of the inliers,
// J_i = [-n.e1, -n.e2, -t n.e1, -t n.e2, -1] (n the surface normal, t the axial coordinate
// from the centroid). The bounds are sqrt of diagonal sums of F^-1: tilt (2) for the angle,
// shift (2) for the axis distance, the last entry for the radius. Outliers are excluded (the
// bound of an estimator told which points are inliers).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "algorithms/cylinder/fitter.h"
#include "benchmarks/records.h"

namespace castbench::bench {

struct CylinderScan {
  Points3 points;    // with noise and outliers
  Normals3 normals;  // true normals (random for outliers)
  Points3 surface;   // the noise-free surface points of the inliers
  std::vector<char> inlier;
  cylinder::Cylinder truth;
};

struct CylinderScanSpec {
  cylinder::Cylinder truth;
  double arc_deg = 60, length = 100, phi0_deg = 0;
  int points = 5000;
  double sigma = 0.03, outlier_fraction = 0;
};

// Points uniform over the arc [phi0, phi0 + arc] and the length, isotropic Gaussian noise,
// outliers uniform in the patch's bounding box grown by 5 mm.
CylinderScan SampleCylinderScan(const CylinderScanSpec& spec, std::uint64_t seed);

struct CramerRao {
  double angle_deg = 0, axis_dist_mm = 0, radius_mm = 0;
};
CramerRao CylinderCramerRao(const cylinder::Cylinder& truth, const Points3& surface, double sigma);

struct CylinderErrors {
  double angle_deg = 0, axis_dist_mm = 0, radius_err_mm = 0;
};
CylinderErrors CompareCylinders(const cylinder::Cylinder& truth, const cylinder::Cylinder& fit,
                                const Points3& surface);

struct CylinderSuiteOptions {
  std::vector<double> arcs = {30, 60, 90, 180, 360};
  std::vector<double> sigmas = {0.01, 0.03, 0.1};
  std::vector<double> outliers = {0, 0.02, 0.05};
  std::vector<std::string> methods;  // empty: every registered method
  int instances = 2;
  int points = 5000;
  std::uint64_t seed = 1;
  Shard shard;  // cases: (arc, sigma, outliers, instance)
};

std::vector<Record> RunCylinderArcs(const CylinderSuiteOptions& options, std::ostream* progress);

}  // namespace castbench::bench
