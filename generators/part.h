// A cast part as a constructive-solid-geometry solid (Requicha 1980): the union of additive
// convex primitives (plates, flanges, cylindrical bodies) minus the union of subtractive ones
// (holes and bores). Rays are cast exactly by combining per-primitive intervals (Roth 1982,
// "Ray casting for modeling solids"); the faces that bound the solid are the named surfaces
// of the ground truth. Millimetres, part coordinates = robot base coordinates.
#pragma once

#include <string>
#include <vector>

#include "algorithms/core/types.h"
#include "generators/primitives.h"

namespace castbench::generators {

struct Surface {
  enum class Type { kPlane, kCylinder, kCone };
  int id = -1;
  Type type = Type::kPlane;
  bool inner = false;  // cylinder, cone: the material is outside (a bore wall, a drill point)
  std::string name;
  int primitive = -1, face = -1;
  Vec3 point = Vec3::Zero();      // plane: face centre; cylinder: a point on the axis (its base);
                                  // cone: the apex
  Vec3 normal = Vec3::Zero();     // plane: unit normal out of the material
  Vec3 axis = Vec3::Zero();       // cylinder: unit axis; cone: from the apex into the cone
  double radius = 0, length = 0;  // cone: base radius and height
  double half_angle = 0;          // cone: radians
  // Plane faces of boxes: in-plane unit axes and half sizes; caps: radius (disk).
  Vec3 u = Vec3::Zero(), v = Vec3::Zero();
  double half_u = 0, half_v = 0;
};

struct Hole {
  int id = -1;
  std::string name;
  Vec3 center = Vec3::Zero();      // where the axis meets the entry face
  Vec3 axis = Vec3::Zero();        // unit, pointing out of the material
  double diameter = 0, depth = 0;  // depth: to the flat bottom or a drill point's shoulder
  double point_angle = 0;          // blind: the drill point's included angle, deg (0: flat)
  bool through = false;
  int entry_surface = -1, wall_surface = -1, bottom_surface = -1;
  int primitive = -1;
};

struct Hit {
  double t = 0;
  int primitive = -1, face = -1;
  int surface = -1;  // -1: a face that is not a named surface (should not be seen)
};

class Part {
 public:
  static constexpr int kMaxPrimitives = 64;

  // face_names: one per face; "" for a face that is hidden inside the material or lies
  // outside it (the caps of a through-hole's cutter). Returns the primitive index.
  int AddSolid(const Primitive& p, const std::vector<std::string>& face_names);
  int AddCut(const Primitive& p, const std::vector<std::string>& face_names);
  // A cylindrical hole entering the material at `center` (on the entry surface) along
  // -axis_out, `depth` deep (blind: flat bottom) or through (depth = material thickness).
  // The cutter starts `margin` outside the entry face and, for a through hole, ends `margin`
  // beyond the exit. A blind hole with point_angle > 0 (deg, e.g. 118) ends in a drill point:
  // a cone cutter below the shoulder at `depth`, its tip (diameter / 2) / tan(point_angle / 2)
  // deeper; the hole's bottom surface is then the cone.
  int AddHole(const std::string& name, const Vec3& center, const Vec3& axis_out, double diameter,
              double depth, bool through, int entry_surface, double margin = 5.0,
              double point_angle = 0);

  // The first point of the solid's boundary on o + t d, tmin <= t <= tmax (|d| = 1, o outside).
  bool RayCast(const Vec3& o, const Vec3& d, double tmin, double tmax, Hit* hit) const;
  // Lower bound of the depth of p inside the material (> 0 inside, < 0 outside).
  double SignedDistance(const Vec3& p) const;
  // Unit normal of the hit surface at p, pointing out of the material.
  Vec3 Normal(const Hit& hit, const Vec3& p) const;
  // Distance from p (on the hit surface) to the nearest border of that surface: its own edges
  // and the rims where other primitives (holes, bosses) meet it.
  double BorderDistance(const Hit& hit, const Vec3& p) const;
  // Distance of p to the named surface (an unbounded plane or cylinder).
  double DistanceToSurface(int surface, const Vec3& p) const;
  // The exact unit normal of the named surface at (the point of it nearest to) p, out of the
  // material: the truth for normal estimators. Throws std::out_of_range for an unknown id and
  // std::invalid_argument for a point on a cylinder's axis.
  Vec3 SurfaceNormal(int surface, const Vec3& p) const;

  const std::vector<Surface>& surfaces() const { return surfaces_; }
  const std::vector<Hole>& holes() const { return holes_; }
  const std::vector<Primitive>& primitives() const { return prims_; }
  bool IsCut(int primitive) const { return cut_[primitive]; }
  int SurfaceOf(int primitive, int face) const { return face_surface_[primitive][face]; }

 private:
  int Add(const Primitive& p, bool cut, const std::vector<std::string>& face_names);

  std::vector<Primitive> prims_;
  std::vector<bool> cut_;
  std::vector<int> solids_, cuts_;
  std::vector<std::vector<int>> face_surface_;
  std::vector<Surface> surfaces_;
  std::vector<Hole> holes_;
};

}  // namespace castbench::generators
