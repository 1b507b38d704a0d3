#include "reports/figures.h"

#include <fstream>
#include <stdexcept>

#include "reports/svg.h"

namespace castbench::reports {

void WriteFigures(const std::string& dir, const std::vector<Figure>& figures) {
  for (const auto& f : figures) {
    const std::string path = dir + "/" + f.file;
    std::ofstream out(path, std::ios::binary);
    out << f.svg;
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write");
  }
}

std::string FiguresHtml(const std::string& title, const std::string& markdown_file,
                        const std::vector<Figure>& figures) {
  const std::string t = svg::Escape(title);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + t +
      "</title>\n<style>body{font-family:sans-serif;max-width:900px;margin:2em auto;}"
      "figure{margin:2em 0;}img{max-width:100%;border:1px solid #ddd;}"
      "figcaption{color:#444;}</style>\n</head>\n<body>\n<h1>" +
      t + "</h1>\n<p>The tables, with the published values beside: <a href=\"" +
      svg::Escape(markdown_file) + "\">" + svg::Escape(markdown_file) + "</a>.</p>\n";
  for (const auto& f : figures) {
    html += "<figure>\n<img src=\"" + svg::Escape(f.file) + "\" alt=\"" + svg::Escape(f.caption) +
            "\">\n<figcaption>" + svg::Escape(f.caption) + "</figcaption>\n</figure>\n";
  }
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace castbench::reports
