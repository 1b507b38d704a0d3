// castbench generate --scene NAME --seed N --out DIR [--param key=value ...]: a synthetic
// casting scanned by the structured-light camera model; writes DIR/scan_NNN.ply (organised,
// camera coordinates), DIR/spliced.ply (all scans in base coordinates), DIR/truth.json, and
// the inspect verb's inputs DIR/poses.json (the reported flange poses) and DIR/calibration.json
// (the rig's true hand-eye and tool).
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "algorithms/core/timer.h"
#include "apps/cli.h"
#include "datasets/calibration_session.h"
#include "datasets/inspect_session.h"
#include "datasets/point_cloud.h"
#include "generators/calibration_session.h"
#include "generators/scenes.h"
#include "generators/truth.h"

namespace castbench::cli {

namespace {

struct GenerateArgs {
  std::string scene, out, format = "ply", seed_text;
  std::uint64_t seed = 0;
  std::vector<std::string> params;
  int threads = 0;
  bool json = false;
};

datasets::CloudFile ToCloud(const generators::Scan& s) {
  datasets::CloudFile c;
  c.width = s.width;
  c.height = s.height;
  c.xyz = s.xyz;
  c.surface = s.surface;
  c.boundary = s.boundary;
  return c;
}

void Write(const std::string& path, const datasets::CloudFile& c, const std::string& format) {
  if (format == "pcd") {
    datasets::WritePcd(path, c, datasets::Encoding::kBinary);
  } else {
    datasets::WritePly(
        path, c, format == "ply-ascii" ? datasets::Encoding::kAscii : datasets::Encoding::kBinary);
  }
}

// A non-negative decimal integer that fits 64 bits (CLI11 would wrap "-1").
std::uint64_t ParseSeed(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || *end != '\0' ||
      errno == ERANGE) {
    throw UsageError("--seed expects a non-negative integer below 2^64, found '" + text + "'");
  }
  return v;
}

// --scene calibration-session: not a scanned casting but a calibration session of the
// eye-in-hand rig; writes DIR/session.json (the calibrate verb's input) and DIR/truth.json.
void RunCalibrationSession(const GenerateArgs& a,
                           const std::vector<std::pair<std::string, std::string>>& overrides) {
  Stopwatch timer;
  generators::CalibrationSessionData g;
  try {
    const auto params = generators::ResolveParams(generators::CalibrationSessionScene(), overrides);
    g = generators::GenerateCalibrationSession(generators::CalibrationSpecFromParams(params),
                                               a.seed);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--param: ") + e.what());
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out))
    throw UsageError("--out: cannot create directory '" + a.out + "'");
  datasets::CalibrationSession s;
  s.width = g.spec.width;
  s.height = g.spec.height;
  s.model = g.model;
  if (g.spec.target == generators::CalibrationTarget::kCircleGrid)
    s.circle_diameter = g.spec.circle_diameter;
  for (std::size_t k = 0; k < g.image.size(); ++k) {
    datasets::CalibrationView v;
    v.T_base_flange = g.T_base_flange[k];
    v.image = g.image[k];
    s.views.push_back(v);
  }
  const std::string session_path = (fs::path(a.out) / "session.json").string();
  datasets::WriteCalibrationSession(s, session_path);
  const std::string truth_path = (fs::path(a.out) / "truth.json").string();
  std::ofstream truth(truth_path);
  truth << generators::CalibrationTruthJson(g);
  if (!truth) throw std::runtime_error("cannot write " + truth_path);
  if (a.json) {
    PrintJson({{"scene", a.scene},
               {"seed", a.seed},
               {"out", a.out},
               {"session", "session.json"},
               {"truth", "truth.json"},
               {"views", g.image.size()},
               {"points_per_view", g.model.size()},
               {"seconds", timer.Seconds()}});
    return;
  }
  std::cout << a.scene << " seed " << a.seed << ": " << g.image.size() << " views of "
            << g.model.size() << " points in " << session_path << "\n";
}

void RunGenerate(GenerateArgs a) {
  a.seed = ParseSeed(a.seed_text);
  std::vector<std::pair<std::string, std::string>> overrides;
  for (const auto& kv : a.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UsageError("--param expects key=value, found '" + kv + "'");
    }
    overrides.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  if (a.scene == generators::kCalibrationSessionScene) {
    RunCalibrationSession(a, overrides);
    return;
  }
  const generators::SceneInfo* info = generators::FindScene(a.scene);
  if (!info) {
    std::string known;
    for (const auto& s : generators::Scenes()) known += (known.empty() ? "" : ", ") + s.name;
    known += std::string(", ") + generators::kCalibrationSessionScene;
    throw UsageError("unknown scene '" + a.scene + "' (known: " + known + ")");
  }
  Stopwatch timer;
  generators::SceneScans scans;
  try {
    const auto params = generators::ResolveParams(*info, overrides);
    scans = generators::GenerateScene(generators::BuildScene(a.scene, params, a.seed), a.seed,
                                      a.threads);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--param: ") + e.what());
  }
  const double gen_seconds = timer.Seconds();
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out))
    throw UsageError("--out: cannot create directory '" + a.out + "'");
  const std::string ext = a.format == "pcd" ? ".pcd" : ".ply";
  generators::TruthFiles files;
  Json scan_json = Json::array();
  for (std::size_t i = 0; i < scans.scans.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "scan_%03zu", i);
    files.scans.push_back(name + ext);
    Write((fs::path(a.out) / files.scans.back()).string(), ToCloud(scans.scans[i]), a.format);
    scan_json.push_back({{"file", files.scans.back()},
                         {"valid_points", scans.scans[i].valid},
                         {"part_points", scans.scans[i].on_part}});
  }
  const auto spliced = generators::Splice(scans);
  datasets::CloudFile sc;
  sc.width = static_cast<int>(spliced.points.size());
  sc.height = 1;
  for (const auto& p : spliced.points) sc.xyz.push_back(p.cast<float>());
  sc.surface = spliced.surface;
  sc.boundary = spliced.boundary;
  files.spliced = "spliced" + ext;
  Write((fs::path(a.out) / files.spliced).string(), sc, a.format);
  const std::string truth_path = (fs::path(a.out) / "truth.json").string();
  std::ofstream truth(truth_path);
  truth << generators::TruthJson(scans, files);
  if (!truth) throw std::runtime_error("cannot write " + truth_path);
  // The inspect verb's inputs: the flange poses the robot reports, and the rig's calibration
  // (the true hand-eye and tool; `calibrate hand-eye` and `calibrate tcp` estimate them).
  {
    std::vector<datasets::InspectionPose> poses;
    for (std::size_t i = 0; i < scans.scans.size(); ++i)
      poses.push_back({files.scans[i], scans.setup.views[i].T_base_flange_reported});
    datasets::WriteInspectionPoses(poses, (fs::path(a.out) / "poses.json").string());
    datasets::InspectionCalibration cal;
    cal.T_flange_camera = scans.setup.T_flange_camera;
    cal.t_flange_tcp = generators::DefaultTcp();
    datasets::WriteInspectionCalibration(cal, (fs::path(a.out) / "calibration.json").string());
  }
  const double seconds = timer.Seconds();
  if (a.json) {
    PrintJson({{"scene", a.scene},
               {"seed", a.seed},
               {"out", a.out},
               {"scans", scan_json},
               {"spliced", {{"file", files.spliced}, {"points", spliced.points.size()}}},
               {"truth", "truth.json"},
               {"poses", "poses.json"},
               {"calibration", "calibration.json"},
               {"holes", scans.setup.part.holes().size()},
               {"generate_seconds", gen_seconds},
               {"seconds", seconds}});
    return;
  }
  std::cout << a.scene << " seed " << a.seed << ": " << scans.scans.size() << " scan(s) in "
            << a.out << "\n";
  for (const auto& s : scan_json) {
    std::cout << "  " << s["file"].get<std::string>() << ": "
              << s["valid_points"].get<std::size_t>() << " valid points, "
              << s["part_points"].get<std::size_t>() << " on the part\n";
  }
  std::cout << "  " << files.spliced << ": " << spliced.points.size()
            << " points in base coordinates\n  truth.json: " << scans.setup.part.holes().size()
            << " holes, " << scans.setup.part.surfaces().size() << " surfaces\n";
}

}  // namespace

void AddGenerateVerb(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "generate", "Scan a synthetic casting with the depth-camera model; write PLY + truth.json");
  auto a = std::make_shared<GenerateArgs>();
  cmd->add_option("--scene", a->scene, "Scene name (see 'castbench list')")->required();
  cmd->add_option("--seed", a->seed_text, "Seed of the camera noise and artefacts (0..2^64-1)")
      ->required();
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->add_option("--param", a->params, "Scene parameter key=value (repeatable)");
  cmd->add_option("--format", a->format, "Cloud files: ply (binary), ply-ascii or pcd")
      ->check(CLI::IsMember({"ply", "ply-ascii", "pcd"}));
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores); output is the same");
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->callback([a] { RunGenerate(*a); });
}

}  // namespace castbench::cli
