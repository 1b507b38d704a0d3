// cgal_vcm: CGAL::vcm_estimate_normals (CGAL Point Set Processing; Merigot, Ovsjanikov &
// Guibas, "Voronoi-based curvature and feature estimation from point clouds", IEEE TVCG 2011):
// the covariance of each point's Voronoi cell (3D Delaunay triangulation of the whole cloud)
// clipped by a ball of radius R (offset radius), convolved over the points within r; the
// normal is the eigenvector of the largest eigenvalue (a surface sample's Voronoi cell is long
// across the surface). R = vcm_offset_spacings and r = vcm_convolve_spacings point spacings.
// CGAL clips with a polyhedron of 20 planes standing in for the ball, fixed to the axes: the
// normal is then not exact on a plane (tenths of a degree) and not invariant under rotation.
// Clouds over vcm_max_points are refused (the triangulation's memory and time). CGAL's normals
// are unoriented: the family's orientation is applied.
#pragma once

#include "algorithms/normals/normals.h"

namespace castbench::normals {

class CgalVcm final : public Estimator {
 protected:
  Termination Compute(const Points3& points, const Options& options, Result* r) const override;
};

}  // namespace castbench::normals
