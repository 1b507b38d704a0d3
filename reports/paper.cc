#include "reports/paper.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "reports/cylinder_tables.h"
#include "reports/hole_tables.h"
#include "reports/tour_tables.h"

namespace castbench::reports {

std::string WritePaperReport(const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/paper.md";
  std::string md = "# castbench — the paper's tables regenerated\n\n";
  md +=
      "Paper: a point-cloud-based feature recognition and path planning method for "
      "irregular porous castings (see shared/seed). Published values are printed beside "
      "the recomputed ones; disagreements are flagged.\n\n";
  // Each family adds its section here, in the paper's order.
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
