// nlopt_minimum_zone: the minimum-zone (Chebyshev) cylinder, the form-tolerance definition
// of cylindricity (ISO 12781, ASME Y14.5): the axis for which the thinnest coaxial band
// [r - t, r + t] holds every point; radius r is the band's middle. Solved as the smooth
// epigraph problem  min t  s.t.  |rho_i(axis) - r| <= t  with NLopt's SLSQP (Kraft 1988),
// over (x0, y0, a, b, r, t) in the frame of the least-squares fit (axis (x0, y0, 0) +
// s (a, b, 1)), started from the least-squares fit (least_squares). Only an active set of
// points enters the constraints (an exchange method): the 32 most extreme on each side at
// the start; after each solve, the most violating points of the whole cloud are added, until
// none violates (at most 40 rounds). Not robust by definition: one outlier sets the zone.
// Summary::rms is over all points; the message carries the zone width 2t.
#pragma once

#include "algorithms/cylinder/fitter.h"

namespace castbench::cylinder {

class NloptMinimumZone : public Fitter {
 public:
  Result Fit(const Points3& P, const Normals3* N, const Options& options) const override;
};

// The zone width (max - min of |(x - p) x a| over P) of an axis.
double ZoneWidth(const Cylinder& c, const Points3& P);

}  // namespace castbench::cylinder
