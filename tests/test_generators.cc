// Synthetic castings and the structured-light camera model: the truth agrees with the points,
// labels match a small scene worked out by hand, scenes are deterministic, parameters are
// validated.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "algorithms/core/rng.h"
#include "generators/depth_camera.h"
#include "generators/part.h"
#include "generators/primitives.h"
#include "generators/scenes.h"
#include "generators/truth.h"

namespace castbench::generators {
namespace {

TEST(Primitives, BoxAndCylinderIntervals) {
  const auto box = Primitive::Box(Vec3(0, 0, -2.5), Eigen::Matrix3d::Identity(), Vec3(10, 10, 2.5));
  RayInterval r;
  ASSERT_TRUE(box.Intersect(Vec3(1, 1, 100), Vec3(0, 0, -1), &r));
  EXPECT_NEAR(r.t_in, 100, 1e-12);
  EXPECT_NEAR(r.t_out, 105, 1e-12);
  EXPECT_EQ(r.face_in, 5);   // +z
  EXPECT_EQ(r.face_out, 4);  // -z
  EXPECT_FALSE(box.Intersect(Vec3(11, 0, 100), Vec3(0, 0, -1), &r));
  EXPECT_NEAR(box.SignedDistance(Vec3(0, 0, -1)), 1, 1e-12);
  EXPECT_NEAR(box.SignedDistance(Vec3(13, 14, -1)), -5, 1e-12);

  const auto cyl = Primitive::Cylinder(Vec3(0, 0, 0), Vec3::UnitZ(), 2, 10);
  ASSERT_TRUE(cyl.Intersect(Vec3(-50, 0, 5), Vec3(1, 0, 0), &r));
  EXPECT_NEAR(r.t_in, 48, 1e-12);
  EXPECT_NEAR(r.t_out, 52, 1e-12);
  EXPECT_EQ(r.face_in, 0);
  ASSERT_TRUE(cyl.Intersect(Vec3(0.5, 0, 50), Vec3(0, 0, -1), &r));
  EXPECT_EQ(r.face_in, 2);
  EXPECT_NEAR(r.t_in, 40, 1e-12);
  EXPECT_NEAR(cyl.SignedDistance(Vec3(1, 0, 5)), 1, 1e-12);
  EXPECT_NEAR(cyl.SignedDistance(Vec3(5, 0, 14)), -5, 1e-12);
}

// A 20 x 20 x 5 mm plate, top at z = 0, one 4 mm through-hole at the centre, on a table at
// z = -5; the camera 100 mm above, 64 x 64 pixels of 0.5 mm at the top face, projector 20 mm
// along +x. Camera x = base x and camera y = base -y, so pixel (c, r) looks at
// x = (c - 31.5) * 0.5, y = -(r - 31.5) * 0.5 on the top face.
struct HandScene {
  Part part;
  Background table;
  CameraModel cam;
  Isometry3 T;
  HandScene() {
    part.AddSolid(Primitive::Box(Vec3(0, 0, -2.5), Eigen::Matrix3d::Identity(), Vec3(10, 10, 2.5)),
                  {"-x", "+x", "-y", "+y", "bottom", "top"});
    part.AddHole("h", Vec3::Zero(), Vec3::UnitZ(), 4, 5, true, part.SurfaceOf(0, 5));
    table.present = true;
    table.point = Vec3(0, 0, -5);
    cam.K = {64, 64, 200, 200, 32, 32};
    cam.working_distance = 100;
    cam.z_near = 50;
    cam.z_far = 200;
    cam.noise = 0;
    cam.outlier_rate = 0;
    cam.multipath_clusters = 0;
    cam.baseline = 20;
    T = LookAt(Vec3(0, 0, 100), Vec3::Zero(), -Vec3::UnitY());
  }
};

TEST(DepthCamera, HandWorkedLabels) {
  HandScene h;
  const int top = h.part.SurfaceOf(0, 5);
  const Scan s = ScanPart(h.part, h.table, h.cam, h.T, 1, 1);
  auto at = [&](int c, int r) { return static_cast<std::size_t>(r) * 64 + c; };
  // Through the hole onto the table: background, 105 mm deep.
  EXPECT_EQ(s.surface[at(31, 31)], -1);
  EXPECT_EQ(s.kind[at(31, 31)], PointKind::kBackground);
  EXPECT_NEAR(s.xyz[at(31, 31)].z(), 105, 1e-4);
  // x = 1.75: inside the hole, but the projector's ray to that table point (x = 1.84) crosses
  // the plate at x = 2.70 > 2: shadowed inside the bore.
  EXPECT_EQ(s.kind[at(35, 31)], PointKind::kInvalid);
  EXPECT_EQ(s.kind[at(28, 31)], PointKind::kBackground);  // x = -1.75: lit through the hole
  // x = 2.25: on the top face 0.26 mm from the rim (< 0.5 mm spacing): a boundary point.
  EXPECT_EQ(s.surface[at(36, 31)], top);
  EXPECT_EQ(s.boundary[at(36, 31)], 1);
  EXPECT_NEAR(s.xyz[at(36, 31)].z(), 100, 1e-4);
  // x = 4.25: 2.25 mm from the rim: interior.
  EXPECT_EQ(s.surface[at(40, 31)], top);
  EXPECT_EQ(s.boundary[at(40, 31)], 0);
  // x = -9.75: 0.25 mm from the plate's edge: boundary.
  EXPECT_EQ(s.surface[at(12, 31)], top);
  EXPECT_EQ(s.boundary[at(12, 31)], 1);
  // x = -10.75 on the table: the plate hides it from the projector at x = +20 (invalid, NaN).
  EXPECT_EQ(s.kind[at(10, 31)], PointKind::kInvalid);
  EXPECT_TRUE(std::isnan(s.xyz[at(10, 31)].x()));
  // x = -11.75: the projector's ray clears the plate edge: the table is seen.
  EXPECT_EQ(s.kind[at(8, 31)], PointKind::kBackground);
  // Right of the plate (x = 12.25) the table is lit directly.
  EXPECT_EQ(s.kind[at(56, 31)], PointKind::kBackground);
  EXPECT_EQ(s.valid, s.on_part + s.background);
}

TEST(DepthCamera, RangeLimits) {
  HandScene h;
  h.cam.z_far = 102;  // the table (105 mm) is out of range, the top face (100 mm) is not
  const Scan s = ScanPart(h.part, h.table, h.cam, h.T, 1, 1);
  EXPECT_EQ(s.kind[31 * 64 + 56], PointKind::kInvalid);
  EXPECT_EQ(s.kind[31 * 64 + 40], PointKind::kPart);
  EXPECT_EQ(s.background, 0u);
}

// An outer cylinder r = 10 along y through the origin, seen from 100 mm above (projector at
// x = +20). Pixel 31 meets the top at depth 90.0025; pixel 50 (x = 8.81) is seen at 56 deg by
// the camera and 55 deg by the projector: valid; pixel 12 (x = -9.42) is lit at 87 deg by
// the projector: grazing dropout; pixel 56 misses the cylinder.
TEST(DepthCamera, HandWorkedCylinder) {
  HandScene h;
  Part part;
  part.AddSolid(Primitive::Cylinder(Vec3(0, -20, 0), Vec3::UnitY(), 10, 40),
                {"side", "end0", "end1"});
  h.table.present = false;
  const Scan s = ScanPart(part, h.table, h.cam, h.T, 1, 1);
  const std::size_t row = 31 * 64;
  EXPECT_EQ(s.surface[row + 31], 0);
  EXPECT_NEAR(s.xyz[row + 31].z(), 100 - std::sqrt(100 - 0.225 * 0.225), 1e-4);
  EXPECT_EQ(s.boundary[row + 31], 0);
  EXPECT_EQ(s.kind[row + 50], PointKind::kPart);
  EXPECT_EQ(s.surface[row + 50], 0);
  EXPECT_EQ(s.kind[row + 12], PointKind::kInvalid);
  EXPECT_EQ(s.kind[row + 56], PointKind::kInvalid);
  const Vec3 p = h.T * s.xyz[row + 50].cast<double>();
  EXPECT_NEAR(std::hypot(p.x(), p.z()), 10, 1e-4);
}

TEST(DepthCamera, MultipathClustersFloatInsideBores) {
  HandScene h;
  Part deep;
  deep.AddSolid(Primitive::Box(Vec3(0, 0, -10), Eigen::Matrix3d::Identity(), Vec3(10, 10, 10)),
                {"-x", "+x", "-y", "+y", "bottom", "top"});
  deep.AddHole("bore", Vec3::Zero(), Vec3::UnitZ(), 8, 16, false, deep.SurfaceOf(0, 5));
  h.table.point = Vec3(0, 0, -20);  // under the block
  h.cam.multipath_clusters = 5;
  h.cam.multipath_radius = 1;
  h.cam.multipath_fill = 1;
  const auto clusters = DrawMultipathClusters(deep, h.cam, 3);
  ASSERT_EQ(clusters.size(), 5u);
  for (const auto& m : clusters) EXPECT_LT(deep.SignedDistance(m.center), -m.radius + 1e-9);
  const Scan s = ScanPart(deep, h.table, h.cam, h.T, 3, 2);
  std::size_t mp = 0;
  for (std::size_t i = 0; i < s.kind.size(); ++i) {
    if (s.kind[i] != PointKind::kMultipath) continue;
    ++mp;
    EXPECT_EQ(s.surface[i], -1);
    const Vec3 p = h.T * s.xyz[i].cast<double>();
    EXPECT_LT(deep.SignedDistance(p), 0);  // in the void, not in the material
    EXPECT_LT(p.z(), 0);                   // below the entry face
  }
  EXPECT_GT(mp, 0u);
}

struct SceneCase {
  std::string name;
  std::vector<std::pair<std::string, std::string>> params;
};

// Small images (same field of view) so the suite stays fast.
std::vector<SceneCase> SmallScenes() {
  return {
      {"paper-specimen",
       {{"width", "320"}, {"height", "256"}, {"spacing", "0.6"}, {"outliers", "0.01"}}},
      {"paper-specimen",
       {{"width", "320"},
        {"height", "256"},
        {"spacing", "0.6"},
        {"view_angle", "35"},
        {"views", "3"},
        {"holes", "6"},
        {"hole_diameter", "12"}}},
      {"paper-cylinders",
       {{"width", "200"}, {"height", "160"}, {"spacing", "1"}, {"noise", "0.05"}}},
      {"casting", {{"width", "320"}, {"height", "256"}, {"spacing", "0.6"}, {"multipath", "4"}}}};
}

TEST(Scenes, PointsAgreeWithTruth) {
  for (const auto& sc : SmallScenes()) {
    SCOPED_TRACE(sc.name);
    const auto params = ResolveParams(*FindScene(sc.name), sc.params);
    const SceneScans s = GenerateScene(BuildScene(sc.name, params, 11), 11, 2);
    const Part& part = s.setup.part;
    const CameraModel& cam = s.setup.camera;
    std::size_t on_part = 0, checked_holes = 0;
    for (const Scan& scan : s.scans) {
      ASSERT_EQ(scan.xyz.size(), static_cast<std::size_t>(scan.width) * scan.height);
      for (std::size_t i = 0; i < scan.xyz.size(); ++i) {
        const PointKind k = scan.kind[i];
        if (k == PointKind::kInvalid) {
          EXPECT_TRUE(std::isnan(scan.xyz[i].z()));
          continue;
        }
        const Vec3 p = scan.T_base_camera * scan.xyz[i].cast<double>();
        const double tol = 6 * DepthSigma(cam, scan.xyz[i].z()) * 1.2 + 2e-3;
        if (k == PointKind::kPart) {
          ++on_part;
          ASSERT_GE(scan.surface[i], 0);
          EXPECT_LE(part.DistanceToSurface(scan.surface[i], p), tol) << "pixel " << i;
        } else {
          EXPECT_EQ(scan.surface[i], -1);
          EXPECT_EQ(scan.boundary[i], 0);
        }
        if (k != PointKind::kOutlier) {
          EXPECT_LE(part.SignedDistance(p), tol) << "inside material";
        }
        // Nothing but labelled artefacts in a hole's mouth.
        for (const Hole& h : part.holes()) {
          const Vec3 v = p - h.center;
          const double along = v.dot(h.axis);
          const double radial = (v - along * h.axis).norm();
          if (std::abs(along) < 0.3 && radial < h.diameter / 2 - 0.3) {
            ++checked_holes;
            EXPECT_TRUE(k == PointKind::kOutlier || k == PointKind::kMultipath) << h.name;
            EXPECT_EQ(scan.surface[i], -1);
          }
        }
      }
    }
    EXPECT_GT(on_part, 1000u);
    (void)checked_holes;
  }
}

TEST(Scenes, SpecimenMatchesThePaper) {
  const auto params = ResolveParams(*FindScene("paper-specimen"), {});
  const SceneScans s = GenerateScene(BuildScene("paper-specimen", params), 1);
  ASSERT_EQ(s.scans.size(), 1u);
  // The paper's Figure 16 cloud has 920,688 points.
  EXPECT_NEAR(static_cast<double>(s.scans[0].on_part), 920688, 0.03 * 920688);
  const auto& holes = s.setup.part.holes();
  ASSERT_EQ(holes.size(), 9u);
  for (const Hole& h : holes) {
    EXPECT_EQ(h.diameter, 8);
    EXPECT_TRUE(h.through);
    EXPECT_NEAR(h.axis.z(), 1, 1e-12);
  }
  EXPECT_NEAR(holes[0].center.z(), 680, 1e-9);
}

TEST(Scenes, CylinderScansArePartialArcs) {
  const auto params = ResolveParams(*FindScene("paper-cylinders"),
                                    {{"width", "160"}, {"height", "128"}, {"spacing", "1.2"}});
  const SceneScans s = GenerateScene(BuildScene("paper-cylinders", params), 5);
  ASSERT_EQ(s.scans.size(), 5u);
  const Surface& cyl = s.setup.part.surfaces()[0];
  EXPECT_NEAR(cyl.radius, 156.734, 1e-12);
  EXPECT_NEAR(cyl.axis.dot(Vec3(59.6430, -158.7892, -985.2741).normalized()), 1, 1e-12);
  const Eigen::Matrix3d F = FrameFromZ(cyl.axis);
  for (const Scan& scan : s.scans) {
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < scan.xyz.size(); ++i) {
      if (scan.kind[i] != PointKind::kPart || scan.surface[i] != 0) continue;
      const Vec3 v = scan.T_base_camera * scan.xyz[i].cast<double>() - cyl.point;
      const double a = std::atan2(v.dot(F.col(1)), v.dot(F.col(0)));
      lo = std::min(lo, a), hi = std::max(hi, a);
    }
    const double span = (hi - lo) * 180 / 3.14159265358979;
    EXPECT_GT(span, 20);
    EXPECT_LT(span, 180);
  }
}

TEST(Scenes, DeterministicAndThreadIndependent) {
  const auto params =
      ResolveParams(*FindScene("casting"),
                    {{"width", "160"}, {"height", "128"}, {"spacing", "1.2"}, {"views", "2"}});
  const SceneSetup setup = BuildScene("casting", params);
  const auto a = GenerateScene(setup, 7, 1), b = GenerateScene(setup, 7, 2),
             c = GenerateScene(setup, 8, 2);
  for (std::size_t v = 0; v < a.scans.size(); ++v) {
    for (std::size_t i = 0; i < a.scans[v].xyz.size(); ++i) {
      const auto &p = a.scans[v].xyz[i], &q = b.scans[v].xyz[i];
      ASSERT_TRUE((p.array() == q.array()).all() || (std::isnan(p.z()) && std::isnan(q.z())));
      ASSERT_EQ(a.scans[v].surface[i], b.scans[v].surface[i]);
    }
  }
  bool differs = false;
  for (std::size_t i = 0; i < a.scans[0].xyz.size() && !differs; ++i) {
    differs = a.scans[0].xyz[i].allFinite() && c.scans[0].xyz[i].allFinite() &&
              a.scans[0].xyz[i] != c.scans[0].xyz[i];
  }
  EXPECT_TRUE(differs);
  // The casting's geometry follows the seed; the paper's does not.
  const auto g1 = BuildScene("casting", params, 1), g2 = BuildScene("casting", params, 2);
  EXPECT_NE(g1.part.holes()[0].center, g2.part.holes()[0].center);
  EXPECT_EQ(BuildScene("casting", params, 1).part.holes()[0].center, g1.part.holes()[0].center);
  const auto sp = ResolveParams(*FindScene("paper-specimen"), {});
  EXPECT_EQ(BuildScene("paper-specimen", sp, 1).part.holes()[0].center,
            BuildScene("paper-specimen", sp, 2).part.holes()[0].center);
}

TEST(Scenes, ParametersAreValidated) {
  const SceneInfo* spec = FindScene("paper-specimen");
  ASSERT_NE(spec, nullptr);
  EXPECT_EQ(FindScene("nope"), nullptr);
  EXPECT_THROW(ResolveParams(*spec, {{"colour", "1"}}), std::invalid_argument);
  EXPECT_THROW(ResolveParams(*spec, {{"noise", "abc"}}), std::invalid_argument);
  EXPECT_THROW(ResolveParams(*spec, {{"noise", "-1"}}), std::invalid_argument);
  EXPECT_THROW(ResolveParams(*spec, {{"holes", "2.5"}}), std::invalid_argument);
  EXPECT_THROW(ResolveParams(*spec, {{"spacing", "nan"}}), std::invalid_argument);
  EXPECT_THROW(BuildScene("nope", {}), std::invalid_argument);
  EXPECT_THROW(BuildScene("paper-specimen",
                          ResolveParams(*spec, {{"holes", "49"}, {"hole_diameter", "30"}})),
               std::invalid_argument);
  EXPECT_EQ(ResolveParams(*spec, {{"noise", "0.5"}}).at("noise"), 0.5);
}

// Boundary labels on the specimen's top face, recomputed from the plate's drawing: within one
// point spacing (depth / fx) of a hole rim or of the plate's edge.
TEST(Scenes, SpecimenBoundaryLabelsMatchTheDrawing) {
  const auto params = ResolveParams(*FindScene("paper-specimen"), {{"width", "320"},
                                                                   {"height", "256"},
                                                                   {"spacing", "0.6"},
                                                                   {"noise", "0"},
                                                                   {"outliers", "0"},
                                                                   {"view_angle", "20"}});
  const SceneScans s = GenerateScene(BuildScene("paper-specimen", params), 4);
  const Surface& top = s.setup.part.surfaces()[5];
  ASSERT_EQ(top.name, "plate/top");
  std::size_t border = 0, interior = 0;
  const Scan& scan = s.scans[0];
  for (std::size_t i = 0; i < scan.xyz.size(); ++i) {
    if (scan.kind[i] != PointKind::kPart || scan.surface[i] != top.id) continue;
    const Vec3 p = scan.T_base_camera * scan.xyz[i].cast<double>();
    const Vec3 v = p - top.point;
    double d = std::min(top.half_u - std::abs(v.x()), top.half_v - std::abs(v.y()));
    for (const Hole& h : s.setup.part.holes()) {
      d = std::min(d, (p - h.center).head<2>().norm() - h.diameter / 2);
    }
    const double spacing = scan.xyz[i].z() / s.setup.camera.K.fx;
    if (std::abs(d - spacing) < 1e-4) continue;  // float rounding at the threshold
    EXPECT_EQ(scan.boundary[i], d <= spacing ? 1 : 0) << "d " << d << " spacing " << spacing;
    (d <= spacing ? border : interior)++;
  }
  EXPECT_GT(border, 300u);
  EXPECT_GT(interior, 10 * border);
}

TEST(Scenes, HolesDoNotOverlap) {
  for (const std::string name : {"paper-specimen", "casting"}) {
    std::vector<std::pair<std::string, std::string>> over;
    if (name == "casting") over = {{"jitter", "1.5"}, {"placement", "20"}};
    const auto setup = BuildScene(name, ResolveParams(*FindScene(name), over), 9);
    const auto& holes = setup.part.holes();
    for (std::size_t i = 0; i < holes.size(); ++i) {
      for (std::size_t j = i + 1; j < holes.size(); ++j) {
        if (holes[i].entry_surface != holes[j].entry_surface) continue;
        EXPECT_GT((holes[i].center - holes[j].center).norm(),
                  (holes[i].diameter + holes[j].diameter) / 2 + 1)
            << name << " " << holes[i].name << " " << holes[j].name;
      }
    }
  }
}

TEST(Scenes, TruthJsonHasFeaturesAndPoses) {
  const auto params =
      ResolveParams(*FindScene("casting"), {{"width", "64"}, {"height", "48"}, {"spacing", "3"}});
  const SceneScans s = GenerateScene(BuildScene("casting", params), 2);
  const auto j =
      nlohmann::json::parse(TruthJson(s, {{"a.ply", "b.ply", "c.ply", "d.ply"}, "s.ply"}));
  EXPECT_EQ(j["scene"], "casting");
  EXPECT_EQ(j["holes"].size(), 4u + 3u + 1u + 4u);  // flange, radial, boss, bores
  int inner = 0, outer = 0;
  for (const auto& c : j["cylinders"]) (c["kind"] == "inner" ? inner : outer)++;
  EXPECT_EQ(inner, 12);
  EXPECT_EQ(outer, 2);
  EXPECT_EQ(j["scans"].size(), 4u);
  for (std::size_t v = 0; v < s.setup.views.size(); ++v) {
    const auto& view = s.setup.views[v];
    EXPECT_TRUE((view.T_base_flange * s.setup.T_flange_camera).isApprox(view.T_base_camera, 1e-12));
    EXPECT_NEAR(j["scans"][v]["T_base_camera"][0][3].get<double>(),
                view.T_base_camera.translation().x(), 1e-9);
  }
  for (const auto& h : j["holes"]) {
    const Vec3 a(h["axis"][0], h["axis"][1], h["axis"][2]);
    EXPECT_NEAR(a.norm(), 1, 1e-12);
    // The axis points out of the material: just outside the entry face there is no material.
    const Vec3 c(h["center"][0], h["center"][1], h["center"][2]);
    EXPECT_LT(s.setup.part.SignedDistance(c + 0.5 * a), 0);
    EXPECT_LT(s.setup.part.SignedDistance(c - 0.5 * a), 0);  // and the hole is open below
    EXPECT_LT(s.setup.part.DistanceToSurface(h["entry_surface"], c), 1e-9);
  }
}

}  // namespace
}  // namespace castbench::generators
