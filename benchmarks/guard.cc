// castbench_guard: the regression guard. Compares a Google Benchmark JSON run with a
// committed baseline as ratios: each benchmark's time is divided by the reference benchmark's
// time of the same run, and the current normalised time by the baseline's. A ratio above the
// threshold is a regression: the table is printed and the exit code is 1 (2 for bad input).
//
//   castbench_guard --baseline benchmarks/baseline/tour.json --current run.json
//                   [--threshold 1.5] [--reference BM_Reference]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

namespace {

// name -> cpu time in ns; the median aggregate when repetitions were run.
std::map<std::string, double> Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  // Google Benchmark writes NaN/inf for undefined counter statistics (the stddev of a
  // counter over one-point groups), which is not JSON: read them as null.
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = std::regex_replace(
      ss.str(), std::regex(R"((:\s*)-?(nan|NaN|inf|Inf|infinity|Infinity)\b)"), "$1null");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not Google Benchmark JSON (" + e.what() + ")");
  }
  if (!j.contains("benchmarks") || !j["benchmarks"].is_array()) {
    throw std::runtime_error(path + ": no 'benchmarks' array");
  }
  const std::map<std::string, double> unit = {{"ns", 1.0}, {"us", 1e3}, {"ms", 1e6}, {"s", 1e9}};
  std::map<std::string, double> iter, median;
  for (const auto& b : j["benchmarks"]) {
    const std::string run = b.value("run_name", b.value("name", std::string()));
    const double scale =
        unit.count(b.value("time_unit", "ns")) ? unit.at(b.value("time_unit", "ns")) : 1.0;
    const double t = b.value("cpu_time", 0.0) * scale;
    if (b.value("error_occurred", false) || !(t > 0)) continue;  // skipped with an error
    if (b.value("run_type", "iteration") == "aggregate") {
      if (b.value("aggregate_name", "") == "median") median[run] = t;
    } else if (!iter.count(run)) {
      iter[run] = t;
    }
  }
  for (const auto& [k, v] : median) iter[k] = v;
  return iter;
}

}  // namespace

int main(int argc, char** argv) {
  std::string baseline, current, reference = "BM_Reference";
  double threshold = 1.5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&](const char* flag) -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "castbench_guard: error: " << flag << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--baseline")
      baseline = next("--baseline");
    else if (a == "--current")
      current = next("--current");
    else if (a == "--reference")
      reference = next("--reference");
    else if (a == "--threshold") {
      try {
        threshold = std::stod(next("--threshold"));
      } catch (const std::exception&) {
        threshold = -1;
      }
      if (!(threshold > 1.0)) {
        std::cerr << "castbench_guard: error: --threshold must be a number > 1\n";
        return 2;
      }
    } else {
      std::cerr << "castbench_guard: error: unknown argument '" << a
                << "' (usage: --baseline F --current F [--threshold R] [--reference NAME])\n";
      return 2;
    }
  }
  if (baseline.empty() || current.empty()) {
    std::cerr << "castbench_guard: error: --baseline and --current are required\n";
    return 2;
  }
  std::map<std::string, double> base, cur;
  try {
    base = Load(baseline);
    cur = Load(current);
  } catch (const std::exception& e) {
    std::cerr << "castbench_guard: error: " << e.what() << "\n";
    return 2;
  }
  if (!base.count(reference) || !cur.count(reference) || base[reference] <= 0 ||
      cur[reference] <= 0) {
    std::cerr << "castbench_guard: error: reference benchmark '" << reference
              << "' missing from one of the runs\n";
    return 2;
  }
  const double machine = cur[reference] / base[reference];
  std::printf("reference %s: current/baseline = %.3f (machine speed factor, divided out)\n",
              reference.c_str(), machine);
  std::printf("%-40s %14s %14s %8s  %s\n", "benchmark", "baseline(ns)", "current(ns)", "ratio",
              "verdict");
  int regressions = 0, compared = 0;
  for (const auto& [name, b] : base) {
    if (name == reference) continue;
    auto it = cur.find(name);
    if (it == cur.end()) {
      std::printf("%-40s %14.0f %14s %8s  missing from current run\n", name.c_str(), b, "—", "—");
      continue;
    }
    const double ratio = (it->second / cur[reference]) / (b / base[reference]);
    const bool bad = ratio > threshold;
    regressions += bad;
    ++compared;
    std::printf("%-40s %14.0f %14.0f %8.3f  %s\n", name.c_str(), b, it->second, ratio,
                bad ? "REGRESSION" : "ok");
  }
  for (const auto& [name, c] : cur) {
    if (!base.count(name))
      std::printf("%-40s %14s %14.0f %8s  new (not in baseline)\n", name.c_str(), "—", c, "—");
  }
  std::printf("%d compared, %d regressions beyond %.2fx\n", compared, regressions, threshold);
  return regressions > 0 ? 1 : 0;
}
