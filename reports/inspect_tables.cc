#include "reports/inspect_tables.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "algorithms/calibration/chain.h"
#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"
#include "algorithms/tour/instance.h"
#include "algorithms/tour/problem.h"
#include "algorithms/tour/solver.h"
#include "benchmarks/inspect_accuracy.h"
#include "generators/robot_poses.h"
#include "generators/scenes.h"
#include "reports/inspect_report.h"
#include "reports/markdown.h"
#include "reports/svg.h"

namespace castbench::reports {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct PublishedRow {
  Vec3 calibration, theoretical;
};
const PublishedRow kTable1[] = {
    {{-223.529, -1292.96, 681.043}, {-223.43, -1292.76, 681.04}},
    {{-222.737, -1371.17, 679.277}, {-222.77, -1371.22, 679.28}},
    {{-226.886, -1331.39, 680.347}, {-226.87, -1331.35, 680.37}},
    {{-148.652, -1375.95, 681.782}, {-148.65, -1375.94, 681.78}},
    {{-153.801, -1336.63, 682.373}, {-153.80, -1336.65, 682.35}},
    {{-207.535, -1388.82, 682.547}, {-207.55, -1388.83, 682.54}},
    {{-233.099, -1331.19, 675.31}, {-233.10, -1331.07, 675.42}},
    {{-159.567, -1340.06, 674.643}, {-159.67, -1340.16, 674.65}},
    {{-161.729, -1300.75, 675.522}, {-161.58, -1300.53, 675.52}},
};

std::string V3(const Vec3& v, int d) {
  return Fmt(v.x(), d) + ", " + Fmt(v.y(), d) + ", " + Fmt(v.z(), d);
}

bench::InspectCase SpecimenCase(std::uint64_t seed) {
  bench::InspectCase c;
  c.scene = "paper-specimen";
  c.views = 3;
  c.view_angle = 20;
  c.seed = seed;
  return c;
}

inspect::Options OptionsFor(const bench::InspectCase& c, int threads,
                            const generators::SceneSetup& setup) {
  inspect::Options o = bench::CaseOptions(c, threads, bench::FlangePositions(setup));
  o.cylinders.clear();        // the budget measures the holes
  o.registration_voxel = -1;  // the pool's scans are subsampled already (MakeEntry)
  return o;
}

// One scan set of the specimen: the scans at the true poses and their holes (camera frames).
struct PoolEntry {
  generators::SceneSetup setup;
  std::uint64_t seed = 0;
  std::vector<inspect::Scan> scans;  // T_base_flange: the true pose
  std::vector<std::vector<holes::Hole>> detections;
};

PoolEntry MakeEntry(std::uint64_t seed, bool clean, int threads) {
  const auto* info = generators::FindScene("paper-specimen");
  std::vector<std::pair<std::string, std::string>> over = {{"views", "3"}, {"view_angle", "20"}};
  if (clean) {
    over.emplace_back("noise", "0");
    over.emplace_back("outliers", "0");
    over.emplace_back("multipath", "0");
  }
  PoolEntry e;
  e.seed = seed;
  auto scans = generators::GenerateScene(
      generators::BuildScene("paper-specimen", generators::ResolveParams(*info, over), seed), seed,
      threads);
  e.scans = bench::ScansOf(scans, false);
  e.setup = std::move(scans.setup);
  inspect::Options o;
  o.threads = threads;
  e.detections = inspect::DetectPerScan(e.scans, o);
  // What the registration would see (inspect::Options::registration_voxel), once: the runs
  // that reuse this entry register these points and the detections above.
  for (auto& s : e.scans) s.points = inspect::RegistrationPoints(s.points, o);
  return e;
}

// The entry's scans with the flange poses a robot of case c reports (field seed robot_seed,
// repeatability stream noise_seed).
std::vector<inspect::Scan> Reported(const PoolEntry& e, const bench::InspectCase& c,
                                    std::uint64_t robot_seed, std::uint64_t noise_seed) {
  const generators::RobotErrorModel robot(
      {c.accuracy_mm, c.accuracy_deg, c.repeatability_mm, c.repeatability_deg}, robot_seed);
  std::vector<inspect::Scan> s = e.scans;
  for (std::size_t i = 0; i < s.size(); ++i) {
    Rng rng(DeriveSeed(noise_seed, "robot/view", i));
    s[i].T_base_flange = robot.Reported(e.setup.views[i].T_base_flange, rng);
  }
  return s;
}

// Found centre per true hole (NaN where missed).
std::vector<Vec3> Centres(const inspect::Result& r, const std::vector<generators::Hole>& truth) {
  std::vector<Vec3> out(truth.size(), Vec3::Constant(std::nan("")));
  for (const auto& f : r.holes) {
    for (std::size_t t = 0; t < truth.size(); ++t) {
      if ((f.center - truth[t].center).norm() < 0.5 * truth[t].diameter && !out[t].allFinite())
        out[t] = f.center;
    }
  }
  return out;
}

// Predicted variance (trace) of the part of the covariance a budget row isolates, per true
// hole.
enum class Part { kRecognition, kRobot, kHandEye, kTotal };
std::vector<double> Predicted(const inspect::Result& r, const std::vector<generators::Hole>& truth,
                              Part part) {
  std::vector<double> out(truth.size(), std::nan(""));
  for (const auto& f : r.holes) {
    for (std::size_t t = 0; t < truth.size(); ++t) {
      if ((f.center - truth[t].center).norm() >= 0.5 * truth[t].diameter) continue;
      const Eigen::Matrix3d& C = part == Part::kRecognition ? f.covariance_recognition
                                 : part == Part::kRobot     ? f.covariance_robot
                                 : part == Part::kHandEye   ? f.covariance_hand_eye
                                                            : f.covariance;
      out[t] = C.trace();
    }
  }
  return out;
}

struct RowStats {
  std::vector<double> err;   // |e| per (run, hole)
  std::vector<double> pred;  // predicted variance per (run, hole)
  int runs = 0, missed = 0;
  void Add(const std::vector<Vec3>& c, const std::vector<Vec3>& ref, const std::vector<double>& p) {
    ++runs;
    for (std::size_t t = 0; t < c.size(); ++t) {
      if (!c[t].allFinite() || !ref[t].allFinite()) {
        ++missed;
        continue;
      }
      err.push_back((c[t] - ref[t]).norm());
      if (std::isfinite(p[t])) pred.push_back(p[t]);
    }
  }
  struct Summary {
    double mean = 0, rms = 0, max = 0, pred_rms = std::nan("");  // mm
  };
  Summary Summarise() const {
    Summary s;
    double ss = 0, pv = 0;
    for (double x : err) {
      s.mean += x;
      ss += x * x;
      s.max = std::max(s.max, x);
    }
    for (double x : pred) pv += x;
    const double n = static_cast<double>(std::max<std::size_t>(err.size(), 1));
    s.mean /= n;
    s.rms = std::sqrt(ss / n);
    if (!pred.empty()) s.pred_rms = std::sqrt(pv / static_cast<double>(pred.size()));
    return s;
  }
  std::vector<std::string> Cells(const std::string& name, const std::string& ref) const {
    const Summary s = Summarise();
    return {name,
            ref,
            std::to_string(runs),
            Fmt(s.mean, 4),
            Fmt(s.rms, 4),
            Fmt(s.max, 4),
            pred.empty() ? "—" : Fmt(s.pred_rms, 4),
            std::to_string(missed)};
  }
};

std::string Table1Run(const Table1Options& options, bench::InspectRun* out,
                      std::vector<Figure>* figures) {
  bench::InspectCase c = SpecimenCase(options.seed);
  bench::SetRobot("paper", &c);
  c.calibration = "ml";
  const bench::InspectRun run = bench::RunInspectCase(c, options.threads);
  *out = run;
  const generators::SceneSetup setup =
      generators::BuildScene("paper-specimen",
                             generators::ResolveParams(*generators::FindScene("paper-specimen"),
                                                       {{"views", "3"}, {"view_angle", "20"}}),
                             run.scene_seed);
  const auto& truth_holes = setup.part.holes();
  const std::uint64_t robot_seed = DeriveSeed(run.scene_seed, "robot/accuracy");
  const Vec3 tcp_true = generators::DefaultTcp();
  const Vec3 tcp = bench::EstimateTcp(c, truth_holes[truth_holes.size() / 2].center, robot_seed,
                                      DeriveSeed(options.seed, "table1/pivot"));
  const generators::RobotErrorModel robot(
      {c.accuracy_mm, c.accuracy_deg, c.repeatability_mm, c.repeatability_deg}, robot_seed);
  std::string md;
  Table t({"hole", "calibration value (mm)", "theoretical value (mm)", "deviation", "truth (mm)",
           "|calibration − truth|", "reported sd (mm)"});
  std::vector<double> dev, err;
  svg::BarChart fig;
  fig.title = "Table 1: positioning deviation per hole, recomputed and published";
  fig.y_label = "mm";
  fig.series = {"deviation calibration - theoretical", "published deviation",
                "|calibration - truth|", "reported sd"};
  std::vector<const bench::InspectHoleMatch*> matches;
  for (const auto& m : run.evaluation.matches) matches.push_back(&m);
  std::sort(matches.begin(), matches.end(),
            [](const auto* a, const auto* b) { return a->truth < b->truth; });
  for (const auto* m : matches) {
    const auto& f = run.result.holes[static_cast<std::size_t>(m->found)];
    const auto& h = truth_holes[static_cast<std::size_t>(m->truth)];
    // The robot moved so that the probe's tip is at the true centre, tool z into the hole;
    // its forward kinematics then reports this tool centre.
    const Eigen::Matrix3d R =
        inspect::ClosestWithZ(Eigen::Matrix3d(Eigen::AngleAxisd(kPi, Vec3::UnitX())), -h.axis);
    const Isometry3 T_true = calibration::FlangeForToolPoint(h.center, R, tcp_true);
    Rng rng(DeriveSeed(options.seed, "table1/theoretical", static_cast<std::uint64_t>(m->truth)));
    const Vec3 theoretical = calibration::ToolPoint(robot.Reported(T_true, rng), tcp);
    dev.push_back((f.center - theoretical).norm());
    err.push_back(m->error.norm());
    t.Row({std::to_string(m->truth + 1), V3(f.center, 3), V3(theoretical, 3), Fmt(dev.back(), 3),
           V3(h.center, 3), Fmt(err.back(), 3), Fmt(std::sqrt(f.covariance.trace()), 3)});
    const auto k = static_cast<std::size_t>(m->truth);
    fig.groups.push_back(
        {std::to_string(m->truth + 1),
         {dev.back(),
          k < std::size(kTable1) ? (kTable1[k].calibration - kTable1[k].theoretical).norm()
                                 : std::nan(""),
          err.back(), std::sqrt(f.covariance.trace())}});
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? std::nan("") : s / static_cast<double>(v.size());
  };
  auto max = [](const std::vector<double>& v) {
    return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
  };
  Table pub({"hole", "calibration value (mm)", "theoretical value (mm)", "deviation"});
  std::vector<double> pdev;
  for (std::size_t k = 0; k < std::size(kTable1); ++k) {
    pdev.push_back((kTable1[k].calibration - kTable1[k].theoretical).norm());
    pub.Row({std::to_string(k + 1), V3(kTable1[k].calibration, 3), V3(kTable1[k].theoretical, 2),
             Fmt(pdev.back(), 3)});
  }
  md += "Recomputed (seed " + std::to_string(options.seed) +
        "): " + std::to_string(run.evaluation.matches.size()) + " of " +
        std::to_string(run.evaluation.holes_true) + " holes found, " +
        std::to_string(run.evaluation.duplicates) + " duplicates, " +
        std::to_string(run.evaluation.spurious) + " spurious; registration " + run.c.registration +
        " (" + run.result.summary.registration_termination + "); the tool " +
        "by pivot calibration is off the truth by " + Fmt((tcp - tcp_true).norm(), 3) + " mm.\n\n" +
        t.Markdown() + "\n";
  Table s({"", "mean (mm)", "max (mm)", "published mean", "published max"});
  s.Row({"deviation calibration − theoretical", Fmt(mean(dev), 3), Fmt(max(dev), 3), "0.107",
         "0.266"});
  s.Row({"error calibration − truth", Fmt(mean(err), 3), Fmt(max(err), 3), "—", "—"});
  s.Row({"published rows, recomputed from their printed values", Fmt(mean(pdev), 3),
         Fmt(max(pdev), 3), "0.107", "0.266"});
  md += s.Markdown() + "\n";
  md += "The paper's rows (its deviation column recomputed from the printed coordinates):\n\n" +
        pub.Markdown() + "\n";
  fig.hlines = {{0.107, "published mean 0.107"}, {0.266, "published max 0.266"}};
  if (figures)
    md += AddFigure(figures, {"table1_deviations.svg",
                              "Table 1: each hole's deviation from the theoretical value, "
                              "recomputed and published (the paper's hole k beside ours)",
                              svg::Render(fig)});
  return md;
}

std::string BudgetSection(const Table1Options& options, std::vector<Figure>* figures) {
  const int P = std::max(1, options.pool);
  const int N = std::max(1, options.budget_runs);
  std::vector<PoolEntry> clean, noisy;
  for (int p = 0; p < P; ++p) {
    const std::uint64_t s = DeriveSeed(options.seed, "budget/pool", static_cast<std::uint64_t>(p));
    clean.push_back(MakeEntry(s, true, options.threads));
    noisy.push_back(MakeEntry(s, false, options.threads));
  }
  const auto& truth = clean[0].setup.part.holes();
  std::vector<Vec3> truth_c;
  for (const auto& h : truth) truth_c.push_back(h.center);
  bench::InspectCase exact = SpecimenCase(options.seed);
  bench::InspectCase paper = exact;
  bench::SetRobot("paper", &paper);
  inspect::Calibration cal0;
  cal0.T_flange_camera = generators::DefaultHandEye();
  cal0.t_flange_tcp = generators::DefaultTcp();
  const inspect::Options o_exact = OptionsFor(exact, options.threads, clean[0].setup);
  const inspect::Options o_paper = OptionsFor(paper, options.threads, clean[0].setup);
  // Row 0: the recognition alone, and the reference the single-source rows are measured from.
  std::vector<std::vector<Vec3>> c0(P);
  RowStats recog, noise, images, session, robot, tcp, all;
  for (int p = 0; p < P; ++p) {
    const auto r = inspect::Inspect(clean[p].scans, cal0, o_exact, &clean[p].detections);
    c0[p] = Centres(r, truth);
    recog.Add(c0[p], truth_c, Predicted(r, truth, Part::kRecognition));
    const auto rn = inspect::Inspect(noisy[p].scans, cal0, o_exact, &noisy[p].detections);
    noise.Add(Centres(rn, truth), c0[p], Predicted(rn, truth, Part::kRecognition));
  }
  for (int k = 0; k < N; ++k) {
    const int p = k % P;
    const std::uint64_t ks = DeriveSeed(options.seed, "budget/run", static_cast<std::uint64_t>(k));
    {  // the calibration images: pixel noise, exact robot in the session
      bench::InspectCase c = exact;
      c.pixel_sigma = 0.2;
      const auto cal = bench::CalibrateRig(c, DeriveSeed(ks, "images"));
      const auto r = inspect::Inspect(clean[p].scans, cal, o_exact, &clean[p].detections);
      images.Add(Centres(r, truth), c0[p], Predicted(r, truth, Part::kHandEye));
    }
    {  // the session's robot error, exact images
      bench::InspectCase c = paper;
      c.pixel_sigma = 0;
      const auto cal = bench::CalibrateRig(c, DeriveSeed(ks, "session"));
      const auto r = inspect::Inspect(clean[p].scans, cal, o_exact, &clean[p].detections);
      session.Add(Centres(r, truth), c0[p], Predicted(r, truth, Part::kHandEye));
    }
    {  // the robot at the scans
      const auto scans = Reported(clean[p], paper, DeriveSeed(ks, "robot/accuracy"), ks);
      const auto r = inspect::Inspect(scans, cal0, o_paper, &clean[p].detections);
      robot.Add(Centres(r, truth), c0[p], Predicted(r, truth, Part::kRobot));
    }
    {  // the tool: pivot calibration by the paper robot (the theoretical value's error)
      const Vec3 t = bench::EstimateTcp(paper, truth_c[truth_c.size() / 2],
                                        DeriveSeed(ks, "tcp/accuracy"), DeriveSeed(ks, "tcp"));
      tcp.err.push_back((t - generators::DefaultTcp()).norm());
      ++tcp.runs;
    }
    {  // everything at once
      bench::InspectCase c = paper;
      c.pixel_sigma = 0.2;
      const auto cal = bench::CalibrateRig(c, DeriveSeed(ks, "all/calibration"));
      const auto scans = Reported(noisy[p], paper, DeriveSeed(ks, "all/robot"), ks);
      const auto r = inspect::Inspect(scans, cal, o_paper, &noisy[p].detections);
      all.Add(Centres(r, truth), truth_c, Predicted(r, truth, Part::kTotal));
    }
  }
  Table t({"source (alone)", "measured from", "runs", "mean |e| (mm)", "RMS |e| (mm)",
           "max |e| (mm)", "predicted RMS (mm)", "holes missed"});
  t.Row(recog.Cells("recognition: noise-free scans, exact chain", "truth"));
  t.Row(noise.Cells("scan noise (0.02 mm) and outliers", "noise-free"));
  t.Row(images.Cells("calibration images: 0.2 px noise -> intrinsics and hand-eye (ml)",
                     "exact chain"));
  t.Row(session.Cells("calibration robot poses: paper robot in the session -> hand-eye",
                      "exact chain"));
  t.Row(robot.Cells("robot at the scans: 0.3 mm / 0.03 deg accuracy + 0.06 mm repeatability",
                    "exact chain"));
  t.Row(tcp.Cells("tool (pivot calibration, paper robot): |t_flange_tcp error|", "truth"));
  t.Row(all.Cells("all together", "truth"));
  std::string md =
      "### Error budget (Monte Carlo)\n\nEach row turns one source on, the others off, "
      "and measures the base-frame hole centres from the noise-free, exactly calibrated "
      "run on the same scans (the first row: that run against the truth); `all together` "
      "turns every source on against the truth. The scans cycle through " +
      std::to_string(P) + " scan sets of the specimen (3 views at 20 degrees), so the first " +
      "two rows have " + std::to_string(P) + " runs; the others " + std::to_string(N) +
      ". Predicted: the part of inspect's covariance that models the source (recognition, "
      "hand-eye, robot; the total for the last row), as an RMS of |e|. The tool's error does "
      "not move the centres (they come from the camera chain) but the probe's pose and the "
      "paper's theoretical value.\n\n" +
      t.Markdown() + "\n";
  if (figures) {
    svg::BarChart b;
    b.title = "Table 1 error budget: each source alone, and all together";
    b.y_label = "mm (log)";
    b.log = true;
    b.series = {"mean |e|", "RMS |e|", "predicted RMS"};
    const std::pair<const char*, const RowStats*> rows[] = {
        {"recognition", &recog},     {"scan noise", &noise},     {"calibration images", &images},
        {"session robot", &session}, {"robot at scans", &robot}, {"tool (pivot)", &tcp},
        {"all together", &all}};
    for (const auto& [name, st] : rows) {
      const RowStats::Summary s = st->Summarise();
      b.groups.push_back({name, {s.mean, s.rms, s.pred_rms}});
    }
    b.hlines = {{0.107, "Table 1 published mean"}};
    md += AddFigure(figures, {"table1_budget.svg",
                              "Table 1 error budget: the error each source causes alone (mm, "
                              "log), with inspect's predicted RMS",
                              svg::Render(b)});
  }
  return md;
}

std::string RepeatabilitySection(const Table1Options& options) {
  // The robot returns to the same 3 poses 9 times (its repeatability, the same absolute
  // error each time); every measurement is a new scan; one calibration.
  bench::InspectCase c = SpecimenCase(options.seed);
  bench::SetRobot("paper", &c);
  const auto cal = bench::CalibrateRig(c, DeriveSeed(options.seed, "repeat/calibration"));
  const int features[4] = {0, 2, 6, 8};
  std::vector<std::vector<Vec3>> meas(4);
  std::vector<Vec3> truth_c;
  const std::uint64_t robot_seed = DeriveSeed(options.seed, "repeat/robot");
  for (int m = 0; m < 9; ++m) {
    const PoolEntry e =
        MakeEntry(DeriveSeed(options.seed, "repeat/scan", static_cast<std::uint64_t>(m)), false,
                  options.threads);
    const auto scans = Reported(
        e, c, robot_seed, DeriveSeed(options.seed, "repeat/pose", static_cast<std::uint64_t>(m)));
    const inspect::Options o = OptionsFor(c, options.threads, e.setup);
    const auto r = inspect::Inspect(scans, cal, o, &e.detections);
    const auto& truth = e.setup.part.holes();
    if (truth_c.empty())
      for (const auto& h : truth) truth_c.push_back(h.center);
    const auto cs = Centres(r, truth);
    for (int f = 0; f < 4; ++f)
      if (static_cast<std::size_t>(features[f]) < cs.size()) meas[f].push_back(cs[features[f]]);
  }
  Table t({"feature (hole)", "measurements", "mean centre (mm)", "sd x, y, z (mm)",
           "max distance from the mean (mm)", "mean − truth (mm)"});
  for (int f = 0; f < 4; ++f) {
    Vec3 mean = Vec3::Zero();
    int n = 0;
    for (const auto& x : meas[f])
      if (x.allFinite()) {
        mean += x;
        ++n;
      }
    if (n == 0) {
      t.Row({std::to_string(features[f] + 1), "0", "—", "—", "—", "—"});
      continue;
    }
    mean /= n;
    Vec3 var = Vec3::Zero();
    double far = 0;
    for (const auto& x : meas[f])
      if (x.allFinite()) {
        var += (x - mean).cwiseAbs2();
        far = std::max(far, (x - mean).norm());
      }
    var /= std::max(n - 1, 1);
    t.Row({std::to_string(features[f] + 1), std::to_string(n), V3(mean, 3), V3(var.cwiseSqrt(), 4),
           Fmt(far, 4), Fmt((mean - truth_c[static_cast<std::size_t>(features[f])]).norm(), 3)});
  }
  return "### Repeatability: 4 features, each measured 9 times (section 3.3)\n\nThe robot "
         "returns to the same three scan poses nine times (the paper robot: the same absolute "
         "error each time, new repeatability noise), every measurement a new scan, one "
         "calibration. The paper states the robot's repeatability (±0.04 mm) but prints no "
         "numbers for this study.\n\n" +
         t.Markdown() + "\n";
}

std::string PathSection(const Table1Options& options, std::vector<Figure>* figures) {
  bench::InspectCase c;
  c.scene = "casting";
  c.views = 4;
  c.view_angle = 45;
  c.seed = options.seed;
  bench::SetRobot("paper", &c);
  const bench::InspectRun run = bench::RunInspectCase(c, options.threads);
  const auto& plan = run.result.plan;
  std::string md = "### Path saving of the plans `inspect` makes on the casting\n\n";
  const int n = static_cast<int>(plan.poses.size());
  if (n < 2) {
    return md + "The casting (seed " + std::to_string(options.seed) +
           ", 4 views at 45 degrees): " + std::to_string(run.result.holes.size()) +
           " holes found of " + std::to_string(run.evaluation.holes_true) +
           "; too few for a path.\n\n";
  }
  // Nodes: the start, then the tool points.
  Points3 pts = {plan.start};
  for (const auto& p : plan.poses) pts.push_back(p.tool_point);
  const int m = static_cast<int>(pts.size());
  // The mean over every order of the open path from the start, in closed form: each hole is
  // first with probability 1/n, and each of the n - 1 legs joins a uniformly random ordered
  // pair of distinct holes.
  double first = 0, pair = 0;
  for (int i = 1; i < m; ++i) first += (pts[i] - pts[0]).norm();
  for (int i = 1; i < m; ++i)
    for (int j = 1; j < m; ++j)
      if (i != j) pair += (pts[i] - pts[j]).norm();
  const double mean = first / n + (n - 1) * pair / (static_cast<double>(n) * (n - 1));
  // The longest path: the shortest under C - d (exact for up to 16 holes).
  double C = 0;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) C = std::max(C, (pts[i] - pts[j]).norm());
  C += 1;
  std::vector<double> M(static_cast<std::size_t>(m * m), 0);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      if (i != j) M[static_cast<std::size_t>(i * m + j)] = C - (pts[i] - pts[j]).norm();
  tour::Problem p;
  p.instance = std::make_shared<tour::Instance>(tour::Instance::FromMatrix(M, m, "longest"));
  p.closed = false;
  p.start = 0;
  const tour::Result lr = tour::Solvers().Get("auto").Solve(p, tour::Options{});
  const double longest = IsUsable(lr.summary.termination) ? (m - 1) * C - lr.length : std::nan("");
  Table t({"holes found / true", "planned (mm)", "proven optimal", "mean order (mm)",
           "longest order (mm)", "efficiency (longest − planned) / longest",
           "saving vs the mean order", "paper (Table 3, 4 features)"});
  t.Row({std::to_string(run.evaluation.matches.size()) + " / " +
             std::to_string(run.evaluation.holes_true),
         Fmt(plan.length, 1), plan.optimal ? "yes" : "no", Fmt(mean, 1), Fmt(longest, 1),
         Percent((longest - plan.length) / longest), Percent((mean - plan.length) / mean),
         "11.5 % (10.7 % quoted in the abstract)"});
  md += "The casting (seed " + std::to_string(options.seed) +
        ", 4 views at 45 degrees, the paper robot, exact calibration), the probe's tool points "
        "at the found holes from the first pose's tool point. The paper's efficiency compares "
        "the shortest with the longest order.\n\n" +
        t.Markdown() + "\n";
  if (figures)
    md += AddFigure(figures, {"table1_casting_plan.svg",
                              "The inspection path inspect planned on the casting (base frame, "
                              "seen along the mean hole axis), with each hole's 1-sigma ellipse",
                              PlanSvg(run.result)});
  return md;
}

}  // namespace

std::string PaperTable1Section(const Table1Options& options, std::vector<Figure>* figures) {
  const Stopwatch w;
  std::string md = "## Table 1 — positioning accuracy, simulated end to end\n\n";
  md +=
      "The chain of section 3: a calibration session of the eye-in-hand rig (15 views of a "
      "chessboard, 0.2 px noise, the paper robot: 0.3 mm / 0.03 deg absolute accuracy and "
      "0.06 mm / 0.005 deg repeatability) -> the hand-eye by `ml` -> the tool by pivot "
      "calibration -> the specimen (9 holes of 8 mm) scanned from 3 robot poses at 20 degrees "
      "with the same robot -> `inspect` (registration `joint_ceres`, holes in each view, merged, "
      "base frame) -> the centres against the truth and against the paper's theoretical value "
      "(the tool centre the robot's forward kinematics reports with the probe's tip at the "
      "hole).\n\n";
  bench::InspectRun run;
  md += Table1Run(options, &run, figures);
  md += BudgetSection(options, figures);
  md += RepeatabilitySection(options);
  md += PathSection(options, figures);
  md += "(Section computed in " + Fmt(w.Seconds(), 0) + " s.)\n\n";
  return md;
}

}  // namespace castbench::reports
