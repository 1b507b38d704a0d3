#include "benchmarks/tour_accuracy.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <ostream>
#include <stdexcept>

#include "algorithms/tour/one_tree.h"
#include "algorithms/tour/solver.h"
#include "datasets/catalogue.h"
#include "datasets/tsplib.h"

namespace castbench::bench {

namespace {

Record MakeRecord(const std::string& method, const std::string& dataset, std::uint64_t seed,
                  long long instance, const tour::Problem& problem, const tour::Result& r) {
  Record rec;
  rec.family = "tour";
  rec.method = method;
  rec.dataset = dataset;
  rec.seed = seed;
  rec.instance = instance;
  rec.termination = std::string(ToString(r.summary.termination));
  rec.seconds = r.summary.seconds;
  rec.metrics["n"] = problem.size();
  rec.metrics["closed"] = problem.closed ? 1 : 0;
  const bool usable = IsUsable(r.summary.termination);
  rec.metrics["length"] = usable ? r.length : std::nan("");
  rec.metrics["optimal"] = r.summary.optimal ? 1 : 0;
  rec.metrics["lower_bound"] = r.summary.lower_bound >= 0 ? r.summary.lower_bound : std::nan("");
  rec.metrics["iterations"] = static_cast<double>(r.summary.iterations);
  if (!r.summary.method.empty() && r.summary.method != method) {
    rec.labels["ran"] = r.summary.method;
  }
  if (!usable && !r.summary.message.empty()) rec.labels["message"] = r.summary.message;
  if (usable) {
    std::string why;
    if (!tour::IsValidOrder(problem, r.order, &why)) {
      rec.termination = "invalid_order";
      rec.labels["message"] = why;
      rec.metrics["length"] = std::nan("");
    }
  }
  return rec;
}

// Fills ref and gap: the reference is a given optimum, else the best proven optimum among
// the records, else the largest proven lower bound (records' and the 1-tree bound).
void AttachGaps(std::vector<Record>& recs, const tour::Problem& problem, double known_optimum) {
  double ref = known_optimum;
  std::string kind = ref > 0 ? "published_optimum" : "";
  if (ref <= 0) {
    for (const auto& r : recs) {
      if (r.Metric("optimal") == 1 && std::isfinite(r.Metric("length"))) {
        ref = r.Metric("length");
        kind = "optimum";
        break;
      }
    }
  }
  if (ref <= 0) {
    double best_ub = std::numeric_limits<double>::infinity();
    double lb = 0;
    for (const auto& r : recs) {
      const double len = r.Metric("length");
      if (std::isfinite(len)) best_ub = std::min(best_ub, len);
      const double b = r.Metric("lower_bound");
      if (std::isfinite(b)) lb = std::max(lb, b);
    }
    if (problem.size() >= 3 && problem.size() <= 2000) {
      if (problem.closed) {
        lb = std::max(lb, tour::HeldKarpBound(*problem.instance, best_ub, 1000).bound);
      } else {
        const auto red = tour::ReduceOpenPathToTour(problem);
        lb = std::max(
            lb, tour::HeldKarpBound(red.instance, best_ub + red.offset, 1000).bound - red.offset);
      }
    }
    ref = lb;
    kind = "lower_bound";
  }
  for (auto& r : recs) {
    r.metrics["reference"] = ref;
    r.labels["reference"] = kind;
    const double len = r.Metric("length");
    r.metrics["gap"] = (std::isfinite(len) && ref > 0) ? len / ref - 1.0 : std::nan("");
  }
}

std::vector<std::string> MethodsOrAll(const std::vector<std::string>& methods) {
  if (!methods.empty()) {
    for (const auto& m : methods) tour::Solvers().Get(m);  // throws for unknown names
    return methods;
  }
  return tour::Solvers().Names();
}

}  // namespace

std::vector<Record> RunTourComparison(const TourSuiteOptions& options, std::ostream* progress) {
  std::vector<Record> all;
  const auto methods = MethodsOrAll(options.methods);
  tour::Options opt;
  opt.time_limit = options.time_limit;
  opt.seed = options.seed;
  long long cases = 0;
  for (const auto& ds_name : options.datasets) {
    const auto& ds = datasets::FindTourDataset(ds_name);
    for (int n : options.sizes) {
      for (int i = 0; i < options.instances; ++i) {
        const long long case_index = cases++;
        if (!options.shard.Take(case_index)) continue;
        const tour::Problem problem = datasets::MakeTourProblem(ds, n, options.seed, i);
        std::vector<Record> recs;
        for (const auto& m : methods) {
          const tour::Result r = tour::Solvers().Get(m).Solve(problem, opt);
          recs.push_back(
              MakeRecord(m, ds.name + "_n" + std::to_string(n), options.seed, i, problem, r));
          recs.back().metrics["features"] = n;
          recs.back().labels["layout"] = ds.name;
          if (progress) {
            *progress << "tour_comparison " << ds.name << " n=" << n << " #" << i << " " << m
                      << ": " << recs.back().termination << " " << r.summary.seconds << " s\n";
          }
        }
        AttachGaps(recs, problem, -1);
        for (auto& r : recs) r.case_index = case_index;
        all.insert(all.end(), recs.begin(), recs.end());
      }
    }
  }
  SetCases(&all, cases);
  return all;
}

std::vector<std::pair<std::string, double>> ReadOptima(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open optima file");
  std::vector<std::pair<std::string, double>> out;
  std::string line;
  long no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) {
      throw std::runtime_error(path + ":" + std::to_string(no) + ": expected 'name : optimum'");
    }
    std::string name = line.substr(0, colon);
    name.erase(name.find_last_not_of(" \t") + 1);
    name.erase(0, name.find_first_not_of(" \t"));
    try {
      out.emplace_back(name, std::stod(line.substr(colon + 1)));
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(no) + ": optimum is not a number");
    }
  }
  return out;
}

std::vector<Record> RunTsplibSuite(const TsplibSuiteOptions& options, std::ostream* progress) {
  const auto optima = ReadOptima(options.directory + "/optima.txt");
  const auto methods = MethodsOrAll(options.methods);
  tour::Options opt;
  opt.time_limit = options.time_limit;
  std::vector<Record> all;
  long long cases = 0;
  for (const auto& name : options.instances) {
    const long long case_index = cases++;
    if (!options.shard.Take(case_index)) continue;
    double optimum = -1;
    for (const auto& [k, v] : optima)
      if (k == name) optimum = v;
    const auto tsp = datasets::ReadTsplib(options.directory + "/" + name + ".tsp");
    tour::Problem problem;
    problem.instance = std::make_shared<tour::Instance>(tsp.instance);
    problem.closed = true;
    std::vector<Record> recs;
    for (const auto& m : methods) {
      const tour::Result r = tour::Solvers().Get(m).Solve(problem, opt);
      recs.push_back(MakeRecord(m, name, 0, 0, problem, r));
      if (progress) {
        *progress << "tsplib " << name << " " << m << ": " << recs.back().termination << " "
                  << r.summary.seconds << " s\n";
      }
    }
    AttachGaps(recs, problem, optimum);
    for (auto& r : recs) r.case_index = case_index;
    all.insert(all.end(), recs.begin(), recs.end());
  }
  SetCases(&all, cases);
  return all;
}

}  // namespace castbench::bench
