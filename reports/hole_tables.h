// The hole family's paper results: Figures 16-17 (section 4.1) regenerated on the generated
// paper specimen (9 through-holes of 8 mm, about 920k points on the plate), every boundary
// method, with the published values beside, the per-hole diameter deviation table, the rim
// bias correction and each hole's KCR bound.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "benchmarks/records.h"
#include "reports/figures.h"

namespace castbench::reports {

struct HolesSectionOptions {
  std::uint64_t seed = 2022;
  bool include_paper_method = false;  // paper_rolling_circle is O(k^2): minutes on the specimen
};

// With `figures`, also Figure 16 (the specimen's boundary points and fitted holes) and Figure
// 17 (the per-hole deviations), linked from the text.
std::string PaperHolesSection(const HolesSectionOptions& options = {},
                              std::vector<Figure>* figures = nullptr);

// `castbench report holes`: the holes suite (evaluate --suite holes) per boundary method and
// noise level over the sweep plates, with the diameter and centre errors against the noise
// (figures, when `figures` is given).
std::string HolesSuiteSection(const std::vector<bench::Record>& records,
                              std::vector<Figure>* figures = nullptr);

// `castbench report holes`, the holes_anywhere suite (evaluate --suite holes_anywhere): per
// scene, bore lean and method, the holes found and their errors against the view tilt, with
// the centre and diameter errors plotted against it (figures, when `figures` is given).
// Empty when the records hold none of that suite.
std::string HolesAnywhereSection(const std::vector<bench::Record>& records,
                                 std::vector<Figure>* figures = nullptr);

}  // namespace castbench::reports
