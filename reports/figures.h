// Figures of the reports: SVG files written beside the Markdown that links them
// (reports/svg.h draws them). A section that has figures appends them to a list the writer
// saves; the Markdown refers to each by its file name.
#pragma once

#include <string>
#include <vector>

namespace castbench::reports {

struct Figure {
  std::string file;     // file name in the report's directory, e.g. "figure16_specimen.svg"
  std::string caption;  // one line: what is drawn
  std::string svg;      // the SVG document
};

// The Markdown that shows it: an image line with the caption as alt text, then the caption.
inline std::string FigureMarkdown(const Figure& f) {
  return "![" + f.caption + "](" + f.file + ")\n\n*" + f.caption + "*\n\n";
}

// Adds `f` to `figures` (when given) and returns its Markdown (empty when not).
inline std::string AddFigure(std::vector<Figure>* figures, Figure f) {
  if (figures == nullptr) return "";
  std::string md = FigureMarkdown(f);
  figures->push_back(std::move(f));
  return md;
}

// Writes each figure to dir/file; throws std::runtime_error naming a file it cannot write.
void WriteFigures(const std::string& dir, const std::vector<Figure>& figures);

// An HTML page that shows the figures with their captions, linking the Markdown report
// `markdown_file` (a name in the same directory) for the tables.
std::string FiguresHtml(const std::string& title, const std::string& markdown_file,
                        const std::vector<Figure>& figures);

}  // namespace castbench::reports
