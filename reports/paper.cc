#include "reports/paper.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "reports/cylinder_tables.h"
#include "reports/hole_tables.h"
#include "reports/inspect_tables.h"
#include "reports/tour_tables.h"

namespace castbench::reports {

std::string WritePaperReport(const std::string& dir, const PaperOptions& options) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/paper.md";
  std::string md = "# castbench — the paper's tables regenerated\n\n";
  md +=
      "Paper: a point-cloud-based feature recognition and path planning method for "
      "irregular porous castings (see shared/seed). Published values are printed beside "
      "the recomputed ones; disagreements are flagged.\n\n";
  // Each family adds its section here, in the paper's order.
  Table1Options t1;
  t1.budget_runs = options.budget_runs;
  if (options.simulation) {
    md += PaperTable1Section(t1);
  } else {
    md += "## Table 1 — positioning accuracy\n\nSkipped (`report paper --no-simulation`).\n\n";
  }
  md += PaperHolesSection();
  md += PaperTable2Section();
  md += Table2SegmentationSection();
  md += PaperTable3Section();
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << md;
  if (!out) throw std::runtime_error(path + ": write failed");
  return path;
}

}  // namespace castbench::reports
