// The hole family's paper results: Figures 16-17 (section 4.1) regenerated on the generated
// paper specimen (9 through-holes of 8 mm, about 920k points on the plate), every boundary
// method, with the published values beside, the per-hole diameter deviation table, the rim
// bias correction and each hole's KCR bound.
#pragma once

#include <cstdint>
#include <string>

namespace castbench::reports {

struct HolesSectionOptions {
  std::uint64_t seed = 2022;
  bool include_paper_method = false;  // paper_rolling_circle is O(k^2): minutes on the specimen
};

std::string PaperHolesSection(const HolesSectionOptions& options = {});

}  // namespace castbench::reports
