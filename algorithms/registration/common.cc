// The family's shared machinery (internal.h): voxel subsample, matching, splice score,
// degeneracy test and the pairwise driver.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>

#include "algorithms/registration/internal.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::registration {

namespace {

// An eigenvalue of the 6 x 6 point-to-plane information below this fraction of the largest
// marks a pose direction the matches leave free. A plane's in-plane directions come out at
// ~1e-5 (the normals' noise), the specimen's (walls of the holes and the plate) at ~1e-3.
constexpr double kUnconstrainedRatio = 1e-4;
// Matches whose normals differ by more than 20 degrees are dropped (45 let the rims' and
// walls' blurred normals pull the casting's weak directions by 0.36 mm; 20: 0.11 mm).
const double kMinNormalCos = std::cos(20.0 * 3.14159265358979323846 / 180.0);

}  // namespace

std::vector<int> VoxelSample(const Points3& points, double voxel,
                             const std::vector<std::uint8_t>* mask) {
  struct Item {
    std::int64_t x, y, z;
    double d2;
    int index;
  };
  std::vector<Item> items;
  items.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (mask && !(*mask)[k]) continue;
    const Vec3& p = points[k];
    if (!p.allFinite()) continue;
    const Vec3 f = (p / voxel).array().floor();
    const Vec3 centre = (f.array() + 0.5) * voxel;
    items.push_back({static_cast<std::int64_t>(f.x()), static_cast<std::int64_t>(f.y()),
                     static_cast<std::int64_t>(f.z()), (p - centre).squaredNorm(),
                     static_cast<int>(k)});
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return std::tie(a.x, a.y, a.z, a.d2, a.index) < std::tie(b.x, b.y, b.z, b.d2, b.index);
  });
  std::vector<int> out;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k > 0 && items[k].x == items[k - 1].x && items[k].y == items[k - 1].y &&
        items[k].z == items[k - 1].z)
      continue;
    out.push_back(items[k].index);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Match> FindMatches(const Prepared& in, int i, int j, const Isometry3& T_j_i,
                               double distance) {
  const PreparedView& vi = in.views[i];
  const PreparedView& vj = in.views[j];
  const spatial::Grid& grid = *in.grids[j];
  const Eigen::Matrix3d R = T_j_i.linear();
  const std::size_t m = vi.sample.size();
  std::vector<int> best(m, -1);
  spatial::ParallelFor(
      m, in.threads,
      [&](std::size_t lo, std::size_t hi) {
        for (std::size_t s = lo; s < hi; ++s) {
          const int src = vi.sample[s];
          const Vec3 q = T_j_i * vi.points[src];
          int bi = -1;
          double bd2 = std::numeric_limits<double>::infinity();
          for (double r = std::min(grid.cell(), distance);; r = std::min(2 * r, distance)) {
            bi = -1;
            bd2 = std::numeric_limits<double>::infinity();
            grid.ForEachInBox(q, r, [&](int k) {
              const double d2 = (vj.points[k] - q).squaredNorm();
              if (d2 < bd2) {
                bd2 = d2;
                bi = k;
              }
              return true;
            });
            if (bd2 <= r * r || r >= distance) break;
          }
          if (bi < 0 || bd2 > distance * distance || vj.border[bi]) continue;
          const Vec3& nj = vj.normals[bi];
          if (nj.squaredNorm() == 0) continue;
          if ((R * vi.normals[src]).dot(nj) < kMinNormalCos) continue;
          best[s] = bi;
        }
      },
      512);
  std::vector<Match> out;
  for (std::size_t s = 0; s < m; ++s)
    if (best[s] >= 0) out.push_back({vi.sample[s], best[s]});
  return out;
}

std::vector<double> PlaneResiduals(const Prepared& in, int i, int j, const Isometry3& T_j_i,
                                   const std::vector<Match>& matches) {
  std::vector<double> r(matches.size());
  const PreparedView& vi = in.views[i];
  const PreparedView& vj = in.views[j];
  for (std::size_t k = 0; k < matches.size(); ++k)
    r[k] = vj.normals[matches[k].tgt].dot(T_j_i * vi.points[matches[k].src] -
                                          vj.points[matches[k].tgt]);
  return r;
}

double RobustSigma(std::vector<double> r) {
  if (r.empty()) return 0;
  for (auto& v : r) v = std::fabs(v);
  const auto mid = r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2);
  std::nth_element(r.begin(), mid, r.end());
  return 1.4826 * *mid;
}

std::string ScoreSplice(const Prepared& in, Result* r) {
  const int n = static_cast<int>(in.views.size());
  double total = 0;
  std::size_t count = 0;
  std::string message;
  for (int i = 0; i < n; ++i) {
    const PreparedView& vi = in.views[i];
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    double ss = 0;
    std::size_t c = 0;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const Isometry3 T_j_i = r->T_base_camera[j].inverse() * r->T_base_camera[i];
      const std::vector<Match> m = FindMatches(in, i, j, T_j_i, in.final_correspondence_mm);
      const std::vector<double> res = PlaneResiduals(in, i, j, T_j_i, m);
      const Eigen::Matrix3d R_i_j = T_j_i.linear().transpose();
      for (std::size_t k = 0; k < m.size(); ++k) {
        ss += res[k] * res[k];
        const Vec3 nrm = R_i_j * in.views[j].normals[m[k].tgt];
        const Vec3 arm = (vi.points[m[k].src] - vi.sample_centroid) / vi.sample_radius;
        Eigen::Matrix<double, 6, 1> J;
        J << arm.cross(nrm), nrm;
        H += J * J.transpose();
      }
      c += m.size();
    }
    ViewSummary& vs = r->summary.views[i];
    vs.correspondences = c;
    vs.rms = c > 0 ? std::sqrt(ss / static_cast<double>(c)) : -1;
    total += ss;
    count += c;
    int free = 6;
    if (c > 0) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(H, Eigen::EigenvaluesOnly);
      const auto ev = es.eigenvalues();
      free = 0;
      for (int k = 0; k < 6; ++k) free += !(ev(k) > kUnconstrainedRatio * ev(5));
    }
    vs.unconstrained = free;
    if (free > 0)
      message += (message.empty() ? "" : "; ") + std::string("view ") + std::to_string(i) + ": " +
                 std::to_string(free) + " of 6 pose directions unconstrained by the " +
                 std::to_string(c) + " matches (" +
                 (c == 0 ? "no overlap" : "the surface slides, e.g. a plane") + ")";
  }
  r->summary.rms = count > 0 ? std::sqrt(total / static_cast<double>(count)) : -1;
  return message;
}

void MarkBorder(const spatial::Grid& grid, int threads, PreparedView* pv) {
  const Points3& P = pv->points;
  const double R = 2.5 * pv->spacing, R2 = R * R;
  pv->border.assign(P.size(), 1);
  spatial::ParallelFor(P.size(), threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t k = lo; k < hi; ++k) {
      const Vec3& n = pv->normals[k];
      if (n.squaredNorm() == 0) continue;
      const Vec3& p = P[k];
      Vec3 sum = Vec3::Zero();
      int count = 0;
      grid.ForEachInBox(p, R, [&](int q) {
        const Vec3 d = P[q] - p;
        if (d.squaredNorm() <= R2) {
          sum += d;
          ++count;
        }
        return true;
      });
      if (count < 6) continue;
      Vec3 c = sum / count;
      c -= c.dot(n) * n;
      // A full disc: the centroid at the point (~R / sqrt(count) off by the sampling); a half
      // disc: 4 R / (3 pi) = 0.42 R off.
      pv->border[k] = c.norm() > 0.2 * R ? 1 : 0;
    }
  });
}

std::vector<int> TargetIndices(const PreparedView& v, double voxel) {
  std::vector<std::uint8_t> has(v.points.size());
  for (std::size_t k = 0; k < v.points.size(); ++k) has[k] = !v.border[k];
  if (voxel > 0) return VoxelSample(v.points, voxel, &has);
  std::vector<int> out;
  for (std::size_t k = 0; k < v.points.size(); ++k)
    if (has[k]) out.push_back(static_cast<int>(k));
  return out;
}

Termination RegisterToReference(const Prepared& in, const Options& options, AlignFn align,
                                Result* r) {
  const int n = static_cast<int>(in.views.size());
  const int ref = options.reference;
  std::vector<Termination> ts(n, Termination::kConverged);
  std::vector<PairOutput> outs(n);
  std::vector<Isometry3> rel(n, Isometry3::Identity());
  spatial::ParallelFor(
      static_cast<std::size_t>(n), in.threads,
      [&](std::size_t lo, std::size_t hi) {
        for (std::size_t v = lo; v < hi; ++v) {
          const int i = static_cast<int>(v);
          if (i == ref) continue;
          PairInput p;
          p.in = &in;
          p.view = i;
          p.reference = ref;
          p.T_ref_view = in.views[ref].prior.inverse() * in.views[i].prior;
          rel[i] = p.T_ref_view;
          const PreparedView& vi = in.views[i];
          const std::vector<Match> overlap =
              FindMatches(in, i, ref, p.T_ref_view, in.max_correspondence_mm);
          p.source.reserve(overlap.size());
          p.source_normals.reserve(overlap.size());
          for (const Match& m : overlap) {
            p.source.push_back(p.T_ref_view * vi.points[m.src]);
            p.source_normals.push_back(p.T_ref_view.linear() * vi.normals[m.src]);
          }
          p.start_distance = in.max_correspondence_mm;
          p.final_distance = in.final_correspondence_mm;
          p.max_iterations = options.max_iterations;
          p.tolerance = options.tolerance;
          try {
            ts[i] = align(p, &outs[i]);
          } catch (const std::exception& e) {
            ts[i] = Termination::kFailed;
            outs[i].message = std::string("internal failure: ") + e.what();
          }
        }
      },
      1);
  Termination worst = Termination::kConverged;
  for (int i = 0; i < n; ++i) {
    if (i == ref) continue;
    if (!IsUsable(ts[i])) {
      r->summary.message = "view " + std::to_string(i) + ": " + outs[i].message;
      return ts[i];
    }
    if (ts[i] != Termination::kConverged) worst = ts[i];
    r->T_base_camera[i] = in.views[ref].prior * outs[i].correction * rel[i];
    r->summary.views[i].iterations = outs[i].iterations;
    r->summary.iterations = std::max(r->summary.iterations, outs[i].iterations);
    if (!outs[i].message.empty())
      r->summary.message += (r->summary.message.empty() ? "" : "; ") + std::string("view ") +
                            std::to_string(i) + ": " + outs[i].message;
  }
  return worst;
}

}  // namespace castbench::registration
