#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/cli.h"
#include "benchmarks/records.h"
#include "reports/calibration_tables.h"
#include "reports/cylinder_tables.h"
#include "reports/hole_tables.h"
#include "reports/inspect_suite_tables.h"
#include "reports/normals_tables.h"
#include "reports/paper.h"
#include "reports/tour_tables.h"

namespace castbench::cli {

namespace {

struct ReportArgs {
  std::string kind, out;
  std::vector<std::string> records;
  int budget_runs = 200;
  bool no_simulation = false;
};

// Every --records file, concatenated; a missing file or none given is a usage error.
std::vector<bench::Record> LoadRecords(const ReportArgs& a) {
  if (a.records.empty()) throw UsageError("report " + a.kind + " needs --records FILE.jsonl");
  std::vector<bench::Record> recs;
  for (const auto& f : a.records) {
    if (!std::filesystem::exists(f)) throw UsageError(f + ": no such records file");
    auto r = bench::ReadRecords(f);
    recs.insert(recs.end(), r.begin(), r.end());
  }
  return recs;
}

std::string OutputPath(const ReportArgs& a, const std::string& file) {
  std::filesystem::create_directories(a.out);
  return a.out + "/" + file;
}

// Writes `text` to DIR/file (a.out) and returns the path; a file that cannot be written, or
// a write that fails, is an error naming it.
std::string WriteReportFile(const ReportArgs& a, const std::string& file, const std::string& text) {
  const std::string path = OutputPath(a, file);
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
  return path;
}

void WriteFigures(const ReportArgs& a, const std::vector<reports::Figure>& figures) {
  for (const auto& f : figures) WriteReportFile(a, f.file, f.svg);
}

void RunReport(const ReportArgs& a) {
  if (a.kind == "paper") {
    if (a.budget_runs < 1) throw UsageError("--budget-runs must be at least 1");
    reports::PaperOptions po;
    po.budget_runs = a.budget_runs;
    po.simulation = !a.no_simulation;
    const std::string path = reports::WritePaperReport(a.out, po);
    std::cerr << "castbench: wrote " << path << "\n";
    return;
  }
  if (a.kind == "tour") {
    const std::string path = WriteReportFile(
        a, "tour_comparison.md",
        "# Tour methods compared\n\nOpen path from the start O (the paper's problem) on "
        "generated layouts; closed tours on TSPLIB. Gap is to the proven optimum where an "
        "exact method finished (or the published optimum), else to the Held-Karp lower "
        "bound.\n\n" +
            reports::TourComparisonSection(LoadRecords(a)));
    std::cerr << "castbench: wrote " << path << "\n";
    return;
  }
  if (a.kind == "cylinder") {
    std::vector<reports::Figure> figures;
    const std::string path = WriteReportFile(
        a, "cylinder_arcs.md",
        "# Cylinder methods compared\n\n" + reports::CylinderArcsSection(LoadRecords(a), &figures));
    WriteFigures(a, figures);
    std::cerr << "castbench: wrote " << path << " and " << figures.size() << " figures\n";
    return;
  }
  if (a.kind == "holes") {
    std::vector<reports::Figure> figures;
    const std::vector<bench::Record> recs = LoadRecords(a);
    // The holes suite's section, and the holes_anywhere suite's when its records are given.
    const std::string anywhere = reports::HolesAnywhereSection(recs, &figures);
    const bool plates = std::any_of(recs.begin(), recs.end(),
                                    [](const bench::Record& r) { return r.family == "holes"; });
    const std::string path = WriteReportFile(
        a, "holes.md",
        "# Boundary methods compared on holes\n\n" +
            (plates || anywhere.empty() ? reports::HolesSuiteSection(recs, &figures) + "\n"
                                        : std::string()) +
            anywhere);
    WriteFigures(a, figures);
    std::cerr << "castbench: wrote " << path << " and " << figures.size() << " figures\n";
    return;
  }
  if (a.kind == "normals") {
    const std::string path = WriteReportFile(
        a, "normals.md",
        "# Normal estimators compared\n\n" + reports::NormalsSection(LoadRecords(a)));
    std::cerr << "castbench: wrote " << path << "\n";
    return;
  }
  if (a.kind == "calibration") {
    const std::vector<bench::Record> recs = LoadRecords(a);
    const std::string path =
        WriteReportFile(a, "calibration.md",
                        "# Hand-eye methods compared\n\n![translation error against pixel noise]"
                        "(calibration_error_vs_noise.svg)\n\n" +
                            reports::CalibrationSection(recs));
    const std::string svg = WriteReportFile(a, "calibration_error_vs_noise.svg",
                                            reports::CalibrationErrorPlotSvg(recs));
    std::cerr << "castbench: wrote " << path << " and " << svg << "\n";
    return;
  }
  if (a.kind == "inspect") {
    const std::string path =
        WriteReportFile(a, "inspect_suite.md",
                        "# The inspection end to end (`evaluate --suite inspect`)\n\n" +
                            reports::InspectSuiteSection(LoadRecords(a)));
    std::cerr << "castbench: wrote " << path << "\n";
    return;
  }
  throw UsageError("unknown report '" + a.kind +
                   "' (known: paper, tour, cylinder, holes, normals, calibration, inspect)");
}

}  // namespace

void AddReportVerb(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report",
                                 "Turn records into Markdown tables; 'paper' "
                                 "regenerates the paper's tables");
  cmd->add_option("kind", a->kind,
                  "paper | tour | cylinder | holes | normals | calibration | inspect")
      ->required();
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->add_option("--records", a->records, "Records files (report tour)");
  cmd->add_option("--budget-runs", a->budget_runs,
                  "report paper: Monte Carlo runs per row of Table 1's error budget")
      ->default_val(200);
  cmd->add_flag("--no-simulation", a->no_simulation,
                "report paper: skip Table 1's end-to-end simulation (minutes)");
  cmd->callback([a] { RunReport(*a); });
}

}  // namespace castbench::cli
