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

bool Primitive::Intersect(const Vec3& o, const Vec3& d, RayInterval* out) const {
  // Early rejection: the line misses the bounding sphere.
  const Vec3 oc = center_ - o;
  const double tc = oc.dot(d);
  const double miss2 = oc.squaredNorm() - tc * tc;
  if (miss2 > bound_ * bound_) return false;
  const Vec3 lo = axes_.transpose() * (o - center_);
  const Vec3 ld = axes_.transpose() * d;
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
  const Eigen::Vector2d q(std::hypot(l.x(), l.y()) - half_.x(), std::abs(l.z()) - half_.z());
  return InsideDistance(q);
}

Vec3 Primitive::Normal(int face, const Vec3& p) const {
  if (kind_ == Kind::kBox) {
    const double s = (face % 2 == 0) ? -1.0 : 1.0;
    return s * axes_.col(face / 2);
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
  if (face == 0) return half_.z() - std::abs(l.z());
  return half_.x() - std::hypot(l.x(), l.y());
}

}  // namespace castbench::generators
