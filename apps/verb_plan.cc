#include <algorithm>
#include <iostream>
#include <memory>

#include "algorithms/tour/solver.h"
#include "apps/cli.h"
#include "datasets/point_cloud.h"
#include "datasets/point_file.h"
#include "datasets/tsplib.h"

namespace castbench::cli {

namespace {

struct PlanArgs {
  std::string input, start, method = "auto";
  int start_node = -1;
  bool closed = false, json = false;
  double time_limit = 2.0;
  std::uint64_t seed = 0;
  int max_enumerate = 11;
  double memory_limit_mb = 4096;
};

// Two identical points make a meaningless plan (a feature listed twice).
void RejectDuplicates(const Points3& pts, const std::string& file) {
  std::vector<int> idx(pts.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  auto key = [&](int i) { return std::tuple(pts[i].x(), pts[i].y(), pts[i].z()); };
  std::sort(idx.begin(), idx.end(),
            [&](int a, int b) { return key(a) < key(b) || (key(a) == key(b) && a < b); });
  for (std::size_t k = 1; k < idx.size(); ++k) {
    if (key(idx[k - 1]) == key(idx[k])) {
      throw UsageError(file + ": points " + std::to_string(idx[k - 1]) + " and " +
                       std::to_string(idx[k]) + " are identical (duplicate feature)");
    }
  }
}

void RunPlan(const PlanArgs& a) {
  if (!a.start.empty() && a.start_node >= 0) {
    throw UsageError("give either --start x,y,z or --start-node K, not both");
  }
  std::shared_ptr<tour::Instance> inst;
  const std::string ext = datasets::Extension(a.input);
  if (ext == ".tsp") {
    inst = std::make_shared<tour::Instance>(datasets::ReadTsplib(a.input).instance);
  } else {
    const auto pf = datasets::ReadPointCloud(a.input);
    RejectDuplicates(pf.points, a.input);
    inst = std::make_shared<tour::Instance>(
        tour::Instance::FromPoints(pf.points, tour::Metric::kEuclidean, a.input));
  }
  const int file_nodes = inst->size();
  tour::Problem problem;
  problem.closed = a.closed;
  bool extra_start = false;
  if (!a.start.empty()) {
    const Vec3 s = ParseVec3(a.start, "--start");
    inst = std::make_shared<tour::Instance>(inst->WithExtraPoint(s));
    problem.start = file_nodes;
    extra_start = true;
  } else {
    problem.start = a.start_node >= 0 ? a.start_node : 0;
    if (problem.start >= file_nodes) {
      throw UsageError("--start-node " + std::to_string(problem.start) + " is outside 0.." +
                       std::to_string(file_nodes - 1) + " (" + a.input + " has " +
                       std::to_string(file_nodes) + " nodes)");
    }
  }
  problem.instance = inst;
  if (problem.size() < 2) {
    throw UsageError(a.input + ": a plan needs at least 2 nodes, found " +
                     std::to_string(file_nodes) + " point(s) and no --start");
  }
  tour::Options opt;
  opt.time_limit = a.time_limit;
  opt.seed = a.seed;
  opt.enumerate_max_nodes = a.max_enumerate;
  opt.memory_limit_mb = a.memory_limit_mb;
  std::string why;
  if (!opt.IsValid(&why)) throw UsageError(why);
  const tour::Result r = tour::Solvers().Get(a.method).Solve(problem, opt);
  if (!IsUsable(r.summary.termination)) {
    throw UsageError(a.method + ": " + std::string(ToString(r.summary.termination)) + ": " +
                     r.summary.message);
  }
  // Report indices of the input file; an extra start point is not one of them.
  std::vector<int> order;
  for (int v : r.order)
    if (!(extra_start && v == problem.start)) order.push_back(v);
  if (a.json) {
    Json j;
    j["method"] = r.summary.method;
    j["requested"] = a.method;
    j["length"] = r.length;
    j["order"] = order;
    j["closed"] = problem.closed;
    j["optimal"] = r.summary.optimal;
    j["lower_bound"] = r.summary.lower_bound >= 0 ? Json(r.summary.lower_bound) : Json(nullptr);
    j["seconds"] = r.summary.seconds;
    j["termination"] = std::string(ToString(r.summary.termination));
    j["start"] = extra_start ? Json("extra") : Json(problem.start);
    if (!r.summary.message.empty()) j["message"] = r.summary.message;
    PrintJson(j);
    return;
  }
  std::cout << "method:      " << r.summary.method
            << (a.method != r.summary.method ? " (requested " + a.method + ")" : "")
            << "\nlength:      " << r.length << "\nclosed:      " << (problem.closed ? "yes" : "no")
            << "\noptimal:     " << (r.summary.optimal ? "proven" : "not proven")
            << "\nlower bound: "
            << (r.summary.lower_bound >= 0 ? std::to_string(r.summary.lower_bound) : "none")
            << "\nseconds:     " << r.summary.seconds
            << "\norder:      " << (extra_start ? " start" : "");
  for (int v : order) std::cout << ' ' << v;
  std::cout << "\n";
}

}  // namespace

void AddPlanVerb(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  auto* cmd = app.add_subcommand(
      "plan", "Plan the order of visiting features: open path from a start, or a closed tour");
  cmd->add_option("--input", a->input, "TSPLIB .tsp, or a point file (.xyz .txt .csv .ds)")
      ->required();
  cmd->add_option("--start", a->start,
                  "Extra start point x,y,z not in the input (the end "
                  "effector's initial point O)");
  cmd->add_option("--start-node", a->start_node, "Start at node K of the input (0-based)")
      ->check(CLI::Range(0, 2147483647));
  cmd->add_flag("--closed", a->closed, "Closed tour (return to the start); default open path");
  cmd->add_option("--method", a->method, "Tour method (castbench list)")->default_val("auto");
  cmd->add_option("--time-limit", a->time_limit, "Seconds for time-limited methods")
      ->default_val(2.0);
  cmd->add_option("--seed", a->seed, "Seed for randomised methods")->default_val(0);
  cmd->add_option("--max-enumerate", a->max_enumerate, "enumerate refuses more nodes than this")
      ->default_val(11);
  cmd->add_option("--memory-limit-mb", a->memory_limit_mb, "held_karp table limit")
      ->default_val(4096);
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->callback([a] { RunPlan(*a); });
}

}  // namespace castbench::cli
