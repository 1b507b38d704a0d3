#include "datasets/catalogue.h"

#include <stdexcept>

#include "algorithms/core/rng.h"

namespace castbench::datasets {

const std::vector<TourDataset>& TourDatasets() {
  static const std::vector<TourDataset> sets = [] {
    using generators::Layout;
    std::vector<TourDataset> v;
    generators::LayoutSpec s;
    s.layout = Layout::kUniform;
    v.push_back({"uniform_fov", "features uniform in a 600 x 450 mm field of view", s});
    s.layout = Layout::kClustered;
    v.push_back({"clustered_fov", "4 Gaussian clusters (sigma 30 mm) in 600 x 450 mm", s});
    s.layout = Layout::kGridJitter;
    v.push_back({"grid_fov", "grid with 25 % jitter in 600 x 450 mm (a hole pattern)", s});
    return v;
  }();
  return sets;
}

const TourDataset& FindTourDataset(const std::string& name) {
  std::string known;
  for (const auto& d : TourDatasets()) {
    if (d.name == name) return d;
    known += (known.empty() ? "" : ", ") + d.name;
  }
  throw std::invalid_argument("unknown tour dataset '" + name + "' (known: " + known + ")");
}

tour::Problem MakeTourProblem(const TourDataset& dataset, int n, std::uint64_t seed,
                              std::uint64_t instance, bool closed) {
  generators::LayoutSpec spec = dataset.spec;
  spec.n = n;
  Points3 pts{Vec3::Zero()};
  const Points3 features = generators::GenerateLayout(
      spec, DeriveSeed(seed, dataset.name + "/" + std::to_string(n), instance));
  pts.insert(pts.end(), features.begin(), features.end());
  tour::Problem p;
  p.instance = std::make_shared<tour::Instance>(
      tour::Instance::FromPoints(std::move(pts), tour::Metric::kEuclidean,
                                 dataset.name + "_n" + std::to_string(n) + "_s" +
                                     std::to_string(seed) + "_i" + std::to_string(instance)));
  p.closed = closed;
  p.start = 0;
  return p;
}

}  // namespace castbench::datasets
