#include "reports/markdown.h"

#include <cmath>
#include <cstdio>

namespace castbench::reports {

namespace {

// A cell's text with its pipes escaped, so "|dD|" stays inside its column.
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string Table::Markdown() const {
  std::string s = "|";
  // (Appended piecewise: GCC 12 warns falsely (-Wrestrict) on " " + std::string here.)
  for (const auto& h : header_) {
    s += ' ';
    s += Cell(h);
    s += " |";
  }
  s += "\n|";
  for (std::size_t i = 0; i < header_.size(); ++i) s += i == 0 ? "---|" : "---:|";
  s += "\n";
  for (const auto& r : rows_) {
    s += "|";
    for (const auto& c : r) {
      s += ' ';
      s += Cell(c);
      s += " |";
    }
    s += "\n";
  }
  return s;
}

std::string Fmt(double v, int digits, bool dash_negative) {
  if (!std::isfinite(v) || (dash_negative && v < 0)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string Percent(double fraction, int digits) {
  if (!std::isfinite(fraction)) return "—";
  return Fmt(100.0 * fraction, digits) + " %";
}

}  // namespace castbench::reports
