// Convex solid primitives of a constructive-solid-geometry part (Requicha 1980, "Representations
// for rigid solids") with exact ray intervals, as in Roth 1982, "Ray casting for modeling
// solids": an oriented box and a finite circular cylinder. A ray meets a convex solid in one
// interval [t_in, t_out]; the faces through which it enters and leaves come with it. Signed
// distances are exact (Euclidean), positive inside. Millimetres. A finite right circular cone
// (apex to a base cap) is the third primitive: a drill point's cutter.
#pragma once

#include <cmath>

#include "algorithms/core/types.h"

namespace castbench::generators {

// One interval of a ray o + t d (|d| = 1) inside a convex solid.
struct RayInterval {
  double t_in = 0, t_out = -1;
  int face_in = -1, face_out = -1;
};

class Primitive {
 public:
  enum class Kind { kBox, kCylinder, kCone };
  // Box faces: 0 -x, 1 +x, 2 -y, 3 +y, 4 -z, 5 +z (local axes). Cylinder faces: 0 side,
  // 1 cap at the base (normal -axis), 2 cap at base + length * axis (normal +axis). Cone
  // faces: 0 side, 1 the base cap at apex + height * axis (normal +axis).
  static Primitive Box(const Vec3& center, const Eigen::Matrix3d& axes, const Vec3& half_extent);
  static Primitive Cylinder(const Vec3& base, const Vec3& axis, double radius, double length);
  // Half angle in radians, in (0, pi / 2).
  static Primitive Cone(const Vec3& apex, const Vec3& axis, double half_angle, double height);

  Kind kind() const { return kind_; }
  int num_faces() const { return kind_ == Kind::kBox ? 6 : kind_ == Kind::kCylinder ? 3 : 2; }
  // True and the interval if the line meets the solid (t may be negative).
  bool Intersect(const Vec3& o, const Vec3& d, RayInterval* out) const;
  double SignedDistance(const Vec3& p) const;  // > 0 inside
  // Outward normal of `face` at a point on it.
  Vec3 Normal(int face, const Vec3& p) const;
  // Smallest distance from p (on face `face`) to the planes or cylinder of the other faces of
  // this primitive, measured inside the face: the distance to the face's own border.
  double DistanceToFaceBorder(int face, const Vec3& p) const;

  const Vec3& center() const { return center_; }  // box centre; cylinder mid-axis point
  double bounding_radius() const { return bound_; }
  // Box: local axes (columns) and half extents. Cylinder: axis = axes.col(2), base point.
  // Cone: base() is the apex, radius() the base cap's, length() the height.
  const Eigen::Matrix3d& axes() const { return axes_; }
  const Vec3& half_extent() const { return half_; }
  Vec3 axis() const { return axes_.col(2); }
  Vec3 base() const { return center_ - half_.z() * axis(); }
  double radius() const { return half_.x(); }
  double length() const { return 2 * half_.z(); }
  double half_angle() const { return std::atan2(half_.x(), 2 * half_.z()); }

 private:
  Kind kind_ = Kind::kBox;
  Vec3 center_ = Vec3::Zero();
  Eigen::Matrix3d axes_ = Eigen::Matrix3d::Identity();  // columns: local x, y, z in world
  Vec3 half_ = Vec3::Zero();  // box half extents; cylinder (r, r, length / 2)
  double bound_ = 0;
};

// An orthonormal frame whose third column is `z` (the first two are arbitrary but fixed).
Eigen::Matrix3d FrameFromZ(const Vec3& z);

}  // namespace castbench::generators
