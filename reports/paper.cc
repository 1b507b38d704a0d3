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
  std::vector<Figure> figures;
  Table1Options t1;
  t1.budget_runs = options.budget_runs;
  if (options.simulation) {
    md += PaperTable1Section(t1, &figures);
  } else {
    md += "## Table 1 — positioning accuracy\n\nSkipped (`report paper --no-simulation`).\n\n";
  }
  md += PaperHolesSection({}, &figures);
  md += PaperTable2Section({}, &figures);
  md += Table2SegmentationSection();
  md += PaperTable3Section({}, &figures);
  md += "The figures on one page: [paper.html](paper.html).\n";
  auto write = [](const std::string& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(file + ": cannot write");
  };
  write(path, md);
  WriteFigures(dir, figures);
  write(dir + "/paper.html",
        FiguresHtml("castbench — the paper's figures regenerated", "paper.md", figures));
  return path;
}

}  // namespace castbench::reports
