// Shared pieces of the castbench command line: errors with exit codes, JSON output, and
// parsing helpers. Verbs live one per file (verb_*.cc) and are added in main.cc.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "algorithms/core/types.h"

namespace castbench::cli {

// Bad input or usage: exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Json = nlohmann::ordered_json;

// Prints one JSON object on stdout.
void PrintJson(const Json& j);
Json ToJson(const Vec3& v);
// A 4x4 transform as 16 numbers, row-major (DESIGN.md).
Json Matrix16(const Isometry3& T);

// --robot-sigma MM,DEG: two non-negative numbers, both zero or both positive; throws
// UsageError otherwise.
void ParseRobotSigma(const std::string& text, double* mm, double* deg);

// "x,y,z" or "x,y" (z = 0); throws UsageError naming the flag.
Vec3 ParseVec3(const std::string& text, const std::string& flag);

// The shared/data directory: $CASTBENCH_DATA, or shared/data beside an ancestor of the
// working directory or of the executable. Throws UsageError if not found.
std::string SharedDataDir();

// Each verb registers a subcommand; its callback does the work and may throw.
void AddListVerb(CLI::App& app);
void AddPlanVerb(CLI::App& app);
void AddEvaluateVerb(CLI::App& app);
void AddReportVerb(CLI::App& app);
void AddFitCircleVerb(CLI::App& app);
void AddFitPlaneVerb(CLI::App& app);
void AddGenerateVerb(CLI::App& app);
void AddFitCylinderVerb(CLI::App& app);
void AddDetectHolesVerb(CLI::App& app);
void AddMergeVerb(CLI::App& app);
void AddDetectFeaturesVerb(CLI::App& app);
void AddInspectVerb(CLI::App& app);

// The `calibrate` verb: returns it, adding it on first use, so each calibrate subcommand
// (camera, hand-eye, tcp) lives in its own verb_calibrate_*.cc and adds itself to it.
CLI::App& CalibrateVerb(CLI::App& app);
// calibrate camera, calibrate tcp (verb_calibrate_camera.cc).
void AddCalibrateCameraVerbs(CLI::App& app);
void AddCalibrateHandEyeVerb(CLI::App& app);

}  // namespace castbench::cli
