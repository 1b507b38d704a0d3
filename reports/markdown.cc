#include "reports/markdown.h"

#include <cmath>
#include <cstdio>

namespace castbench::reports {

std::string Table::Markdown() const {
  std::string s = "|";
  for (const auto& h : header_) s += " " + h + " |";
  s += "\n|";
  for (std::size_t i = 0; i < header_.size(); ++i) s += i == 0 ? "---|" : "---:|";
  s += "\n";
  for (const auto& r : rows_) {
    s += "|";
    for (const auto& c : r) s += " " + c + " |";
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
