// Hole extraction: a generated plate (every hole found, errors within the targets),
// the hand-made plate, and degenerate input reported cleanly.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "algorithms/core/rng.h"
#include "algorithms/holes/geometry.h"
#include "algorithms/holes/holes.h"
#include "algorithms/normals/normals.h"
#include "algorithms/spatial/grid.h"
#include "benchmarks/fit4cad_holes.h"
#include "benchmarks/holes_accuracy.h"
#include "datasets/fit4cad.h"
#include "generators/depth_camera.h"
#include "generators/scenes.h"
#include "tests/plate_sampler.h"
#include "tests/test_util.h"

namespace castbench {
namespace {

using testing::SamplePlate;

TEST(Holes, HandMadePlateOneHole) {
  const auto s = SamplePlate(10, 0.1, 3, 0.005, 0.0, 0, 4);
  const auto r = holes::DetectHoles(s.points);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  ASSERT_EQ(r.holes.size(), 1u) << r.summary.message;
  EXPECT_LT(r.holes[0].center.head<2>().norm(), 0.02);
  EXPECT_NEAR(r.holes[0].center.z(), 5.0, 0.01);
  EXPECT_NEAR(r.holes[0].diameter, 6.0, 0.03);
  EXPECT_GT(std::abs(r.holes[0].axis.z()), 0.99999);
}

// A sampling with samples on the edge itself (a CAD model's mesh vertices, as in Fit4CAD's
// clouds): rings of radius R + k h about the hole, a sample every h along each, turned by a
// random phase per ring. The rim is the ring on the edge, which fits its circle exactly: no
// bias to remove (the calibrated correction alone took 2 f h = 0.21 mm off the diameter). On
// the plate sampled as a jittered lattice the full correction stays.
TEST(Holes, NoRimBiasWhereTheSamplesLieOnTheEdge) {
  const double R = 3.5, h = 0.2;
  Rng rng(23);
  Points3 P;
  for (int k = 0; k * h <= 12; ++k) {
    const double rho = R + k * h;
    const int n = static_cast<int>(std::ceil(2 * 3.141592653589793 * rho / h));
    const double phase = rng.Uniform(0, 1);
    for (int i = 0; i < n; ++i) {
      const double t = 2 * 3.141592653589793 * (i + phase) / n;
      P.emplace_back(rho * std::cos(t), rho * std::sin(t), 5.0);
    }
  }
  const auto r = holes::DetectHoles(P);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  ASSERT_EQ(r.holes.size(), 1u) << r.summary.message;
  EXPECT_NEAR(r.holes[0].diameter, 2 * R, 0.01);
  EXPECT_LT(r.holes[0].center.head<2>().norm(), 0.01);
  // A jittered sampling has a rim bias, and the cap leaves the calibrated correction whole.
  const auto s = SamplePlate(10, h, R, 0.01, 0.5, 0, 5);
  holes::Options calibrated;
  calibrated.rim_bias = holes::RimBiasMode::kCalibrated;
  const auto j = holes::DetectHoles(s.points, calibrated);
  ASSERT_EQ(j.holes.size(), 1u) << j.summary.message;
  const double removed = (j.holes[0].diameter_uncorrected - j.holes[0].diameter) / 2;
  EXPECT_GT(removed, holes::DefaultBiasFraction() * j.holes[0].spacing);
  EXPECT_NEAR(j.holes[0].diameter, 2 * R, 0.03);
  // The default (RimBiasMode::kAuto) measures the bias, but a lone hole keeps the calibration.
  const auto a = holes::DetectHoles(s.points);
  ASSERT_EQ(a.holes.size(), 1u) << a.summary.message;
  EXPECT_TRUE(std::isfinite(a.holes[0].rim_bias_measured));
  EXPECT_EQ(a.summary.rim_bias_holes, 1);
  EXPECT_EQ(a.summary.rim_bias_weight, 0);
  EXPECT_EQ(a.holes[0].diameter, j.holes[0].diameter);
}

// Fit4CAD's clouds (data this project did not make) list the points on the edges between faces
// under each face, so a hole's rim samples lie on its edge. On the six clouds whose holes the
// pipeline finds there (PC2, PC8, PC18, PC22, PC32, PC38: 13 holes, 3 of them sized from the
// rim), every hole matches a cylinder of the cloud's truth (its axis within 0.2 of the centre
// and 5 degrees) and its radius to 0.01. Without the cap on the rim-bias correction, the
// rim-sized holes of PC8 and PC18 came out 0.46 and 0.25 short in radius. PC32's bore through
// a 20 mm block and PC38's four through an L-bracket's 4.8 mm plates are seen from both
// mouths: each was reported twice, and PC38's from the rim at up to 0.55 mm off in diameter
// (the plate's far face within the face fit's slab; the walls, sampled whole, carry normals
// blended with the faces' and were not found); now once each, sized from the wall between the
// mouths. A fillet's crease 0.8 mm beyond PC18's 6.4 mm hole joined its rim (RMS 0.58 mm):
// the robust refit of the cutter's circle drops it. PC1's 7.9 mm bore, sampled at 0.65 mm, has
// wall normals blended across it by pca_cells' 5.8 mm block: sized from its rim it came out
// 0.56 mm wide; its wall samples, their normals taken again from their neighbours, size it.
TEST(Holes, Fit4CadHolesToTheirCylinders) {
  const std::string dir = testing::DataDir() + "/fit4cad/training";
  std::size_t holes_found = 0, from_rim = 0;
  for (const char* name : {"PC1", "PC2", "PC8", "PC18", "PC22", "PC32", "PC38"}) {
    const datasets::Fit4CadCloud c = datasets::ReadFit4Cad(dir, name);
    const auto r = holes::DetectHoles(c.points);
    ASSERT_TRUE(IsUsable(r.summary.termination)) << name << ": " << r.summary.message;
    EXPECT_GE(r.holes.size(), 1u) << name;
    for (const auto& h : r.holes) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& p : c.primitives) {
        if (p.type != "Cylinder") continue;
        const double off = (h.center - p.point).cross(p.axis).norm();
        const double deg = normals::AngleDeg(h.axis, p.axis, true);
        if (off <= 0.2 && deg <= 5) best = std::min(best, std::abs(h.diameter / 2 - p.radius));
      }
      EXPECT_LE(best, 0.01) << name << ": hole of diameter " << h.diameter << " at "
                            << h.center.transpose() << " (" << h.axis_source << ")";
      // Its rim, also where the mouth kept for a bore is the one found second.
      EXPECT_GE(h.rim.size(), 24u) << name << ": hole at " << h.center.transpose();
      ++holes_found;
      from_rim += h.axis_source == "face";
    }
  }
  EXPECT_EQ(holes_found, 14u);
  EXPECT_EQ(from_rim, 2u);
}

// The suite on two of those clouds: the through holes the truth derives (a cylinder sampled all
// round with nothing within 0.9 of its radius along it) are PC2's two of radius 1.5 and PC32's
// of 4, 6 and 4; the pipeline finds each to its radius, and PCL's angle criterion finds none
// (the bore wall is sampled, so the rim is a crease, not a gap in the cloud).
TEST(Holes, Fit4CadHolesSuite) {
  const std::string dir = testing::DataDir() + "/fit4cad/training";
  const auto pc32 = bench::Fit4CadThroughHoles(datasets::ReadFit4Cad(dir, "PC32"));
  ASSERT_EQ(pc32.size(), 3u);
  std::vector<double> radii;
  for (const auto& h : pc32) radii.push_back(h.radius);
  std::sort(radii.begin(), radii.end());
  EXPECT_NEAR(radii[0], 4, 1e-6);
  EXPECT_NEAR(radii[1], 4, 1e-6);
  EXPECT_NEAR(radii[2], 6, 1e-6);
  const auto recs = bench::RunFit4CadHolesSuite(dir, {}, {"PC2", "PC32"}, nullptr);
  ASSERT_EQ(recs.size(), 4u);
  for (const auto& r : recs) {
    EXPECT_EQ(r.Metric("expected"), r.dataset == "fit4cad_PC2" ? 2 : 3) << r.dataset;
    if (r.method == "castbench") {
      EXPECT_EQ(r.Metric("found"), r.Metric("expected")) << r.dataset;
      EXPECT_EQ(r.Metric("precision"), 1.0) << r.dataset;
      EXPECT_LT(r.Metric("radius_err_max"), 1e-3) << r.dataset;
      EXPECT_LT(r.Metric("axis_deg_max"), 0.1) << r.dataset;
    } else {
      EXPECT_EQ(r.method, "pcl_peer");
      EXPECT_EQ(r.Metric("found"), 0) << r.dataset;
    }
  }
  EXPECT_THROW(bench::RunFit4CadHolesSuite(dir, {"no_such"}, {"PC2"}, nullptr), UnknownNameError);
}

// A drilled plate sampled on both faces and all down its bore, as a CAD model's mesh or a
// merged scan samples it: faces z = z0 and z0 - T on [-10, 10] x [-10, y_max] (a lattice of h)
// less the hole of radius R about the z axis, and the bore wall between them (rings h apart in
// depth, a sample every h along each). With `flange`, a face y = y_max hangs 40 mm from the
// bottom face beside the hole, its normals across the hole's axis like the bore wall's.
Points3 DrilledPlate(double z0, double T, double R, double h, double y_max, bool flange) {
  Points3 P;
  const int n = static_cast<int>(std::floor(20 / h));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = -10 + i * h, y = -10 + j * h;
      if (y > y_max || std::hypot(x, y) < R) continue;
      P.emplace_back(x, y, z0);
      P.emplace_back(x, y, z0 - T);
    }
  const int around = static_cast<int>(std::ceil(2 * 3.141592653589793 * R / h));
  for (int k = 1; k * h < T; ++k)
    for (int i = 0; i < around; ++i) {
      const double t = 2 * 3.141592653589793 * (i + 0.5 * (k % 2)) / around;
      P.emplace_back(R * std::cos(t), R * std::sin(t), z0 - k * h);
    }
  if (flange)
    for (int i = 0; i <= n; ++i)
      for (int k = 1; k * h <= 40; ++k) P.emplace_back(-10 + i * h, y_max, z0 - T - k * h);
  return P;
}

// Both mouths of a bore sampled whole give one hole, through, its axis and diameter from the
// wall between them (their normals blend with the faces' over the normal estimator's
// neighbourhood, so the wall is taken by its distance from the axis). The flange beside it,
// whose normals also lie across the axis, used to count as wall above the top face and turned
// the axis into the material: the wall was then looked for in the air and not found. On a
// 1.5 mm sheet the far mouth's edge samples are not marked (the normals' neighbourhood spans
// the sheet), its rim comes out 1.5 mm wide, and it used to stand as a second hole.
TEST(Holes, BothMouthsOfABoreSampledWholeAreOneHole) {
  const double R = 3, h = 0.25;
  // (A flange beside the 1.5 mm sheet's far mouth keeps that mouth from closing at all.)
  for (const auto& [T, flange] : {std::pair{3.0, false}, {3.0, true}, {1.5, false}}) {
    const Points3 P = DrilledPlate(0, T, R, h, flange ? 6 : 10, flange);
    const auto r = holes::DetectHoles(P);
    ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
    ASSERT_EQ(r.holes.size(), 1u) << "T " << T << " flange " << flange << ": " << r.summary.message;
    const auto& hole = r.holes[0];
    EXPECT_EQ(hole.kind, holes::HoleKind::kThrough);
    EXPECT_EQ(hole.axis_source, "wall");
    EXPECT_GE(hole.rim.size(), 24u) << "the kept mouth's rim";
    EXPECT_NEAR(hole.diameter, 2 * R, 0.01) << "T " << T << " flange " << flange;
    EXPECT_LT(hole.center.head<2>().norm(), 0.01);
    // At either mouth, the axis out of the material.
    const bool top = std::abs(hole.center.z()) < 0.01;
    EXPECT_TRUE(top || std::abs(hole.center.z() + T) < 0.01) << hole.center.transpose();
    EXPECT_GT(top ? hole.axis.z() : -hole.axis.z(), 0.99999) << hole.axis.transpose();
  }
}

// Two plates drilled in line, 7 mm apart (a clevis): their mouths are coaxial and of one size,
// and the outer two are back to back, but no wall joins them across the gap: two holes.
TEST(Holes, TwoPlatesDrilledInLineAreTwoHoles) {
  const double R = 3, h = 0.25;
  Points3 P = DrilledPlate(0, 3, R, h, 10, false);
  const Points3 Q = DrilledPlate(-10, 3, R, h, 10, false);
  P.insert(P.end(), Q.begin(), Q.end());
  const auto r = holes::DetectHoles(P);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  ASSERT_EQ(r.holes.size(), 2u) << r.summary.message;
  const double z0 = r.holes[0].center.z(), z1 = r.holes[1].center.z();
  EXPECT_GT(std::abs(z0 - z1), 6.9) << z0 << " " << z1;
  for (const auto& hole : r.holes) EXPECT_NEAR(hole.diameter, 2 * R, 0.02);
}

// holes_anywhere's `scene` at `spacing` mm (0.3 by default) with 0.3 % outliers, its instance
// `instance` (the first by default) of catalogue seed `catalogue`, seen at `tilt` degrees with
// `noise` mm and `sampling`.
generators::SceneScans AnywhereScene(const std::string& scene, const char* tilt, const char* noise,
                                     const char* sampling, std::uint64_t catalogue,
                                     std::uint64_t instance = 0, const char* spacing = "0.3") {
  const auto* info = generators::FindScene(scene);
  const auto params = generators::ResolveParams(*info, {{"spacing", spacing},
                                                        {"noise", noise},
                                                        {"outliers", "0.003"},
                                                        {"view_angle", tilt},
                                                        {"sampling", sampling}});
  const std::uint64_t seed = DeriveSeed(catalogue, "holes_anywhere/" + scene, instance);
  return generators::GenerateScene(generators::BuildScene(scene, params, seed), seed);
}

generators::SceneScans SteepTiltedPlate(const char* tilt, const char* noise, const char* sampling,
                                        std::uint64_t catalogue) {
  return AnywhereScene("tilted-plate", tilt, noise, sampling, catalogue);
}

// A gap of a few missing samples in a sparse sampling is rimmed like a small hole: on a tilted
// plate seen at 60 degrees by the line scanner (0.3 mm, 0.05 mm noise; the holes_anywhere case
// of catalogue seed 12), a "hole" of 2.6 mm in a face sampled at 0.66 mm, far from every true
// hole. A hole spans at least min_diameter_spacings (5) of its face's spacings; the true holes
// are all still found.
TEST(Holes, NoHoleFromAGapInASparseSampling) {
  const auto scans = SteepTiltedPlate("60", "0.05", "2", 12);
  const Points3 P = generators::Splice(scans).points;
  const auto& truth = scans.setup.part.holes();
  auto count = [&](const holes::Options& o, std::size_t* matched) {
    const auto r = holes::DetectHoles(P, o);
    EXPECT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
    std::size_t unmatched = 0;
    *matched = 0;
    for (const auto& h : r.holes) {
      bool near = false;
      for (const auto& t : truth) near = near || (h.center - t.center).norm() < t.diameter / 4;
      (near ? *matched : unmatched) += 1;
    }
    return unmatched;
  };
  std::size_t expected = 0;
  for (const auto& t : truth)
    expected += generators::RimVisibility(scans.setup.part, scans.setup.camera,
                                          scans.setup.views.at(0).T_base_camera, t) >= 0.98;
  holes::Options o;
  std::size_t matched = 0;
  EXPECT_EQ(count(o, &matched), 0u);
  EXPECT_GE(matched, expected);
  o.min_diameter_spacings = 0;
  std::size_t matched0 = 0;
  EXPECT_GE(count(o, &matched0), 1u) << "the gap should be rimmed without the gate";
  EXPECT_EQ(matched0, matched);
}

// DetectHoles on a scene's one view, its camera the viewpoint (set in *o).
holes::Result DetectFromItsCamera(const generators::SceneScans& scans, holes::Options* o) {
  o->viewpoint = scans.setup.views.at(0).T_base_camera.translation();
  return holes::DetectHoles(generators::Splice(scans).points, *o);
}

// The other side of that gate: a true hole as narrow. On the tilted plate seen at 70 degrees
// (0.3 mm lattice, 0.01 mm noise; the holes_anywhere case of catalogue seed 11), the 6 mm
// hole's face is sampled at 1.3 mm, so it spans under 5 of its spacings; its far wall shows
// just below the edge (about 80 samples down to 2 mm), and that keeps it. A gap in a face has
// nothing under its edge.
TEST(Holes, NarrowHoleKeptWhereItsWallShows) {
  const auto scans = SteepTiltedPlate("70", "0.01", "0", 11);
  holes::Options o;
  const auto r = DetectFromItsCamera(scans, &o);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  std::size_t matched = 0, narrow = 0;
  for (const auto& t : scans.setup.part.holes()) {
    for (const auto& h : r.holes) {
      if ((h.center - t.center).norm() >= t.diameter / 4) continue;
      ++matched;
      if (h.diameter < o.min_diameter_spacings * h.spacing) {
        ++narrow;
        EXPECT_NEAR(t.diameter, 6.0, 0.01);
        // Sized from a rim of samples 1.3 mm apart: to within 0.4 of a spacing.
        EXPECT_NEAR(h.diameter, t.diameter, 0.4 * h.spacing);
        EXPECT_GT(h.axis.dot(Vec3(*o.viewpoint - h.center)), 0);
      }
    }
  }
  EXPECT_EQ(matched, r.holes.size()) << "no false hole";
  EXPECT_EQ(matched, scans.setup.part.holes().size());
  EXPECT_EQ(narrow, 1u);
}

// Every hole of a steep scan whose rim is seen but `missed`, matched and sized to `tol_mm`,
// with no false hole: the cases below are holes_anywhere's, of catalogue seed 12.
void ExpectHolesSized(const generators::SceneScans& scans, double tol_mm, std::size_t missed) {
  holes::Options o;
  const auto r = DetectFromItsCamera(scans, &o);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  std::size_t matched = 0, expected = 0;
  for (const auto& t : scans.setup.part.holes()) {
    const bool seen = generators::RimVisibility(scans.setup.part, scans.setup.camera,
                                                scans.setup.views.at(0).T_base_camera, t) >= 0.98;
    expected += seen;
    for (const auto& h : r.holes) {
      if ((h.center - t.center).norm() >= t.diameter / 4) continue;
      ++matched;
      EXPECT_NEAR(h.diameter, t.diameter, tol_mm) << "hole of " << t.diameter << " mm";
    }
  }
  EXPECT_EQ(matched, r.holes.size()) << "no false hole";
  EXPECT_EQ(matched + missed, expected);
}

// Seen at 60 degrees by the line scanner (0.3 mm, 0.01 mm noise), grazing dropouts thin the
// face, and a 16.6 mm hole's rim component also holds the lower edge of its wall's lit part,
// 3 to 5 mm below the face (about 250 samples). Projected into the rim's plane with the rest,
// they drew the rim's RANSAC circle 1 mm off and its rim stayed open (closure 0.74): a circle
// in space now takes only its plane's inliers. Its cutter fit then held 16 samples of a
// neighbour's rim 2.5 to 3 mm outward (RMS 0.77 mm against a gate of 0.61): the RANSAC circle
// of the samples gives the fit a second chance. Before, 7 of 8 holes were found.
TEST(Holes, SteepLineScanRimTakesItsFaceAlone) {
  ExpectHolesSized(SteepTiltedPlate("60", "0.01", "2", 12), 0.05, 0);
}

// Seen at 70 degrees (0.3 mm lattice, 0.01 mm noise), the first coarse pass found a 14.5 mm
// hole from a rim a step off in the sparse face, too far to gather the wall (centre 0.78 mm
// and diameter 1.1 mm off); the next pass found it again from its wall, exactly, and was
// dropped as known. A hole found again with its axis from the wall now replaces the one
// found from its rim alone. The 3.2 mm hole stays missed: grazing dropouts leave its face
// about 1 mm apart there, so it spans 3 spacings and its rim is a few scattered samples.
TEST(Holes, HoleFoundAgainFromItsWallReplacesTheRimsFind) {
  ExpectHolesSized(SteepTiltedPlate("70", "0.01", "0", 12), 0.05, 1);
}

// Seen at 70 degrees (0.3 mm jittered samples, 0.01 mm noise; catalogue seed 11), the 6 mm
// and 8.7 mm holes' faces are sampled about 1 mm apart. Their rim components are the outline
// of the far wall seen through the mouth (its top crease and the lower edge of what the near
// rim lets be seen, 2 mm down), whose circle leans 53 degrees into the bore, 1.4 mm off, and
// stays open; the near edge shows no boundary point on the true circle over half the turn.
// The wall below the face places each hole (its cylinder 0.02 mm off on the 6 mm one), and
// the face beyond the circle, sector by sector, closes its rim. Before, 6 of 8 were found.
TEST(Holes, OpenArcPlacedByItsWall) {
  ExpectHolesSized(SteepTiltedPlate("70", "0.01", "1", 11), 0.05, 0);
}

// Seen at 70 degrees (0.3 mm lattice, 0.01 mm noise; catalogue seed 14), the 6.3 mm hole
// was found from its rim, 1.27 mm short and its centre 0.25 mm off: no wall was fitted in the
// window about its open arcs' circle, though 53 wall samples lie within 0.12 mm of its
// radius (gathered about the truth). On the same hole at 0.05 mm noise the arcs' circles
// have about half its radius, centred 2.5 - 3 mm off, and that window held 6 and 11 wall
// samples. The wall is looked for again within 2 r + 4 mm of the arc's samples, their RANSAC
// circle in the face the fit's start.
TEST(Holes, WallFoundAboutAnArcFarOffItsCircle) {
  const auto scans = SteepTiltedPlate("70", "0.01", "0", 14);
  holes::Options o;
  const auto r = DetectFromItsCamera(scans, &o);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  std::size_t six = 0;
  for (const auto& t : scans.setup.part.holes()) {
    if (std::abs(t.diameter - 6.32) > 0.01) continue;
    ++six;
    std::size_t matched = 0;
    for (const auto& h : r.holes) {
      if ((h.center - t.center).norm() >= t.diameter / 4) continue;
      ++matched;
      EXPECT_NEAR(h.diameter, t.diameter, 0.05);
      EXPECT_LT((h.center - t.center).norm(), 0.05);
      EXPECT_NE(h.axis_source.find("wall"), std::string::npos) << h.axis_source;
      EXPECT_GT(h.axis.dot(t.axis), 0.99);
    }
    EXPECT_EQ(matched, 1u);
  }
  EXPECT_EQ(six, 1u);
}

// Seen at 70 degrees (0.3 mm jittered samples, 0.01 mm noise; catalogue seed 13), a 3.7 mm
// hole shows about 12 wall samples, too few to place it. Its rim component joins the far
// edge's crease to the lower edge of that wall: the circle leans 55 degrees from the face and
// lies 0.8 mm deep, and its samples see no face outward. Its samples on the face give the
// circle again, in the face, and the boundary points on that circle close the rim. The hole
// is sized from a rim of samples about 1 mm apart, to within a tenth of a millimetre; before,
// it was missed.
TEST(Holes, LeaningRimCircleRefittedInItsFace) {
  ExpectHolesSized(SteepTiltedPlate("70", "0.01", "1", 13), 0.1, 0);
}

// Every hole of `scans` found from its camera, and no false hole; the hole of `diameter`
// (within 0.01 mm) found with its centre within `max_centre` mm.
void ExpectAllFoundWithin(const generators::SceneScans& scans, double diameter, double max_centre) {
  holes::Options o;
  const auto r = DetectFromItsCamera(scans, &o);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  std::size_t matched = 0;
  bool named_found = false;
  for (const auto& t : scans.setup.part.holes())
    for (const auto& h : r.holes) {
      if ((h.center - t.center).norm() >= t.diameter / 4) continue;
      ++matched;
      if (std::abs(t.diameter - diameter) < 0.01) {
        named_found = true;
        EXPECT_LT((h.center - t.center).norm(), max_centre);
      }
    }
  EXPECT_TRUE(named_found) << "the hole of " << diameter << " mm";
  EXPECT_EQ(matched, r.holes.size()) << "no false hole";
  EXPECT_EQ(matched, scans.setup.part.holes().size());
}

// A rim that closes but is bare, because its circle leans from a curved face: holes_anywhere's
// curved body (radius 62 mm) seen at 30 degrees, 0.3 mm lattice, 0.05 mm noise (catalogue
// seed 52, instance 1). Its 4.05 mm blind hole's rim circle came out 17 degrees off the face
// normal, 0.35 mm off-centre and 0.25 mm wide in radius, and its samples mostly saw no face
// outward: the hole was missed. Refitted in its face it is found, its centre 0.11 mm off and
// its diameter 0.29 mm short (the cloud's spacing and noise estimates are 0.37 and 0.07 mm),
// and the other five are found as before, with no false hole.
TEST(Holes, BareRimRefittedInItsCurvedFace) {
  ExpectAllFoundWithin(AnywhereScene("curved-holes", "30", "0.05", "0", 52, 1), 4.05, 0.15);
}

// Open arcs keep their circles for the gathering: on holes_anywhere's tilted plate at 70
// degrees (lattice, 0.01 mm noise, catalogue seed 52, instance 3) the rims about a 4.63 mm and
// a 7.21 mm hole are open arcs already in their face (leaning under a degree); refitted in it,
// their circles moved, the 4.63 mm hole was lost and the 7.21 mm one came out 0.39 mm off.
// All eight are found.
TEST(Holes, OpenArcsKeepTheirCirclesForTheGathering) {
  ExpectAllFoundWithin(AnywhereScene("tilted-plate", "70", "0.01", "0", 52, 3), 7.21, 0.1);
}

// Rims as sparse as their holes' sampling allows: on holes_anywhere's tilted plate at 70
// degrees (jittered, 0.05 mm noise, catalogue seed 12; the face's local spacing about the
// holes 0.67 - 1.1 mm) the rim of a 3.18 mm blind hole holds 34 samples but its components
// fewer than the 24 min_rim_points once was (the narrowest hole min_diameter_spacings allows
// has a rim of about 16). And a coarse pass does not let a sparse stretch of a rim take it: a
// component of 17 samples on the 16.6 mm hole's rim was found as that hole, then dropped
// for its rim's density after taking its samples, and the rim of 104 that found the hole
// before no longer closed. All eight found, the 16.6 mm one within 0.05 mm.
TEST(Holes, SparseRimsAtASteepView) {
  ExpectAllFoundWithin(AnywhereScene("tilted-plate", "70", "0.05", "1", 12), 16.6, 0.05);
}

// A hole's rim points are used, not the whole of every rim component they touch. On
// holes_anywhere's tilted plate at 70 degrees (jittered, 0.05 mm noise, catalogue seed 61) a
// component joins part of a 17.2 mm hole's rim to part of a 3.99 mm one's, 14 mm from its
// centre; found first, the large hole used the component up, the small hole's refit in its
// face found 22 of its 31 rim samples, and it was lost. All eight are found (the small hole
// from its rim alone, its centre 0.23 mm off: its face is sampled about 0.82 mm apart).
TEST(Holes, ASmallHoleBesideALargeOneKeepsItsRim) {
  ExpectAllFoundWithin(AnywhereScene("tilted-plate", "70", "0.05", "1", 61), 3.99, 0.3);
}

// A rim closed at a notch of a face's outline is no hole: the face is not all round it. On
// holes_anywhere's tilted plate at 30 degrees (catalogue seed 62) coarse passes closed rims on
// the table, at notches of the outline of what the plate leaves seen of it: a 5.26 mm "hole"
// (lattice, 0.01 mm noise, instance 0) and a 7.33 mm one (jittered, 0.05 mm, instance 1); 145
// and 185 degrees of their turns hold no face sample, rim or wall. Each cloud's eight holes are
// found and nothing else.
TEST(Holes, ANotchInTheOutlineIsNoHole) {
  const auto notch = AnywhereScene("tilted-plate", "30", "0.01", "0", 62);
  ExpectAllFoundWithin(notch, notch.setup.part.holes()[0].diameter, 0.05);
  const auto far = AnywhereScene("tilted-plate", "30", "0.05", "1", 62, 1);
  ExpectAllFoundWithin(far, far.setup.part.holes()[0].diameter, 0.05);
}

// A gap beside a crease is no hole: the material's side of a narrow hole shows its wall under
// the mouth's edge and nothing beyond it. On holes_anywhere's tilted plate at 15 degrees (0.2 mm,
// line scanner, 0.05 mm noise, catalogue seed 73) the plate's side face is seen at 82 degrees,
// its samples about 1 mm apart, and a gap in it touching the edge to the top face was a 3.03 mm
// "hole": the top face lies under its mouth's edge (86 samples) and beyond it (131). The
// cloud's eight holes are found and nothing else.
TEST(Holes, AGapBesideACreaseIsNoHole) {
  const auto scans = AnywhereScene("tilted-plate", "15", "0.05", "2", 73, 0, "0.2");
  ExpectAllFoundWithin(scans, scans.setup.part.holes()[0].diameter, 0.05);
}

// Every hole of `scans` found from its camera, nothing else, each on a cylinder face, its
// centre within 0.05 mm and its axis within 0.2 degrees of the truth.
void ExpectEveryHoleOnItsCylinderFace(const generators::SceneScans& scans) {
  holes::Options o;
  const auto r = DetectFromItsCamera(scans, &o);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  std::size_t matched = 0;
  for (const auto& t : scans.setup.part.holes())
    for (const auto& h : r.holes) {
      if ((h.center - t.center).norm() >= t.diameter / 4) continue;
      ++matched;
      EXPECT_EQ(h.face, holes::FaceKind::kCylinder);
      EXPECT_LT((h.center - t.center).norm(), 0.05) << "hole of " << t.diameter << " mm";
      EXPECT_LT(normals::AngleDeg(h.axis, t.axis), 0.2) << "hole of " << t.diameter << " mm";
    }
  EXPECT_EQ(matched, r.holes.size()) << "no false hole";
  EXPECT_EQ(matched, scans.setup.part.holes().size());
}

// A shallow patch of a curved face is fitted as its body: on holes_anywhere's curved body at 30
// degrees (0.2 mm, jittered, 0.03 mm noise, catalogue seed 82), the annulus of a 9.0 mm hole
// seen at 65 degrees (8 mm of a 61 mm body) was fitted as a cylinder of 86.5 mm at an RMS of
// 0.082 mm, where the quadric height field fits to 0.015 mm: its centre lay 0.28 mm deep and
// its axis 0.37 degrees off. Refitted from the quadric's start (61.2 mm, 0.015 mm), every
// hole's face is a cylinder and every hole is placed to 0.05 mm and 0.2 degrees.
TEST(Holes, AShallowCurvedPatchIsFittedAsItsBody) {
  ExpectEveryHoleOnItsCylinderFace(AnywhereScene("curved-holes", "30", "0.03", "1", 82, 0, "0.2"));
}

// Options::rim_bias measures the rim bias on the hole's own sampling (virtual holes cut into
// its face): on tilted plates seen head-on at 0.2 mm with 0.03 mm noise (catalogue seed 5,
// instance 0; 8 holes), the mean signed diameter error of the holes measured (kMeasured) lies
// within 0.012 mm for the lattice, jittered samples and the line scanner (-0.002, -0.0085,
// -0.006). The calibrated f(h) x h, fitted on lattice plates, corrects the other two samplings
// by about 0.02 mm too much (-0.022, -0.024; over three instances -0.025 and -0.021 mm,
// measured -0.0075 and -0.0013). The default (kAuto) keeps the calibration on the lattice it
// was fitted on (the measured fraction departs from it by 0.001, under its residual) and
// takes 0.46 and 0.52 of the measured departure (-0.035 and -0.036) on the other two
// (-0.016 and -0.015 mm): the departure's share beyond the calibration's residual and the
// measurement's own error.
TEST(Holes, RimBiasMeasuredOnTheHolesOwnSampling) {
  using holes::RimBiasMode;
  for (const char* sampling : {"0", "1", "2"}) {
    SCOPED_TRACE(std::string("sampling ") + sampling);
    const auto scans = AnywhereScene("tilted-plate", "0", "0.03", sampling, 5, 0, "0.2");
    auto run = [&](RimBiasMode mode) {
      holes::Options o;
      o.rim_bias = mode;
      const auto r = DetectFromItsCamera(scans, &o);
      EXPECT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
      return r;
    };
    auto mean_error = [&](const holes::Result& r) {
      double sum = 0;
      int n = 0;
      for (const auto& t : scans.setup.part.holes())
        for (const auto& h : r.holes)
          if ((h.center - t.center).norm() < t.diameter / 4) {
            sum += h.diameter - t.diameter;
            ++n;
          }
      EXPECT_EQ(n, static_cast<int>(scans.setup.part.holes().size()));
      return n > 0 ? sum / n : 1.0;
    };
    const holes::Result a = run(RimBiasMode::kAuto), c = run(RimBiasMode::kCalibrated);
    const double measured = mean_error(run(RimBiasMode::kMeasured)), calibrated = mean_error(c);
    EXPECT_LT(std::abs(measured), 0.012) << "calibrated " << calibrated;
    EXPECT_GE(a.summary.rim_bias_holes, 3);
    if (std::string(sampling) == "0") {
      EXPECT_EQ(a.summary.rim_bias_weight, 0);
      EXPECT_EQ(mean_error(a), calibrated);
    } else {
      EXPECT_LT(std::abs(measured), std::abs(calibrated)) << "calibrated " << calibrated;
      // Shrunk toward the calibration: between it and the measurement, well off the former.
      const double e = mean_error(a);
      EXPECT_GT(a.summary.rim_bias_weight, 0.3);
      EXPECT_LT(std::abs(e), 0.8 * std::abs(calibrated)) << "calibrated " << calibrated;
      EXPECT_GT(std::abs(e), std::abs(measured)) << "measured " << measured;
    }
  }
}

// A sampling that no generator of ours makes: a plate z = 5 sampled at uniformly random
// positions (a Poisson sampling, 25 samples per mm^2: h = 0.2 mm), 0.03 mm noise, five
// holes of 5-12 mm, nothing seen through them.
struct PoissonPlate {
  Points3 points;
  std::vector<Vec3> centres;
  std::vector<double> diameters;
};
PoissonPlate SamplePoissonPlate(std::uint64_t seed) {
  PoissonPlate s;
  const double L = 30, h = 0.2;
  const double holes[5][3] = {
      {-15, -15, 2.5}, {0, -15, 4}, {15, -15, 3}, {-14, 12, 5}, {11, 11, 6}};
  Rng rng(seed);
  const int n = static_cast<int>(4 * L * L / (h * h));
  for (int k = 0; k < n; ++k) {
    const double x = rng.Uniform(-L, L), y = rng.Uniform(-L, L);
    bool inside = false;
    for (const auto& c : holes) inside = inside || std::hypot(x - c[0], y - c[1]) < c[2];
    if (!inside) s.points.emplace_back(x, y, 5.0 + 0.03 * rng.Normal());
  }
  for (const auto& c : holes) {
    s.centres.emplace_back(c[0], c[1], 5.0);
    s.diameters.push_back(2 * c[2]);
  }
  return s;
}

// The mean |diameter error| of what `options` find on the Poisson plate, every hole found.
double PoissonPlateError(const PoissonPlate& s, const holes::Options& options) {
  const auto r = holes::DetectHoles(s.points, options);
  EXPECT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t t = 0; t < s.centres.size(); ++t)
    for (const auto& h : r.holes)
      if ((h.center - s.centres[t]).norm() < s.diameters[t] / 4) {
        sum += std::abs(h.diameter - s.diameters[t]);
        ++n;
      }
  EXPECT_EQ(n, s.centres.size()) << options.boundary;
  EXPECT_EQ(r.holes.size(), s.centres.size()) << options.boundary;
  return n > 0 ? sum / static_cast<double>(n) : 1.0;
}

// On it the lattice's calibration over-corrects the rims (mean |error| 0.024 and 0.032 mm on
// seeds 1 and 2) and the default, measuring the bias on the plate's own samples, takes about
// half of that off (0.013 and 0.016 mm). The boundary methods that test every sample they are given
// (pcl_angle: 0.054 and 0.032 mm calibrated, 0.018 and 0.023 by default; cgal_alpha_shape:
// 0.018 and 0.006, not departed from) read the marks of the virtual cut's own ring only: they
// also mark the outer edge of the samples handed to them, which made their diameters 0.13 -
// 0.29 mm off here.
TEST(Holes, RimBiasOnAPoissonSampling) {
  for (std::uint64_t seed : {1, 2}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const PoissonPlate s = SamplePoissonPlate(seed);
    holes::Options calibrated;
    calibrated.rim_bias = holes::RimBiasMode::kCalibrated;
    const double e_cal = PoissonPlateError(s, calibrated), e_auto = PoissonPlateError(s, {});
    EXPECT_LT(e_auto, 0.6 * e_cal) << "calibrated " << e_cal;
    EXPECT_LT(e_auto, 0.025);
    for (const char* method : {"pcl_angle", "cgal_alpha_shape"}) {
      holes::Options c = calibrated, a;
      c.boundary = a.boundary = method;
      const double ec = PoissonPlateError(s, c), ea = PoissonPlateError(s, a);
      EXPECT_LT(ea, ec + 0.01) << method << " calibrated " << ec;
    }
  }
}

// A curved face is fitted as a cylinder whatever the cloud's noise estimate: on the body of
// radius 72 mm seen at 30 degrees (0.3 mm lattice, 0.05 mm depth noise; holes_anywhere's
// case of catalogue seed 12) the estimate is 0.075 mm, the faces about the holes fit
// cylinders to 0.023 - 0.048 mm, and a gate at twice the estimate kept all six planes: five
// centres lay 0.11 - 0.18 mm inside the body, the sixth's axis 2.5 degrees off. Seen by the
// line scanner, a 10.3 mm hole's rim closes only when gathered, and the gathered circle's
// refit to its inner samples now runs on a curved face too (it ran on planes only, and the
// rim, 0.5 mm too wide, failed the material test). That hole lies at the edge of the scan:
// its face is unseen over 108 degrees beyond it, and the test that the rim is closed in its
// face finds the bore wall there (on the face alone it was lost).
TEST(Holes, CurvedFaceFittedWhateverTheNoiseEstimate) {
  for (const char* sampling : {"0", "2"}) {
    SCOPED_TRACE(std::string("sampling ") + sampling);
    ExpectEveryHoleOnItsCylinderFace(AnywhereScene("curved-holes", "30", "0.05", sampling, 12));
  }
}

// A hole in a face sampled far more sparsely than the rest of the cloud (rows 0.55 mm apart
// and 30 % dropouts, as a steep view gives, beside a face at 0.15 mm that sets the cloud's
// spacing): the filter keeps the sparse face, the band closes its rim, and the material test
// compares the annulus with that face, not with the cloud's spacing.
TEST(Holes, HoleInAFaceSampledSparserThanTheCloud) {
  Points3 P;
  for (int i = 0; i <= 133; ++i)
    for (int j = 0; j <= 133; ++j) P.emplace_back(-10 + 0.15 * i, -10 + 0.15 * j, 0.0);
  Rng rng(17);
  for (int i = 0; i <= 100; ++i)
    for (int j = -18; j <= 18; ++j) {
      const Vec3 p(30 + 0.2 * i, 0.55 * j, 0.005 * rng.Normal());
      const bool dropped = rng.Uniform() < 0.3;
      if (!dropped && std::hypot(p.x() - 40, p.y()) >= 4) P.push_back(p);
    }
  const auto r = holes::DetectHoles(P);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  EXPECT_NEAR(r.summary.spacing, 0.15, 0.01);
  ASSERT_EQ(r.holes.size(), 1u) << r.summary.message;
  // Rim samples sit back from the edge by up to a row gap g = 0.55 mm, differently on each side
  // with the dropouts: the centre scatters by about g / sqrt(rows crossed, 2 x 8 / 0.55) = 0.1.
  EXPECT_LT((r.holes[0].center - Vec3(40, 0, 0)).norm(), 0.15);
  EXPECT_NEAR(r.holes[0].diameter, 8.0, 0.15);
  EXPECT_GT(std::abs(r.holes[0].axis.z()), 0.9999);
}

// A face sampled too coarsely for the rolling circle of 1 mm, with no other surface: a jittered
// 0.9 mm lattice with 35 % dropouts (a disc of radius 1 holds about 2.5 samples, and many discs
// hold none), and rows 0.45 mm x 1.3 mm apart with 40 % dropouts (a steep view's rows thinned
// by grazing dropouts; with 20 % the rows alone, under 2 alpha apart, leave no empty disc, and
// the first pass finds both holes); two seeds each. At alpha = 1 the face breaks up into
// boundary points; the passes at the larger alpha its sampling needs (Options::coarse_levels)
// find both holes.
TEST(Holes, CoarseSamplingRunsAtTheAlphaItNeeds) {
  const Vec3 c1(12, 0, 0), c2(-12, 3, 0);
  struct Sampling {
    double sx, sy, drop;
  };
  for (const Sampling& g : {Sampling{0.9, 0.9, 0.35}, Sampling{0.45, 1.3, 0.4}})
    for (std::uint64_t seed : {23u, 29u}) {
      Points3 P;
      Rng rng(seed);
      for (int i = static_cast<int>(-36 / g.sx); i <= static_cast<int>(36 / g.sx); ++i)
        for (int j = static_cast<int>(-27 / g.sy); j <= static_cast<int>(27 / g.sy); ++j) {
          const Vec3 p(g.sx * (i + 0.3 * (rng.Uniform() - 0.5)),
                       g.sy * (j + 0.3 * (rng.Uniform() - 0.5)), 0.01 * rng.Normal());
          if (rng.Uniform() < g.drop) continue;
          if ((p - c1).head<2>().norm() < 5 || (p - c2).head<2>().norm() < 4) continue;
          P.push_back(p);
        }
      const std::string what = "rows " + std::to_string(g.sx) + " x " + std::to_string(g.sy) +
                               ", seed " + std::to_string(seed);
      holes::Options off;
      off.coarse_levels = 0;
      const auto r0 = holes::DetectHoles(P, off);
      ASSERT_TRUE(IsUsable(r0.summary.termination)) << r0.summary.message;
      EXPECT_EQ(r0.summary.coarse_passes, 0);
      EXPECT_LT(r0.holes.size(), 2u) << what;
      const auto r = holes::DetectHoles(P);
      ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
      EXPECT_GT(r.summary.coarse_points, 0u) << what;
      ASSERT_EQ(r.holes.size(), 2u) << what << ": " << r.summary.message;
      int coarse = 0;
      for (const auto& h : r.holes) {
        const bool first = (h.center - c1).norm() < (h.center - c2).norm();
        const Vec3 c = first ? c1 : c2;
        const double D = first ? 10 : 8;
        coarse += h.alpha > 1.0;
        // The rim samples sit back from the edge by up to a step of the thinned sampling, each
        // by its own amount: the centre scatters by about a step over sqrt(rim samples / 2),
        // 0.2-0.3 mm; what is left of the rim bias after the correction (from the local
        // spacing) is a fraction of a step. Half the larger step bounds both.
        const double step = std::max(g.sx, g.sy);
        EXPECT_LT((h.center - c).norm(), 0.5 * step) << what << ", D " << D;
        EXPECT_NEAR(h.diameter, D, 0.5 * step) << what << ", alpha " << h.alpha;
        EXPECT_GT(std::abs(h.axis.z()), 0.9999) << what;
      }
      EXPECT_GE(coarse, 1) << what;
    }
}

// A whole cloud sampled as coarsely as the rolling circle is wide (a jittered 1.2 mm lattice:
// about 2 samples per disc of alpha = 1 mm, as in Fit4CAD's PC33 and PC39) has every cell
// below the coarse passes' stray floor of 3 per disc: none ran, and its 16 mm hole was not
// found (three seeds). The floor follows the cloud's own spacing there.
TEST(Holes, CoarsePassesRunOnACloudSampledCoarselyThroughout) {
  const double h = 1.2, R = 8;
  for (std::uint64_t seed : {3u, 5u, 7u}) {
    Rng rng(seed);
    Points3 P;
    for (int i = 0; i <= 41; ++i)
      for (int j = 0; j <= 41; ++j) {
        const double x = -25 + (i + rng.Uniform(-0.5, 0.5)) * h;
        const double y = -25 + (j + rng.Uniform(-0.5, 0.5)) * h;
        if (std::hypot(x, y) >= R) P.emplace_back(x, y, 5.0);
      }
    const auto r = holes::DetectHoles(P);
    ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
    EXPECT_GT(r.summary.coarse_passes, 0) << "seed " << seed;
    ASSERT_EQ(r.holes.size(), 1u) << "seed " << seed << ": " << r.summary.message;
    // As in CoarseSamplingRunsAtTheAlphaItNeeds: the centre within half a step; the diameter
    // within a step (a jittered lattice's rim samples sit back from the edge by up to 1.5
    // steps, by each its own amount).
    EXPECT_LT(r.holes[0].center.head<2>().norm(), 0.5 * h) << "seed " << seed;
    EXPECT_NEAR(r.holes[0].diameter, 2 * R, h) << "seed " << seed;
    EXPECT_GT(r.holes[0].alpha, 1.0);
  }
}

// Points on a wall of radius R about the z axis over the angles [a0, a1] and depths [0, L].
Points3 WallPoints(double R, double a0, double a1, double L, int na, int nz) {
  Points3 P;
  for (int i = 0; i < na; ++i)
    for (int k = 0; k < nz; ++k) {
      const double a = a0 + (a1 - a0) * (i + 0.5) / na, z = L * (k + 0.5) / nz;
      P.emplace_back(R * std::cos(a), R * std::sin(a), z);
    }
  return P;
}

// The wall bound at unit variance against its closed form where one exists: a full wall
// bounds the centre by 2/n on each axis, as a full circle does, once the tilt is separated
// (the crossing is taken at depth 0, the wall's mean depth L/2: the lever adds
// (L/2)^2 var(tilt) = (L/2)^2 * 2 / (n var(z)) = 6/n for a uniform depth); a wall seen over
// the half circle [0, pi] bounds it by 1 / (n (1/2 - 4/pi^2)) = 10.5/n across the chord, five
// times the full circle's.
TEST(Holes, WallBoundMatchesClosedForms) {
  const double R = 4, L = 6;
  const int na = 400, nz = 25, n = na * nz;
  const Vec3 c(0, 0, 0), z = Vec3::UnitZ(), u = Vec3::UnitX(), v = Vec3::UnitY();
  const double pi = 3.14159265358979323846;
  const auto full =
      holes::internal::WallCenterBound(WallPoints(R, 0, 2 * pi, L, na, nz), c, z, u, v);
  ASSERT_TRUE(full.valid);
  EXPECT_NEAR(full.across(0, 0) * n, 2 + 6, 0.05);
  EXPECT_NEAR(full.across(1, 1) * n, 2 + 6, 0.05);
  EXPECT_NEAR(full.tilt(0, 0) * n * L * L / 12, 2, 0.05);
  // Centred at mid-depth, the crossing and the tilt decouple: 2/n.
  const auto mid = holes::internal::WallCenterBound(WallPoints(R, 0, 2 * pi, L, na, nz),
                                                    Vec3(0, 0, L / 2), z, u, v);
  EXPECT_NEAR(mid.across(0, 0) * n, 2, 0.02);
  const auto half =
      holes::internal::WallCenterBound(WallPoints(R, 0, pi, L, na, nz), Vec3(0, 0, L / 2), z, u, v);
  ASSERT_TRUE(half.valid);
  EXPECT_NEAR(half.across(0, 0) * n, 2, 0.02);
  EXPECT_NEAR(half.across(1, 1) * n, 1 / (0.5 - 4 / (pi * pi)), 0.1);
  // One generator line of a wall (every point at one angle) leaves the centre free.
  EXPECT_FALSE(holes::internal::WallCenterBound(WallPoints(R, 1, 1, L, 1, 50), c, z, u, v).valid);
}

// The bound is the scatter of the actual fit: FitWall on noisy samples of a 120-degree wall
// (noise 0.01), 400 trials; the crossing of the fitted axis with the plane z = 0 scatters as
// sigma^2 times the bound (each variance within 25 %, about 3.5 standard errors of a variance
// estimated from 400 trials), and so does its tilt along the principal directions of the tilt
// block (measured: crossing 1.00 and 1.07, tilt 0.88 and 1.00 times the bound). That block is
// not round: one principal variance is 2.4 times the other here (the fusion with the face
// normal must weigh the two apart).
TEST(Holes, WallBoundIsTheFitsScatter) {
  const double R = 3, L = 4, sigma = 0.01, pi = 3.14159265358979323846;
  const Points3 clean = WallPoints(R, 0.3, 0.3 + 2 * pi / 3, L, 40, 10);
  const Vec3 z = Vec3::UnitZ(), u = Vec3::UnitX(), v = Vec3::UnitY();
  const auto bound = holes::internal::WallCenterBound(clean, Vec3::Zero(), z, u, v);
  ASSERT_TRUE(bound.valid);
  Rng rng(5);
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero(), St = Eigen::Matrix2d::Zero();
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    Points3 P = clean;
    for (auto& p : P) {
      const Vec3 radial(p.x(), p.y(), 0);
      p += sigma * rng.Normal() * radial.normalized();
    }
    const auto w = holes::internal::FitWall(P, Vec3(0, 0, L / 2), z, R);
    ASSERT_TRUE(w.ok);
    const Vec3 x = w.point - (w.point.z() / w.axis.z()) * w.axis;  // at z = 0
    const Eigen::Vector2d e(x.x(), x.y());
    S += e * e.transpose() / trials;
    const Eigen::Vector2d tilt(w.axis.x() / w.axis.z(), w.axis.y() / w.axis.z());
    St += tilt * tilt.transpose() / trials;
  }
  const Eigen::Matrix2d B = sigma * sigma * bound.across;
  EXPECT_NEAR(S(0, 0) / B(0, 0), 1, 0.25);
  EXPECT_NEAR(S(1, 1) / B(1, 1), 1, 0.25);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(sigma * sigma * bound.tilt);
  const Eigen::Vector2d lo = es.eigenvectors().col(0), hi = es.eigenvectors().col(1);
  EXPECT_GT(es.eigenvalues()(1), 2 * es.eigenvalues()(0));
  EXPECT_NEAR(lo.dot(St * lo) / es.eigenvalues()(0), 1, 0.25);
  EXPECT_NEAR(hi.dot(St * hi) / es.eigenvalues()(1), 1, 0.25);
}

// The fusion weighs the wall's tilt by its covariance, its smaller principal variance taken
// no less than the mean: a face normal 2.5 sigmas off along the wall's weak direction agrees
// (a test on the mean variance would refuse it: 7.5 sigma_u against 3.03 sqrt(5) sigma_u =
// 6.8); along the strong one the mean variance holds: 5 sigma_u agrees, 7.5 does not. The
// fused axis follows the far better face normal, with a smaller sd than either.
TEST(HolesGeometry, FuseAxisWeighsTheWallByItsCovariance) {
  const Vec3 a = Vec3::UnitZ(), u = Vec3::UnitX(), v = Vec3::UnitY();
  const double su = 0.001, sv = 0.003, sf = 0.0002;
  Eigen::Matrix2d Cw = Eigen::Matrix2d::Zero();
  Cw(0, 0) = su * su;
  Cw(1, 1) = sv * sv;
  Vec3 fused = Vec3::Zero();
  double sd = -1;
  const Vec3 weak = (a + 2.5 * sv * v).normalized();
  ASSERT_TRUE(holes::internal::FuseAxis(a, u, v, Cw, weak, sf * sf, &fused, &sd));
  EXPECT_LT(std::acos(std::min(1.0, fused.dot(weak))), 0.01 * 2.5 * sv);
  EXPECT_GT(sd, 0);
  EXPECT_LT(sd, sf);
  // The mean-variance test would have refused it.
  EXPECT_GT(std::pow(2.5 * sv, 2), 9.21 * (0.5 * (su * su + sv * sv) + sf * sf));
  EXPECT_TRUE(
      holes::internal::FuseAxis(a, u, v, Cw, (a + 5 * su * u).normalized(), sf * sf, &fused, &sd));
  fused = Vec3::Zero();
  sd = -1;
  EXPECT_FALSE(holes::internal::FuseAxis(a, u, v, Cw, (a + 7.5 * su * u).normalized(), sf * sf,
                                         &fused, &sd));
  EXPECT_EQ(fused, Vec3::Zero());
  EXPECT_EQ(sd, -1);
  // Along the axis: fused is the axis itself. The wrong side, or a NaN covariance: refused.
  ASSERT_TRUE(holes::internal::FuseAxis(a, u, v, Cw, a, sf * sf, &fused, &sd));
  EXPECT_NEAR((fused - a).norm(), 0, 1e-12);
  EXPECT_FALSE(holes::internal::FuseAxis(a, u, v, Cw, -weak, sf * sf, &fused, &sd));
  Eigen::Matrix2d bad = Cw;
  bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(holes::internal::FuseAxis(a, u, v, bad, weak, sf * sf, &fused, &sd));
}

// The "continues beyond the part" test of a through hole's bottom: a wide plane passes; a
// disc as large as the biggest hole allowed, a long narrow strip (a curved face crossing the
// plane), points tilted off the normal, and points the caller skips do not.
TEST(Holes, PlaneExtendsBeyondOnlyForAWidePlane) {
  auto grid = [](double x0, double x1, double y0, double y1, double z, double step) {
    Points3 P;
    for (double x = x0; x <= x1; x += step)
      for (double y = y0; y <= y1; y += step) P.emplace_back(x, y, z);
    return P;
  };
  const Vec3 o(0, 0, -5), n = Vec3::UnitZ();
  // On a grid of cell 0.6, the link (as the hole pipeline passes), and of cell 2 (the
  // function builds one of the link's cell): the same answers.
  auto test = [&](const Points3& P, const Vec3& normal, bool skip_all = false) {
    const std::vector<Vec3> N(P.size(), normal);
    bool out[2];
    for (int k = 0; k < 2; ++k) {
      const spatial::Grid g(P, k == 0 ? 0.6 : 2.0);
      out[k] = holes::internal::PlaneExtendsBeyond(g, N, o, n, 0.2, 10, 0.6, 500, 15,
                                                   [&](const Vec3&) { return skip_all; });
    }
    EXPECT_EQ(out[0], out[1]);
    return out[0];
  };
  const Points3 wide = grid(-80, 80, -60, 60, -5, 0.5);
  EXPECT_TRUE(test(wide, n));
  EXPECT_FALSE(test(wide, n, true));
  EXPECT_FALSE(test(wide, Vec3(0.5, 0, 0.866)));           // 30 degrees off
  EXPECT_FALSE(test(grid(-80, 80, -60, 60, -6, 0.5), n));  // another depth
  Points3 disc;
  for (const auto& p : wide)
    if ((p - Vec3(40, 0, -5)).norm() <= 30) disc.push_back(p);  // a 60 mm bottom
  EXPECT_FALSE(test(disc, n));
  EXPECT_FALSE(test(grid(-80, 80, 20, 27, -5, 0.5), n));  // a strip 7 mm wide
  // Strips 30 mm wide, 1 mm apart (more than the link): not one patch, so not wide.
  Points3 strips = grid(-80, 80, -31, -1, -5, 0.5);
  for (const auto& p : grid(-80, 80, 0, 30, -5, 0.5)) strips.push_back(p);
  EXPECT_FALSE(test(strips, n));
  // 0.5 mm apart (within it): one patch.
  strips = grid(-80, 80, -30.5, -0.5, -5, 0.5);
  for (const auto& p : grid(-80, 80, 0, 30, -5, 0.5)) strips.push_back(p);
  EXPECT_TRUE(test(strips, n));
  // Within `away` of the axis: the hole's own bottom does not count.
  EXPECT_FALSE(test(grid(-9, 9, -6, 6, -5, 0.2), n));
}

// Through or blind on the tilted plate (the plate lies on the table, so a through hole's
// bottom is the table: told apart from a flat bottom by the table seen around the plate at
// that depth; drill points are cones), at 20 and 30 degrees, two seeds each: no hole gets the
// wrong kind (with the camera as the viewpoint or without one), at least three in four get one
// with it, every cone bottom's point angle is within 3 degrees of 118, and every blind depth
// within 0.3 mm.
TEST(Holes, ThroughOrBlindOnTheTiltedPlate) {
  int known = 0, total = 0;
  for (const char* angle : {"20", "30"})
    for (std::uint64_t seed : {21u, 22u}) {
      const auto* info = generators::FindScene("tilted-plate");
      const auto params = generators::ResolveParams(*info, {{"view_angle", angle},
                                                            {"spacing", "0.3"},
                                                            {"width", "640"},
                                                            {"height", "512"},
                                                            {"noise", "0.02"}});
      const auto scans =
          generators::GenerateScene(generators::BuildScene("tilted-plate", params, seed), seed);
      const auto& sc = scans.scans[0];
      const Isometry3 T = scans.setup.views[0].T_base_camera;
      Points3 P;
      for (const auto& p : sc.xyz)
        if (p.allFinite()) P.push_back(T * p.cast<double>());
      // With the camera as the viewpoint, and without one (the hole taken as seen along its
      // axis): never a wrong kind.
      for (bool with_viewpoint : {true, false}) {
        holes::Options o;
        if (with_viewpoint) o.viewpoint = T.translation();
        const auto r = holes::DetectHoles(P, o);
        ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
        for (const auto& h : r.holes) {
          const generators::Hole* t = nullptr;
          for (const auto& th : scans.setup.part.holes())
            if ((th.center - h.center).norm() < 0.5 * th.diameter) t = &th;
          ASSERT_NE(t, nullptr);
          if (h.kind == holes::HoleKind::kUnknown) {
            total += with_viewpoint;
            continue;
          }
          if (with_viewpoint) ++known, ++total;
          EXPECT_EQ(h.kind == holes::HoleKind::kThrough, t->through)
              << "angle " << angle << " seed " << seed << " D " << t->diameter
              << (with_viewpoint ? "" : " without a viewpoint");
          if (h.kind != holes::HoleKind::kBlind || t->through) continue;
          EXPECT_NEAR(h.depth, t->depth, 0.3);
          EXPECT_EQ(h.bottom, t->point_angle > 0 ? "cone" : "flat");
          if (h.bottom == "cone") {
            EXPECT_NEAR(h.point_angle_deg, t->point_angle, 3);
          }
        }
      }
    }
  EXPECT_GE(4 * known, 3 * total) << known << " of " << total;
}

// The casting seen at 45 degrees: the table, the flange's top and the image's edge meet in
// concave corners whose edges are boundary points too. A stretch of such an edge, closed by
// unrelated boundary points near its circle, gave holes of 7-37 mm with centre sds of 1-24 mm
// on the table and the flange (2-7 per splice in the build before). Every hole reported lies
// on a true one, and the holes whose rim the view sees whole are found. Seeds the dev runs
// did not use; a coarser camera than the scene's default, with the same field of view.
TEST(Holes, NoHolesFromTheEdgesOfFacesOnTheCasting) {
  int expected = 0, found = 0, false_holes = 0;
  for (std::uint64_t seed : {7u, 8u}) {
    const auto* info = generators::FindScene("casting");
    const auto params = generators::ResolveParams(*info, {{"views", "3"},
                                                          {"view_angle", "45"},
                                                          {"spacing", "0.3"},
                                                          {"width", "640"},
                                                          {"height", "512"}});
    const auto scans =
        generators::GenerateScene(generators::BuildScene("casting", params, seed), seed);
    const auto& setup = scans.setup;
    for (std::size_t v = 0; v < scans.scans.size(); ++v) {
      const Isometry3 T = setup.views[v].T_base_camera;
      Points3 P;
      for (const auto& p : scans.scans[v].xyz)
        if (p.allFinite()) P.push_back(p.cast<double>());
      holes::Options o;
      o.viewpoint = Vec3::Zero();
      const auto r = holes::DetectHoles(P, o);
      ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
      std::vector<char> hit(setup.part.holes().size(), 0);
      for (const auto& h : r.holes) {
        const Vec3 c = T * h.center;
        bool on_true = false;
        for (std::size_t k = 0; k < setup.part.holes().size(); ++k) {
          const auto& th = setup.part.holes()[k];
          if ((th.center - c).norm() < 0.5 * th.diameter) {
            hit[k] = 1;
            on_true = true;
          }
        }
        false_holes += !on_true;
        EXPECT_TRUE(on_true) << "seed " << seed << " view " << v << ": D " << h.diameter << " at "
                             << c.transpose() << ", centre sd "
                             << std::sqrt(h.center_covariance.trace());
      }
      for (std::size_t k = 0; k < setup.part.holes().size(); ++k) {
        if (generators::RimVisibility(setup.part, setup.camera, T, setup.part.holes()[k]) < 1)
          continue;
        ++expected;
        found += hit[k];
      }
    }
  }
  EXPECT_EQ(false_holes, 0);
  EXPECT_GT(expected, 0);
  EXPECT_GE(10 * found, 9 * expected) << found << " of " << expected;
}

// A tilted plate's first scan in base coordinates, detected with its camera as the viewpoint.
struct PlateScan {
  generators::SceneScans scans;
  holes::Result result;
};
PlateScan DetectOnTiltedPlate(const std::vector<std::pair<std::string, std::string>>& given,
                              std::uint64_t seed) {
  const auto* info = generators::FindScene("tilted-plate");
  const auto params = generators::ResolveParams(*info, given);
  PlateScan out{
      generators::GenerateScene(generators::BuildScene("tilted-plate", params, seed), seed), {}};
  const Isometry3 T = out.scans.setup.views[0].T_base_camera;
  Points3 P;
  for (const auto& p : out.scans.scans[0].xyz)
    if (p.allFinite()) P.push_back(T * p.cast<double>());
  holes::Options o;
  o.viewpoint = T.translation();
  out.result = holes::DetectHoles(P, o);
  return out;
}

// Seen at 70 degrees, a rim splits when linked: the far edge's samples carry the wall's
// normals (or ones blended with them), the near edge's the face's, and the near edge is ragged
// (rows h / cos(70) apart, samples lost at the jump). The extraction gathers the arcs on one
// circle and closes gaps the face shows no opening across. Seeds the suites do not use; the
// build before this (open arcs rejected) found 18 of these 32 holes.
TEST(Holes, SteepViewRimsCloseAcrossTheirSplit) {
  int expected = 0, found = 0, false_holes = 0;
  double centre_sum = 0;
  for (std::uint64_t seed : {31u, 32u})
    for (const char* sampling : {"0", "1"}) {
      const PlateScan ps = DetectOnTiltedPlate(
          {{"view_angle", "70"}, {"spacing", "0.2"}, {"noise", "0.03"}, {"sampling", sampling}},
          seed);
      const auto& scans = ps.scans;
      const auto& r = ps.result;
      ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
      expected += static_cast<int>(scans.setup.part.holes().size());
      for (const auto& h : r.holes) {
        const generators::Hole* t = nullptr;
        for (const auto& th : scans.setup.part.holes())
          if ((th.center - h.center).norm() < 0.5 * th.diameter) t = &th;
        if (!t) {
          ++false_holes;
          continue;
        }
        ++found;
        centre_sum += (t->center - h.center).norm();
        EXPECT_LT((t->center - h.center).norm(), 0.5) << "seed " << seed << " D " << t->diameter;
        // The wall's axis fused with the face's normal (a band of wall at this view tilts a
        // wall-only axis by up to 3 degrees on these seeds).
        EXPECT_LT(
            std::acos(std::min(1.0, std::abs(h.axis.dot(t->axis)))) * 180 / 3.14159265358979323846,
            0.2)
            << "seed " << seed << " D " << t->diameter << " axis from " << h.axis_source;
      }
    }
  EXPECT_EQ(false_holes, 0);
  EXPECT_GE(found, 27) << "of " << expected;
  EXPECT_LT(centre_sum / std::max(found, 1), 0.05);
}

TEST(HolesGeometry, EllipseFitRecoversAnObliqueMouth) {
  // The mouth of a cutter of radius 5 leaning 20 degrees: semi-axes 5 / cos 20 and 5, the
  // major one at 30 degrees, centred at (1, -2); 240 samples over the whole turn.
  constexpr double kPi = 3.14159265358979323846;
  const double a = 5 / std::cos(20 * kPi / 180), b = 5, phi = 30 * kPi / 180;
  const Vec2 c(1, -2), u(std::cos(phi), std::sin(phi)), v(-std::sin(phi), std::cos(phi));
  Points2 q;
  for (int k = 0; k < 240; ++k) {
    const double t = 2 * kPi * k / 240;
    q.push_back(c + a * std::cos(t) * u + b * std::sin(t) * v);
  }
  auto e = holes::internal::FitEllipse(q);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.major, a, 1e-9);
  EXPECT_NEAR(e.minor, b, 1e-9);
  EXPECT_NEAR((e.center - c).norm(), 0, 1e-9);
  EXPECT_NEAR(std::abs(e.direction.dot(u)), 1, 1e-12);
  // Radial noise of 0.02 mm: the lean from acos(minor / major) within half a degree.
  Rng rng(5);
  Points2 noisy;
  for (const auto& p : q) noisy.push_back(p + 0.02 * rng.Normal() * (p - c).normalized());
  e = holes::internal::FitEllipse(noisy);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(std::acos(e.minor / e.major) * 180 / kPi, 20, 0.5);
  EXPECT_NEAR(e.minor, b, 0.01);
  // A circle is an ellipse of equal axes; too few points, or points on a line, are none.
  Points2 circle;
  for (int k = 0; k < 60; ++k) circle.emplace_back(3 * std::cos(k * 0.1), 3 * std::sin(k * 0.1));
  e = holes::internal::FitEllipse(circle);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.major - e.minor, 0, 1e-9);
  EXPECT_FALSE(holes::internal::FitEllipse(Points2(q.begin(), q.begin() + 5)).ok);
  Points2 line;
  for (int k = 0; k < 20; ++k) line.emplace_back(k, 2 * k);
  EXPECT_FALSE(holes::internal::FitEllipse(line).ok);
}

// The section residual is the distance from the leaning cutter's axis less its radius: zero
// on the mouth, the offset itself across the lean, and the offset x cos t along it (the cutter
// seen along its axis). Checked against the 3D distance from the axis of the cutter of
// radius 4 leaning 30 degrees.
TEST(HolesGeometry, SectionResidualIsTheDistanceFromTheCuttersAxis) {
  constexpr double kPi = 3.14159265358979323846;
  const double lean = 30 * kPi / 180, r = 4, phi = 50 * kPi / 180;
  holes::internal::Ellipse e;
  e.center = Vec2(-3, 7);
  e.direction = Vec2(std::cos(phi), std::sin(phi));
  e.major = r / std::cos(lean);
  e.minor = r;
  e.ok = true;
  const Vec2 u = e.direction, v(-u.y(), u.x());
  const Vec3 axis(std::sin(lean) * u.x(), std::sin(lean) * u.y(), std::cos(lean));
  Rng rng(3);
  for (int k = 0; k < 50; ++k) {
    const double t = rng.Uniform(0, 2 * kPi), off = rng.Uniform(-1, 1);
    const Vec2 x = e.center + (e.major + off) * std::cos(t) * u + (e.minor + off) * std::sin(t) * v;
    const Vec3 d(x.x() - e.center.x(), x.y() - e.center.y(), 0);
    const double from_axis = (d - d.dot(axis) * axis).norm() - r;
    EXPECT_NEAR(holes::internal::SectionResidual(e, x), from_axis, 1e-12);
  }
  EXPECT_NEAR(holes::internal::SectionResidual(e, e.center + e.major * u), 0, 1e-12);
  EXPECT_NEAR(holes::internal::SectionResidual(e, e.center + (r + 0.1) * v), 0.1, 1e-12);
  EXPECT_NEAR(holes::internal::SectionResidual(e, e.center + (e.major + 0.1) * u),
              0.1 * std::cos(lean), 1e-12);
}

// Oblique holes (tilted-plate hole_tilt = 20: every bore leans 20 degrees from the face
// normal, all one way), seen head-on and at 30 degrees: the mouth is an ellipse, sized by its
// minor semi-axis; the lean's side comes from the wall, a flat bottom or the bore's contents.
// The build before oblique holes sized these mouths as circles (diameters 0.25-0.32 mm too
// large on these scans) and gave every axis along the face normal (20 degrees off).
TEST(Holes, ObliqueHolesTakeTheirAxisAndDiameterFromTheMouth) {
  constexpr double kPi = 3.14159265358979323846;
  int found = 0, expected = 0, leaning = 0, false_holes = 0;
  double diam_sum = 0;
  for (const char* tilt : {"0", "20"})
    for (std::uint64_t seed : {41u, 42u})
      for (const char* view : {"0", "30"}) {
        const PlateScan ps = DetectOnTiltedPlate(
            {{"view_angle", view}, {"hole_tilt", tilt}, {"spacing", "0.2"}, {"noise", "0.03"}},
            seed);
        const auto& scans = ps.scans;
        const auto& r = ps.result;
        ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
        const bool oblique = std::string(tilt) != "0";
        for (const auto& h : r.holes) {
          const generators::Hole* t = nullptr;
          for (const auto& th : scans.setup.part.holes())
            if ((th.center - h.center).norm() < 0.25 * th.diameter) t = &th;
          if (!t) {
            ++false_holes;
            continue;
          }
          // Square holes never take a lean.
          if (!oblique) {
            EXPECT_NE(h.axis_source, "rim") << "seed " << seed << " view " << view;
            continue;
          }
          ++found;
          diam_sum += std::abs(h.diameter - t->diameter);
          EXPECT_LT((h.center - t->center).norm(), 0.1) << "seed " << seed << " D " << t->diameter;
          const double ang = std::acos(std::min(1.0, std::abs(h.axis.dot(t->axis)))) * 180 / kPi;
          if (h.axis_source != "face") {
            ++leaning;
            EXPECT_LT(ang, 3.5) << "seed " << seed << " view " << view << " D " << t->diameter
                                << " axis from " << h.axis_source;
          }
        }
        if (oblique) expected += static_cast<int>(scans.setup.part.holes().size());
      }
  EXPECT_EQ(false_holes, 0);
  EXPECT_GE(found, expected - 2);  // a 16.5 mm mouth at 20 degrees is too elliptic for the rim
  EXPECT_LT(diam_sum / std::max(found, 1), 0.05);
  EXPECT_GE(leaning, found * 2 / 3) << "of " << found;
}

// An oblique hole not from the generator: a jittered 0.2 mm sampling of a plane, placed
// anywhere, with a mouth of radius 5 leaning 20 degrees and a flat bottom square to the bore
// 6 mm down, sampled where a camera 400 mm above the mouth sees it through the mouth; the
// wall is left out (a scanner drops it at a graze). The bottom tells the lean's side: the
// axis must follow the lean to either side. Without the bottom nothing shows the side: the
// diameter is still the mouth's minor axis and the axis sd owns up to the lean.
TEST(Holes, ObliqueMouthOnAHandMadeSampling) {
  constexpr double kPi = 3.14159265358979323846;
  const double r = 5, lean = 20 * kPi / 180, depth = 6, h = 0.2;
  double diam_sum = 0;
  int n = 0;
  for (double azimuth : {40.0, 220.0})
    for (std::uint64_t seed : {1u, 2u, 3u})
      for (bool bottom : {true, false}) {
        const double az = azimuth * kPi / 180;
        const Vec3 a(std::sin(lean) * std::cos(az), std::sin(lean) * std::sin(az), std::cos(lean));
        const Vec3 eye(0, 0, 400);
        auto in_bore = [&](const Vec3& x) { return (x - x.dot(a) * a).norm() <= r; };
        Rng rng(seed * 1000 + static_cast<std::uint64_t>(azimuth));
        Points3 P;
        for (double x = -30; x <= 30; x += h)
          for (double y = -30; y <= 30; y += h) {
            const Vec3 p(x + 0.5 * h * rng.Uniform(-1, 1), y + 0.5 * h * rng.Uniform(-1, 1), 0);
            if (!in_bore(p)) P.push_back(p + Vec3(0, 0, 0.02 * rng.Normal()));
          }
        if (bottom) {
          Vec3 u = a.cross(Vec3::UnitX()).normalized(), v = a.cross(u);
          const Vec3 cb = -depth * a;
          for (double x = -r; x <= r; x += h)
            for (double y = -r; y <= r; y += h) {
              const Vec3 q = cb + (x + 0.5 * h * rng.Uniform(-1, 1)) * u +
                             (y + 0.5 * h * rng.Uniform(-1, 1)) * v;
              if ((q - cb).norm() > r) continue;
              const Vec3 cross = eye + (q - eye) * (eye.z() / (eye.z() - q.z()));  // at z = 0
              if (in_bore(cross)) P.push_back(q + 0.02 * rng.Normal() * (q - eye).normalized());
            }
        }
        // Placed anywhere.
        const Eigen::Matrix3d R =
            Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
        const Vec3 t(150, -80, 420);
        for (auto& p : P) p = R * p + t;
        holes::Options o;
        o.viewpoint = R * eye + t;
        const auto res = holes::DetectHoles(P, o);
        ASSERT_TRUE(IsUsable(res.summary.termination)) << res.summary.message;
        const std::string what = "azimuth " + std::to_string(azimuth) + ", seed " +
                                 std::to_string(seed) + (bottom ? ", bottom seen" : ", no bottom");
        ASSERT_EQ(res.holes.size(), 1u) << what << ": " << res.summary.message;
        const auto& hole = res.holes[0];
        EXPECT_LT((hole.center - t).norm(), 0.05) << what;
        // The minor axis, from the rim samples near its two ends, scatters by about 0.04 mm
        // over jitter draws; the circle's diameter is 0.32 mm too large on every draw.
        EXPECT_NEAR(hole.diameter, 2 * r, 0.15) << what;
        diam_sum += std::abs(hole.diameter - 2 * r);
        ++n;
        const double ang = std::acos(std::min(1.0, std::abs(hole.axis.dot(R * a)))) * 180 / kPi;
        if (bottom) {
          EXPECT_EQ(hole.axis_source, "rim") << what;
          EXPECT_LT(ang, 3) << what;
        } else {
          EXPECT_EQ(hole.axis_source, "face") << what;
          EXPECT_GE(hole.axis_sd_deg, 10) << what;  // the lean over sqrt(2)
        }
      }
  EXPECT_LT(diam_sum / n, 0.06);
}

// A plate 8 mm thick over a table 14 mm below it, drilled with leaning bores, seen by rays
// from `eye` through jittered points h apart on the face (z = 0) and cast into the mouths: the
// wall, a flat bottom square to the bore, or the table under a through bore. No generator of
// ours makes it.
struct LeaningBore {
  Vec3 c;
  double r, azimuth, depth;  // depth along the axis; 0: through
};
Points3 CastLeaningPlate(const std::vector<LeaningBore>& bores, const std::vector<Vec3>& axes,
                         const Vec3& eye, double h, double noise, Rng* rng) {
  const double thickness = 8, table = 14;
  Points3 P;
  for (double x = -30; x <= 30; x += h)
    for (double y = -30; y <= 30; y += h) {
      const Vec3 q(x + 0.5 * h * rng->Uniform(-1, 1), y + 0.5 * h * rng->Uniform(-1, 1), 0);
      const Vec3 d = (q - eye).normalized();
      Vec3 hit = q;
      for (std::size_t k = 0; k < bores.size(); ++k) {
        const LeaningBore& b = bores[k];
        const Vec3& a = axes[k];
        const Vec3 qc = q - b.c;
        if ((qc - qc.dot(a) * a).norm() > b.r) continue;
        // The face below a shallow bore's bottom (deeper than depth along the axis) is not cut.
        if (b.depth > 0 && qc.dot(a) < -b.depth) continue;
        // Inside the mouth: the ray leaves the bore's cylinder through the wall.
        const Vec3 o = eye - b.c;
        const Vec3 op = o - o.dot(a) * a, dp = d - d.dot(a) * a;
        const double A = dp.squaredNorm(), B = 2 * op.dot(dp), C = op.squaredNorm() - b.r * b.r;
        const double s = (-B + std::sqrt(std::max(B * B - 4 * A * C, 0.0))) / (2 * A);
        hit = eye + s * d;
        if (b.depth > 0 && (hit - b.c).dot(a) < -b.depth) {  // the flat bottom
          const double sb = (-b.depth - o.dot(a)) / d.dot(a);
          hit = eye + sb * d;
        } else if (b.depth == 0 && hit.z() < -thickness) {  // the table seen through
          hit = eye + (-table - eye.z()) / d.z() * d;
        }
        break;
      }
      P.push_back(hit + noise * rng->Normal() * d);
    }
  return P;
}

// The axes of `bores` leaning lean_deg from the face normal (+z) toward their azimuths.
std::vector<Vec3> LeaningAxes(const std::vector<LeaningBore>& bores, double lean_deg) {
  constexpr double kPi = 3.14159265358979323846;
  const double lean = lean_deg * kPi / 180;
  std::vector<Vec3> axes;
  for (const auto& b : bores) {
    const double az = b.azimuth * kPi / 180;
    axes.emplace_back(std::sin(lean) * std::cos(az), std::sin(lean) * std::sin(az), std::cos(lean));
  }
  return axes;
}

// The cloud and its camera placed anywhere (x -> R x + t), and its holes with the camera for
// the viewpoint.
holes::Result PlaceAndDetect(Points3* P, const Eigen::Matrix3d& R, const Vec3& t, const Vec3& eye) {
  for (auto& p : *P) p = R * p + t;
  holes::Options o;
  o.viewpoint = R * eye + t;
  return holes::DetectHoles(*P, o);
}

// Leaning bores whose walls the camera sees, on a sampling no generator of ours makes
// (CastLeaningPlate: a camera 400 mm above the plate, jittered points 0.2 mm apart). Three
// bores of 4.4, 6 and 12 mm lean 20 degrees at different azimuths. Their walls,
// seen at a graze, give the axes; the rims seen along them give the centres and diameters.
// The build before "wall+rim", on such plates from an independent ray caster (Poisson rays,
// 20 degree leans, seeds 1-3 and 11-14), left most mouths under 10 mm with the face normal
// for their axis (20 degrees off) and sized them as circles (up to 0.24 mm too large).
TEST(Holes, LeaningBoresTakeTheirAxesFromTheWallSeenAtAGraze) {
  constexpr double kPi = 3.14159265358979323846;
  const std::vector<LeaningBore> bores = {{Vec3(-14, -4, 0), 2.2, 30, 5},
                                          {Vec3(2, 13, 0), 3.0, 160, 0},
                                          {Vec3(11, -9, 0), 6.0, 260, 0}};
  const double h = 0.2, noise = 0.02;
  for (double lean_deg : {20.0, 0.0})
    for (std::uint64_t seed : {1u, 2u}) {
      const std::vector<Vec3> axes = LeaningAxes(bores, lean_deg);
      const Vec3 eye(0, 0, 400);
      Rng rng(seed * 7 + static_cast<std::uint64_t>(lean_deg));
      Points3 P = CastLeaningPlate(bores, axes, eye, h, noise, &rng);
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(1.1, Vec3(-2, 1, 3).normalized()).toRotationMatrix();
      const Vec3 t(-60, 210, 380);
      const auto res = PlaceAndDetect(&P, R, t, eye);
      ASSERT_TRUE(IsUsable(res.summary.termination)) << res.summary.message;
      EXPECT_EQ(res.holes.size(), 3u) << "lean " << lean_deg << " seed " << seed;
      for (std::size_t k = 0; k < 3; ++k) {
        const Vec3 c = R * bores[k].c + t, a = R * axes[k];
        const holes::Hole* found = nullptr;
        for (const auto& hole : res.holes)
          if ((hole.center - c).norm() < 0.5 * bores[k].r) found = &hole;
        const std::string what = "lean " + std::to_string(lean_deg) + " seed " +
                                 std::to_string(seed) + " D " + std::to_string(2 * bores[k].r);
        ASSERT_NE(found, nullptr) << what;
        const double ang = std::acos(std::min(1.0, std::abs(found->axis.dot(a)))) * 180 / kPi;
        EXPECT_LT(ang, 0.5) << what << " axis from " << found->axis_source;
        EXPECT_LT((found->center - c).norm(), 0.06) << what;
        // The rim samples on the lean's side, where the face meets the wall it sees at an
        // obtuse crease, lie nearer the edge than the calibrated rim bias (0.01-0.06 mm from it
        // on these scans, 0.05-0.14 elsewhere), so a leaning mouth comes out up to 0.07 mm
        // small.
        EXPECT_NEAR(found->diameter, 2 * bores[k].r, lean_deg > 0 ? 0.08 : 0.05) << what;
        if (lean_deg > 0) {
          EXPECT_EQ(found->axis_source.rfind("wall", 0), 0u) << what;
        }
      }
    }
}

// Bores leaning 30 degrees whose mouths no circle holds: a mouth of semi-axes r and
// r / cos 30 departs from its circle by 0.077 r, past the rim band (2 h, 0.4 mm on these)
// from about 10 mm on, so their rims came out open or over the RMS gate. The ellipse of the
// rim closes them (elliptic_rim) and the wall gives the lean. Through bores of 10 and 14 mm,
// a blind one of 5 mm, and one of 12 mm only 3 mm deep, under r tan 30 (3.5 mm): its bottom
// cuts its mouth short at one end. CastLeaningPlate seen from above and from 30 degrees off.
// Measured: axes 0.005-0.10 degrees off, centres 0.001-0.057 mm (the cut mouth's
// 0.070-0.080: it has no rim over the cut), diameters -0.053 to +0.004 mm. The build before
// found none of the 12 and 14 mm mouths, and the 10 mm one only from above; the first build
// of elliptic_rim found all but the cut one.
TEST(Holes, BoresLeaningThirtyDegreesCloseOnTheirEllipse) {
  constexpr double kPi = 3.14159265358979323846;
  const std::vector<LeaningBore> bores = {{Vec3(10, 10, 0), 7.0, 200, 0},
                                          {Vec3(-14, -12, 0), 5.0, 70, 0},
                                          {Vec3(-14, 14, 0), 2.5, 300, 5},
                                          {Vec3(14, -16, 0), 6.0, 120, 3}};
  const std::vector<Vec3> axes = LeaningAxes(bores, 30);
  for (const Vec3& eye : {Vec3(0, 0, 400), Vec3(0, -200, 346)})
    for (std::uint64_t seed : {3u, 4u}) {
      Rng rng(seed * 11 + static_cast<std::uint64_t>(eye.y() < 0));
      Points3 P = CastLeaningPlate(bores, axes, eye, 0.2, 0.02, &rng);
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(-0.6, Vec3(3, -1, 2).normalized()).toRotationMatrix();
      const Vec3 t(40, -120, 300);
      const auto res = PlaceAndDetect(&P, R, t, eye);
      ASSERT_TRUE(IsUsable(res.summary.termination)) << res.summary.message;
      const std::string view = eye.y() < 0 ? "30 degrees off" : "from above";
      EXPECT_EQ(res.holes.size(), bores.size()) << view << " seed " << seed;
      for (std::size_t k = 0; k < bores.size(); ++k) {
        const Vec3 c = R * bores[k].c + t, a = R * axes[k];
        const holes::Hole* found = nullptr;
        for (const auto& hole : res.holes)
          if ((hole.center - c).norm() < 0.5 * bores[k].r) found = &hole;
        const std::string what =
            view + " seed " + std::to_string(seed) + " D " + std::to_string(2 * bores[k].r);
        ASSERT_NE(found, nullptr) << what;
        const double ang = std::acos(std::min(1.0, std::abs(found->axis.dot(a)))) * 180 / kPi;
        EXPECT_LT(ang, 0.5) << what << " axis from " << found->axis_source;
        EXPECT_LT((found->center - c).norm(), k == 3 ? 0.1 : 0.08) << what;
        EXPECT_NEAR(found->diameter, 2 * bores[k].r, 0.1) << what;
      }
    }
}

// The turn the open gaps leave, in degrees.
double OpenDegrees(const Points3& pts, const Vec3& c, const Vec3& axis, double link) {
  double open = 0;
  for (const auto& [from, to] : holes::internal::OpenGaps(pts, c, axis, link)) open += to - from;
  return open * 180 / 3.14159265358979323846;
}

TEST(HolesGeometry, OpenGapsFollowTheLinkNotTheBins) {
  // 18 samples 20 degrees apart on a circle of radius 5: chords of 1.74, within a link of 2,
  // so closed, though they fill only half of 36 bins; with a link of 1.5 every gap is open.
  Points3 ring;
  for (int k = 0; k < 18; ++k) {
    const double a = k * 20 * 3.14159265358979323846 / 180;
    ring.emplace_back(5 * std::cos(a), 5 * std::sin(a), 0);
  }
  const Vec3 c = Vec3::Zero(), z = Vec3::UnitZ();
  EXPECT_NEAR(holes::internal::Coverage(ring, c, z), 0.5, 1e-12);
  EXPECT_NEAR(OpenDegrees(ring, c, z, 2.0), 0, 1e-12);
  EXPECT_TRUE(holes::internal::OpenGaps(ring, c, z, 2.0).empty());
  EXPECT_NEAR(OpenDegrees(ring, c, z, 1.5), 360, 1e-9);
  // An arc of 300 degrees: one gap of 60 (it wraps past +-180), whatever the link.
  Points3 arc;
  for (int k = 0; k <= 300; ++k) {
    const double a = (k - 150) * 3.14159265358979323846 / 180;
    arc.emplace_back(5 * std::cos(a), 5 * std::sin(a), 0);
  }
  const auto gaps = holes::internal::OpenGaps(arc, c, z, 2.0);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_NEAR((gaps[0].second - gaps[0].first) * 180 / 3.14159265358979323846, 60, 1e-9);
  EXPECT_NEAR(OpenDegrees(arc, c, z, 2.0), 60, 1e-9);
  EXPECT_NEAR(OpenDegrees({}, c, z, 2.0), 360, 1e-9);
}

TEST(HolesGeometry, WidestGapWrapsTheTurn) {
  constexpr double kPi = 3.14159265358979323846;
  // Angles in any range (350 degrees given as -10): turns of 30, 180 and 150 between them.
  EXPECT_NEAR(holes::internal::WidestGap({20 * kPi / 180, 200 * kPi / 180, -10 * kPi / 180}),
              180 * kPi / 180, 1e-12);
  EXPECT_NEAR(holes::internal::WidestGap({3.0, -3.0}), 6.0, 1e-12);
  EXPECT_NEAR(holes::internal::WidestGap({1.0}), 2 * kPi, 0);
  EXPECT_NEAR(holes::internal::WidestGap({}), 2 * kPi, 0);
  std::vector<double> ring;
  for (int k = 0; k < 36; ++k) ring.push_back(k * 10 * kPi / 180);
  EXPECT_NEAR(holes::internal::WidestGap(ring), 10 * kPi / 180, 1e-12);
}

// A cloud out of scale with the rolling circle says so: in metres (a plate at 0.1 mm spacing
// scaled by 1 / 1000, its 6 mm hole 0.006 across) it is refused before the boundary stage,
// whose cost grows as (alpha / h)^2 per point; sampled coarser than the largest circle the
// coarse passes try (2.5 mm), it runs and warns; a plate at 0.1 mm has no warning.
TEST(Holes, SpacingOutOfScaleIsNamed) {
  const auto s = SamplePlate(10, 0.1, 3, 0.0, 0.0, 0, 4);
  const auto ok = holes::DetectHoles(s.points);
  ASSERT_EQ(ok.holes.size(), 1u);
  EXPECT_TRUE(ok.summary.warning.empty()) << ok.summary.warning;
  Points3 metres;
  for (const auto& p : s.points) metres.push_back(p / 1000);
  const auto m = holes::DetectHoles(metres);
  EXPECT_EQ(m.summary.termination, Termination::kRefused) << m.summary.message;
  EXPECT_TRUE(m.holes.empty());
  EXPECT_NE(m.summary.warning.find("metres"), std::string::npos) << m.summary.warning;
  EXPECT_EQ(m.summary.message, m.summary.warning);
  const auto coarse = SamplePlate(100, 2.5, 20, 0.0, 0.0, 0, 4);
  const auto c = holes::DetectHoles(coarse.points);
  ASSERT_TRUE(IsUsable(c.summary.termination)) << c.summary.message;
  EXPECT_NE(c.summary.warning.find("falls through"), std::string::npos) << c.summary.warning;
}

TEST(Holes, EmptyCloudIsDegenerate) {
  const auto r = holes::DetectHoles({});
  EXPECT_EQ(r.summary.termination, Termination::kDegenerate);
  EXPECT_EQ(r.summary.message, "empty cloud");
}

TEST(Holes, NanOnlyAndCollinearAreReported) {
  Points3 nan_pts(10, Vec3(std::nan(""), 0, 0));
  const auto a = holes::DetectHoles(nan_pts);
  EXPECT_FALSE(IsUsable(a.summary.termination));
  EXPECT_FALSE(a.summary.message.empty());
  Points3 line;
  for (int i = 0; i < 500; ++i) line.emplace_back(0.1 * i, 0.0, 0.0);
  const auto b = holes::DetectHoles(line);
  if (IsUsable(b.summary.termination)) {
    EXPECT_TRUE(b.holes.empty());
    EXPECT_FALSE(b.summary.message.empty());
  }
}

TEST(Holes, PlateWithoutHolesGivesAnEmptyResultWithItsReason) {
  const auto s = SamplePlate(8, 0.1, 0, 0.005, 0.3, 0, 4);
  const auto r = holes::DetectHoles(s.points);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  EXPECT_TRUE(r.holes.empty());
  EXPECT_NE(r.summary.message.find("no hole"), std::string::npos) << r.summary.message;
  EXPECT_GT(r.summary.boundary_points, 0u);  // the border, rejected as a hole
}

TEST(Holes, NanPointsAreDropped) {
  auto s = SamplePlate(10, 0.1, 3, 0.005, 0.0, 0, 4);
  s.points.insert(s.points.begin(), Vec3(std::nan(""), 1, 2));
  const auto r = holes::DetectHoles(s.points);
  ASSERT_EQ(r.holes.size(), 1u);
  EXPECT_EQ(r.keep[0], 0);
}

// The default pipeline on a generated plate: all nine holes, nothing else, within the issue's
// targets (mean centre and diameter error <= 0.02 mm, axis within 0.1 degrees).
void ExpectPlateTargets(const bench::PlateSpec& spec) {
  const auto scan = bench::GeneratePlate(spec);
  const auto r = holes::DetectHoles(scan.points);
  ASSERT_TRUE(IsUsable(r.summary.termination)) << r.summary.message;
  const auto e = bench::EvaluateHoles(scan, r);
  EXPECT_EQ(e.expected, 9);
  EXPECT_EQ(e.matched, 9);
  EXPECT_EQ(e.missed, 0);
  EXPECT_EQ(e.false_holes, 0);
  EXPECT_LE(e.center_err_mean, 0.02);
  EXPECT_LE(e.diam_err_mean, 0.02);
  EXPECT_LE(e.axis_deg_max, 0.1);
  for (const auto& m : e.matches) EXPECT_GT(m.kcr_center, 0);
}

// The target configuration: 0.2 mm spacing, 0.03 mm noise, 0.3 % outliers.
TEST(Holes, GeneratedPlateMeetsTargets) {
  ExpectPlateTargets(bench::SweepPlate(0.2, 0.03, 0.003, 5));
}

// Small holes (4 mm, alpha = 1 mm) at 0.2 mm spacing: the rolling circle touches about one
// rim sample in three, too few for a rim; the default (sweep_rolling_band) finds all nine,
// within the same targets. Seed 11 is not one the bias calibration used.
TEST(Holes, SmallHolesFoundByTheDefault) {
  bench::PlateSpec spec = bench::SweepPlate(0.2, 0.03, 0.003, 11);
  spec.hole_diameter = 4;
  ExpectPlateTargets(spec);
}

}  // namespace
}  // namespace castbench
