#include <iostream>

#include "algorithms/cylinder/fitter.h"
#include "algorithms/tour/solver.h"
#include "apps/cli.h"
#include "datasets/catalogue.h"

namespace castbench::cli {

namespace {

template <typename R>
Json FamilyJson(const R& registry) {
  Json methods = Json::array();
  for (const auto& e : registry.entries()) {
    methods.push_back({{"name", e.name}, {"description", e.description}});
  }
  return {{"family", registry.family()}, {"methods", methods}};
}

}  // namespace

void AddListVerb(CLI::App& app) {
  auto* cmd = app.add_subcommand("list", "List the method families, their methods and datasets");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print one JSON object");
  cmd->callback([json] {
    Json families = Json::array({FamilyJson(tour::Solvers()), FamilyJson(cylinder::Fitters())});
    Json datasets = Json::array();
    for (const auto& d : datasets::TourDatasets()) {
      datasets.push_back({{"name", d.name}, {"family", "tour"}, {"description", d.description}});
    }
    if (*json) {
      PrintJson({{"families", families}, {"datasets", datasets}});
      return;
    }
    for (const auto& f : families) {
      std::cout << f["family"].get<std::string>() << ":\n";
      for (const auto& m : f["methods"]) {
        std::cout << "  " << m["name"].get<std::string>() << " — "
                  << m["description"].get<std::string>() << "\n";
      }
    }
    std::cout << "datasets:\n";
    for (const auto& d : datasets) {
      std::cout << "  " << d["name"].get<std::string>() << " (" << d["family"].get<std::string>()
                << ") — " << d["description"].get<std::string>() << "\n";
    }
  });
}

}  // namespace castbench::cli
