// Shared machinery of the algebraic circle fits (kasa, pratt, taubin, hyper): the circle
// A z + B x + C y + D = 0 (z = x² + y²) minimising the algebraic distance sum |Z a|² under a
// method-specific normalisation aᵀ N a = 1 (Chernov, "Circular and Linear Regression:
// Fitting Circles and Lines by Least Squares", CRC 2010, ch. 5-7). Solved by the SVD of Z,
// never by forming ZᵀZ, in the frame of circle::Normalized.
#pragma once

#include "algorithms/circle/fitter.h"

namespace castbench::circle {

// The generalized eigenvector of (ZᵀZ, N) with the smallest positive eigenvalue, for an
// invertible constraint matrix N with exactly one negative eigenvalue (Pratt, hyper). On a
// singular Z (points exactly on a circle) the null vector of Z.
Eigen::Vector4d AlgebraicFitSvd(const Points2& normalized, const Eigen::Matrix4d& n_matrix);

// Means of x, y and z = x² + y² over the (normalised) points.
Eigen::Vector3d MeanXYZ(const Points2& normalized);

}  // namespace castbench::circle
