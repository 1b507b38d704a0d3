// `castbench report paper`: every paper table regenerated, published values beside.
#pragma once

#include <string>

namespace castbench::reports {

struct PaperOptions {
  int budget_runs = 200;   // Table 1's Monte Carlo error budget: runs per row
  bool simulation = true;  // Table 1's end-to-end simulation (minutes); false: skipped
};

// Writes dir/paper.md, its figures (SVG, linked from the text) and dir/paper.html showing them;
// returns the Markdown's path. Throws std::runtime_error if it cannot write.
std::string WritePaperReport(const std::string& dir, const PaperOptions& options = {});

}  // namespace castbench::reports
