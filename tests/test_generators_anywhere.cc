// Scenes for holes on any face and from any view (issue 9): other samplings (jittered pixel
// rays, a laser line scanner), holes in curved faces, tilted drilled plates, random placement,
// and the truth that comes with them. Also the guard that the existing scenes' default output
// keeps its bytes (the paper tables depend on it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "generators/depth_camera.h"
#include "generators/part.h"
#include "generators/scenes.h"
#include "generators/truth.h"

namespace castbench::generators {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// FNV-1a over the bytes of every scan's points and labels.
std::uint64_t HashScans(const SceneScans& s) {
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ULL;
  };
  for (const Scan& sc : s.scans) {
    add(sc.xyz.data(), sc.xyz.size() * sizeof(Eigen::Vector3f));
    add(sc.surface.data(), sc.surface.size() * sizeof(std::int32_t));
    add(sc.boundary.data(), sc.boundary.size());
  }
  return h;
}

SceneScans Small(const std::string& name, std::vector<std::pair<std::string, std::string>> over,
                 std::uint64_t seed, int threads = 2) {
  const auto params = ResolveParams(*FindScene(name), over);
  return GenerateScene(BuildScene(name, params, seed), seed, threads);
}

// The existing scenes at reduced size, default parameters otherwise: the hashes were taken
// before the samplings, placements and new scenes were added and must never change.
TEST(ExistingScenes, BytesUnchanged) {
  const std::vector<std::pair<std::string, std::string>> small = {
      {"width", "200"}, {"height", "160"}, {"spacing", "1"}};
  EXPECT_EQ(HashScans(Small("paper-specimen", small, 3)), 0x6de9c8f927466f0dULL);
  EXPECT_EQ(HashScans(Small("paper-cylinders", small, 3)), 0xfe3420b688eaf9b8ULL);
  EXPECT_EQ(HashScans(Small("casting", small, 3)), 0x07f9f57db6e4e858ULL);
}

using Overrides = std::vector<std::pair<std::string, std::string>>;

// Same field of view as the full camera, 1/16 of the pixels.
Overrides Smaller(Overrides extra) {
  Overrides o = {{"width", "320"}, {"height", "256"}, {"spacing", "0.6"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

struct Checked {
  std::size_t part = 0, background = 0, outliers = 0, wall = 0, bottom = 0, rim = 0,
              through_table = 0, valid = 0, drill_point = 0;
};

// Every scan of `s` against the truth: points on their labelled surface within the noise,
// none inside the material, nothing unlabelled in a hole's mouth, wall points at the hole's
// radius between its mouth and its depth, bottom points at its depth, boundary-labelled points
// of the entry face near a hole between its radius and one spacing beyond (the rim), and the
// exact normal of the labelled surface pointing out of the material.
Checked CheckAgainstTruth(const SceneScans& s) {
  const Part& part = s.setup.part;
  const CameraModel& cam = s.setup.camera;
  Checked out;
  for (const Scan& scan : s.scans) {
    EXPECT_EQ(scan.xyz.size(), static_cast<std::size_t>(scan.width) * scan.height);
    for (std::size_t i = 0; i < scan.xyz.size(); ++i) {
      const PointKind k = scan.kind[i];
      if (k == PointKind::kInvalid) {
        EXPECT_TRUE(std::isnan(scan.xyz[i].z()));
        continue;
      }
      ++out.valid;
      const Vec3 p = scan.T_base_camera * scan.xyz[i].cast<double>();
      const double z = scan.xyz[i].z();
      const double tol = 6 * DepthSigma(cam, z) * 1.3 + 2e-3;
      const double spacing = PointSpacing(cam, z);
      if (k == PointKind::kOutlier) ++out.outliers;
      if (k == PointKind::kBackground) ++out.background;
      if (k != PointKind::kOutlier) {
        EXPECT_LE(part.SignedDistance(p), tol) << "inside material";
      }
      if (k != PointKind::kPart) {
        EXPECT_EQ(scan.surface[i], -1);
        EXPECT_EQ(scan.boundary[i], 0);
      } else {
        ++out.part;
        const int sid = scan.surface[i];
        EXPECT_GE(sid, 0);
        if (sid < 0) continue;
        EXPECT_LE(part.DistanceToSurface(sid, p), tol) << "pixel " << i;
        const Surface& surf = part.surfaces()[sid];
        const bool near_tip =
            surf.type == Surface::Type::kCone && (p - surf.point).norm() < 2 * spacing;
        if (!scan.boundary[i] && !near_tip) {
          // Half a spacing along the exact normal: out of the material; against it: inside.
          const Vec3 n = part.SurfaceNormal(sid, p);
          EXPECT_LT(part.SignedDistance(p + 0.5 * spacing * n), 0) << part.surfaces()[sid].name;
          EXPECT_GT(part.SignedDistance(p - 0.5 * spacing * n), 0) << part.surfaces()[sid].name;
        }
      }
      for (const Hole& h : part.holes()) {
        const Vec3 v = p - h.center;
        const double along = v.dot(h.axis);
        const double radial = (v - along * h.axis).norm();
        const double r = h.diameter / 2;
        if (k == PointKind::kPart && scan.surface[i] == h.wall_surface) {
          ++out.wall;
          EXPECT_NEAR(radial, r, tol) << h.name;
          EXPECT_LE(along, tol) << h.name;  // a mouth in a convex face lies under its centre
          EXPECT_GE(along, -h.depth - tol) << h.name;
        }
        if (k == PointKind::kPart && scan.surface[i] == h.bottom_surface) {
          ++out.bottom;
          EXPECT_LE(radial, r + tol) << h.name;
          if (h.point_angle > 0) {
            // On the drill point's cone, between its tip and the shoulder.
            ++out.drill_point;
            const double t = std::tan(h.point_angle / 2 * kDeg), tip = r / t;
            EXPECT_LE(along, -h.depth + 0.05 + tol) << h.name;
            EXPECT_GE(along, -h.depth - tip - tol) << h.name;
            EXPECT_NEAR(radial, (h.depth + tip + along) * t, 2 * tol) << h.name;
          } else {
            EXPECT_NEAR(along, -h.depth, tol) << h.name;
          }
        }
        if (k == PointKind::kPart && scan.surface[i] == h.entry_surface && scan.boundary[i] &&
            radial < r + 2 * spacing) {
          ++out.rim;
          EXPECT_GE(radial, r - tol) << h.name;
          EXPECT_LE(radial, r + spacing + tol) << h.name;
        }
        if (k == PointKind::kBackground && h.through && radial < r - tol && along < 0) {
          ++out.through_table;
        }
        if (std::abs(along) < 0.3 && radial < r - 0.3) {
          EXPECT_TRUE(k == PointKind::kOutlier || k == PointKind::kMultipath) << h.name;
        }
      }
    }
  }
  return out;
}

TEST(NewScenes, PointsAgreeWithTruthOnEverySampling) {
  for (const std::string scene : {"tilted-plate", "curved-holes"}) {
    for (const std::string sampling : {"0", "1", "2"}) {
      for (const std::string tilt : {"0", "45"}) {
        SCOPED_TRACE(scene + " sampling " + sampling + " tilt " + tilt);
        Overrides o = Smaller({{"sampling", sampling}, {"view_angle", tilt}});
        if (sampling == "2") o.push_back({"profile_spacing", "1.1"});
        const SceneScans s = Small(scene, o, 21);
        const Checked c = CheckAgainstTruth(s);
        EXPECT_GT(c.part, sampling == "2" ? 5000u : 10000u);
        EXPECT_GT(c.rim, 100u);
        EXPECT_GT(c.bottom, 20u);
        // The line scanner samples 0.6 x 1.1 mm cells, the cameras 0.6 x 0.6.
        if (tilt == "45") {
          EXPECT_GT(c.wall, sampling == "2" ? 40u : 100u) << "the tilt shows the bore walls";
        }
        EXPECT_GT(c.background, 100u);
      }
    }
  }
}

TEST(NewScenes, TableSeenThroughThroughHolesAndOutliers) {
  const SceneScans s =
      Small("tilted-plate",
            Smaller({{"view_angle", "0"}, {"holes", "10"}, {"blind_fraction", "0.3"}}), 5);
  const Checked c = CheckAgainstTruth(s);
  EXPECT_GT(c.through_table, 50u);
  // 0.3 % outliers by default.
  EXPECT_NEAR(static_cast<double>(c.outliers) / static_cast<double>(c.valid), 0.003, 0.001);
}

TEST(Samplings, JitteredRaysStayInTheirPixelsAndFormNoLattice) {
  for (const std::string sampling : {"0", "1"}) {
    const SceneScans s = Small(
        "tilted-plate",
        Smaller({{"sampling", sampling}, {"noise", "0"}, {"outliers", "0"}, {"view_angle", "0"}}),
        3);
    const Scan& scan = s.scans[0];
    const Intrinsics& K = s.setup.camera.K;
    std::size_t n = 0, in_quarter = 0, on_centre = 0;
    for (std::size_t i = 0; i < scan.xyz.size(); ++i) {
      if (scan.kind[i] == PointKind::kInvalid) continue;
      const Eigen::Vector3d q = scan.xyz[i].cast<double>();
      const double u = K.fx * q.x() / q.z() + K.cx, v = K.fy * q.y() / q.z() + K.cy;
      const int col = static_cast<int>(i % scan.width), row = static_cast<int>(i / scan.width);
      ASSERT_NEAR(u, col + 0.5, 0.5 + 1e-3);
      ASSERT_NEAR(v, row + 0.5, 0.5 + 1e-3);
      ++n;
      in_quarter += u - col < 0.25;
      on_centre += std::abs(u - col - 0.5) < 1e-3 && std::abs(v - row - 0.5) < 1e-3;
    }
    ASSERT_GT(n, 10000u);
    if (sampling == "0") {
      EXPECT_EQ(on_centre, n);
    } else {
      EXPECT_LT(on_centre, n / 100);
      EXPECT_NEAR(static_cast<double>(in_quarter) / static_cast<double>(n), 0.25,
                  0.02);  // uniform in the pixel
    }
  }
}

TEST(Samplings, DeterministicThreadIndependentAndDistinct) {
  std::vector<std::uint64_t> hashes;
  for (const std::string sampling : {"0", "1", "2"}) {
    const Overrides o = Smaller({{"sampling", sampling}, {"views", "2"}});
    const std::uint64_t a = HashScans(Small("tilted-plate", o, 8, 1));
    EXPECT_EQ(a, HashScans(Small("tilted-plate", o, 8, 2))) << sampling;
    EXPECT_EQ(a, HashScans(Small("tilted-plate", o, 8, 3))) << sampling;
    EXPECT_NE(a, HashScans(Small("tilted-plate", o, 9, 2))) << sampling;
    hashes.push_back(a);
  }
  EXPECT_NE(hashes[0], hashes[1]);
  EXPECT_NE(hashes[0], hashes[2]);
  EXPECT_NE(hashes[1], hashes[2]);
}

// The line scanner on a plate seen head-on: every point of profile r lies in its laser plane,
// neighbours along a profile are `spacing` apart and profiles `profile_spacing` apart.
TEST(Samplings, LineScannerProfiles) {
  const SceneScans s = Small(
      "tilted-plate",
      Smaller(
          {{"sampling", "2"}, {"profile_spacing", "1.5"}, {"view_angle", "0"}, {"placement", "0"}}),
      4);
  const Scan& scan = s.scans[0];
  const double ps = 1.5;
  std::vector<double> along, across;
  for (int row = 0; row < scan.height; ++row) {
    for (int col = 0; col < scan.width; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * scan.width + col;
      if (scan.kind[i] == PointKind::kInvalid) continue;
      ASSERT_NEAR(scan.xyz[i].y(), (row + 0.5 - scan.height / 2.0) * ps, 1e-4);
      if (scan.kind[i] != PointKind::kPart || scan.boundary[i]) continue;
      if (col + 1 < scan.width && scan.kind[i + 1] == PointKind::kPart && !scan.boundary[i + 1])
        along.push_back((scan.xyz[i + 1] - scan.xyz[i]).norm());
      if (row + 1 < scan.height && scan.kind[i + scan.width] == PointKind::kPart &&
          !scan.boundary[i + scan.width])
        across.push_back((scan.xyz[i + scan.width] - scan.xyz[i]).norm());
    }
  }
  ASSERT_GT(along.size(), 1000u);
  ASSERT_GT(across.size(), 1000u);
  std::nth_element(along.begin(), along.begin() + along.size() / 2, along.end());
  std::nth_element(across.begin(), across.begin() + across.size() / 2, across.end());
  EXPECT_NEAR(along[along.size() / 2], 0.6, 0.01);
  EXPECT_NEAR(across[across.size() / 2], ps, 0.01);
}

// A 20 x 20 x 5 mm plate (top z = 0) with a 4 mm through-hole at the origin on a table at
// z = -5, swept by a line scanner 100 mm above: sweep frame x = base x, y = base -y, profiles
// 0.5 mm apart, its camera 20 mm along sweep +y (base -y). Profile 28 (laser at base
// y = +1.75) lights the table through the hole and the camera's ray to that point passes the
// mouth at y = 0.80: seen. Profile 35 (base y = -1.75): the camera's ray meets the top face at
// y = -2.70, outside the hole: the laser lights the table but the camera is occluded.
TEST(Samplings, LineScannerOcclusionByLaserAndCamera) {
  Part part;
  part.AddSolid(Primitive::Box(Vec3(0, 0, -2.5), Eigen::Matrix3d::Identity(), Vec3(10, 10, 2.5)),
                {"-x", "+x", "-y", "+y", "bottom", "top"});
  part.AddHole("h", Vec3::Zero(), Vec3::UnitZ(), 4, 5, true, part.SurfaceOf(0, 5));
  Background table;
  table.present = true;
  table.point = Vec3(0, 0, -5);
  CameraModel cam;
  cam.K = {64, 64, 200, 200, 32, 32};
  cam.sampling = Sampling::kLineScanner;
  cam.profile_spacing = 0.5;
  cam.working_distance = 100;
  cam.z_near = 50;
  cam.z_far = 200;
  cam.noise = 0;
  cam.outlier_rate = 0;
  cam.multipath_clusters = 0;
  cam.baseline = 20;
  const Isometry3 T = LookAt(Vec3(0, 0, 100), Vec3::Zero(), -Vec3::UnitY());
  const Scan s = ScanPart(part, table, cam, T, 1, 1);
  auto at = [&](int c, int r) { return static_cast<std::size_t>(r) * 64 + c; };
  EXPECT_EQ(s.kind[at(31, 28)], PointKind::kBackground);
  EXPECT_NEAR(s.xyz[at(31, 28)].z(), 105, 1e-4);
  EXPECT_NEAR((T * s.xyz[at(31, 28)].cast<double>()).y(), 1.75, 1e-4);
  EXPECT_EQ(s.kind[at(31, 35)], PointKind::kInvalid);
  EXPECT_EQ(s.kind[at(40, 28)], PointKind::kPart);  // the top face
  EXPECT_NEAR(s.xyz[at(40, 28)].z(), 100, 1e-4);
  // Its truth: the hole's rim is wholly in the sweep and seen.
  EXPECT_EQ(RimVisibility(part, cam, T, part.holes()[0]), 1.0);
  cam.K.height = 4;  // a sweep of 2 mm: most of the rim is outside it
  EXPECT_LT(RimVisibility(part, cam, T, part.holes()[0]), 0.5);
}

TEST(CurvedHoles, RandomBodyAndRadialHoleTruth) {
  std::vector<double> radii;
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6}) {
    const SceneSetup s =
        BuildScene("curved-holes", ResolveParams(*FindScene("curved-holes"), {}), seed);
    const Part& part = s.part;
    const Surface& outer = part.surfaces()[0];
    ASSERT_EQ(outer.name, "tube/outer");
    ASSERT_EQ(outer.type, Surface::Type::kCylinder);
    EXPECT_GE(outer.radius, 30);
    EXPECT_LE(outer.radius, 80);
    radii.push_back(outer.radius);
    EXPECT_EQ(part.holes().size(), 6u);
    for (const Hole& h : part.holes()) {
      SCOPED_TRACE(h.name);
      EXPECT_GE(h.diameter, 4);
      EXPECT_LE(h.diameter, 12);
      EXPECT_EQ(h.entry_surface, outer.id);
      EXPECT_LT(part.DistanceToSurface(outer.id, h.center), 1e-9);
      // Radial: the axis is the outer face's normal at the centre.
      EXPECT_NEAR(h.axis.dot(part.SurfaceNormal(outer.id, h.center)), 1, 1e-12);
      EXPECT_LT(part.SignedDistance(h.center + 0.5 * h.axis), 0);
      EXPECT_LT(part.SignedDistance(h.center - 0.5 * h.axis), 0);  // open under the mouth
      const Vec3 deep = h.center - (h.depth + 0.5) * h.axis;
      if (h.through) {
        EXPECT_LT(part.SignedDistance(deep), 0) << "through: the bore lies beyond";
      } else {
        EXPECT_GT(part.SignedDistance(deep), 0) << "blind: material under the bottom";
      }
    }
  }
  std::sort(radii.begin(), radii.end());
  EXPECT_GT(radii.back() - radii.front(), 10) << "the radius follows the seed";
}

TEST(TiltedPlate, RandomHolesAndPlacement) {
  std::size_t through = 0, blind = 0;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const auto params = ResolveParams(*FindScene("tilted-plate"), {});
    const SceneSetup s = BuildScene("tilted-plate", params, seed);
    const Surface& top = s.part.surfaces()[5];
    ASSERT_EQ(top.name, "plate/top");
    EXPECT_LT(std::abs(top.normal.z()), 0.999) << "placed anywhere, not flat in base";
    EXPECT_NEAR(top.normal.dot(s.table.normal), 1, 1e-12);
    for (const Hole& h : s.part.holes()) {
      EXPECT_GE(h.diameter, 3);
      EXPECT_LE(h.diameter, 20);
      EXPECT_NEAR(h.axis.dot(top.normal), 1, 1e-12);
      EXPECT_LT(s.part.DistanceToSurface(top.id, h.center), 1e-9);
      (h.through ? through : blind)++;
      if (!h.through) {
        EXPECT_GE(h.depth, 3 - 1e-9);
        EXPECT_LE(h.depth, 8 + 1e-9);
      }
    }
    // The views still look at the plate: most rims are wholly seen.
    double seen = 0;
    for (const Hole& h : s.part.holes()) {
      seen += RimVisibility(s.part, s.camera, s.views[0].T_base_camera, h);
    }
    EXPECT_GT(seen / static_cast<double>(s.part.holes().size()), 0.8);
  }
  EXPECT_GT(through, 5u);
  EXPECT_GT(blind, 5u);
  // The drawing's pose: top face z = 0, normal +z.
  const auto s0 = BuildScene("tilted-plate",
                             ResolveParams(*FindScene("tilted-plate"), {{"placement", "0"}}), 1);
  EXPECT_NEAR(s0.part.surfaces()[5].normal.z(), 1, 1e-12);
  EXPECT_NEAR(s0.part.surfaces()[5].point.z(), 0, 1e-12);
}

TEST(Specimen, PlacementMovesThePlateOnlyWhenAsked) {
  const SceneInfo& info = *FindScene("paper-specimen");
  const auto a = BuildScene("paper-specimen", ResolveParams(info, {}), 1);
  const auto b = BuildScene("paper-specimen", ResolveParams(info, {{"placement", "5"}}), 1);
  const auto c = BuildScene("paper-specimen", ResolveParams(info, {{"placement", "5"}}), 2);
  EXPECT_EQ(a.part.holes()[0].center,
            BuildScene("paper-specimen", ResolveParams(info, {}), 2).part.holes()[0].center);
  EXPECT_NE(b.part.holes()[0].center, a.part.holes()[0].center);
  EXPECT_NE(b.part.holes()[0].center, c.part.holes()[0].center);
  EXPECT_NEAR(b.part.holes()[0].center.z(), 680, 1e-9);  // still on the table
  EXPECT_LT((b.part.holes()[0].center - a.part.holes()[0].center).norm(), 5 * 1.5 + 110 * 0.09);
}

// A cone, apex at the origin, axis +z, half angle 30 deg, 10 high (base radius 5.7735).
TEST(Primitives, ConeIntervalsAndDistances) {
  const double a = 30 * kDeg, h = 10, R = h * std::tan(a);
  const auto cone = Primitive::Cone(Vec3::Zero(), Vec3::UnitZ(), a, h);
  EXPECT_EQ(cone.num_faces(), 2);
  EXPECT_NEAR(cone.radius(), R, 1e-12);
  EXPECT_NEAR(cone.half_angle(), a, 1e-12);
  RayInterval r;
  // Down the axis: in through the base cap, out at the apex.
  ASSERT_TRUE(cone.Intersect(Vec3(0, 0, 50), Vec3(0, 0, -1), &r));
  EXPECT_NEAR(r.t_in, 40, 1e-12);
  EXPECT_NEAR(r.t_out, 50, 1e-12);
  EXPECT_EQ(r.face_in, 1);
  // Across at z = 4: the chord is 2 * 4 tan(30 deg), both ends on the side.
  ASSERT_TRUE(cone.Intersect(Vec3(-20, 0, 4), Vec3(1, 0, 0), &r));
  EXPECT_NEAR(r.t_in, 20 - 4 * std::tan(a), 1e-12);
  EXPECT_NEAR(r.t_out, 20 + 4 * std::tan(a), 1e-12);
  EXPECT_EQ(r.face_in, 0);
  EXPECT_EQ(r.face_out, 0);
  // The other nappe (z < 0) is not part of the solid; a line crossing both meets this one only.
  EXPECT_FALSE(cone.Intersect(Vec3(-20, 0, -4), Vec3(1, 0, 0), &r));
  // Steep through (0, 0, 2): in through the side at z = 0.514, out through the cap.
  const Vec3 d = Vec3(0.2, 0, 1).normalized(), o = Vec3(0, 0, 2) - 30 * d;
  ASSERT_TRUE(cone.Intersect(o, d, &r));
  EXPECT_NEAR((o + r.t_out * d).z(), 10, 1e-9);
  EXPECT_NEAR((o + r.t_in * d).z(), 2 - 2 * std::tan(a) / (0.2 + std::tan(a)), 1e-9);
  EXPECT_EQ(r.face_in, 0);
  EXPECT_EQ(r.face_out, 1);
  EXPECT_FALSE(cone.Intersect(Vec3(0, 20, 12), Vec3(1, 0, 0), &r));  // above the cap
  // Distances: inside on the axis at z = 4, the side is 4 sin(30) = 2 away; below the apex,
  // outside by the distance to the apex; beside the rim, to the rim.
  EXPECT_NEAR(cone.SignedDistance(Vec3(0, 0, 4)), 2, 1e-12);
  EXPECT_NEAR(cone.SignedDistance(Vec3(0, 0, 9.5)), 0.5, 1e-12);
  EXPECT_NEAR(cone.SignedDistance(Vec3(0, 0, -3)), -3, 1e-12);
  EXPECT_NEAR(cone.SignedDistance(Vec3(R + 1, 0, 11)), -std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(cone.Normal(0, Vec3(2, 0, 2 / std::tan(a)))
                  .isApprox(Vec3(std::cos(a), 0, -std::sin(a)), 1e-12));
}

// A 10 mm blind hole, shoulder 4 mm deep, 118 deg drill point, in a 20 mm block seen from
// 100 mm straight above: the centre pixel sees the tip, 4 + 5 / tan(59 deg) = 7.004 mm deep.
TEST(Part, DrillPointBottom) {
  Part part;
  part.AddSolid(Primitive::Box(Vec3(0, 0, -10), Eigen::Matrix3d::Identity(), Vec3(15, 15, 10)),
                {"-x", "+x", "-y", "+y", "bottom", "top"});
  part.AddHole("h", Vec3::Zero(), Vec3::UnitZ(), 10, 4, false, part.SurfaceOf(0, 5), 5.0, 118);
  const Hole& h = part.holes()[0];
  EXPECT_EQ(h.point_angle, 118);
  const Surface& bottom = part.surfaces().at(h.bottom_surface);
  EXPECT_EQ(bottom.type, Surface::Type::kCone);
  EXPECT_TRUE(bottom.inner);
  const double tip = 5 / std::tan(59 * kDeg);
  Hit hit;
  ASSERT_TRUE(part.RayCast(Vec3(0.001, 0, 100), Vec3(0, 0, -1), 0, 200, &hit));
  EXPECT_EQ(hit.surface, h.bottom_surface);
  EXPECT_NEAR(hit.t, 100 + 4 + tip, 1e-3);
  // Halfway out: on the cone, 4 + tip / 2 deep; its normal points up and in, out of the metal.
  ASSERT_TRUE(part.RayCast(Vec3(2.5, 0, 100), Vec3(0, 0, -1), 0, 200, &hit));
  EXPECT_EQ(hit.surface, h.bottom_surface);
  EXPECT_NEAR(hit.t, 100 + 4 + tip / 2, 1e-9);
  const Vec3 n = part.SurfaceNormal(h.bottom_surface, Vec3(2.5, 0, -4 - tip / 2));
  EXPECT_TRUE(n.isApprox(Vec3(-std::cos(59 * kDeg), 0, std::sin(59 * kDeg)), 1e-12));
  EXPECT_TRUE(n.isApprox(part.Normal(hit, Vec3(2.5, 0, -4 - tip / 2)), 1e-12));
  EXPECT_NEAR(part.DistanceToSurface(h.bottom_surface, Vec3(2.5, 0, -4 - tip / 2)), 0, 1e-12);
  // Near the wall: the wall, above the shoulder; the cylinder's own bottom is never seen.
  ASSERT_TRUE(part.RayCast(Vec3(4.9, 0, 100), Vec3(0, 0, -1), 0, 200, &hit));
  EXPECT_EQ(hit.surface, h.bottom_surface);
  EXPECT_NEAR(hit.t, 100 + 4 + 0.1 / std::tan(59 * kDeg), 1e-9);
  const Vec3 o(-20, 0, 100), to(4.99, 0, -3);
  ASSERT_TRUE(part.RayCast(o, (to - o).normalized(), 0, 300, &hit));
  EXPECT_EQ(hit.surface, h.wall_surface);
  EXPECT_GT(part.SignedDistance(Vec3(0, 0, -4 - tip - 0.5)), 0);  // metal under the tip
  EXPECT_LT(part.SignedDistance(Vec3(0, 0, -4 - tip + 0.5)), 0);
  EXPECT_THROW(part.AddHole("bad", Vec3(8, 8, 0), Vec3::UnitZ(), 2, 2, false, 5, 5.0, 180),
               std::invalid_argument);
}

TEST(TiltedPlate, DrillPointsAgreeWithTruth) {
  const SceneScans s = Small("tilted-plate",
                             Smaller({{"drill_point", "1"},
                                      {"blind_fraction", "1"},
                                      {"view_angle", "20"},
                                      {"min_diameter", "8"},
                                      {"max_diameter", "14"},
                                      {"holes", "6"}}),
                             6);
  int pointed = 0;
  for (const Hole& h : s.setup.part.holes()) {
    pointed += h.point_angle > 0;
    EXPECT_LE(h.depth + (h.point_angle > 0 ? h.diameter / 2 / std::tan(59 * kDeg) : 0), 9.5 + 1e-9);
  }
  EXPECT_GE(pointed, 4);
  const Checked c = CheckAgainstTruth(s);
  EXPECT_GT(c.drill_point, 100u);
  const auto j = nlohmann::json::parse(TruthJson(s, {{"a.ply"}, "s.ply"}));
  int cones = 0, drill = 0;
  for (const auto& h : j["holes"]) drill += h["bottom"] == "drill_point";
  for (const auto& k : j["cones"]) cones += k["half_angle_deg"].get<double>() > 58.99;
  EXPECT_EQ(drill, pointed);
  EXPECT_EQ(cones, pointed);
}

TEST(Part, SurfaceNormalIsExactAndOutOfTheMaterial) {
  Part part;
  part.AddSolid(Primitive::Cylinder(Vec3(0, 0, 0), Vec3::UnitZ(), 10, 20),
                {"outer", "bottom", "top"});
  part.AddCut(Primitive::Cylinder(Vec3(0, 0, -1), Vec3::UnitZ(), 4, 22), {"inner", "", ""});
  EXPECT_TRUE(part.SurfaceNormal(0, Vec3(10, 0, 5)).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(part.SurfaceNormal(0, Vec3(0, 12, 5)).isApprox(Vec3(0, 1, 0)));  // nearest point
  EXPECT_TRUE(part.SurfaceNormal(1, Vec3(5, 0, 0)).isApprox(Vec3(0, 0, -1)));
  EXPECT_TRUE(part.SurfaceNormal(2, Vec3(5, 0, 20)).isApprox(Vec3(0, 0, 1)));
  EXPECT_TRUE(part.SurfaceNormal(3, Vec3(0, -4, 5)).isApprox(Vec3(0, 1, 0)));  // toward the axis
  EXPECT_THROW(part.SurfaceNormal(0, Vec3(0, 0, 5)), std::invalid_argument);
  EXPECT_THROW(part.SurfaceNormal(7, Vec3(0, 0, 5)), std::out_of_range);
}

TEST(NewScenes, ParametersAreValidated) {
  const SceneInfo& tp = *FindScene("tilted-plate");
  const SceneInfo& ch = *FindScene("curved-holes");
  EXPECT_THROW(ResolveParams(tp, {{"sampling", "3"}}), std::invalid_argument);
  EXPECT_THROW(ResolveParams(tp, {{"sampling", "1.5"}}), std::invalid_argument);
  EXPECT_THROW(BuildScene("tilted-plate",
                          ResolveParams(tp, {{"min_diameter", "10"}, {"max_diameter", "5"}})),
               std::invalid_argument);
  EXPECT_THROW(BuildScene("tilted-plate", ResolveParams(tp, {{"blind_depth", "9.8"}})),
               std::invalid_argument);
  EXPECT_THROW(
      BuildScene("tilted-plate", ResolveParams(tp, {{"holes", "40"}, {"min_diameter", "15"}})),
      std::invalid_argument);
  EXPECT_THROW(BuildScene("curved-holes", ResolveParams(ch, {{"radius", "8"}})),
               std::invalid_argument);
  EXPECT_THROW(
      BuildScene("curved-holes", ResolveParams(ch, {{"radius_min", "60"}, {"radius_max", "40"}})),
      std::invalid_argument);
  EXPECT_THROW(
      BuildScene("curved-holes", ResolveParams(ch, {{"holes", "40"}, {"min_diameter", "10"}})),
      std::invalid_argument);
  // A 9.5 mm hole in a 1.5 mm wall of a 10 mm tube: no room for a bottom, wider than the bore.
  EXPECT_THROW(BuildScene("curved-holes", ResolveParams(ch, {{"radius", "10"},
                                                             {"wall", "1.5"},
                                                             {"min_diameter", "9.5"},
                                                             {"max_diameter", "9.5"}})),
               std::invalid_argument);
}

TEST(NewScenes, TruthJsonHasKindDepthFaceAndRimVisibility) {
  for (const std::string scene : {"tilted-plate", "curved-holes"}) {
    const SceneScans s =
        Small(scene, {{"width", "64"}, {"height", "48"}, {"spacing", "3"}, {"sampling", "1"}}, 2);
    const auto j = nlohmann::json::parse(TruthJson(s, {{"a.ply"}, "s.ply"}));
    EXPECT_EQ(j["camera"]["sampling"], "jittered");
    ASSERT_EQ(j["holes"].size(), s.setup.part.holes().size());
    ASSERT_EQ(j["scans"][0]["hole_rim_seen"].size(), s.setup.part.holes().size());
    for (const auto& h : j["holes"]) {
      EXPECT_EQ(h["kind"], h["through"].get<bool>() ? "through" : "blind");
      EXPECT_GT(h["depth"].get<double>(), 0);
      EXPECT_EQ(h["face"]["surface"], h["entry_surface"]);
      EXPECT_EQ(h["face"]["type"], scene == "tilted-plate" ? "plane" : "cylinder");
      if (scene == "curved-holes") {
        EXPECT_GE(h["face"]["radius"].get<double>(), 30);
      }
    }
  }
}

}  // namespace
}  // namespace castbench::generators
