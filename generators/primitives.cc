#include "generators/primitives.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace castbench::generators {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Signed distance of a point to a 2D or 3D axis-aligned box given q = |p| - half, > 0 inside.
template <typename V>
double InsideDistance(const V& q) {
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return -(outside + inside);
}
}  // namespace

Eigen::Matrix3d FrameFromZ(const Vec3& z_in) {
  const Vec3 z = z_in.normalized();
  const Vec3 helper = std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 x = (helper - helper.dot(z) * z).normalized();
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = z.cross(x);
  m.col(2) = z;
  return m;
}

Primitive Primitive::Box(const Vec3& center, const Eigen::Matrix3d& axes, const Vec3& half) {
  Primitive p;
  p.kind_ = Kind::kBox;
  p.center_ = center;
  p.axes_ = axes;
  p.half_ = half;
  p.bound_ = half.norm();
  return p;
}

Primitive Primitive::Cylinder(const Vec3& base, const Vec3& axis, double radius, double length) {
  Primitive p;
  p.kind_ = Kind::kCylinder;
  p.axes_ = FrameFromZ(axis);
  p.half_ = Vec3(radius, radius, length / 2);
  p.center_ = base + (length / 2) * p.axes_.col(2);
  p.bound_ = std::hypot(radius, length / 2);
  return p;
}

Primitive Primitive::Cone(const Vec3& apex, const Vec3& axis, double half_angle, double height) {
  Primitive p;
  p.kind_ = Kind::kCone;
  p.axes_ = FrameFromZ(axis);
  const double r = height * std::tan(half_angle);
  p.half_ = Vec3(r, r, height / 2);
  p.center_ = apex + (height / 2) * p.axes_.col(2);
  p.bound_ = std::hypot(r, height / 2);
  return p;
}

namespace {

// The cone's interval: the slab 0 <= z <= h (z from the apex) meets the solid single cone
// x^2 + y^2 <= k z^2, k = tan^2(half angle); the solid is convex, so the result is one interval.
bool ConeInterval(const Vec3& lo, const Vec3& ld, double r, double h, RayInterval* out) {
  double t0 = -kInf, t1 = kInf;
  int f0 = 0, f1 = 0;
  if (std::abs(ld.z()) < 1e-300) {
    if (lo.z() < 0 || lo.z() > h) return false;
  } else {
    double a = -lo.z() / ld.z(), b = (h - lo.z()) / ld.z();
    int fa = 0, fb = 1;  // z = 0 is the apex (side), z = h the cap
    if (a > b) {
      std::swap(a, b);
      std::swap(fa, fb);
    }
    t0 = a, f0 = fa, t1 = b, f1 = fb;
  }
  const double k = (r / h) * (r / h);
  const double A = ld.x() * ld.x() + ld.y() * ld.y() - k * ld.z() * ld.z();
  const double B = lo.x() * ld.x() + lo.y() * ld.y() - k * lo.z() * ld.z();
  const double C = lo.x() * lo.x() + lo.y() * lo.y() - k * lo.z() * lo.z();
  auto clip = [&](double lo_t, double hi_t) {  // intersect [t0, t1] with [lo_t, hi_t]
    if (lo_t > t0) t0 = lo_t, f0 = 0;
    if (hi_t < t1) t1 = hi_t, f1 = 0;
  };
  if (std::abs(A) < 1e-14) {
    // Parallel to a generator: f(t) = 2 B t + C <= 0 on a half line.
    if (std::abs(B) < 1e-300) {
      if (C > 0) return false;
    } else if (B > 0) {
      clip(-kInf, -C / (2 * B));
    } else {
      clip(-C / (2 * B), kInf);
    }
  } else {
    const double disc = B * B - A * C;
    if (A > 0) {
      if (disc < 0) return false;
      const double s = std::sqrt(disc);
      clip((-B - s) / A, (-B + s) / A);
    } else if (disc > 0) {
      // f <= 0 outside the roots: two half lines, one on each nappe; keep this nappe's
      // (the one that overlaps the slab more).
      const double s = std::sqrt(disc);
      const double r1 = (-B + s) / A, r2 = (-B - s) / A;  // r1 < r2 for A < 0
      const double len1 = std::min(t1, r1) - t0, len2 = t1 - std::max(t0, r2);
      if (len1 >= len2) {
        clip(-kInf, r1);
      } else {
        clip(r2, kInf);
      }
    }
  }
  if (t0 > t1) return false;
  out->t_in = t0;
  out->t_out = t1;
  out->face_in = f0;
  out->face_out = f1;
  return true;
}

// Distance from q to the segment a-b in the plane.
double SegmentDistance(const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (q - a - t * ab).norm();
}

}  // namespace

bool Primitive::Intersect(const Vec3& o, const Vec3& d, RayInterval* out) const {
  // Early rejection: the line misses the bounding sphere.
  const Vec3 oc = center_ - o;
  const double tc = oc.dot(d);
  const double miss2 = oc.squaredNorm() - tc * tc;
  if (miss2 > bound_ * bound_) return false;
  const Vec3 lo = axes_.transpose() * (o - center_);
  const Vec3 ld = axes_.transpose() * d;
  if (kind_ == Kind::kCone) {
    return ConeInterval(lo + Vec3(0, 0, half_.z()), ld, half_.x(), 2 * half_.z(), out);
  }
  double t0 = -kInf, t1 = kInf;
  int f0 = -1, f1 = -1;
  // Slabs: all three axes for a box, the axis only for a cylinder.
  const int first = kind_ == Kind::kBox ? 0 : 2;
  for (int i = first; i < 3; ++i) {
    if (std::abs(ld[i]) < 1e-300) {
      if (std::abs(lo[i]) > half_[i]) return false;
      continue;
    }
    double a = (-half_[i] - lo[i]) / ld[i], b = (half_[i] - lo[i]) / ld[i];
    int fa = 2 * i, fb = 2 * i + 1;  // box face ids; remapped for cylinders below
    if (a > b) {
      std::swap(a, b);
      std::swap(fa, fb);
    }
    if (kind_ == Kind::kCylinder) {
      fa = fa == 4 ? 1 : 2;
      fb = fb == 4 ? 1 : 2;
    }
    if (a > t0) t0 = a, f0 = fa;
    if (b < t1) t1 = b, f1 = fb;
    if (t0 > t1) return false;
  }
  if (kind_ == Kind::kCylinder) {
    const double r = half_.x();
    const double A = ld.x() * ld.x() + ld.y() * ld.y();
    const double B = lo.x() * ld.x() + lo.y() * ld.y();
    const double C = lo.x() * lo.x() + lo.y() * lo.y() - r * r;
    if (A < 1e-300) {
      if (C > 0) return false;
    } else {
      const double disc = B * B - A * C;
      if (disc < 0) return false;
      const double s = std::sqrt(disc);
      const double a = (-B - s) / A, b = (-B + s) / A;
      if (a > t0) t0 = a, f0 = 0;
      if (b < t1) t1 = b, f1 = 0;
      if (t0 > t1) return false;
    }
  }
  out->t_in = t0;
  out->t_out = t1;
  out->face_in = f0;
  out->face_out = f1;
  return true;
}

double Primitive::SignedDistance(const Vec3& p) const {
  const Vec3 l = axes_.transpose() * (p - center_);
  if (kind_ == Kind::kBox) return InsideDistance(Vec3(l.cwiseAbs() - half_));
  if (kind_ == Kind::kCone) {
    // The half cross-section is the triangle apex (0, 0), rim (r, h), cap centre (0, h); its
    // boundary in the solid of revolution is the side and the cap segments.
    const double r = half_.x(), h = 2 * half_.z();
    const Eigen::Vector2d q(std::hypot(l.x(), l.y()), l.z() + half_.z());
    const double dist =
        std::min(SegmentDistance(q, {0, 0}, {r, h}), SegmentDistance(q, {0, h}, {r, h}));
    const bool inside = q.y() >= 0 && q.y() <= h && q.x() * h <= q.y() * r;
    return inside ? dist : -dist;
  }
  const Eigen::Vector2d q(std::hypot(l.x(), l.y()) - half_.x(), std::abs(l.z()) - half_.z());
  return InsideDistance(q);
}

Vec3 Primitive::Normal(int face, const Vec3& p) const {
  if (kind_ == Kind::kBox) {
    const double s = (face % 2 == 0) ? -1.0 : 1.0;
    return s * axes_.col(face / 2);
  }
  if (kind_ == Kind::kCone) {
    if (face == 1) return axes_.col(2);
    const Vec3 v = p - center_;
    Vec3 radial = v - v.dot(axes_.col(2)) * axes_.col(2);
    radial = radial.norm() > 0 ? Vec3(radial.normalized()) : Vec3(axes_.col(0));
    const double a = half_angle();
    return std::cos(a) * radial - std::sin(a) * axes_.col(2);
  }
  if (face == 1) return -axes_.col(2);
  if (face == 2) return axes_.col(2);
  const Vec3 v = p - center_;
  const Vec3 radial = v - v.dot(axes_.col(2)) * axes_.col(2);
  return radial.normalized();
}

double Primitive::DistanceToFaceBorder(int face, const Vec3& p) const {
  const Vec3 l = axes_.transpose() * (p - center_);
  if (kind_ == Kind::kBox) {
    double best = kInf;
    for (int i = 0; i < 3; ++i) {
      if (i == face / 2) continue;
      best = std::min(best, half_[i] - std::abs(l[i]));
    }
    return best;
  }
  if (kind_ == Kind::kCone) {
    if (face == 1) return half_.x() - std::hypot(l.x(), l.y());
    return (half_.z() - l.z()) / std::cos(half_angle());  // along the slant to the rim
  }
  if (face == 0) return half_.z() - std::abs(l.z());
  return half_.x() - std::hypot(l.x(), l.y());
}

}  // namespace castbench::generators
