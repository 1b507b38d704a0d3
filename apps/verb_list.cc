#include <iostream>

#include "algorithms/boundary/boundary.h"
#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/circle/fitter.h"
#include "algorithms/cylinder/fitter.h"
#include "algorithms/filter/filter.h"
#include "algorithms/handeye/handeye.h"
#include "algorithms/holes/holes.h"
#include "algorithms/normals/normals.h"
#include "algorithms/plane/fitter.h"
#include "algorithms/registration/registration.h"
#include "algorithms/segment/segment.h"
#include "algorithms/tour/solver.h"
#include "apps/cli.h"
#include "datasets/catalogue.h"
#include "generators/calibration_session.h"
#include "generators/scenes.h"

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
  auto* cmd =
      app.add_subcommand("list", "List the method families, their methods, datasets and scenes");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print one JSON object");
  cmd->callback([json] {
    Json families = Json::array(
        {FamilyJson(tour::Solvers()), FamilyJson(circle::Fitters()), FamilyJson(plane::Fitters()),
         FamilyJson(cylinder::Fitters()), FamilyJson(filter::Filters()),
         FamilyJson(normals::Estimators()), FamilyJson(boundary::Detectors()),
         FamilyJson(holes::Pipelines()), FamilyJson(segment::Segmenters()),
         FamilyJson(calibration::CameraCalibrators()), FamilyJson(handeye::Solvers()),
         FamilyJson(registration::Registrars())});
    Json datasets = Json::array();
    for (const auto& d : datasets::TourDatasets()) {
      datasets.push_back({{"name", d.name}, {"family", "tour"}, {"description", d.description}});
    }
    Json scenes = Json::array();
    std::vector<generators::SceneInfo> all_scenes = generators::Scenes();
    all_scenes.push_back(generators::CalibrationSessionScene());
    for (const auto& s : all_scenes) {
      Json params = Json::array();
      for (const auto& p : s.params) {
        params.push_back({{"key", p.key},
                          {"default", p.value},
                          {"min", p.min},
                          {"max", p.max},
                          {"integer", p.integer},
                          {"description", p.help}});
      }
      scenes.push_back({{"name", s.name}, {"description", s.description}, {"params", params}});
    }
    if (*json) {
      PrintJson({{"families", families}, {"datasets", datasets}, {"scenes", scenes}});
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
    std::cout << "scenes (castbench generate --scene NAME [--param key=value]):\n";
    for (const auto& s : scenes) {
      std::cout << "  " << s["name"].get<std::string>() << " — "
                << s["description"].get<std::string>() << "\n    params:";
      for (const auto& p : s["params"]) {
        std::cout << " " << p["key"].get<std::string>() << "=" << p["default"].get<double>();
      }
      std::cout << "\n";
    }
  });
}

}  // namespace castbench::cli
