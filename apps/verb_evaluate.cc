#include <algorithm>
#include <filesystem>
#include <iostream>

#include "algorithms/boundary/boundary.h"
#include "algorithms/handeye/handeye.h"
#include "algorithms/holes/holes.h"
#include "algorithms/normals/normals.h"
#include "algorithms/registration/registration.h"
#include "algorithms/segment/segment.h"
#include "apps/cli.h"
#include "benchmarks/calibration_accuracy.h"
#include "benchmarks/cylinder_accuracy.h"
#include "benchmarks/fit4cad_holes.h"
#include "benchmarks/holes_accuracy.h"
#include "benchmarks/holes_anywhere.h"
#include "benchmarks/inspect_accuracy.h"
#include "benchmarks/normals_accuracy.h"
#include "benchmarks/registration_accuracy.h"
#include "benchmarks/segmentation_accuracy.h"
#include "benchmarks/tour_accuracy.h"
#include "generators/scenes.h"

namespace castbench::cli {

namespace {

struct EvalArgs {
  std::string suite, out;
  std::uint64_t seed = 1;
  double time_limit = 2.0;
  int instances = 2;
  int points = 5000;
  std::vector<double> arcs, sigmas, outliers, spacings, hole_diameters, tilts, hole_tilts, radii,
      view_angles, placements;
  bool no_specimen = false, instances_set = false, peer = false;
  std::vector<int> sizes, samplings, views, levels;
  std::vector<double> pixel_sigmas, robot_sigmas;
  double accuracy_mm = 0;
  std::vector<std::uint64_t> seeds;
  bool no_splice = false, no_viewpoint = false;
  std::vector<std::string> methods, datasets, tsplib, robots, calibrations, scenes, targets;
  std::string shard;  // "K/N"
  bool quiet = false;
};

const char* kSuites =
    "tour_comparison, tsplib, cylinder_arcs, holes, holes_anywhere, normals, calibration, "
    "segmentation, fit4cad, fit4cad_holes, registration, inspect";

// --samplings, as the generator's `sampling` parameter takes them.
void CheckSamplings(const std::vector<int>& samplings) {
  for (int v : samplings)
    if (v < 0 || v > 2)
      throw UsageError("--samplings must be 0 (lattice), 1 (jittered) or 2 (line scanner)");
}

void RunEvaluate(const EvalArgs& a) {
  const bench::Shard shard = a.shard.empty() ? bench::Shard{} : bench::ParseShard(a.shard);
  std::filesystem::create_directories(a.out);
  std::ostream* progress = a.quiet ? nullptr : &std::cerr;
  std::vector<bench::Record> recs;
  if (a.suite == "tour_comparison") {
    bench::TourSuiteOptions o;
    if (!a.sizes.empty()) o.sizes = a.sizes;
    if (!a.datasets.empty()) o.datasets = a.datasets;
    o.methods = a.methods;
    o.instances = a.instances;
    o.seed = a.seed;
    o.time_limit = a.time_limit;
    o.shard = shard;
    for (int n : o.sizes)
      if (n < 1) throw UsageError("--sizes must be positive");
    recs = bench::RunTourComparison(o, progress);
  } else if (a.suite == "tsplib") {
    bench::TsplibSuiteOptions o;
    o.directory = SharedDataDir() + "/tsplib";
    if (!a.tsplib.empty()) o.instances = a.tsplib;
    o.methods = a.methods;
    o.time_limit = a.time_limit;
    o.shard = shard;
    recs = bench::RunTsplibSuite(o, progress);
  } else if (a.suite == "cylinder_arcs") {
    bench::CylinderSuiteOptions o;
    if (!a.arcs.empty()) o.arcs = a.arcs;
    if (!a.sigmas.empty()) o.sigmas = a.sigmas;
    if (!a.outliers.empty()) o.outliers = a.outliers;
    for (double v : o.arcs)
      if (!(v > 0 && v <= 360)) throw UsageError("--arcs must be in (0, 360] degrees");
    for (double v : o.sigmas)
      if (!(v > 0)) throw UsageError("--sigmas must be positive (mm)");
    for (double v : o.outliers)
      if (!(v >= 0 && v < 0.5)) throw UsageError("--outliers must be fractions in [0, 0.5)");
    if (a.points < 20) throw UsageError("--points must be >= 20");
    o.methods = a.methods;
    o.instances = a.instances;
    o.points = a.points;
    o.seed = a.seed;
    o.shard = shard;
    recs = bench::RunCylinderArcs(o, progress);
  } else if (a.suite == "holes") {
    bench::HolesSuiteOptions o;
    if (!a.spacings.empty()) o.spacings = a.spacings;
    if (!a.sigmas.empty()) o.noises = a.sigmas;
    if (!a.outliers.empty()) o.outliers = a.outliers[0];
    for (double v : o.spacings)
      if (!(v >= 0.05 && v <= 1)) throw UsageError("--spacings must be in [0.05, 1] mm");
    for (double v : o.noises)
      if (!(v >= 0 && v <= 1)) throw UsageError("--sigmas must be in [0, 1] mm");
    if (!(o.outliers >= 0 && o.outliers < 0.5)) throw UsageError("--outliers must be in [0, 0.5)");
    if (!a.hole_diameters.empty()) o.hole_diameters = a.hole_diameters;
    for (double v : o.hole_diameters)
      if (!(v >= 3 && v <= 16))
        throw UsageError("--hole-diameters must be in [3, 16] mm (the 3 x 3 plate pattern)");
    for (const auto& m : a.methods) boundary::Detectors().Get(m);
    o.methods = a.methods;
    o.specimen = !a.no_specimen;
    o.instances = a.instances_set ? a.instances : 1;
    o.seed = a.seed;
    o.shard = shard;
    recs = bench::RunHolesSuite(o, progress);
  } else if (a.suite == "holes_anywhere") {
    bench::HolesAnywhereOptions o;
    if (!a.spacings.empty()) o.spacings = a.spacings;
    if (!a.sigmas.empty()) o.noises = a.sigmas;
    if (!a.tilts.empty()) o.tilts = a.tilts;
    if (!a.samplings.empty()) o.samplings = a.samplings;
    if (!a.hole_tilts.empty()) o.hole_tilts = a.hole_tilts;
    for (double v : o.spacings)
      if (!(v >= 0.05 && v <= 1)) throw UsageError("--spacings must be in [0.05, 1] mm");
    for (double v : o.noises)
      if (!(v >= 0 && v <= 0.5)) throw UsageError("--sigmas must be in [0, 0.5] mm");
    for (double v : o.tilts)
      if (!(v >= 0 && v <= 80)) throw UsageError("--tilts must be in [0, 80] degrees");
    for (double v : o.hole_tilts)
      if (!(v >= 0 && v <= 40)) throw UsageError("--hole-tilts must be in [0, 40] degrees");
    CheckSamplings(o.samplings);
    for (const auto& m : a.methods) boundary::Detectors().Get(m);
    o.methods = a.methods;
    o.peer = a.peer;
    o.viewpoint = !a.no_viewpoint;
    o.instances = a.instances_set ? a.instances : 1;
    o.seed = a.seed;
    o.shard = shard;
    recs = bench::RunHolesAnywhere(o, progress);
  } else if (a.suite == "normals") {
    bench::NormalsSuiteOptions o;
    if (!a.spacings.empty()) o.spacings = a.spacings;
    if (!a.sigmas.empty()) o.noises = a.sigmas;
    if (!a.tilts.empty()) o.tilts = o.curved_tilts = a.tilts;
    if (!a.radii.empty()) o.radii = a.radii;
    for (double v : o.spacings)
      if (!(v >= 0.05 && v <= 1)) throw UsageError("--spacings must be in [0.05, 1] mm");
    for (double v : o.noises)
      if (!(v >= 0 && v <= 0.5)) throw UsageError("--sigmas must be in [0, 0.5] mm");
    for (double v : o.tilts)
      if (!(v >= 0 && v <= 70)) throw UsageError("--tilts must be in [0, 70] degrees");
    for (double v : o.radii)
      if (!(v >= 20 && v <= 500)) throw UsageError("--radii must be in [20, 500] mm");
    for (const auto& m : a.methods) normals::Estimators().Get(m);
    o.methods = a.methods;
    o.instances = a.instances_set ? a.instances : 1;
    o.seed = a.seed;
    o.shard = shard;
    recs = bench::RunNormalsSuite(o, progress);
  } else if (a.suite == "registration") {
    bench::RegistrationSuiteOptions o;
    if (!a.seeds.empty()) o.seeds = a.seeds;
    if (!a.spacings.empty()) o.spacings = a.spacings;
    if (!a.datasets.empty()) o.scenes = a.datasets;
    if (!a.levels.empty()) o.levels = a.levels;
    for (double v : o.spacings)
      if (!(v >= 0.1 && v <= 1)) throw UsageError("--spacings must be in [0.1, 1] mm");
    for (const auto& s : o.scenes)
      if (s != "paper-specimen" && s != "casting")
        throw UsageError("--datasets for registration: paper-specimen, casting (found '" + s +
                         "')");
    for (int v : o.levels)
      if (v < 0 || v > 2) throw UsageError("--levels must be 0 (exact), 1 (robot) or 2 (bad)");
    for (const auto& m : a.methods) registration::Registrars().Get(m);
    o.methods = a.methods;
    o.seed = a.seed;
    o.shard = shard;
    recs = bench::RunRegistrationSuite(o, progress);
  } else if (a.suite == "calibration") {
    bench::CalibrationSuiteOptions o;
    if (!a.views.empty()) o.views = a.views;
    if (!a.pixel_sigmas.empty()) o.pixel_sigmas = a.pixel_sigmas;
    if (!a.robot_sigmas.empty()) o.robot_sigmas = a.robot_sigmas;
    if (!a.targets.empty()) o.targets = a.targets;
    for (const auto& t : o.targets)
      if (t != "chessboard" && t != "circles")
        throw UsageError("--targets: chessboard or circles (found '" + t + "')");
    for (int v : o.views)
      if (v < 3 || v > 200) throw UsageError("--views must be in [3, 200]");
    for (double v : o.pixel_sigmas)
      if (!(v > 0 && v <= 10)) throw UsageError("--pixel-sigmas must be in (0, 10] px");
    for (double v : o.robot_sigmas)
      if (!(v >= 0 && v <= 10)) throw UsageError("--robot-sigmas must be in [0, 10] mm");
    if (!(a.accuracy_mm >= 0 && a.accuracy_mm <= 10))
      throw UsageError("--accuracy-mm must be in [0, 10] mm");
    for (const auto& m : a.methods) handeye::Solvers().Get(m);
    o.methods = a.methods;
    o.accuracy_mm = a.accuracy_mm;
    o.sessions = a.instances_set ? a.instances : 2;
    o.seed = a.seed;
    o.shard = shard;
    recs = bench::RunCalibrationSuite(o, progress);
  } else if (a.suite == "segmentation") {
    bench::SegmentationSuiteOptions o;
    if (!a.seeds.empty()) o.seeds = a.seeds;
    if (!a.placements.empty()) o.placements = a.placements;
    if (!a.view_angles.empty()) o.view_angles = a.view_angles;
    if (!a.sigmas.empty()) o.noises = a.sigmas;
    if (!a.spacings.empty()) o.spacings = a.spacings;
    if (!a.samplings.empty()) o.samplings = a.samplings;
    CheckSamplings(o.samplings);
    for (double v : o.placements)
      if (!(v >= 0 && v <= 20)) throw UsageError("--placements must be in [0, 20] mm");
    for (double v : o.view_angles)
      if (!(v >= -80 && v <= 80)) throw UsageError("--view-angles must be in [-80, 80] degrees");
    for (double v : o.noises)
      if (!(v >= 0 && v <= 1)) throw UsageError("--sigmas must be in [0, 1] mm");
    for (double v : o.spacings)
      if (!(v >= 0.05 && v <= 1)) throw UsageError("--spacings must be in [0.05, 1] mm");
    for (const auto& m : a.methods) segment::Segmenters().Get(m);
    o.methods = a.methods;
    o.splice = !a.no_splice;
    o.shard = shard;
    recs = bench::RunSegmentationSuite(o, progress);
  } else if (a.suite == "inspect") {
    bench::InspectSuiteOptions o;
    if (!a.robots.empty()) o.robots = a.robots;
    if (!a.calibrations.empty()) o.calibrations = a.calibrations;
    if (!a.scenes.empty()) o.scenes = a.scenes;
    for (const auto& r : o.robots) {
      bench::InspectCase c;
      try {
        bench::SetRobot(r, &c);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--robots: ") + e.what());
      }
    }
    for (const auto& c : o.calibrations)
      if (c != "exact" && c != "ml")
        throw UsageError("--calibrations: unknown '" + c + "' (known: exact, ml)");
    for (const auto& s : o.scenes)
      if (!generators::FindScene(s)) throw UsageError("--scenes: unknown scene '" + s + "'");
    if (!a.samplings.empty()) o.samplings = a.samplings;
    if (!a.view_angles.empty()) o.view_angles = a.view_angles;
    if (!a.sigmas.empty()) o.noises = a.sigmas;
    if (!a.spacings.empty()) o.spacings = a.spacings;
    for (double v : o.spacings)
      if (!(v >= 0.05 && v <= 1)) throw UsageError("--spacings must be in [0.05, 1] mm");
    CheckSamplings(o.samplings);
    for (double v : o.view_angles)
      if (!(v >= 0 && v <= 60)) throw UsageError("--view-angles must be in [0, 60] degrees");
    for (double v : o.noises)
      if (!(v >= 0 && v <= 1)) throw UsageError("--sigmas must be in [0, 1] mm");
    if (a.peer) o.pipelines.push_back("pcl_peer");
    for (const auto& m : a.methods) registration::Registrars().Get(m);
    o.methods = a.methods;
    o.instances = a.instances_set ? a.instances : 1;
    o.seed = a.seed;
    recs = bench::RunInspectSuite(o, progress, shard);
  } else if (a.suite == "fit4cad_holes") {
    for (const auto& m : a.methods) holes::Pipelines().Get(m);
    const std::string dir = SharedDataDir() + "/fit4cad/training";
    const auto known = datasets::ListFit4Cad(dir);
    for (const auto& d : a.datasets)
      if (std::find(known.begin(), known.end(), d) == known.end())
        throw UsageError("--datasets: no Fit4CAD cloud '" + d + "' in " + dir);
    recs = bench::RunFit4CadHolesSuite(dir, a.methods, a.datasets, progress, shard);
  } else if (a.suite == "fit4cad") {
    for (const auto& m : a.methods) segment::Segmenters().Get(m);
    recs =
        bench::RunFit4CadSuite(SharedDataDir() + "/fit4cad/training", a.methods, progress, shard);
  } else {
    throw UsageError("unknown suite '" + a.suite + "' (known: " + kSuites + ")");
  }
  const std::string path =
      a.out + "/" + a.suite +
      (a.shard.empty() ? std::string()
                       : ".shard" + std::to_string(shard.k) + "of" + std::to_string(shard.n)) +
      ".jsonl";
  bench::WriteRecords(path, recs);
  std::cerr << "castbench: wrote " << recs.size() << " records to " << path << "\n";
}

}  // namespace

void AddEvaluateVerb(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand("evaluate", "Run an accuracy suite, writing JSON-line records");
  cmd->add_option("--suite", a->suite, std::string("Suite: ") + kSuites)->required();
  cmd->add_option("--out", a->out, "Directory for SUITE.jsonl")->required();
  cmd->add_option("--seed", a->seed, "Catalogue seed")->default_val(1);
  cmd->add_option("--time-limit", a->time_limit, "Seconds per time-limited run")->default_val(2.0);
  cmd->add_option("--instances", a->instances, "Instances per (dataset, size)")
      ->default_val(2)
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--sizes", a->sizes, "Feature counts (tour_comparison)")->delimiter(',');
  cmd->add_option("--methods", a->methods, "Methods (default: all)")->delimiter(',');
  cmd->add_option("--datasets", a->datasets, "Catalogue datasets (registration: scenes)")
      ->delimiter(',');
  cmd->add_option("--tsplib", a->tsplib, "TSPLIB instance names (tsplib)")->delimiter(',');
  cmd->add_option("--robots", a->robots, "Robot levels exact, repeat, paper (inspect)")
      ->delimiter(',');
  cmd->add_option("--calibrations", a->calibrations, "Calibrations exact, ml (inspect)")
      ->delimiter(',');
  cmd->add_option("--scenes", a->scenes, "Scenes (inspect)")->delimiter(',');
  cmd->add_option("--arcs", a->arcs, "Arc angles in degrees (cylinder_arcs)")->delimiter(',');
  cmd->add_option("--sigmas", a->sigmas,
                  "Noise levels in mm (cylinder_arcs, holes, segmentation, inspect)")
      ->delimiter(',');
  cmd->add_option("--outliers", a->outliers, "Outlier fractions (cylinder_arcs)")->delimiter(',');
  cmd->add_option("--points", a->points, "Points per scan (cylinder_arcs)")->default_val(5000);
  cmd->add_option("--spacings", a->spacings, "Point spacings in mm (holes, normals)")
      ->delimiter(',');
  cmd->add_option("--hole-diameters", a->hole_diameters, "Hole diameters in mm (holes)")
      ->delimiter(',');
  cmd->add_option("--hole-tilts", a->hole_tilts,
                  "Oblique holes: bore lean from the face normal, degrees (holes_anywhere, "
                  "tilted plates)")
      ->delimiter(',');
  cmd->add_option("--tilts", a->tilts, "View tilts in degrees (normals, holes_anywhere)")
      ->delimiter(',');
  cmd->add_option("--radii", a->radii, "Curved-face radii in mm (normals)")->delimiter(',');
  cmd->add_option(
         "--samplings", a->samplings,
         "Samplings (holes_anywhere, inspect, segmentation): 0 lattice, 1 jittered, 2 line scanner")
      ->delimiter(',');
  cmd->add_flag("--peer", a->peer,
                "holes_anywhere, inspect: also the pcl_peer hole pipeline (slow)");
  cmd->add_option("--views", a->views, "View counts (calibration)")->delimiter(',');
  cmd->add_option("--targets", a->targets,
                  "Calibration targets (calibration): chessboard, circles (a circle grid)")
      ->delimiter(',');
  cmd->add_option("--pixel-sigmas", a->pixel_sigmas, "Pixel noise levels, px (calibration)")
      ->delimiter(',');
  cmd->add_option("--robot-sigmas", a->robot_sigmas, "Robot repeatability levels, mm (calibration)")
      ->delimiter(',');
  cmd->add_option("--accuracy-mm", a->accuracy_mm,
                  "Robot absolute-accuracy error, mm RMS (calibration)")
      ->default_val(0);
  cmd->add_flag("--no-specimen", a->no_specimen, "holes: skip the full-size specimen");
  cmd->add_option("--shard", a->shard,
                  "K/N: only the cases c with c mod N = K (0 <= K < N), written to "
                  "SUITE.shardKofN.jsonl; combine with 'castbench merge'");
  cmd->add_option("--seeds", a->seeds, "Casting seeds (segmentation), scene seeds (registration)")
      ->delimiter(',');
  cmd->add_option("--levels", a->levels,
                  "Prior error levels (registration): 0 exact, 1 the paper's robot, 2 bad")
      ->delimiter(',');
  cmd->add_option("--placements", a->placements, "Part placements, mm (segmentation)")
      ->delimiter(',');
  cmd->add_option("--view-angles", a->view_angles,
                  "View angles, degrees (segmentation; inspect: the views' tilt)")
      ->delimiter(',');
  cmd->add_flag("--no-splice", a->no_splice, "segmentation: the views only, not the splice");
  cmd->add_flag("--no-viewpoint", a->no_viewpoint,
                "holes_anywhere: do not give the pipelines the camera's position");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a, cmd] {
    a->instances_set = cmd->count("--instances") > 0;
    RunEvaluate(*a);
  });
}

}  // namespace castbench::cli
