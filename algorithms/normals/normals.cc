#include "algorithms/normals/normals.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "algorithms/core/timer.h"
#include "algorithms/normals/internal.h"

namespace castbench::normals {

bool Options::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (k < 3) return fail("k must be >= 3");
  if (viewpoint && !viewpoint->allFinite()) return fail("viewpoint must be finite");
  if (!(cell >= 0) || !std::isfinite(cell)) return fail("cell must be >= 0 (mm)");
  if (jet_degree < 1 || jet_degree > 4) return fail("jet_degree must be in [1, 4]");
  if (!(vcm_offset_spacings > 0) || !std::isfinite(vcm_offset_spacings))
    return fail("vcm_offset_spacings must be > 0");
  if (!(vcm_convolve_spacings >= 0) || !std::isfinite(vcm_convolve_spacings))
    return fail("vcm_convolve_spacings must be >= 0");
  if (!(crease_sigmas >= 0) || !std::isfinite(crease_sigmas))
    return fail("crease_sigmas must be >= 0");
  if (!(crease_band >= 0) || !std::isfinite(crease_band)) return fail("crease_band must be >= 0");
  if (!(crease_cell_spacings > 0) || !std::isfinite(crease_cell_spacings))
    return fail("crease_cell_spacings must be > 0");
  return true;
}

Result Estimator::Estimate(const Points3& points, const Options& options) const {
  const Stopwatch watch;
  Result r;
  const std::size_t n = points.size();
  r.normals.assign(n, Vec3::Zero());
  r.valid.assign(n, 0);
  auto finish = [&]() {
    r.summary.valid = 0;
    for (auto v : r.valid) r.summary.valid += v != 0;
    r.summary.invalid = n - r.summary.valid;
    r.summary.seconds = watch.Seconds();
  };
  std::string why;
  if (!options.IsValid(&why)) {
    r.summary.termination = Termination::kInvalidInput;
    r.summary.message = why;
    finish();
    return r;
  }
  // The finite points. When every point is (a scan of millions usually is), the method
  // works on the cloud itself and writes into r: no copy of the points, its normals or its
  // flags.
  std::size_t n_finite = 0;
  for (const auto& p : points) n_finite += p.allFinite() ? 1 : 0;
  r.summary.non_finite = n - n_finite;
  const bool all = n_finite == n;
  std::vector<std::size_t> index;
  Points3 finite;
  if (!all) {
    index.reserve(n_finite);
    finite.reserve(n_finite);
    for (std::size_t i = 0; i < n; ++i)
      if (points[i].allFinite()) {
        index.push_back(i);
        finite.push_back(points[i]);
      }
  }
  const Points3& F = all ? points : finite;
  if (F.size() < 3) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = n == 0 ? "empty cloud"
                               : "fewer than 3 finite points (" + std::to_string(F.size()) +
                                     " of " + std::to_string(n) + ")";
    finish();
    return r;
  }
  {
    // The whole cloud collinear (or one point): no method has a tangent plane anywhere. (Per
    // neighbourhood, each method applies its own test; CGAL's and PCL's return some
    // perpendicular for a collinear neighbourhood, which this catches for the whole cloud.)
    const Vec3 c = internal::Centroid(F);
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (const auto& p : F) S += (p - c) * (p - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S, Eigen::EigenvaluesOnly);
    const Vec3 ev = es.eigenvalues();
    if (!(ev(2) > 0) || !(ev(1) > 1e-10 * ev(2))) {
      r.summary.termination = Termination::kDegenerate;
      r.summary.message = ev(2) > 0 ? "collinear points: no tangent plane" : "all points coincide";
      finish();
      return r;
    }
  }
  Result sub_storage;
  Result& sub = all ? r : sub_storage;
  if (!all) {
    sub.normals.assign(F.size(), Vec3::Zero());
    sub.valid.assign(F.size(), 0);
  }
  Termination t = Termination::kFailed;
  try {
    t = Compute(F, options, &sub);
  } catch (const std::exception& e) {
    sub.summary.message = std::string("internal failure: ") + e.what();
    t = Termination::kFailed;
  }
  r.summary.spacing = sub.summary.spacing;
  if (!IsUsable(t)) {
    if (all) {  // nothing of a failed method's partial output stands
      r.normals.assign(n, Vec3::Zero());
      r.valid.assign(n, 0);
      r.curvature.clear();
    }
    r.summary.termination = t;
    r.summary.message = sub.summary.message;
    finish();
    return r;
  }
  // Whatever the method returned: unit and finite, else invalid.
  for (std::size_t i = 0; i < F.size(); ++i) {
    Vec3& v = sub.normals[i];
    const double len = v.norm();
    if (sub.valid[i] && v.allFinite() && len > 0 && std::isfinite(len)) {
      if (std::fabs(len - 1) > 1e-12) v /= len;  // keep a method's unit vectors bit for bit
    } else {
      v.setZero();
      sub.valid[i] = 0;
    }
  }
  if (!OrientsItself())
    Orient(F, sub.valid, options.viewpoint, options.cell, options.threads, &sub.normals);
  const bool curv = sub.curvature.size() == F.size();
  if (all) {
    if (curv)
      for (std::size_t i = 0; i < n; ++i)
        if (!(r.valid[i] && std::isfinite(r.curvature[i]))) r.curvature[i] = 0;
    if (!curv) r.curvature.clear();
  } else {
    if (curv) r.curvature.assign(n, 0.0);
    for (std::size_t s = 0; s < F.size(); ++s) {
      const std::size_t i = index[s];
      r.normals[i] = sub.normals[s];
      r.valid[i] = sub.valid[s];
      if (curv)
        r.curvature[i] = sub.valid[s] && std::isfinite(sub.curvature[s]) ? sub.curvature[s] : 0;
    }
  }
  finish();
  r.summary.message = sub.summary.message;
  if (r.summary.valid == 0) {
    r.summary.termination = Termination::kDegenerate;
    if (r.summary.message.empty())
      r.summary.message = "no point has a normal (collinear or too sparse neighbourhoods)";
  } else {
    r.summary.termination = Termination::kFeasible;
  }
  if (r.summary.non_finite > 0 && r.summary.message.empty())
    r.summary.message = std::to_string(r.summary.non_finite) + " non-finite points skipped";
  return r;
}

void Orient(const Points3& points, const std::vector<std::uint8_t>& valid,
            const std::optional<Vec3>& viewpoint, double cell, int threads, Normals3* normals) {
  Normals3& N = *normals;
  if (viewpoint) {
    for (std::size_t i = 0; i < points.size(); ++i)
      if (valid[i] && N[i].dot(*viewpoint - points[i]) < 0) N[i] = -N[i];
    return;
  }
  std::optional<internal::CellPca> c = internal::ComputeCellPca(points, cell, threads);
  if (!c) return;
  internal::OrientCells(internal::Centroid(points), &*c);
  const auto& runs = c->grid().runs();
  const auto& order = c->grid().order();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    // The reference: the cell's own normal, else the fullest oriented cell of its block.
    int ref = c->ok[k] ? static_cast<int>(k) : -1;
    if (ref < 0) {
      double best = 0;
      c->grid().ForEachRunInBlock(k, [&](const spatial::Grid::Run& run) {
        const int u = static_cast<int>(&run - runs.data());
        if (c->ok[u] && c->count[u] > best) {
          best = c->count[u];
          ref = u;
        }
      });
    }
    if (ref < 0) continue;
    const Vec3& n_ref = c->normal[ref];
    for (std::uint32_t t = runs[k].begin; t < runs[k].end; ++t) {
      const int i = order[t];
      if (valid[i] && N[i].dot(n_ref) < 0) N[i] = -N[i];
    }
  }
}

namespace {

// pca_knn's orientation of g's normals: toward the viewpoint, else over the k-neighbour graph.
Estimate Oriented(const Points3& P, internal::KnnPca g, const Options& options) {
  Estimate out;
  out.normals = std::move(g.normal);
  out.curvature = g.curvature;
  if (options.viewpoint) {
    for (std::size_t i = 0; i < P.size(); ++i)
      if (out.normals[i].dot(*options.viewpoint - P[i]) < 0) out.normals[i] = -out.normals[i];
    return out;
  }
  internal::OrientOverKnn(P, g, internal::Centroid(P), &out.normals);
  return out;
}

Estimate TooFew(std::size_t n) {
  Estimate out;
  out.normals.assign(n, Vec3::Zero());
  out.curvature.assign(n, 0.0);
  return out;
}

}  // namespace

Estimate EstimateNormals(const Points3& P, const Options& options) {
  if (options.k < 3) throw std::invalid_argument("normals: k must be >= 3");
  if (P.size() < 3) return TooFew(P.size());
  return Oriented(P, internal::ComputeKnnPca(P, options.k, options.threads), options);
}

Estimate EstimateNormalsFromNeighbours(const Points3& P, const std::vector<int>& nbr, int stride,
                                       const Options& options) {
  if (options.k < 3) throw std::invalid_argument("normals: k must be >= 3");
  if (stride < options.k - 1 || nbr.size() != P.size() * static_cast<std::size_t>(stride))
    throw std::invalid_argument("normals: the neighbour lists must hold k - 1 per point");
  if (P.size() < 3) return TooFew(P.size());
  return Oriented(P, internal::KnnPcaFromNeighbours(P, nbr, stride, options.k, options.threads),
                  options);
}

Normals3 CellNormals(const Points3& points, double cell, int threads,
                     std::optional<Vec3> viewpoint) {
  Normals3 normals(points.size(), Vec3::Zero());
  const std::optional<internal::CellPca> c = internal::ComputeCellPca(points, cell, threads);
  if (!c) return normals;
  const auto& runs = c->grid().runs();
  const auto& order = c->grid().order();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (!c->ok[k]) continue;
    for (std::uint32_t t = runs[k].begin; t < runs[k].end; ++t) {
      const int i = order[t];
      Vec3 ni = c->normal[k];
      if (viewpoint) {
        if (ni.dot(*viewpoint - points[i]) < 0) ni = -ni;
      } else {
        int a = 0;
        for (int j = 1; j < 3; ++j)
          if (std::abs(ni(j)) > std::abs(ni(a))) a = j;
        if (ni(a) < 0) ni = -ni;
      }
      normals[i] = ni;
    }
  }
  return normals;
}

double AngleDeg(const Vec3& a, const Vec3& b, bool signless) {
  const double s = a.cross(b).norm(), c = a.dot(b);
  return std::atan2(s, signless ? std::fabs(c) : c) * 180.0 / 3.14159265358979323846;
}

}  // namespace castbench::normals
