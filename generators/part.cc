#include "generators/part.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace castbench::generators {

namespace {
constexpr double kEps = 1e-9;
}

int Part::Add(const Primitive& p, bool cut, const std::vector<std::string>& names) {
  if (static_cast<int>(prims_.size()) >= kMaxPrimitives) {
    throw std::invalid_argument("part has more than 64 primitives");
  }
  if (static_cast<int>(names.size()) != p.num_faces()) {
    throw std::invalid_argument("face names do not match the primitive's faces");
  }
  const int index = static_cast<int>(prims_.size());
  prims_.push_back(p);
  cut_.push_back(cut);
  (cut ? cuts_ : solids_).push_back(index);
  std::vector<int> ids(names.size(), -1);
  for (int f = 0; f < p.num_faces(); ++f) {
    if (names[f].empty()) continue;
    Surface s;
    s.id = static_cast<int>(surfaces_.size());
    s.name = names[f];
    s.primitive = index;
    s.face = f;
    const double sign = cut ? -1.0 : 1.0;  // normals out of the material
    if (p.kind() == Primitive::Kind::kCone) {
      if (f == 0) {
        s.type = Surface::Type::kCone;
        s.inner = cut;
        s.point = p.base();
        s.axis = p.axis();
        s.radius = p.radius();
        s.length = p.length();
        s.half_angle = p.half_angle();
      } else {
        s.type = Surface::Type::kPlane;
        s.normal = sign * p.axis();
        s.point = p.base() + p.length() * p.axis();
        s.radius = p.radius();
      }
    } else if (p.kind() == Primitive::Kind::kBox) {
      const int a = f / 2;
      const Vec3 n = p.Normal(f, p.center());
      s.type = Surface::Type::kPlane;
      s.normal = sign * n;
      s.point = p.center() + p.half_extent()[a] * n;
      const int iu = (a + 1) % 3, iv = (a + 2) % 3;
      s.u = p.axes().col(iu);
      s.v = p.axes().col(iv);
      s.half_u = p.half_extent()[iu];
      s.half_v = p.half_extent()[iv];
    } else if (f == 0) {
      s.type = Surface::Type::kCylinder;
      s.inner = cut;
      s.point = p.base();
      s.axis = p.axis();
      s.radius = p.radius();
      s.length = p.length();
    } else {
      s.type = Surface::Type::kPlane;
      const Vec3 n = f == 1 ? -p.axis() : p.axis();
      s.normal = sign * n;
      s.point = f == 1 ? p.base() : Vec3(p.base() + p.length() * p.axis());
      s.radius = p.radius();
    }
    ids[f] = s.id;
    surfaces_.push_back(s);
  }
  face_surface_.push_back(ids);
  return index;
}

int Part::AddSolid(const Primitive& p, const std::vector<std::string>& names) {
  return Add(p, false, names);
}

int Part::AddCut(const Primitive& p, const std::vector<std::string>& names) {
  return Add(p, true, names);
}

int Part::AddHole(const std::string& name, const Vec3& center, const Vec3& axis_out,
                  double diameter, double depth, bool through, int entry_surface, double margin,
                  double point_angle) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  if (!(point_angle >= 0 && point_angle < 180)) {
    throw std::invalid_argument("drill point angle outside [0, 180) degrees");
  }
  const Vec3 a = axis_out.normalized();
  const bool pointed = !through && point_angle > 0;
  const double length = margin + depth + (through ? margin : 0.0);
  const Vec3 base = center - (depth + (through ? margin : 0.0)) * a;  // the deep end
  // The cutter's axis points out of the material: cap 1 is the bottom, cap 2 the mouth. Under
  // a drill point the cylinder's bottom cap lies inside the cone (never seen): the cone's base
  // reaches 0.05 mm above the shoulder so no sliver of material separates them.
  const int prim = AddCut(Primitive::Cylinder(base, a, diameter / 2, length),
                          {name + "/wall", through || pointed ? "" : name + "/bottom", ""});
  int bottom = face_surface_[prim][1];
  if (pointed) {
    const double half = point_angle / 2 * kDeg;
    const double tip = diameter / 2 / std::tan(half);
    const int cone = AddCut(Primitive::Cone(center - (depth + tip) * a, a, half, tip + 0.05),
                            {name + "/bottom", ""});
    bottom = face_surface_[cone][0];
  }
  Hole h;
  h.id = static_cast<int>(holes_.size());
  h.name = name;
  h.center = center;
  h.axis = a;
  h.diameter = diameter;
  h.depth = depth;
  h.through = through;
  h.point_angle = pointed ? point_angle : 0.0;
  h.entry_surface = entry_surface;
  h.wall_surface = face_surface_[prim][0];
  h.bottom_surface = bottom;
  h.primitive = prim;
  holes_.push_back(h);
  return h.id;
}

bool Part::RayCast(const Vec3& o, const Vec3& d, double tmin, double tmax, Hit* hit) const {
  std::array<RayInterval, kMaxPrimitives> in_solid, in_cut;
  std::array<int, kMaxPrimitives> solid_prim, cut_prim;
  int ns = 0, nc = 0;
  RayInterval r;
  for (int i : solids_) {
    if (prims_[i].Intersect(o, d, &r) && r.t_out >= tmin && r.t_in <= tmax) {
      in_solid[ns] = r;
      solid_prim[ns++] = i;
    }
  }
  if (ns == 0) return false;  // hole tests only for rays that meet the material
  for (int i : cuts_) {
    if (prims_[i].Intersect(o, d, &r) && r.t_out >= tmin && r.t_in <= tmax) {
      in_cut[nc] = r;
      cut_prim[nc++] = i;
    }
  }
  auto inside_solid = [&](double t, int skip) {
    for (int k = 0; k < ns; ++k) {
      if (k != skip && t > in_solid[k].t_in + kEps && t < in_solid[k].t_out - kEps) return true;
    }
    return false;
  };
  auto touches_solid = [&](double t) {
    for (int k = 0; k < ns; ++k) {
      if (t >= in_solid[k].t_in - kEps && t <= in_solid[k].t_out + kEps) return true;
    }
    return false;
  };
  auto inside_cut = [&](double t, int skip) {
    for (int k = 0; k < nc; ++k) {
      if (k != skip && t > in_cut[k].t_in + kEps && t < in_cut[k].t_out - kEps) return true;
    }
    return false;
  };
  double best = std::numeric_limits<double>::infinity();
  int best_prim = -1, best_face = -1;
  // Entering an additive primitive where no other material or cut is: the outer boundary.
  for (int k = 0; k < ns; ++k) {
    const double t = in_solid[k].t_in;
    if (t < tmin || t > tmax || t >= best) continue;
    if (inside_solid(t, k) || inside_cut(t, -1)) continue;
    best = t, best_prim = solid_prim[k], best_face = in_solid[k].face_in;
  }
  // Leaving a cut inside the material: a bore wall or a blind hole's bottom.
  for (int k = 0; k < nc; ++k) {
    const double t = in_cut[k].t_out;
    if (t < tmin || t > tmax || t >= best) continue;
    if (!touches_solid(t) || inside_cut(t, k)) continue;
    if (!inside_solid(t, -1)) {
      // On the border of the material only: the exit must lie strictly inside some solid.
      continue;
    }
    best = t, best_prim = cut_prim[k], best_face = in_cut[k].face_out;
  }
  if (best_prim < 0) return false;
  hit->t = best;
  hit->primitive = best_prim;
  hit->face = best_face;
  hit->surface = face_surface_[best_prim][best_face];
  return true;
}

double Part::SignedDistance(const Vec3& p) const {
  double sd = -std::numeric_limits<double>::infinity();
  for (int i : solids_) sd = std::max(sd, prims_[i].SignedDistance(p));
  for (int i : cuts_) sd = std::min(sd, -prims_[i].SignedDistance(p));
  return sd;
}

Vec3 Part::Normal(const Hit& hit, const Vec3& p) const {
  const Vec3 n = prims_[hit.primitive].Normal(hit.face, p);
  return cut_[hit.primitive] ? Vec3(-n) : n;
}

double Part::BorderDistance(const Hit& hit, const Vec3& p) const {
  double best = prims_[hit.primitive].DistanceToFaceBorder(hit.face, p);
  for (int i = 0; i < static_cast<int>(prims_.size()); ++i) {
    if (i == hit.primitive) continue;
    const Primitive& q = prims_[i];
    if ((q.center() - p).norm() - q.bounding_radius() > best) continue;
    best = std::min(best, std::abs(q.SignedDistance(p)));
  }
  return best;
}

double Part::DistanceToSurface(int surface, const Vec3& p) const {
  const Surface& s = surfaces_.at(surface);
  if (s.type == Surface::Type::kPlane) return std::abs((p - s.point).dot(s.normal));
  const Vec3 v = p - s.point;
  if (s.type == Surface::Type::kCone) {
    // The unbounded single cone: distance to the generator in p's half plane, or to the apex.
    const double z = v.dot(s.axis), rho = (v - z * s.axis).norm();
    const double c = std::cos(s.half_angle), sn = std::sin(s.half_angle);
    if (rho * sn + z * c < 0) return v.norm();
    return std::abs(rho * c - z * sn);
  }
  return std::abs((v - v.dot(s.axis) * s.axis).norm() - s.radius);
}

Vec3 Part::SurfaceNormal(int surface, const Vec3& p) const {
  const Surface& s = surfaces_.at(surface);
  if (s.type == Surface::Type::kPlane) return s.normal;
  const Vec3 v = p - s.point;
  const Vec3 radial = v - v.dot(s.axis) * s.axis;
  const double r = radial.norm();
  if (!(r > 1e-12 * std::max(1.0, s.radius))) {
    throw std::invalid_argument("SurfaceNormal: point on the axis of '" + s.name + "'");
  }
  Vec3 n = radial / r;
  if (s.type == Surface::Type::kCone) {
    n = std::cos(s.half_angle) * n - std::sin(s.half_angle) * s.axis;
  }
  return s.inner ? Vec3(-n) : n;
}

}  // namespace castbench::generators
