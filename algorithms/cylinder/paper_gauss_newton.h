// paper_gauss_newton: the paper's cylinder fit as written (section 2.1, formulas 5-8; the
// method of its reference [28]).
//  (1) Initial axis: a unit normal per point (PCA over k neighbours, algorithms/normals, or
//      the given normals); "the unit normal vector of each point is regarded as a point, and
//      these points are fitted into a plane": the plane's normal is the initial axis
//      (a0, b0, c0). Fitting a plane to points means a plane through their centroid, so this
//      is the eigenvector of the smallest eigenvalue of the covariance of the mean-centred
//      normals. The points are rotated so that the axis is Z, and a circle is fitted to
//      their (x, y): the centre (x1, y1) and radius r; z1 is the mean z.
//  (2) Iteration: f = [(x-x1)^2+(y-y1)^2+(z-z1)^2 - (a(x-x1)+b(y-y1)+c(z-z1))^2 - r^2]/(2r)
//      (formula 5, second form), linearised in the seven parameters (formulas 6-8), the error
//      equations A X = Y with Y = -f0 solved by least squares, the parameters updated by X,
//      until X is small.
// Ambiguities and the choices made here:
//  - The text says both "A X = Y" and "the least square solution of A X = 0 ... the
//    eigenvector corresponding to the minimum eigenvalue of A^T A". The eigenvector of a
//    homogeneous system is not a parameter update (it has unit norm whatever the data), so the
//    update is the least-squares solution of A X = -f0 (Gauss-Newton).
//  - Seven parameters for a five-dimensional family: sliding (x1, y1, z1) along the axis
//    changes nothing, and (a, b, c) must stay a unit vector for f to be a distance (with a free
//    scale the least-squares step keeps shrinking the axis, and renormalising it afterwards
//    leaves a step that never becomes small: the iteration never meets its tolerance). So
//    the derivatives in (a, b, c) are projected onto the plane perpendicular to (a, b, c), A^T A
//    then has a two-dimensional null space, and the minimum-norm solution is taken
//    (pseudo-inverse); (a, b, c) is renormalised after every update and the point moved to the
//    axis point closest to the centroid.
//  - The circle fit of step (1) is not named; the algebraic (Kasa) fit is used.
//  - "Small enough" is options.tolerance on the update (mm scaled by 1 + r, and radians).
//  - Coordinates are centred on the centroid before solving (numerics only).
// Known weakness, kept on purpose: on short arcs the mean-centred normals spread least across
// the arc's mean normal rather than along the axis, so step (1) can pick a wrong axis (measured:
// 90 degrees off on a 30 degree arc of 100,000 points with 0.03 mm noise, where the normals'
// noise exceeds their spread across the arc); the iteration then converges to a wrong cylinder,
// diverges, or, from far off, sometimes recovers. No outlier handling either.
#pragma once

#include "algorithms/cylinder/fitter.h"

namespace castbench::cylinder {

class PaperGaussNewton : public Fitter {
 public:
  Result Fit(const Points3& P, const Normals3* N, const Options& options) const override;
};

}  // namespace castbench::cylinder
