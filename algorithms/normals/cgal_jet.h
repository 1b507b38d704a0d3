// cgal_jet: CGAL::jet_estimate_normals (CGAL Point Set Processing; Cazals & Pouget,
// "Estimating differential quantities using polynomial fitting of osculating jets", SGP 2003):
// a bivariate polynomial of degree options.jet_degree fitted over the k nearest neighbours in
// a local frame from PCA; the normal is that of the jet at the point. Parallel (TBB) when CGAL
// is built with it. CGAL's normals are unoriented: the family's orientation is applied.
#pragma once

#include "algorithms/normals/normals.h"

namespace castbench::normals {

class CgalJet final : public Estimator {
 protected:
  Termination Compute(const Points3& points, const Options& options, Result* r) const override;
};

}  // namespace castbench::normals
