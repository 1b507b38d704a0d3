// The boundary methods (one .cc each); see boundary.h.
#pragma once

#include "algorithms/boundary/boundary.h"

namespace castbench::boundary {

// Paper section 2.1, formulas 3-4, as written: for each point p, Q = the points within 2 alpha
// (3D distance), projected onto p's tangent plane; for each p1 in Q with S = |p1 - p| (in the
// plane) the two circles of radius alpha through p and p1 have centres
//   p2,3 = p + (p1 - p)/2 -/+ H * perp(p1 - p),  perp(x, y) = (-y, x),  H = sqrt(a^2/S^2 - 1/4).
// Our reading of the typos: formula 4's "S = (x - x1)^2 (y - y1)^2" is the distance between p
// and p1 (only then is |p2 - p| = alpha); formula 3's second centre, printed with x2, y2 in place
// of x1, y1, is the mirror of the first (the opposite sign of H). p is a boundary point if for
// some p1 every other point of Q is farther than alpha from p2, or every one from p3. Points of
// Q coinciding with p in the plane (S = 0) are skipped; a p with no other point in Q is not a
// boundary point (step 4: there is no p1). Early exit at the first blocking point.
class PaperRollingCircle final : public Detector {
 public:
  Result Detect(const Points3& points, const Normals3& normals,
                const Options& options) const override;
};

// Ours, exactly the rolling circle's answer. A neighbour q at distance d and angle phi from p
// in the tangent plane lies within alpha of the centre c(theta) = p + alpha (cos theta,
// sin theta) iff |theta - phi| <= w = acos(d / 2 alpha): it blocks a closed interval of centre
// directions. The circles through p are exactly these c(theta); p is a boundary point iff the
// blocked intervals leave a gap (the gap's ends are the paper's centres p2/p3 of some p1, so
// the two tests agree except on exact ties). Prefilter, exact: if each of the 8 octants of
// directions holds a neighbour with d < sqrt(2) alpha (w > 45 degrees) the circle is covered;
// only the other points (near borders, a few percent) get the O(k log k) sweep over all of Q.
class SweepRollingCircle final : public Detector {
 public:
  Result Detect(const Points3& points, const Normals3& normals,
                const Options& options) const override;
};

// Ours, the border band: p is marked if an empty disc of radius alpha touches it (exactly the
// rolling circle's test) or passes at clearance e from it (centre at distance alpha + e, e =
// band, else band_spacings x the estimated spacing). The rolling circle marks only the samples
// an alpha-disc can touch: on a rim that crosses the sampling grid obliquely (every hole) that
// is about one in three of the outermost row, because a sample set back from its neighbours by
// more than the disc's sagitta (about 0.01 mm at 0.15 mm spacing) cannot be reached; with
// clearance e the disc reaches samples set back by up to e. Same sweep (a neighbour at distance
// d blocks the centre directions within acos((rho^2 + d^2 - alpha^2) / (2 rho d)) of it).
class SweepRollingBand final : public Detector {
 public:
  Result Detect(const Points3& points, const Normals3& normals,
                const Options& options) const override;
};

// pcl::BoundaryEstimation: the largest angular gap between the tangent-plane projections of
// the k nearest neighbours exceeds the threshold (pi/2). Our normals are passed in.
class PclAngle final : public Detector {
 public:
  Result Detect(const Points3& points, const Normals3& normals,
                const Options& options) const override;
};

// CGAL Alpha_shape_2 in GENERAL mode with alpha = (rolling radius)^2 (CGAL's parameter is the
// squared radius). The cloud is cut into cubic tiles (10 mm); within a tile the points are
// grouped by normal (within 30 degrees of the group's first point), each group with a margin
// of 2 alpha projected onto its first point's tangent plane; a point is a boundary point if
// its vertex is REGULAR, or SINGULAR with a non-exterior incident edge (an alpha-exposed edge:
// the same empty-circle test as the paper's, on the group's plane rather than per point).
class CgalAlphaShape final : public Detector {
 public:
  Result Detect(const Points3& points, const Normals3& normals,
                const Options& options) const override;
};

}  // namespace castbench::boundary
