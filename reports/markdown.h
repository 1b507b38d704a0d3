// Markdown tables and number formatting for the reports.
#pragma once

#include <string>
#include <vector>

namespace castbench::reports {

class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void Row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  std::string Markdown() const;
  bool empty() const { return rows_.empty(); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// Fixed-point with `digits` decimals; "—" for a negative sentinel or non-finite value when
// `dash_negative` is set.
std::string Fmt(double v, int digits, bool dash_negative = false);
std::string Percent(double fraction, int digits = 1);  // 0.069 -> "6.9 %"

}  // namespace castbench::reports
